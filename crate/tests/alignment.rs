//! The rotating self-alignment (docs/ins.md §3) against an independent
//! computation: the reference of `common::nav` (the forcing from the
//! gimbal's matrices along the scheme as the test writes it, its cycle
//! mean and the mean of its running integral by its own quadrature, then
//! Runge–Kutta on the equations) for continuous, reversing, indexed and
//! dual-axis schemes; and the case that shows what centring does.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's

mod common;

use common::nav::{as_scheme, close, cycle_of_indexed, cycle_of_steps, repeat, Piece, Reference};
use rotmod::models::ins::alignment;
use rotmod::models::ins::sim::{self as inertial, exact::exact};
use rotmod::models::ins::{self, Dynamics, Ins, State};
use rotmod::scheme::Scheme;
use rotmod::Scenario;
use serde_json::{json, Value};
use std::f64::consts::PI;

/// Every error source, at 40° N, heading 0.4, aligned while turning.
fn case(duration: f64) -> (Scenario, Ins) {
    common::nav::every_source(duration, json!({"alignment": "rotating"}))
}

fn scheme(v: Value) -> Scheme {
    serde_json::from_value(v).unwrap()
}

/// The schemes, each with its first cycle as the reference writes it.
fn schemes() -> Vec<(&'static str, Scheme, Vec<Piece>)> {
    let w = 0.63;
    let turn = 2.0 * PI / w;
    let dual = [
        (1, PI, 4.0, 30.0),
        (0, PI, 4.0, 30.0),
        (1, -PI, 4.0, 30.0),
        (0, 0.5 * PI, 3.0, 15.0),
        (0, -1.5 * PI, 5.0, 0.0),
    ];
    let angles = [0.3, 0.3 + PI, 0.3 + 0.5 * PI, 0.3 + 1.5 * PI];
    vec![
        (
            "continuous",
            scheme(json!({"kind": "continuous", "rate": w})),
            cycle_of_steps(&[(0, 2.0 * PI, turn, 0.0)]),
        ),
        (
            "reversing",
            scheme(json!({"kind": "reversing", "rate": w, "turns": 1.0})),
            cycle_of_steps(&[(0, 2.0 * PI, turn, 0.0), (0, -2.0 * PI, turn, 0.0)]),
        ),
        (
            "indexed",
            scheme(json!({"kind": "indexed", "angles": angles, "dwell": 30.0, "transition": 4.0})),
            cycle_of_indexed(&angles, 30.0, 4.0),
        ),
        ("dual-axis", as_scheme(&dual), cycle_of_steps(&dual)),
    ]
}

/// The library's alignment over each scheme's first cycle equals the
/// reference's to 1e-9 of the attitude; the exact response from it (the
/// chain of exponentials) equals Runge–Kutta from the reference's
/// alignment over 40 min to 1e-8, and for the indexed scheme (ramps: no
/// exact chain) the sampled run at 100 Hz to 1e-4.
#[test]
fn every_scheme_aligns_over_its_first_cycle() {
    let (s, i) = case(2400.0);
    let d = Dynamics::new(&s, &i);
    let reference = Reference {
        s: s.clone(),
        ins: i,
    };
    for (name, scheme, cycle) in schemes() {
        let profile = scheme.profile().unwrap();
        let want0 = reference.aligned(&cycle, true);
        let got0 = alignment::initial(&d, &s, &profile);
        let err = (got0 - want0).amax() / want0.amax();
        assert!(err < 1e-9, "{name}: aligned {got0} vs {want0}: {err}");
        // Centring moves the attitude by far more than the tolerance.
        let plain = reference.aligned(&cycle, false);
        assert!((plain - want0).amax() > 1e-6 * want0.amax(), "{name}");
        let want = reference.integrate_pieces(want0, &repeat(&cycle, s.duration));
        if profile.constant_rate() {
            let got = exact(&s, &i, &profile, &[s.duration]).unwrap()[0];
            close(&got, &want, 1e-8, name);
        } else {
            let sim = common::settings(100.0, scheme);
            let plan = sim.plan(&s).unwrap();
            let run = inertial::run(&s, &i, &sim, &plan, &mut |_| false).unwrap();
            close(&State::from(run.r#final.to_array()), &want, 1e-4, name);
        }
    }
}

/// The case of docs/ins.md §3: a gyro leaning 1 mrad toward the rotation
/// axis, continuous rotation at 0.63 rad/s, 50.4° N, 90 min. Aligned at
/// the centre of the attitude oscillation the turn drives, the error is
/// 5.13 m at T (about 13 m at the peak); the cycle mean of the forcing
/// alone leaves the oscillation's mean as a tilt, 368 m at T. `predict`
/// gives the first; the reference from both alignments gives both.
#[test]
fn a_turning_alignment_sits_at_the_centre_of_the_oscillation() {
    let doc = json!({
        "bias": [0, 0, 0], "omega": 0.63, "duration": 5400, "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.88, "gyro": {"misalignment": {"xy": 1e-3}},
                "initial": {"alignment": "rotating"}}
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    let i = i.unwrap();
    let p = ins::predict(&s, &i);
    let at_t = p.rotating.horizontal;
    assert!((at_t / 5.13 - 1.0).abs() < 0.01, "at T {at_t}");
    let peak = p.max_abs.rotating.horizontal;
    assert!(peak > 12.0 && peak < 14.0, "peak {peak}");
    let reference = Reference {
        s: s.clone(),
        ins: i,
    };
    let cycle = cycle_of_steps(&[(0, 2.0 * PI, 2.0 * PI / 0.63, 0.0)]);
    let pieces = repeat(&cycle, s.duration);
    let centred = reference.integrate_pieces(reference.aligned(&cycle, true), &pieces);
    let r = centred[5].hypot(centred[6]);
    assert!((r - at_t).abs() < 1e-6 * at_t, "reference {r} vs {at_t}");
    let tilted = reference.integrate_pieces(reference.aligned(&cycle, false), &pieces);
    let r = tilted[5].hypot(tilted[6]);
    assert!((r / 368.0 - 1.0).abs() < 0.01, "cycle mean alone: {r}");
    // The breakdown gives it all to the gyros' non-orthogonality: the
    // alignment is that source's own, and `initial` is only given errors.
    let b = &p.by_source.rotating;
    assert_eq!(b.initial.horizontal, 0.0);
    assert!((b.gyro_misalignment.horizontal - at_t).abs() < 1e-9 * at_t);
}

/// What an alignment hides (docs/ins.md §3): on a fixed platform aligned
/// at rest, an east accelerometer bias (z at heading 0) and an east gyro
/// bias leave an equilibrium — no error at all after 90 min (rounding) —
/// where, unaligned, they give 184 m and 3.19 km. The same alignment
/// followed by turning brings them back (185 m, 3.19 km: the tilt and the
/// heading the alignment set are no longer balanced); aligned while
/// turning, the alignment sees their cycle mean, zero, and they are only
/// modulated (0.52 m, under a millimetre).
#[test]
fn a_static_alignment_hides_the_east_biases_and_turning_brings_them_back() {
    let run = |acc: [f64; 3], gyro: [f64; 3], alignment: &str| {
        let doc = json!({
            "bias": acc, "omega": 0.63, "duration": 5400, "specific_force": [0, 9.80665, 0],
            "ins": {"latitude": 0.88, "gyro": {"bias": gyro}, "initial": {"alignment": alignment}}
        });
        let (s, i) = rotmod::input::split_ins(doc).unwrap();
        let p = ins::predict(&s, &i.unwrap());
        (p.fixed.horizontal, p.rotating.horizontal)
    };
    let near = |got: f64, want: f64, what: &str| {
        assert!((got / want - 1.0).abs() < 0.01, "{what}: {got} vs {want}");
    };
    for (acc, gyro, bare, back, modulated) in [
        ([0.0, 0.0, 1e-3], [0.0; 3], 184.2, 184.7, 0.524),
        ([0.0; 3], [0.0, 0.0, 1e-7], 3187.4, 3187.4, 7.98e-4),
    ] {
        let (hidden, turned) = run(acc, gyro, "static");
        assert!(hidden < 1e-9, "{acc:?} {gyro:?}: hidden {hidden}");
        near(run(acc, gyro, "none").0, bare, "unaligned");
        near(turned, back, "aligned at rest, then turning");
        near(
            run(acc, gyro, "rotating").1,
            modulated,
            "aligned while turning",
        );
    }
    // The breakdown: a hidden source is hidden in its own share too, not a
    // large term cancelled by a large `initial` one.
    let doc = json!({
        "bias": [0, 0, 1e-3], "omega": 0.63, "duration": 5400, "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.88, "initial": {"alignment": "static"}}
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    let b = ins::predict(&s, &i.unwrap()).by_source.fixed;
    assert!(b.accelerometer_bias.horizontal < 1e-9, "{b:?}");
    assert_eq!(b.initial.horizontal, 0.0);
    // The north accelerometer bias is not hidden: its tilt leaks through
    // the Earth rate into the heading.
    let (north, _) = run([1e-3, 0.0, 0.0], [0.0; 3], "static");
    assert!(north > 100.0, "north {north}");
}

/// An alignment gyrocompasses with Ω·cos L: below 1e-9 rad/s (subnormal
/// rates made every INS number null) it is refused by name before any
/// work; just above, every command's numbers are finite.
#[test]
fn an_alignment_needs_an_earth_rate_it_can_gyrocompass_with() {
    use assert_cmd::Command;
    let input = |rate: f64, alignment: &str| {
        json!({"bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 1800,
               "specific_force": [0, 9.80665, 0],
               "ins": {"latitude": 1.5, "earth_rate": rate, "gyro": {"bias": [1e-9, 1e-9, 0]},
                       "initial": {"alignment": alignment}}})
    };
    for rate in [1e-320, 1e-310, 1e-12, 1.41e-8] {
        for alignment in ["static", "rotating"] {
            let text = input(rate, alignment).to_string();
            let e = rotmod::input::parse_predict(&text)
                .expect_err("refused")
                .to_string();
            assert!(
                e.starts_with("ins.earth_rate: ")
                    && e.contains("allowed for an alignment: Ω·cos L ≥ 1e-9 rad/s"),
                "{rate}: {e}"
            );
        }
    }
    // Given initial errors need no gyrocompass: a tiny rate is taken.
    let given = json!({"bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 1800,
        "specific_force": [0, 9.80665, 0], "ins": {"latitude": 1.5, "earth_rate": 1e-320}});
    assert!(rotmod::input::parse_predict(&given.to_string()).is_ok());
    // Just above the limit: predict's, size's and simulate's numbers are all finite.
    fn finite(v: &Value, at: &str) {
        match v {
            Value::Number(n) => assert!(n.as_f64().unwrap().is_finite(), "{at}"),
            Value::Array(a) => a
                .iter()
                .enumerate()
                .for_each(|(i, x)| finite(x, &format!("{at}[{i}]"))),
            Value::Object(o) => o.iter().for_each(|(k, x)| finite(x, &format!("{at}.{k}"))),
            _ => {}
        }
    }
    let rate = 1e-9 / 1.5f64.cos() * (1.0 + 1e-9);
    for alignment in ["static", "rotating"] {
        let mut doc = input(rate, alignment);
        let run = |args: &[&str], doc: &Value| {
            let out = Command::cargo_bin("rotmod")
                .unwrap()
                .args(args)
                .write_stdin(doc.to_string())
                .output()
                .unwrap();
            assert!(
                out.status.success(),
                "{args:?}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            String::from_utf8(out.stdout).unwrap()
        };
        let predicted: Value = serde_json::from_str(&run(&["predict", "-"], &doc)).unwrap();
        finite(&predicted, "predict");
        assert!(
            predicted["ins"]["rotating"]["attitude"][2].is_number(),
            "{alignment}: a heading"
        );
        let csv = run(&["predict", "--format", "csv", "-"], &doc);
        // Every row keyed by name, with a value (a null once made empty
        // cells and keys `.0`, `.1`, `.2`).
        for line in csv.lines().filter(|l| l.starts_with("ins.")) {
            let cells: Vec<&str> = line.split(',').collect();
            assert!(
                cells.len() >= 2 && !cells[1].is_empty(),
                "{alignment}: {line}"
            );
            assert!(
                !cells[0].ends_with(".0") && !cells[0].ends_with(".2"),
                "{alignment}: {line}"
            );
        }
        doc["simulation"] =
            json!({"sample_rate": 10, "rotation": {"kind": "continuous", "rate": 0.63}});
        let simulated: Value = serde_json::from_str(&run(&["simulate", "-"], &doc)).unwrap();
        finite(&simulated, "simulate");
        doc.as_object_mut().unwrap().remove("simulation");
        doc["requirement"] = json!({"position": 5000});
        let sized: Value = serde_json::from_str(&run(&["size", "-"], &doc)).unwrap();
        finite(&sized, "size");
    }
}
