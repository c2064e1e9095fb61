//! Sizing judged on CEP50 or R95 with noise: the statistic against the
//! Monte Carlo's runs and the simulation's exact radii, the worst case over
//! the figures' signs against every sign choice, and the bias answers fed
//! back sitting on the budget.
#![cfg(not(target_arch = "wasm32"))]

use rotmod::models::ins::sizing::{
    size_noisy, statistic_rates, Breaks, InsSizing, Rates, StatisticAnswer,
};
use rotmod::sim::Control;
use serde_json::{json, Value};

/// A navigation-grade unit with a tactical gyro's noise, over half an hour at 50° N, its noise sampled at 10 Hz
/// on 31 output times (small enough for an unoptimised test).
fn doc(extra: Value) -> Value {
    let mut d = json!({
        "bias": [2e-4, 0, 0], "duration": 1800, "omega": 0.5,
        "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727, "gyro": {"bias": [2.4e-7, 0, 1.2e-7]}},
        "requirement": {"position": 3000, "statistic": "cep50", "signs": "as_entered"},
        "simulation": {"sample_rate": 10, "points": 31, "noise": {
            "vrw": [1e-3, 1e-3, 1e-3],
            "gyro": {"arw": [4e-6, 4e-6, 4e-6], "bias_instability": [2e-7, 2e-7, 2e-7],
                     "correlation_time": [300, 300, 300]}}}
    });
    merge(&mut d, extra);
    d
}

fn merge(a: &mut Value, b: Value) {
    match (a, b) {
        (Value::Object(a), Value::Object(b)) => {
            for (k, v) in b {
                merge(a.entry(k).or_insert(Value::Null), v);
            }
        }
        (a, b) => *a = b,
    }
}

fn sized(d: &Value) -> InsSizing {
    let z = rotmod::input::parse_size(&d.to_string()).unwrap();
    size_noisy(
        &z.scenario,
        z.ins.as_ref().unwrap(),
        &z.requirement,
        z.scheme.as_ref(),
        z.noise.as_ref(),
        Rates::Scanned,
        &mut |_, _| Control::Continue,
    )
    .unwrap()
}

fn statistic(d: &Value) -> StatisticAnswer {
    sized(d).statistic.expect("noise beside the requirement")
}

/// The simulation of the same sensor on the fixed platform: its exact CEP50
/// on the grid (from its own noiseless path) and its runs' at T.
fn simulated(runs: usize) -> (Vec<f64>, f64) {
    let mut d = doc(json!({}));
    let sim = d["simulation"].clone();
    d.as_object_mut().unwrap().remove("requirement");
    d["simulation"] = json!({
        "sample_rate": 10, "points": 31, "runs": runs, "seed": 7,
        "rotation": {"kind": "fixed"}, "noise": sim["noise"]
    });
    let (s, sim, ins) = rotmod::input::parse_simulate(&d.to_string()).unwrap();
    let on = rotmod::navigation::simulation::On::of(ins.as_ref());
    let out =
        rotmod::navigation::simulation::simulate(&s, on, &sim, 2, &mut |_, _| Control::Continue)
            .unwrap();
    let v = serde_json::to_value(&out).unwrap();
    let acc = &v["accuracy"];
    let curve = acc["cep50"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    (curve, acc["runs_at_t"]["cep50"].as_f64().unwrap())
}

/// The sizing's CEP50 is the largest of the simulation's exact CEP50 on the
/// same grid (its noiseless path sampled, the sizing's exact) and, CEP50
/// growing here to T, that of 4000 runs there within their sampling error.
#[test]
fn the_statistic_is_the_simulations_radius_and_the_runs() {
    let st = statistic(&doc(json!({})));
    let (curve, runs) = simulated(4000);
    let top = curve.iter().copied().fold(0.0, f64::max);
    let got = st.worst.fixed.position;
    assert!((got - top).abs() <= 1e-3 * top, "{got} vs {top}");
    assert_eq!(curve.last().copied(), Some(top), "CEP50 grows to T here");
    // CEP50's standard error from 4000 runs is under 2 %.
    assert!((runs - got).abs() <= 0.05 * got, "runs {runs} vs {got}");
    // The noise alone is less, and the fixed errors' norm is less still
    // than the two together.
    assert!(st.floor.fixed.position < got);
}

/// With the signs free, the statistic is the largest over every one of
/// the 2³ sign choices of the three figures, each judged as entered.
#[test]
fn the_worst_signs_are_the_worst_of_every_sign_choice() {
    let worst = statistic(&doc(json!({"requirement": {"signs": "worst"}})));
    let mut brute = [0.0f64; 2];
    for mask in 0..8 {
        let sign = |k: u32| if mask >> k & 1 == 1 { -1.0 } else { 1.0 };
        let d = doc(json!({
            "bias": [2e-4 * sign(0), 0, 0],
            "ins": {"gyro": {"bias": [2.4e-7 * sign(1), 0, 1.2e-7 * sign(2)]}}
        }));
        let st = statistic(&d);
        brute[0] = brute[0].max(st.worst.fixed.position);
        brute[1] = brute[1].max(st.worst.rotating.position);
    }
    for (got, want) in [worst.worst.fixed.position, worst.worst.rotating.position]
        .into_iter()
        .zip(brute)
    {
        assert!((got - want).abs() <= 1e-7 * want, "{got} vs {want}");
    }
}

/// The largest bias fed back as the accelerometer bias puts the statistic
/// on the budget, as entered (along the fixed-error answer's direction)
/// and with the signs free (±β on each sized axis).
#[test]
fn the_bias_answers_put_the_statistic_on_the_budget() {
    for signs in ["as_entered", "worst"] {
        let d = doc(json!({"requirement": {"signs": signs}}));
        let st = statistic(&d);
        for (rotating, b) in [(false, st.bias.fixed), (true, st.bias.rotating)] {
            let bias = b.bias.unwrap_or_else(|| panic!("{signs}: reachable here"));
            let back = statistic(&doc(json!({
                "bias": [bias.x, bias.y, bias.z],
                "requirement": {"signs": signs}
            })));
            let got = if rotating {
                back.worst.rotating.position
            } else {
                back.worst.fixed.position
            };
            assert!(
                (got - 3000.0).abs() <= 1e-4 * 3000.0,
                "{signs}, rotating {rotating}: {got}"
            );
        }
    }
}

/// Noise that alone breaks the budget: unreachable, the term named is the
/// one whose own CEP50 is largest, and the least CEP50 is the noise's.
#[test]
fn noise_that_breaks_the_budget_is_named() {
    let st = statistic(&doc(json!({"requirement": {"position": 50}})));
    assert!(!st.reachable && !st.meets.fixed && !st.meets.rotating);
    let top = st
        .sources
        .rotating
        .iter()
        .find(|s| !s.source.starts_with("the fixed errors"))
        .unwrap();
    assert!(st.verdict.contains(&top.source), "{}", st.verdict);
    assert!(st.verdict.contains("not reachable"), "{}", st.verdict);
    assert!(st.bias.fixed.unreachable && st.gyro_bias.rotating.unreachable);
    // Each term alone is at most the noise together.
    for s in &st.sources.rotating {
        if !s.source.starts_with("the fixed errors") {
            assert!(s.errors.position <= st.floor.rotating.position * (1.0 + 1e-9));
        }
    }
}

/// A random constant alone, {"sigma": b}: its error is ξ·a(t), a(t) the
/// response to b, so CEP50 is the median of |ξ| (0.6744897502) and R95
/// its 95 % point (1.9599639845) times the largest ‖a‖ over the output
/// times — read from the same bias signed, as the fixed errors' norm.
#[test]
fn a_random_constant_is_a_one_dimensional_normal() {
    let b = 2e-4;
    let tiny = json!({"sigma": 1e-15});
    let quiet = |bias: Value, stat: &str| {
        let mut d = doc(json!({
            "bias": bias,
            "ins": {"gyro": {"bias": [0, 0, tiny]}},
            "requirement": {"statistic": stat}
        }));
        d["simulation"].as_object_mut().unwrap().remove("noise");
        statistic(&d)
    };
    let signed = quiet(json!([b, 0, 0]), "cep50");
    let norm = signed
        .sources
        .fixed
        .iter()
        .find(|s| s.source.starts_with("the fixed errors"))
        .unwrap()
        .errors
        .position;
    for (stat, k) in [("cep50", 0.674_489_750_2), ("r95", 1.959_963_984_5)] {
        let random = quiet(json!([{"sigma": b}, 0, 0]), stat);
        let got = random.worst.fixed.position;
        assert!(
            (got / (k * norm) - 1.0).abs() < 1e-6,
            "{stat}: {got} vs {}",
            k * norm
        );
        assert!(random
            .sources
            .fixed
            .iter()
            .any(|s| s.source == "bias[0] (a random constant, 1σ)"));
    }
    // Only `size` takes them; elsewhere the field is named.
    let mut d = doc(json!({"bias": [{"sigma": b}, 0, 0]}));
    d.as_object_mut().unwrap().remove("requirement");
    d["simulation"] = json!({"sample_rate": 10, "rotation": {"kind": "fixed"}});
    let e = rotmod::input::parse_simulate(&d.to_string())
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("bias[0]") && e.contains("random constant"),
        "{e}"
    );
    let e = rotmod::input::parse_size(
        &doc(json!({"ins": {"gyro": {"scale_factor": [{"sigma": -1e-6}, 0, 0]}}})).to_string(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("ins.gyro.scale_factor[0].sigma"), "{e}");
    let e = rotmod::input::parse_size(
        &doc(json!({"bias": [{"sigma": 1, "mean": 0}, 0, 0]})).to_string(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("bias") && e.contains("\"sigma\""), "{e}");
}

/// The statistic needs noise and noise a statistic; the open-loop model
/// takes none; each refusal names its field.
#[test]
fn the_statistic_and_the_noise_go_together() {
    let err = |d: Value| {
        rotmod::input::parse_size(&d.to_string())
            .unwrap_err()
            .to_string()
    };
    let mut quiet = doc(json!({}));
    quiet["simulation"].as_object_mut().unwrap().remove("noise");
    quiet["simulation"]
        .as_object_mut()
        .unwrap()
        .remove("sample_rate");
    quiet["simulation"]
        .as_object_mut()
        .unwrap()
        .remove("points");
    let e = err(quiet);
    assert!(
        e.contains("requirement.statistic") && e.contains("none is given"),
        "{e}"
    );
    let e = err(doc(json!({"requirement": {"statistic": "peak"}})));
    assert!(
        e.contains("requirement.statistic") && e.contains("\"cep50\""),
        "{e}"
    );
    let mut open = doc(json!({}));
    open.as_object_mut().unwrap().remove("ins");
    let e = err(open);
    assert!(
        e.contains("simulation.noise") && e.contains("INS model"),
        "{e}"
    );
    let e = err(doc(json!({"simulation": {"points": 5001}})));
    assert!(e.contains("simulation.points") && e.contains("5000"), "{e}");
    // Absent, the statistic is CEP50.
    let mut d = doc(json!({}));
    d["requirement"]
        .as_object_mut()
        .unwrap()
        .remove("statistic");
    let z = rotmod::input::parse_size(&d.to_string()).unwrap();
    assert_eq!(
        z.requirement.statistic,
        Some(rotmod::sizing::Statistic::Cep50)
    );
}

/// The band of rates under the statistic agrees with the statistic's own
/// answers at the rates it names: inside its bisected end the rotating
/// platform meets the budget, a tolerance's width outside it does not;
/// the noise's band and least floor are the answers' noise alone; and the
/// band computed apart is the one in the answers.
#[test]
fn the_statistic_band_is_the_answers_at_its_rates() {
    let at = |omega: f64, budget: f64| {
        statistic(&doc(
            json!({"omega": omega, "requirement": {"position": budget}}),
        ))
    };
    let d = doc(json!({"requirement": {"position": 1500}}));
    let band = statistic(&d).rate.expect("continuous rotation has a rate");
    let [lo, hi] = band.band.expect("some rates meet 1500 m");
    assert_eq!(hi, band.max_rate);
    assert!(
        matches!(band.limited_below, Some(Breaks::Together)),
        "{:?}",
        band.limited_below
    );
    assert!(at(lo, 1500.0).meets.rotating, "the band's end {lo} meets");
    assert!(!at(0.97 * lo, 1500.0).meets.rotating, "just outside fails");
    // The least floor is the noise alone at that rate.
    let least = at(band.least_floor.omega, 1500.0);
    let (got, want) = (
        band.least_floor.floor.position,
        least.floor.rotating.position,
    );
    assert!((got / want - 1.0).abs() < 1e-9, "{got} vs {want}");
    // The noise's band starts at a scanned rate whose noise alone is
    // within the budget, the one below it not.
    let [nlo, _] = band.noise_band.expect("the noise meets it at some rates");
    assert!(at(nlo, 1500.0).floor.rotating.position <= 1500.0);
    let below = at(nlo / rotmod::math::powf(10.0, 0.25), 1500.0)
        .floor
        .rotating
        .position;
    assert!(below > 1500.0, "{below}");
    // Apart, the same band.
    let z = rotmod::input::parse_size(&d.to_string()).unwrap();
    let (s, i, r) = (&z.scenario, z.ins.as_ref().unwrap(), &z.requirement);
    let noisy = z.noise.as_ref().unwrap();
    let go = &mut |_, _| Control::Continue;
    let apart = statistic_rates(s, i, r, None, noisy, go).unwrap();
    assert_eq!(apart.as_ref(), Some(&band));
    let left = size_noisy(s, i, r, None, Some(noisy), Rates::Apart, go).unwrap();
    assert_eq!(left.statistic.unwrap().rate, None);
    // Below the least floor no rate can meet it, whatever the fixed errors.
    let none = statistic(&doc(json!({"requirement": {"position": 1000}})))
        .rate
        .unwrap();
    assert!(none.band.is_none() && none.noise_band.is_none());
    assert!(none.least_floor.floor.position > 1000.0);
}
