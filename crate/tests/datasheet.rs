//! A datasheet's noise figures read into the simulated processes: the
//! Gauss–Markov conventions against the Allan variance of the process,
//! derived here from its autocorrelation; each unit against its
//! definition; the datasheet form against the same run in SI.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // the test's own numbers use std's functions

use rotmod::sim::noise::datasheet::{GM_PEAK_RATIO, GM_PEAK_TAU, IEEE_B_FLOOR};
use rotmod::sim::noise::Noise;
use std::f64::consts::PI;

/// The Allan variance of a Gauss–Markov process (variance σ² = 1,
/// correlation time 1) at averaging time x, from its autocorrelation
/// R(t) = e^{−|t|}: with I the integral over one window,
/// Var I = 2(x − 1 + e^{−x}) and Cov(I₁, I₂) = (1 − e^{−x})² for
/// neighbouring windows, so σ_A²(x) = (Var I − Cov)/x².
fn gm_allan_variance(x: f64) -> f64 {
    (2.0 * (x - 1.0 + (-x).exp()) - (1.0 - (-x).exp()).powi(2)) / (x * x)
}

#[test]
fn the_gauss_markov_peak_is_where_the_datasheet_convention_puts_it() {
    // Ternary search for the maximum of σ_A(x) on [0.5, 5] (one peak).
    let (mut lo, mut hi) = (0.5, 5.0);
    for _ in 0..200 {
        let (a, b) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
        if gm_allan_variance(a) < gm_allan_variance(b) {
            lo = a;
        } else {
            hi = b;
        }
    }
    let x = 0.5 * (lo + hi);
    let peak = gm_allan_variance(x).sqrt();
    // The constants are these to their four digits.
    assert!(
        (x - GM_PEAK_TAU).abs() < 5e-5,
        "peak at {x} correlation times"
    );
    assert!((peak - GM_PEAK_RATIO).abs() < 5e-5, "peak {peak}·σ");
    // A flicker floor is B·√(2 ln 2 / π), to the three digits IEEE 952 prints.
    let flicker = (2.0 * 2f64.ln() / PI).sqrt();
    assert!((flicker - IEEE_B_FLOOR).abs() < 5e-4, "{flicker}");
}

fn noise_of(text: &str) -> Result<Noise, rotmod::Error> {
    rotmod::error::parse_json_in::<Noise>(text, "simulation.noise")
}

#[test]
fn a_datasheet_reads_into_the_processes() {
    let n = noise_of(
        r#"{"datasheet": {"vrw": "0.06 m/s/√h", "bias_instability": "0.05 mg",
            "bias_instability_tau": "100 s", "bias_random_walk": "2 µg/√s",
            "gyro": {"arw": "0.15 °/√h", "bias_instability": "0.5 deg/h",
                     "bias_instability_tau": "3 min", "bias_instability_is": "ieee_b",
                     "rate_random_walk": "0.1 deg/h/rth"}}}"#,
    )
    .unwrap();
    let g0 = 9.80665;
    let close = |got: f64, want: f64| {
        assert!(
            (got - want).abs() <= 1e-15 * want.abs(),
            "{got} against {want}"
        )
    };
    for i in 0..3 {
        // m/s/√h: 1/60 of m/s/√s.
        close(n.vrw[i], 0.06 / 60.0);
        close(n.bias_instability[i], 0.05e-3 * g0 / 0.6174);
        close(n.correlation_time[i], 100.0 / 1.8926);
        close(n.bias_random_walk[i], 2e-6 * g0);
        close(n.gyro.arw[i], 0.15 * PI / 180.0 / 60.0);
        // B, so the floor is 0.664·B.
        close(
            n.gyro.bias_instability[i],
            0.664 * 0.5 * PI / 180.0 / 3600.0 / 0.6174,
        );
        close(n.gyro.correlation_time[i], 180.0 / 1.8926);
        close(n.gyro.rate_random_walk[i], 0.1 * PI / 180.0 / 3600.0 / 60.0);
    }
    // A plain number is SI; no floor, no process (and no averaging time needed).
    let n = noise_of(r#"{"datasheet": {"vrw": 0.001}}"#).unwrap();
    assert_eq!(
        (n.vrw, n.bias_instability, n.correlation_time),
        ([0.001; 3], [0.0; 3], [0.0; 3])
    );
}

#[test]
fn a_bad_figure_names_its_field_and_what_is_allowed() {
    for (text, path, says) in [
        (
            r#"{"vrw": "0.06 furlongs"}"#,
            "simulation.noise.datasheet.vrw",
            "m/s/√h",
        ),
        (
            r#"{"vrw": "fast"}"#,
            "simulation.noise.datasheet.vrw",
            "not a number with a unit",
        ),
        (
            r#"{"vrw": "-1 m/s/rth"}"#,
            "simulation.noise.datasheet.vrw",
            "out of range",
        ),
        (
            r#"{"bias_instability": "0.05 mg"}"#,
            "simulation.noise.datasheet.bias_instability_tau",
            "is required",
        ),
        (
            r#"{"gyro": {"arw": "1 mg"}}"#,
            "simulation.noise.datasheet.gyro.arw",
            "°/√h",
        ),
        (
            r#"{"bias_instability_is": "sigma"}"#,
            "simulation.noise.datasheet.bias_instability_is",
            "floor",
        ),
        (
            r#"{"speed": "1 m/s"}"#,
            "simulation.noise.datasheet.speed",
            "vrw",
        ),
    ] {
        let e = noise_of(&format!(r#"{{"datasheet": {text}}}"#))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with(&format!("{path}: ")), "{text}: {e}");
        assert!(e.contains(says), "{text}: {e}");
    }
    let both = noise_of(r#"{"vrw": [0, 0, 0], "datasheet": {}}"#)
        .unwrap_err()
        .to_string();
    assert!(
        both.starts_with("simulation.noise.datasheet: ") && both.contains("not both"),
        "{both}"
    );
}

#[test]
fn every_unit_is_its_definition() {
    use rotmod::units::{find, KINDS};
    for (kind, units) in KINDS {
        assert_eq!(units[0].si, 1.0, "{kind}: the first unit is SI");
        for u in units.iter() {
            assert!(u.id.is_ascii(), "{kind} {}", u.id);
            assert_eq!(find(kind, u.id), Some(*u));
            assert_eq!(find(kind, u.label), Some(*u));
        }
    }
    let g0 = 9.80665;
    let deg = PI / 180.0;
    for (kind, id, want) in [
        ("acceleration", "ug", 1e-6 * g0),
        ("drift", "deg/h", deg / 3600.0),
        ("density", "ug/rtHz", 1e-6 * g0),
        ("arw", "deg/rth", deg / 60.0),
        ("rrw", "deg/h/rth", deg / 3600.0 / 60.0),
        ("walk", "m/s/h/rth", 1.0 / 3600.0 / 60.0),
        ("speed", "kn", 1852.0 / 3600.0),
        ("rate", "rpm", 2.0 * PI / 60.0),
        ("angle", "arcsec", deg / 3600.0),
    ] {
        let u = find(kind, id).unwrap();
        assert!(
            (u.si - want).abs() <= 1e-15 * want,
            "{kind} {id}: {} against {want}",
            u.si
        );
    }
    // The micro sign and the Greek mu read alike.
    assert_eq!(find("acceleration", "μg"), find("acceleration", "µg"));
}

/// `rotmod simulate` of the same run, its noise once as a datasheet and
/// once in SI: the same output.
#[test]
fn the_datasheet_form_runs_as_the_si_form() {
    use assert_cmd::Command;
    let run = |noise: &str| {
        let input = format!(
            r#"{{"bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 300, "specific_force": [0, 9.80665, 0], "ins": {{"latitude": 0.87}},
                "simulation": {{"sample_rate": 10, "rotation": {{"kind": "continuous", "rate": 0.63}}, "runs": 3, "points": 5, "seed": 4, "noise": {noise}}}}}"#
        );
        let out = Command::cargo_bin("rotmod")
            .unwrap()
            .arg("simulate")
            .arg("-")
            .write_stdin(input)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        out.stdout
    };
    let sheet = run(
        r#"{"datasheet": {"vrw": "0.06 m/s/rth", "bias_instability": "0.05 mg", "bias_instability_tau": "100 s",
                 "gyro": {"arw": "0.15 deg/rth", "bias_instability": "0.5 deg/h", "bias_instability_tau": "100 s"}}}"#,
    );
    let (s, t, g, gt) = (
        0.05e-3 * 9.80665 / 0.6174,
        100.0 / 1.8926,
        0.5 * PI / 180.0 / 3600.0 / 0.6174,
        100.0 / 1.8926,
    );
    let arw = 0.15 * PI / 180.0 / 60.0;
    let si = run(&format!(
        r#"{{"vrw": [{v}, {v}, {v}], "bias_instability": [{s}, {s}, {s}], "correlation_time": [{t}, {t}, {t}],
             "gyro": {{"arw": [{arw}, {arw}, {arw}], "bias_instability": [{g}, {g}, {g}], "correlation_time": [{gt}, {gt}, {gt}]}}}}"#,
        v = 0.06 / 60.0
    ));
    // The same numbers, to the rounding of the unit factors' order of
    // operations.
    fn same(a: &serde_json::Value, b: &serde_json::Value, at: &str) {
        use serde_json::Value::*;
        match (a, b) {
            (Number(x), Number(y)) => {
                let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
                assert!((x - y).abs() <= 1e-9 * y.abs(), "{at}: {x} against {y}");
            }
            (Array(x), Array(y)) => {
                assert_eq!(x.len(), y.len(), "{at}");
                for (i, (x, y)) in x.iter().zip(y).enumerate() {
                    same(x, y, &format!("{at}[{i}]"));
                }
            }
            (Object(x), Object(y)) => {
                assert_eq!(x.len(), y.len(), "{at}");
                for (k, v) in x {
                    same(v, &y[k], &format!("{at}.{k}"));
                }
            }
            _ => assert_eq!(a, b, "{at}"),
        }
    }
    let parse = |b: Vec<u8>| serde_json::from_slice::<serde_json::Value>(&b).unwrap();
    same(&parse(sheet), &parse(si), "");
}
