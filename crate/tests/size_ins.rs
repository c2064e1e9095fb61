//! Sizing on the INS model against the exact INS response: each answer
//! fed back to the prediction sits on the budget (the bias answers'
//! peaks, the mission time's crossing), the worst direction is worst, and
//! the rate band's inside meets the budget while just outside does not,
//! for the sources named.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's

mod common;

use nalgebra::Vector3;
use rotmod::models::ins::sizing::size;
use rotmod::models::ins::{self, Ins, InsSource};
use rotmod::sizing::Requirement;
use rotmod::Scenario;
use serde_json::json;

/// 200 µg accelerometers, 0.004 °/h gyros with a 10 ppm scale factor on
/// the rotation axis, 2 h at 50° N, 1 km: too slow leaves the accelerometer
/// bias, too fast the scale factor × rate.
fn navigation_grade(omega: f64) -> (Scenario, Ins) {
    let doc = json!({
        "bias": [2e-4, 0, 2e-4], "omega": omega, "duration": 7200,
        "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727, "gyro": {"bias": [2e-8, 0, 2e-8], "scale_factor": [0, 1e-5, 0]}}
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    (s, i.unwrap())
}

fn budget() -> Requirement {
    Requirement {
        position: Some(1000.0),
        velocity: None,
        max_rate: std::f64::consts::TAU,
        max_duration: 30.0 * 86400.0,
        signs: Some(rotmod::sizing::signs::Signs::AsEntered),
        statistic: None,
    }
}

/// Too slow leaves the accelerometer bias, too fast the scale factor × rate.
fn assert_limits(r: &rotmod::models::ins::sizing::InsRateAnswer) {
    assert_eq!(r.limited_below, Some(InsSource::AccelerometerBias));
    assert_eq!(r.limited_above, Some(InsSource::GyroScaleFactor));
}

/// The prediction's peak of ‖(δr_N, δr_E)‖ over [0, T].
fn peak(s: &Scenario, i: &Ins, rotating: bool) -> f64 {
    let p = ins::predict(s, i);
    if rotating {
        p.max_abs.rotating.horizontal
    } else {
        p.max_abs.fixed.horizontal
    }
}

#[test]
fn the_bias_answers_put_the_peak_on_the_budget_in_the_worst_direction() {
    let (s, i) = navigation_grade(0.005);
    let out = size(&s, &i, &budget());
    // The accelerometers' horizontal bias.
    let acc = out.bias.rotating;
    let (beta, b) = (acc.magnitude.unwrap(), acc.bias.unwrap());
    assert!((b.x.hypot(b.z) - beta).abs() <= 1e-12 * beta);
    let with = Scenario {
        bias: b,
        ..s.clone()
    };
    let p = peak(&with, &i, true);
    assert!((p / 1000.0 - 1.0).abs() <= 1e-9, "fed back: {p}");
    for k in 0..12 {
        let a = std::f64::consts::TAU * k as f64 / 12.0;
        let other = Scenario {
            bias: Vector3::new(beta * a.cos(), 0.0, beta * a.sin()),
            ..s.clone()
        };
        let p = peak(&other, &i, true);
        assert!(p <= 1000.0 * (1.0 + 1e-6), "direction {a}: {p}");
    }
    // The gyros' bias, all three axes.
    let gyro = out.gyro_bias.rotating;
    let (beta, g) = (gyro.magnitude.unwrap(), gyro.bias.unwrap());
    assert!((g.norm() - beta).abs() <= 1e-12 * beta);
    let mut with = i;
    with.gyro.bias = g;
    let p = peak(&s, &with, true);
    assert!((p / 1000.0 - 1.0).abs() <= 1e-9, "gyro fed back: {p}");
    for k in 0..24 {
        let (a, e) = (
            std::f64::consts::TAU * (k % 8) as f64 / 8.0,
            (k / 8) as f64 - 1.0,
        );
        let mut other = i;
        other.gyro.bias = Vector3::new(e.cos() * a.cos(), e.sin(), e.cos() * a.sin()) * beta;
        let p = peak(&s, &other, true);
        assert!(p <= 1000.0 * (1.0 + 1e-6), "gyro direction {a}, {e}: {p}");
    }
    // A budget the other errors already break has no bias answer, and says why.
    let fixed = out.bias.fixed;
    assert!(fixed.magnitude.is_none());
    assert_eq!(fixed.unreachable.unwrap().source, Some(InsSource::GyroBias));
}

#[test]
fn the_longest_mission_is_where_the_error_first_reaches_the_budget() {
    let (s, i) = navigation_grade(0.63);
    let out = size(&s, &i, &budget());
    for (rotating, t) in [(true, out.duration.rotating), (false, out.duration.fixed)] {
        let t = t.duration.unwrap();
        let omega = if rotating { s.omega } else { 0.0 };
        let at = |d: f64| {
            let m = Scenario {
                duration: d,
                omega,
                ..s.clone()
            };
            ins::at(&m, &i, d).unwrap().rotating.horizontal
        };
        assert!(
            (at(t) / 1000.0 - 1.0).abs() <= 1e-6,
            "at T* = {t}: {}",
            at(t)
        );
        let before = Scenario {
            duration: t * (1.0 - 1e-6),
            omega,
            ..s.clone()
        };
        assert!(peak(&before, &i, true) <= 1000.0, "before T*");
    }
}

#[test]
fn the_rate_band_meets_the_budget_inside_and_names_what_breaks_it_outside() {
    let (s, i) = navigation_grade(0.63);
    let out = size(&s, &i, &budget());
    let [lo, hi] = out.rate.as_ref().unwrap().band.unwrap();
    assert!(
        0.0 < lo && lo < hi && hi < std::f64::consts::TAU,
        "{lo} {hi}"
    );
    let meets = |w: f64| {
        peak(
            &Scenario {
                omega: w,
                ..s.clone()
            },
            &i,
            true,
        ) <= 1000.0
    };
    for w in [lo * 1.001, (lo * hi).sqrt(), hi * 0.999] {
        assert!(meets(w), "inside at {w}");
    }
    for w in [lo * 0.99, hi * 1.01] {
        assert!(!meets(w), "outside at {w}");
    }
    assert_limits(out.rate.as_ref().unwrap());
    // Its lower end, 1.7e-3 rad/s, is within a factor of 3 of ω_s = √(g/R):
    // Schuler resonance, and the answer says so.
    let ws = (9.80665f64 / 6_371_000.0).sqrt();
    assert!((out.rate.as_ref().unwrap().schuler_rate - ws).abs() < 1e-12 * ws);
    assert!(
        out.rate.as_ref().unwrap().below_near_schuler && lo / ws < 3.0,
        "{lo}"
    );
    let best = out.rate.as_ref().unwrap().best;
    assert!(lo <= best.omega && best.omega <= hi, "{best:?}");
    let at_t = |w: f64| {
        ins::at(
            &Scenario {
                omega: w,
                ..s.clone()
            },
            &i,
            s.duration,
        )
        .unwrap()
        .rotating
        .horizontal
    };
    assert!((at_t(best.omega) - best.position).abs() <= 1e-9 * best.position);
    for w in [
        lo,
        hi,
        (lo * hi).sqrt(),
        best.omega * 1.05,
        best.omega / 1.05,
    ] {
        assert!(best.position <= at_t(w) * (1.0 + 1e-9), "{w}: {}", at_t(w));
    }
}

/// Every source of the INS rate chart at once: eight lines and the budget
/// in two styles, each colour apart from the rest of its style for every
/// reader; a source's colour names its kind of error, its dash the
/// accelerometers, on the total drawn over them.
#[test]
fn the_ins_rate_chart_keeps_every_source_apart() {
    use rotmod::chart::legend::Stroke;
    use rotmod::navigation::chart::sizing_rate;
    let doc = json!({
        "bias": [2e-4, 0, 2e-4], "scale_factor": [1e-4, 1e-4, 1e-4],
        "misalignment": {"xy": 1e-4, "xz": 1e-4, "yx": 1e-4, "yz": 1e-4, "zx": 1e-4, "zy": 1e-4},
        "angle_error": 1e-4, "omega": 0.63, "duration": 7200, "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727, "gyro": {"bias": [2e-8, 2e-8, 2e-8], "scale_factor": [1e-5, 1e-5, 1e-5],
                "misalignment": {"xy": 1e-5, "xz": 1e-5, "yx": 1e-5, "yz": 1e-5, "zx": 1e-5, "zy": 1e-5}}}
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    let marks = sizing_rate::MarkerOptions {
        band: None,
        marker: None,
        scale: 1.0,
    };
    let c = sizing_rate::spec(&s, &budget(), &marks, i.as_ref()).unwrap();
    let legend = c.legend();
    common::colour::assert_distinct("the INS sizing rate chart, every source", &legend);
    let of = |label: &str| {
        legend
            .iter()
            .find(|e| e.label == label)
            .unwrap_or_else(|| panic!("{label}"))
    };
    for kind in ["bias", "non-orthogonality"] {
        let (a, g) = (
            of(&format!("accelerometer {kind}")),
            of(&format!("gyro {kind}")),
        );
        assert_eq!(
            (a.color, a.stroke, g.stroke),
            (g.color, Stroke::Dashed, Stroke::Solid),
            "{kind}"
        );
    }
    assert!(legend.len() >= 7, "{legend:?}");
    let labels: Vec<&str> = c.lines.iter().map(|l| l.label.as_str()).collect();
    assert_eq!(
        labels[labels.len() - 2..],
        ["rotating, all sources", "fixed"],
        "the total over its parts"
    );
}

/// The sizing charts on the INS model: the rate chart's lines are the
/// exact INS errors at T by source (the accelerometer bias falling, the
/// rotation-axis scale factor rising with the rate), the time chart's the
/// exact error over T, and the sensor bars carry each preset's gyros.
#[test]
fn the_sizing_charts_draw_the_ins_model() {
    use rotmod::navigation::chart::{sensors, sizing_rate, sizing_time};
    let (s, i) = navigation_grade(0.63);
    let req = budget();
    let marks = sizing_rate::MarkerOptions {
        band: None,
        marker: None,
        scale: 1.0,
    };
    let c = sizing_rate::spec(&s, &req, &marks, Some(&i)).unwrap();
    common::colour::assert_distinct("the INS sizing rate chart", &c.legend());
    // ω_s = √(g/R) marked on the rate axis, named for what it is.
    let ws = (9.80665f64 / 6_371_000.0).sqrt();
    assert_eq!(c.guides.len(), 1);
    assert!((c.guides[0].x - ws).abs() < 1e-12 * ws);
    assert!(
        c.guides[0].label.ends_with("rad/s: Schuler resonance"),
        "{}",
        c.guides[0].label
    );
    let line = |name: &str| c.lines.iter().find(|l| l.label == name).unwrap();
    let total = line("rotating, all sources");
    for k in [0, 300, 599] {
        let w = total.x[k];
        let exact = ins::at(
            &Scenario {
                omega: w,
                ..s.clone()
            },
            &i,
            s.duration,
        )
        .unwrap()
        .rotating
        .horizontal;
        assert!((total.y[k] - exact).abs() <= 1e-9 * exact, "ω = {w}");
    }
    let (acc, sf) = (line("accelerometer bias"), line("gyro scale factor"));
    assert!(
        acc.y[0] > 10.0 * acc.y[599],
        "the accelerometer bias modulated away"
    );
    assert!(sf.y[599] > 100.0 * sf.y[0], "scale factor × rate");
    let t = sizing_time::spec(&s, &req, &marks, Some(&i));
    let last = *t.lines[0].y.last().unwrap();
    let long = Scenario {
        duration: 2.0 * s.duration,
        ..s.clone()
    };
    let exact = ins::at(&long, &i, long.duration)
        .unwrap()
        .rotating
        .horizontal;
    assert!((last - exact).abs() <= 1e-9 * exact, "{last} vs {exact}");
    let bars = sensors::spec(
        &s,
        &req,
        &sensors::SensorsOptions {
            sensors: vec!["entered".into(), "stim300".into()],
            scale: 1.0,
        },
        Some(&i),
    )
    .unwrap();
    let stim = rotmod::presets::find("stim300").unwrap();
    let with = ins::at(&stim.sensor_on(&s), &stim.gyros_on(&i), s.duration).unwrap();
    assert!((bars.values[3] - with.rotating.horizontal).abs() <= 1e-9 * with.rotating.horizontal);
    assert!(
        bars.values[3] > 10.0 * bars.values[1],
        "STIM300 gyros against these"
    );
    // By default the bars are judged as the sizing is, on the worst signs:
    // the entered sensor's bars are the sizing's errors at T, and the title
    // says so.
    let worst = Requirement { signs: None, ..req };
    let bars = sensors::spec(
        &s,
        &worst,
        &sensors::SensorsOptions {
            sensors: vec!["entered".into()],
            scale: 1.0,
        },
        Some(&i),
    )
    .unwrap();
    let out = size(&s, &i, &worst);
    assert_eq!(
        bars.values,
        vec![out.errors.fixed.position, out.errors.rotating.position]
    );
    assert!(
        bars.title.ends_with("worst over its figures' signs"),
        "{}",
        bars.title
    );
}

/// `size_with` reports its ten parts in order up to all done, gives what
/// `size` gives, and a cancel at any report ends it with `Cancelled`.
#[test]
fn sizing_reports_progress_and_can_be_cancelled() {
    use rotmod::models::ins::sizing::size_with;
    use rotmod::sim::Control;
    let (s, i) = navigation_grade(0.01);
    let req = budget();
    let mut seen = Vec::new();
    let out = size_with(&s, &i, &req, None, &mut |d, t| {
        seen.push((d, t));
        Control::Continue
    })
    .unwrap();
    assert_eq!(
        serde_json::to_value(&out).unwrap(),
        serde_json::to_value(size(&s, &i, &req)).unwrap()
    );
    assert_eq!(seen.len(), 11);
    assert!(seen
        .iter()
        .enumerate()
        .all(|(k, &(d, t))| d == k as f64 && t == 10.0));
    for stop in [0, 4, 10] {
        let mut calls = 0;
        let out = size_with(&s, &i, &req, None, &mut |_, _| {
            calls += 1;
            if calls > stop {
                Control::Cancel
            } else {
                Control::Continue
            }
        });
        assert!(
            matches!(out, Err(rotmod::Error::Cancelled)),
            "stop after {stop}"
        );
    }
}

/// What limits each end of the band is named on the band's own
/// criterion, the peak over [0, T]: just outside each end, the named
/// source alone peaks highest of all (each source's prediction alone,
/// here with 200 µg accelerometers, whose bias rings up to 827 m below the
/// band while it ends near 306 m at T).
#[test]
fn the_band_names_its_limits_on_the_peak_criterion() {
    let doc = |acc: [f64; 3], gyro: [f64; 3], sf: f64, omega: f64| {
        let (s, i) = rotmod::input::split_ins(json!({
            "bias": acc, "omega": omega, "duration": 7200, "specific_force": [0, 9.80665, 0],
            "ins": {"latitude": 0.8727, "gyro": {"bias": gyro, "scale_factor": [0, sf, 0]}}
        }))
        .unwrap();
        (s, i.unwrap())
    };
    let (acc, gyro, sf) = ([1.96e-3, 0.0, 1.96e-3], [2e-8, 0.0, 2e-8], 1e-5);
    let (s, i) = doc(acc, gyro, sf, 0.63);
    let out = size(&s, &i, &budget());
    let [lo, hi] = out.rate.as_ref().unwrap().band.unwrap();
    let alone = |w: f64| {
        [
            (InsSource::AccelerometerBias, doc(acc, [0.0; 3], 0.0, w)),
            (InsSource::GyroBias, doc([0.0; 3], gyro, 0.0, w)),
            (InsSource::GyroScaleFactor, doc([0.0; 3], [0.0; 3], sf, w)),
        ]
        .map(|(src, (s, i))| (src, peak(&s, &i, true)))
    };
    for (w, named) in [
        (lo * (1.0 - 1e-6), out.rate.as_ref().unwrap().limited_below),
        (hi * (1.0 + 1e-6), out.rate.as_ref().unwrap().limited_above),
    ] {
        let peaks = alone(w);
        let top = peaks.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        assert_eq!(Some(top.0), named, "at {w}: {peaks:?}");
    }
    assert_limits(out.rate.as_ref().unwrap());
}

/// `size` says what it assumes, from the input and its answers, and
/// carries the prediction's warnings: the STIM300's errors (its preset's
/// gyros) at 2 h reach attitudes far past the small-angle model, and
/// `size` says so as `predict` does.
#[test]
fn sizing_says_what_it_assumes_and_warns_as_predict_does() {
    use rotmod::presets;
    let stim = presets::find("stim300").unwrap().fields;
    let g = stim.gyro.as_ref().unwrap();
    let (m, a) = (&g.misalignment, &stim.misalignment);
    let (s, i) = rotmod::input::split_ins(json!({
        "bias": stim.bias, "scale_factor": stim.scale_factor, "omega": 0.63, "duration": 7200,
        "specific_force": [0, 9.80665, 0],
        "misalignment": {"xy": a.xy, "xz": a.xz, "yx": a.yx, "yz": a.yz, "zx": a.zx, "zy": a.zy},
        "ins": {"latitude": 0.88, "gyro": {"bias": g.bias, "scale_factor": g.scale_factor,
                "misalignment": {"xy": m.xy, "xz": m.xz, "yx": m.yx, "yz": m.yz, "zx": m.zx, "zy": m.zy}},
                "initial": {"alignment": "static"}}
    }))
    .unwrap();
    let i = i.unwrap();
    let out = size(&s, &i, &budget());
    let p = ins::predict(&s, &i);
    assert!(!p.warnings.is_empty());
    assert_eq!(out.warnings, p.warnings);
    let a = &out.assumptions;
    assert!(
        a.scheme
            .starts_with("continuous one-way rotation about the vertical at 0.63 rad/s"),
        "{}",
        a.scheme
    );
    assert_eq!(a.initial, "a self-alignment with the platform at rest");
    assert!(a.vehicle.contains("latitude 0.88 rad"), "{}", a.vehicle);
    // The navigation-grade case's upper end is the scale factor × rate,
    // and the words say which schemes cancel it; no warning there.
    let (s, i) = navigation_grade(0.63);
    let out = size(&s, &i, &budget());
    assert!(out
        .assumptions
        .scheme
        .contains("which a reversing or indexed scheme cancels"));
    assert_eq!(out.assumptions.initial, "no initial errors");
    assert!(out.warnings.is_empty(), "{:?}", out.warnings);
}

/// A datasheet's ± figures are tolerances: with `signs: worst` (the INS
/// sizing's default) every answer is the worst over the signs of every
/// figure, here against the brute force of all 2^5 sign choices of five
/// figures, each predicted on its own (`predict`, exact peaks). The peaks
/// and the errors at T are the brute force's (sampled peaks within 1 %,
/// at T to 1e-9); every choice meets the budget inside the rate band and
/// some breaks it outside; ±β per axis of the gyro bias puts the worst
/// choice on the budget; and the longest mission is where the worst choice
/// first breaks it.
#[test]
fn worst_signs_are_the_brute_force_over_every_sign_choice() {
    let figures = [
        (0, 5e-5),
        (2, 3.75e-5),
        (3, 5e-9),
        (5, -2.5e-9),
        (7, 2.5e-6),
    ];
    let case = |signs: u32, omega: f64, duration: f64, gyro_extra: [f64; 3]| {
        let mut v = [0.0; 8];
        for (j, &(slot, value)) in figures.iter().enumerate() {
            v[slot] = if signs >> j & 1 == 1 { -value } else { value };
        }
        let (s, i) = rotmod::input::split_ins(json!({
            "bias": [v[0], v[1], v[2]], "omega": omega, "duration": duration,
            "specific_force": [0, 9.80665, 0],
            "ins": {"latitude": 0.8727, "gyro": {
                "bias": [v[3] + gyro_extra[0], v[4] + gyro_extra[1], v[5] + gyro_extra[2]],
                "scale_factor": [v[6], v[7], 0]}}
        }))
        .unwrap();
        (s, i.unwrap())
    };
    let all = |omega: f64, duration: f64, extra: [f64; 3]| -> Vec<ins::InsPrediction> {
        (0..32)
            .map(|m| {
                let (s, i) = case(m, omega, duration, extra);
                ins::predict(&s, &i)
            })
            .collect()
    };
    let worst_req = Requirement {
        signs: None,
        ..budget()
    };
    let (s, i) = case(0, 0.05, 7200.0, [0.0; 3]);
    let out = size(&s, &i, &worst_req);
    assert!(out
        .assumptions
        .signs
        .starts_with("every figure a tolerance"));
    let brute = all(0.05, 7200.0, [0.0; 3]);
    let max = |f: &dyn Fn(&ins::InsPrediction) -> f64| brute.iter().map(f).fold(0.0, f64::max);
    let peak = max(&|p| p.max_abs.rotating.horizontal);
    let got = out.peaks.rotating.position;
    assert!(
        got <= peak * (1.0 + 1e-9) && got >= 0.99 * peak,
        "peak {got} vs {peak}"
    );
    let at_t = max(&|p| p.rotating.horizontal);
    assert!((out.errors.rotating.position - at_t).abs() <= 1e-9 * at_t);
    let fixed = max(&|p| p.fixed.horizontal);
    assert!((out.errors.fixed.position - fixed).abs() <= 1e-9 * fixed);
    // The band: every sign choice meets it inside, some breaks it outside.
    let [lo, hi] = out.rate.as_ref().unwrap().band.unwrap();
    let worst_peak = |w: f64| {
        all(w, 7200.0, [0.0; 3])
            .iter()
            .map(|p| p.max_abs.rotating.horizontal)
            .fold(0.0, f64::max)
    };
    let inside = if lo > 0.0 { (lo * hi).sqrt() } else { 0.5 * hi };
    assert!(worst_peak(inside) <= 1000.0 * 1.01, "{lo} {hi}");
    assert!(worst_peak(hi * 1.1) > 1000.0, "{lo} {hi}");
    assert!(lo == 0.0 || worst_peak(lo * 0.9) > 1000.0, "{lo} {hi}");
    // The gyro bias: ±β on x, y and z on top of the figures' own, the
    // worst of all choices peaks on the budget (within the sampling).
    let g = out.gyro_bias.rotating;
    let beta = g.magnitude.unwrap();
    let mut top = 0.0f64;
    for axes in 0..8u32 {
        let sgn = |k: u32| if axes >> k & 1 == 1 { -beta } else { beta };
        // Only the gyro bias's own figures flip with it: zero them here.
        for m in 0..32u32 {
            let (s, mut i) = case(m, 0.05, 7200.0, [0.0; 3]);
            i.gyro.bias = nalgebra::Vector3::new(sgn(0), sgn(1), sgn(2));
            top = top.max(ins::predict(&s, &i).max_abs.rotating.horizontal);
        }
    }
    assert!(
        (top / 1000.0 - 1.0).abs() < 0.01,
        "±β = {beta}: worst peak {top}"
    );
    // The longest mission: every choice holds the budget just before it,
    // some breaks it just after.
    let t = out.duration.rotating.duration.unwrap();
    let worst_at = |duration: f64| {
        all(0.05, duration, [0.0; 3])
            .iter()
            .map(|p| p.max_abs.rotating.horizontal)
            .fold(0.0, f64::max)
    };
    assert!(worst_at(t * 0.999) <= 1000.0 * (1.0 + 1e-6), "before {t}");
    assert!(worst_at(t * 1.01) > 1000.0, "after {t}");
    // As entered, the same input is judged on its own signs alone: the
    // prediction's peak for them, no more than the worst choice's.
    let entered = size(&s, &i, &budget());
    let own = brute[0].max_abs.rotating.horizontal;
    assert!((entered.peaks.rotating.position - own).abs() <= 1e-9 * own);
    assert!(own <= peak);
    assert_eq!(
        entered.assumptions.signs,
        "the errors with the signs as entered"
    );
}

/// The rate scan's work, what `rotmod size` times before it starts: at
/// each of the 97 scanned rates ω the exact peaks sample the mission every
/// h = min(T_s/256, (2π/ω)/64, T/64) s, at least T/4e6 (docs/ins.md §8),
/// T_s = 2π·√(R/g) the Schuler period; none with the worst case's sampled
/// peaks, nor for a scheme without a rate.
#[test]
fn the_rate_scans_work_is_its_samples() {
    use rotmod::models::ins::sizing::scan_samples;
    let text = r#"{"bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 3600,
        "specific_force": [0, 9.80665, 0],
        "requirement": {"position": 1000, "max_rate": 10000, "signs": "as_entered"},
        "ins": {"latitude": 0.8}}"#;
    let rotmod::input::Sizing {
        scenario: s,
        requirement: req,
        ins,
        ..
    } = rotmod::input::parse_size(text).unwrap();
    let i = ins.unwrap();
    let schuler = 2.0 * std::f64::consts::PI * (6_371_000.0f64 / 9.80665).sqrt();
    let t = 3600.0;
    let want: f64 = (0..=96)
        .map(|j| {
            let w = if j == 96 {
                1e4
            } else {
                1e4 * 10f64.powf(-4.0 + j as f64 / 24.0)
            };
            let h = (schuler / 256.0)
                .min(2.0 * std::f64::consts::PI / w / 64.0)
                .min(t / 64.0);
            t / h.max(t / 4e6)
        })
        .sum();
    let got = scan_samples(&s, &i, &req, None).unwrap();
    assert!((got / want - 1.0).abs() < 1e-9, "{got} against {want}");
    let worst = rotmod::sizing::Requirement { signs: None, ..req };
    assert_eq!(scan_samples(&s, &i, &worst, None).unwrap(), 0.0);
    let fixed = rotmod::scheme::Scheme::Fixed;
    assert_eq!(scan_samples(&s, &i, &req, Some(&fixed)).unwrap(), 0.0);
}
