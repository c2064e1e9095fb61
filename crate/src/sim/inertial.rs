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
//!
//! Noise: the accelerometers' (as the open-loop run's, the same stream for
//! a seed) and the gyros' (`noise.gyro`: angle random walk, Gauss–Markov
//! bias, rate random walk; a stream of its own, so adding gyro noise
//! leaves the accelerometers' draws as they were), per platform axis,
//! rotated to the navigation frame at each sample's measured angle. A
//! bias is forcing, taken at both ends of a step like the rest; a white
//! term is the step's increment (δv, δθ), added to the state at its end.
//! Units: SI (rad, m/s, m).

use serde::{Deserialize, Serialize};

use nalgebra::Vector3;

use super::angles::Angles;
use super::noise::{self, Normals, Processes};
use super::sinks::{Curve, Decimator, Sink};
use super::{Plan, Simulation};
use crate::model::ins::{Dynamics, Ins, NavForcing, State};
use crate::model::rotation::{Integrand, UPRIGHT};
use crate::scenario::{Model, Scenario};

/// Mixed into the seed for the gyros' stream (the golden ratio's bits).
const GYRO_STREAM: u64 = 0x9E37_79B9_7F4A_7C15;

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
    // The noise: two seeded streams, each with its processes and normals.
    let frames = Integrand::new(&full, UPRIGHT);
    let mut acc_rng = noise::rng(sim.seed);
    let mut acc = Processes::new(&sim.noise, plan.dt, &mut acc_rng);
    let mut acc_normals = Normals::new(acc.slots(), &mut acc_rng);
    let mut gyro_rng = noise::rng(sim.seed ^ GYRO_STREAM);
    let mut gyro = Processes::new(&sim.noise.gyro.as_processes(), plan.dt, &mut gyro_rng);
    let mut gyro_normals = Normals::new(gyro.slots(), &mut gyro_rng);
    let noisy = acc.has_bias() || acc.has_white() || gyro.has_bias() || gyro.has_white();
    // Platform-frame vectors (accelerometers', gyros') at the measured
    // angle `rot`, as navigation-frame forcing.
    let to_nav = |rot: (f64, f64), a: [f64; 3], g: [f64; 3]| {
        d.to_navigation(
            &frames.to_instrument(rot, Vector3::from(a)),
            &frames.to_instrument(rot, Vector3::from(g)),
        )
    };
    let first = angles.next();
    let rate0 = angles.rate_last();
    let mut rot = frames.measured(first.0, first.1);
    let bias0 = if noisy {
        to_nav(rot, acc.bias(), gyro.bias())
    } else {
        NavForcing::zeros()
    };
    // The alignment sees the platform as the scheme starts it: held at its
    // first angle (static), or turning at its first rate (rotating).
    let x0 = d.initial_at(scn, rate0, first.1.atan2(first.0));
    let mut y = model.scaled(&x0);
    let mut b = model.input(first, rate0, &bias0);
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
        let (b_next, jump) = if noisy {
            let (wa, ba) = acc.step(acc_normals.take());
            let (wg, bg) = gyro.step(gyro_normals.take());
            let white = model.scaled_forcing(&to_nav(rot, wa, wg));
            rot = frames.measured(cs.0, cs.1);
            (
                model.input(cs, angles.rate_last(), &to_nav(rot, ba, bg)),
                white,
            )
        } else {
            (
                model.input(cs, angles.rate_last(), &NavForcing::zeros()),
                State::zeros(),
            )
        };
        y = model.step(&y, &b, &b_next) + jump;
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
