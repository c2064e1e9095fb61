//! The paper's Table 2 (docs/open-loop.md §5): every exact and every paper number.
#![cfg(not(target_arch = "wasm32"))]
use rotmod::models::open_loop::paper::{self, Corrections};
use rotmod::{predict, Scenario};

/// |got − want| ≤ half a unit in the last printed digit.
fn rounds_to(got: f64, want: f64, digits_after_point: i32) {
    let half = 0.5 * 10f64.powi(-digits_after_point);
    assert!(
        (got - want).abs() <= half * (1.0 + 1e-12),
        "{got} does not round to {want}"
    );
}

#[test]
fn fixed_platform_matches_the_exact_values() {
    let p = predict(&Scenario::table2());
    rounds_to(p.fixed.velocity.x, 124.2, 1);
    rounds_to(p.fixed.velocity.z, 70.2, 1);
    rounds_to(p.fixed.position.x / 1e3, 335.34, 2);
    rounds_to(p.fixed.position.z / 1e3, 189.54, 2);
    // No vertical bias and nothing else: the vertical channel stays exactly zero.
    assert_eq!((p.fixed.velocity.y, p.fixed.position.y), (0.0, 0.0));
}

#[test]
fn rotating_platform_matches_the_exact_values_at_t() {
    let p = predict(&Scenario::table2());
    rounds_to(p.rotating.velocity.x, -0.0277, 4);
    rounds_to(p.rotating.velocity.z, 0.0778, 4);
    rounds_to(p.rotating.position.x / 1e3, -0.1113, 4);
    rounds_to(p.rotating.position.z / 1e3, 0.1972, 4);
}

#[test]
fn rotating_platform_peaks_over_the_mission_match_the_exact_values() {
    let p = predict(&Scenario::table2());
    rounds_to(p.max_abs.velocity.x, 0.0626, 4);
    rounds_to(p.max_abs.velocity.z, 0.0784, 4);
    rounds_to(p.max_abs.position.x / 1e3, 0.1113, 4);
    rounds_to(p.max_abs.position.z / 1e3, 0.1972, 4);
}

#[test]
fn paper_formulas_as_printed_give_the_papers_analytic_columns() {
    let s = Scenario::table2();
    let p = predict(&s);
    // Mode 1, eqs. (7)–(8): 124, 70 m/s and 335, 190 km.
    rounds_to(p.paper.fixed.velocity.x, 124.0, 0);
    rounds_to(p.paper.fixed.velocity.z, 70.0, 0);
    rounds_to(p.paper.fixed.position.x / 1e3, 335.0, 0);
    rounds_to(p.paper.fixed.position.z / 1e3, 190.0, 0);
    // Mode 2, eqs. (25)–(26): the paper prints magnitudes 0.02, 0.04 m/s and 0.1, 0.2 km.
    let r = p.paper.rotating.expect("ω ≠ 0");
    rounds_to(r.velocity.x.abs(), 0.02, 2);
    rounds_to(r.velocity.z.abs(), 0.04, 2);
    rounds_to(r.position.x.abs() / 1e3, 0.1, 1);
    rounds_to(r.position.z.abs() / 1e3, 0.2, 1);
    // The general (18)–(24) and the ideal (25)–(26) agree here (no Kα, no Δφ).
    assert_eq!(paper::ideal(&s, Corrections::PRINTED), p.paper.rotating);
}

/// docs/open-loop.md §5: the paper's mode-2 velocities are |period mean|, not V(T) nor the peak.
#[test]
fn papers_rotating_velocities_are_the_period_mean_magnitudes() {
    let p = predict(&Scenario::table2());
    let mean = p.mean_velocity.expect("ω ≠ 0");
    let printed = p.paper.rotating.unwrap().velocity;
    assert!((printed.x + mean.x).abs() < 1e-15 && (printed.z + mean.z).abs() < 1e-15);
    rounds_to(mean.x.abs(), 0.02, 2);
    rounds_to(mean.z.abs(), 0.04, 2);
    // The true peaks are ~3× and ~2× larger.
    assert!(p.max_abs.velocity.x / mean.x.abs() > 2.9);
    assert!(p.max_abs.velocity.z / mean.z.abs() > 2.1);
}

/// The rows' paper columns are what the paper's formulas, evaluated here,
/// give at the paper's printed digits (V and S in m/s and km: fixed to
/// whole units; rotating to 0.01 m/s and 0.1 km); the exact columns are the
/// prediction's; the turntable experiment on the fixed platform agrees
/// with the exact values to within 2.5 %.
#[test]
fn table2_rows_hold_paper_exact_and_experiment() {
    let rows = rotmod::models::open_loop::table2::rows();
    let p = predict(&Scenario::table2());
    let exact = [
        (p.fixed.velocity.x, p.rotating.velocity.x),
        (p.fixed.velocity.z, p.rotating.velocity.z),
        (p.fixed.position.x / 1e3, p.rotating.position.x / 1e3),
        (p.fixed.position.z / 1e3, p.rotating.position.z / 1e3),
    ];
    let names = ["V_x", "V_z", "S_x", "S_z"];
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.quantity, names[i]);
        rounds_to(r.printed_fixed, r.paper_fixed, 0);
        let digits = if i < 2 { 2 } else { 1 };
        rounds_to(r.printed_rotating.abs(), r.paper_rotating, digits);
        let near = |a: f64, b: f64| (a - b).abs() <= 1e-15 * b.abs();
        assert!(near(r.exact_fixed, exact[i].0) && near(r.exact_rotating, exact[i].1));
        let off = (r.experiment_fixed - r.exact_fixed).abs() / r.exact_fixed;
        assert!(
            off < 0.025,
            "{}: experiment {} against {}",
            r.quantity,
            r.experiment_fixed,
            r.exact_fixed
        );
    }
    let text = rotmod::models::open_loop::table2::render(&rows);
    for needle in ["124.2000", "-0.0277", "0.0784", "0.1972", "342", "0.6"] {
        assert!(text.contains(needle), "table text lacks {needle}:\n{text}");
    }
}

/// `rotmod table2 --format csv`: a `#` line saying what it is, then one
/// line a row, every number the rows hold.
#[test]
fn table2_csv_carries_the_rows() {
    let rows = rotmod::models::open_loop::table2::rows();
    let csv = rotmod::models::open_loop::table2::csv(&rows);
    assert!(csv.starts_with("# rotmod "), "{csv}");
    let lines: Vec<&str> = csv.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(lines.len(), 1 + rows.len());
    assert!(lines[0].starts_with("quantity,unit,paper_fixed,"));
    for (line, r) in lines[1..].iter().zip(&rows) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!((cells[0], cells[1]), (r.quantity, r.unit));
        let num = |i: usize| cells[i].parse::<f64>().unwrap();
        assert_eq!(num(6), r.exact_fixed);
        assert_eq!(num(7), r.exact_rotating);
        assert_eq!(num(8), r.max_rotating);
    }
}
