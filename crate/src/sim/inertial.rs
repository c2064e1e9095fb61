//! One sampled run of the INS model (docs/ins.md §3) under any rotation
//! scheme: the platform's angle θ_k and rate ω_k at each sample come from
//! the scheme's profile (as for the open-loop run), the instrument errors
//! are rotated to the navigation frame there, and the 7-state error
//! x = (φ_N, φ_E, φ_D, δv_N, δv_E, δr_N, δr_E) advances by
//! [`Sampled::step`](crate::model::ins::Sampled): the exact transition of
//! the Schuler and Earth-rate dynamics, the trapezoidal rule on the
//! forcing — second order in Δt. It starts from the initial errors or the
//! alignment `ins.initial` gives, for the scheme's platform held at its
//! first angle (static) or turning at the scheme's first rate (rotating).
//! Units: SI (rad, m/s, m).

use serde::{Deserialize, Serialize};

use super::angles::Angles;
use super::sinks::{Curve, Decimator, Sink};
use super::{Plan, Simulation};
use crate::model::ins::{Dynamics, Ins, NavForcing, State};
use crate::scenario::{Model, Scenario};

/// The errors at one time: attitude (N, E, D), velocity (N, E), position (N, E).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InsFinal {
    pub attitude: [f64; 3],
    pub velocity: [f64; 2],
    pub position: [f64; 2],
}

impl InsFinal {
    pub fn of(x: &State) -> InsFinal {
        InsFinal {
            attitude: [x[0], x[1], x[2]],
            velocity: [x[3], x[4]],
            position: [x[5], x[6]],
        }
    }
}

/// Each error over the run, min/max decimated (see `sinks`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct InsCurves {
    pub attitude: [Curve; 3],
    pub velocity: [Curve; 2],
    pub position: [Curve; 2],
}

/// One sampled INS run: the errors at T and their curves.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InsSingle {
    pub r#final: InsFinal,
    pub curves: InsCurves,
}

/// Runs the INS model sampled at `plan`'s steps; `cancel` is polled every
/// 2^16 samples. `points` bounds each curve's points.
pub fn run(
    scn: &Scenario,
    ins: &Ins,
    sim: &Simulation,
    plan: &Plan,
    cancel: &mut dyn FnMut(u64) -> bool,
) -> Option<InsSingle> {
    let full = Scenario {
        model: Model::Complete,
        ..scn.clone()
    };
    let d = Dynamics::new(scn, ins);
    let model = d.sampled(&full, plan.dt);
    let mut angles = Angles::new(&plan.profile, plan.dt);
    let quiet = NavForcing::zeros();
    let first = angles.next();
    let rate0 = angles.rate_last();
    // The alignment sees the platform as the scheme starts it: held at its
    // first angle (static), or turning at its first rate (rotating).
    let x0 = d.initial_at(scn, rate0, first.1.atan2(first.0));
    let mut y = model.scaled(&x0);
    let mut b = model.input(first, rate0, &quiet);
    let start = |x: &State| [x[0], x[1], x[2], x[3], x[4], 0.0];
    let mut a = Decimator::new(plan.steps, sim.points).starting_at(start(&x0));
    let mut p =
        Decimator::new(plan.steps, sim.points).starting_at([x0[5], x0[6], 0.0, 0.0, 0.0, 0.0]);
    let v3 = |a: f64, b: f64, c: f64| nalgebra::Vector3::new(a, b, c);
    for k in 1..=plan.steps {
        if k & 0xFFFF == 0 && cancel(k) {
            return None;
        }
        let cs = angles.next();
        let b_next = model.input(cs, angles.rate_last(), &quiet);
        y = model.step(&y, &b, &b_next);
        b = b_next;
        let t = if k == plan.steps {
            scn.duration
        } else {
            k as f64 * plan.dt
        };
        let x = model.unscaled(&y);
        a.sample(k, t, &v3(x[0], x[1], x[2]), &v3(x[3], x[4], 0.0));
        p.sample(k, t, &v3(x[5], x[6], 0.0), &v3(0.0, 0.0, 0.0));
    }
    let x = model.unscaled(&y);
    let (a, p) = (a.finish(), p.finish());
    let [a0, a1, a2] = a.velocity;
    let [v0, v1, _] = a.position;
    let [p0, p1, _] = p.velocity;
    Some(InsSingle {
        r#final: InsFinal::of(&x),
        curves: InsCurves {
            attitude: [a0, a1, a2],
            velocity: [v0, v1],
            position: [p0, p1],
        },
    })
}
