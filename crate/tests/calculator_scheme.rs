//! The calculator on a scheme (`predict` with `simulation.rotation`):
//! its INS answers at T, its peaks, its curves and read-out against
//! Runge–Kutta on the equations of docs/ins.md §3 along the same steps
//! (`common::nav`, its own poses and matrices); a preset named in the
//! input against the simulation's exact answer for the same scheme; and
//! what it refuses, by field.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's

mod common;

use common::nav::{as_scheme, close, cycle_of_steps, repeat, Reference, TestStep};
use rotmod::input::parse_calculation;
use rotmod::models::ins::{self, Rotating, State};
use serde_json::{json, Value};
use std::f64::consts::PI;

/// Every error source (`common::nav::every_source`), its initial errors
/// given, as a `predict` document flying `rotation` when given.
fn document(duration: f64, rotation: Option<Value>) -> Value {
    let given =
        json!({"attitude": [1e-4, -2e-4, 3e-4], "velocity": [0.1, -0.2], "position": [10, -20]});
    let (s, i) = common::nav::every_source(duration, given);
    let mut doc = json!({
        "bias": s.bias.as_slice(), "scale_factor": s.scale_factor.as_slice(),
        "misalignment": s.misalignment, "angle_error": s.angle_error, "omega": s.omega,
        "duration": duration, "specific_force": s.specific_force.as_slice(), "ins": i,
    });
    if let Some(r) = rotation {
        doc["simulation"] = json!({ "rotation": r });
    }
    doc
}

const X0: [f64; 7] = [1e-4, -2e-4, 3e-4, 0.1, -0.2, 10.0, -20.0];

/// A two-axis sequence with turns of both signs and a dwell-less step.
const STEPS: [TestStep; 4] = [
    (1, PI, 4.0, 20.0),
    (0, 0.5 * PI, 3.0, 15.0),
    (1, -PI, 2.5, 0.0),
    (0, -0.5 * PI, 5.0, 11.0),
];

fn scheme_json() -> Value {
    serde_json::to_value(as_scheme(&STEPS)).unwrap()
}

/// At T the calculator's rotating platform is the RK4 integration along
/// the scheme's steps, its peaks the integration's largest node to the
/// peak search's refinement, its parts by source add up to it, and its
/// fixed platform is the one without a scheme, to the bit.
#[test]
fn the_calculator_on_a_scheme_is_the_direct_integration() {
    let duration = 3000.0;
    let c = parse_calculation(&document(duration, Some(scheme_json())).to_string()).unwrap();
    assert!(matches!(c.rotating, Rotating::Scheme { .. }));
    let ins_settings = c.ins.unwrap();
    let p = rotmod::navigation::predict::predict(&c).ins.unwrap();
    let reference = Reference {
        s: c.scenario.clone(),
        ins: ins_settings,
    };
    let want = reference.integrate(State::from(X0), &STEPS);
    let nav = p.rotating;
    let got = State::from([
        nav.attitude[0],
        nav.attitude[1],
        nav.attitude[2],
        nav.velocity[0],
        nav.velocity[1],
        nav.position[0],
        nav.position[1],
    ]);
    close(&got, &want, 1e-9, "predict on the scheme at T");
    let pieces = repeat(&cycle_of_steps(&STEPS), duration);
    let (top_r, top_v) = reference.peaks_pieces(State::from(X0), &pieces);
    let peak = p.max_abs.rotating;
    assert!(
        peak.horizontal >= top_r * (1.0 - 1e-9) && peak.horizontal <= top_r * 1.001,
        "peak ‖δr‖ {} vs RK4 nodes {top_r}",
        peak.horizontal
    );
    let v_peak = peak.velocity[0].hypot(peak.velocity[1]);
    assert!(
        v_peak >= top_v * (1.0 - 1e-9),
        "peak velocity components {v_peak} under the RK4 nodes' norm {top_v}"
    );
    let parts = serde_json::to_value(p.by_source.rotating).unwrap();
    let sum: Vec<f64> = (0..2)
        .map(|k| {
            parts
                .as_object()
                .unwrap()
                .iter()
                .filter(|(name, _)| *name != "dominant")
                .map(|(_, n)| n["position"][k].as_f64().unwrap())
                .sum()
        })
        .collect();
    for k in 0..2 {
        assert!(
            (sum[k] - nav.position[k]).abs() <= 1e-9 * nav.horizontal,
            "parts {sum:?} vs {:?}",
            nav.position
        );
    }
    let plain = parse_calculation(&document(duration, None).to_string()).unwrap();
    let q = rotmod::navigation::predict::predict(&plain).ins.unwrap();
    assert_eq!(p.fixed, q.fixed);
    assert_eq!(p.max_abs.fixed, q.max_abs.fixed);
    assert_eq!(q.scheme, None);
    let named = p.scheme.unwrap();
    assert_eq!(named.rotation, as_scheme(&STEPS));
    assert!(
        named.description.contains("4 turns"),
        "{}",
        named.description
    );
}

/// The curves, the read-out and the chart follow the scheme: each at its
/// times against RK4 along the steps up to that time.
#[test]
fn the_calculators_curves_and_read_out_follow_the_scheme() {
    let duration = 1800.0;
    let c = parse_calculation(&document(duration, Some(scheme_json())).to_string()).unwrap();
    let (s, i) = (&c.scenario, c.ins.as_ref().unwrap());
    let reference = Reference {
        s: s.clone(),
        ins: *i,
    };
    let cycle = cycle_of_steps(&STEPS);
    let rk = |t: f64| reference.integrate_pieces(State::from(X0), &repeat(&cycle, t));
    let n = 10;
    let curves = ins::curves_on(s, i, &c.rotating, n);
    for k in [1, 4, 7, 9] {
        let t = curves.t[k];
        let got = State::from(std::array::from_fn::<f64, 7, _>(|j| {
            curves.rotating.column(j)[k]
        }));
        close(&got, &rk(t), 1e-9, &format!("curves at {t} s"));
    }
    for t in [0.0, 7.3, 123.4, 1000.0, duration] {
        let at = ins::at_on(s, i, &c.rotating, t).unwrap().rotating;
        let got = State::from([
            at.attitude[0],
            at.attitude[1],
            at.attitude[2],
            at.velocity[0],
            at.velocity[1],
            at.position[0],
            at.position[1],
        ]);
        let want = if t == 0.0 { State::from(X0) } else { rk(t) };
        close(&got, &want, 1e-9, &format!("read-out at {t} s"));
    }
    let window = rotmod::chart::window::Window::whole(duration);
    let opts: ins::chart::InsChartOptions =
        serde_json::from_value(json!({"shown": "position"})).unwrap();
    let chart = ins::chart::spec(s, i, &c.rotating, &opts, &window, 40);
    let rotating = chart
        .lines
        .iter()
        .find(|l| l.label == "rotating north")
        .unwrap();
    let end = rk(duration);
    let last = *rotating.v.last().unwrap();
    assert!(
        (last - end[5]).abs() <= 1e-9 * end[5].abs().max(end[6].abs()),
        "chart's last {last} vs {}",
        end[5]
    );
    let fixed = chart
        .lines
        .iter()
        .find(|l| l.label == "fixed north")
        .unwrap();
    let plain = ins::chart::spec(s, i, &Rotating::Continuous, &opts, &window, 40);
    assert_eq!(
        fixed.v,
        plain
            .lines
            .iter()
            .find(|l| l.label == "fixed north")
            .unwrap()
            .v
    );
}

/// A preset named in the input is resolved at the scenario's ω, and the
/// calculator's answer at T is the simulation's exact one for it.
#[test]
fn a_named_preset_is_the_simulations_exact_answer() {
    let doc = document(3600.0, Some(json!({"preset": "reversing"})));
    let c = parse_calculation(&doc.to_string()).unwrap();
    let Rotating::Scheme { scheme, .. } = &c.rotating else {
        panic!("a scheme")
    };
    let p = rotmod::navigation::predict::predict(&c).ins.unwrap();
    let (s, i) = (&c.scenario, c.ins.as_ref().unwrap());
    let want = ins::sim::exact::at_end(s, i, scheme).unwrap().unwrap();
    let want = want.position[0].hypot(want.position[1]);
    let rel = (p.rotating.horizontal - want).abs() / want;
    assert!(rel <= 1e-9, "{} vs {want}", p.rotating.horizontal);
    assert_eq!(
        serde_json::to_value(scheme).unwrap(),
        json!({"kind": "reversing", "rate": 0.63, "turns": 1.0})
    );
    // Reversing every turn cuts the rotation-axis gyro scale factor's
    // heading drift, which continuous rotation leaves: the words' premise.
    let continuous = ins::predict(s, i);
    assert!(p.rotating.attitude[2].abs() < continuous.rotating.attitude[2].abs());
    assert!(p.warnings.iter().all(|w| !w.contains("Schuler")));
}

/// What the calculator refuses, by field, before any work.
#[test]
fn the_calculators_scheme_refusals_name_the_field() {
    let mut open = document(600.0, Some(json!({"kind": "fixed"})));
    open.as_object_mut().unwrap().remove("ins");
    let cases = [
        (open, "simulation.rotation"),
        (
            {
                let mut d = document(600.0, None);
                d["simulation"] = json!({"rotation": {"kind": "fixed"}, "runs": 3});
                d
            },
            "simulation.runs",
        ),
        (
            document(600.0, Some(json!({"preset": "nine"}))),
            "simulation.rotation.preset",
        ),
        (
            document(
                1e7,
                Some(json!({"kind": "indexed", "angles": [0, PI], "dwell": 1, "transition": 1})),
            ),
            "simulation.rotation",
        ),
        (
            document(600.0, Some(json!({"kind": "continuous", "rate": 1e9}))),
            "simulation.rotation.rate",
        ),
    ];
    for (doc, field) in cases {
        let e = parse_calculation(&doc.to_string()).unwrap_err();
        let text = e.to_string();
        assert!(text.starts_with(field), "{field}: {text}");
        assert!(
            text.contains("allowed") || text.contains("known:"),
            "{text}"
        );
    }
}
