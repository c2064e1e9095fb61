//! The paper's Table 2 beside the exact values (docs/open-loop.md §5): STIM300 biases
//! Δ0x = 0.023 m/s², Δ0z = 0.013 m/s², T = 90 min, fixed and at ω = 0.63 rad/s.
//! Velocities in m/s, positions in km (the paper's units), per row.

use serde::Serialize;

use super::paper::{self, Corrections, TABLE2};
use super::predict::predict;
use crate::scenario::Scenario;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    pub quantity: &'static str,
    pub unit: &'static str,
    /// The paper's printed analytic values, fixed and rotating (modes 1 and 2).
    pub paper_fixed: f64,
    pub paper_rotating: f64,
    /// The paper's formulas as printed, evaluated here (before the paper's rounding).
    pub printed_fixed: f64,
    pub printed_rotating: f64,
    /// Exact closed form at T.
    pub exact_fixed: f64,
    pub exact_rotating: f64,
    /// Exact max |·| over [0, T], rotating.
    pub max_rotating: f64,
    /// The paper's turntable experiment.
    pub experiment_fixed: f64,
    pub experiment_rotating: f64,
}

/// The four rows V_x, V_z, S_x, S_z.
pub fn rows() -> Vec<Row> {
    let s = Scenario::table2();
    let p = predict(&s);
    let printed = paper::rotating(&s, Corrections::PRINTED).expect("Table 2 turns at 0.63 rad/s");
    TABLE2
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let axis = if i % 2 == 0 { 0 } else { 2 };
            let (scale, pick): (f64, fn(&crate::nav::Nav) -> nalgebra::Vector3<f64>) = if i < 2 {
                (1.0, |n| n.velocity)
            } else {
                (1e-3, |n| n.position)
            };
            Row {
                quantity: r.quantity,
                unit: r.unit,
                paper_fixed: r.fixed_analytic,
                paper_rotating: r.rotating_analytic,
                printed_fixed: pick(&p.paper.fixed)[axis] * scale,
                printed_rotating: pick(&printed)[axis] * scale,
                exact_fixed: pick(&p.fixed)[axis] * scale,
                exact_rotating: pick(&p.rotating)[axis] * scale,
                max_rotating: pick(&p.max_abs)[axis] * scale,
                experiment_fixed: r.fixed_experiment,
                experiment_rotating: r.rotating_experiment,
            }
        })
        .collect()
}

/// The rows as CSV: one line a row, the columns named as in the JSON
/// (velocities in m/s, positions in km, as the paper prints them).
pub fn csv(rows: &[Row]) -> String {
    let mut out = crate::export::header_alone(
        "table2, the paper's Table 2 beside the exact closed forms (units in the unit column)",
    );
    out.push_str(
        "quantity,unit,paper_fixed,paper_rotating,printed_fixed,printed_rotating,exact_fixed,exact_rotating,max_rotating,experiment_fixed,experiment_rotating\n",
    );
    for r in rows {
        out.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{}\n",
            r.quantity,
            r.unit,
            r.paper_fixed,
            r.paper_rotating,
            r.printed_fixed,
            r.printed_rotating,
            r.exact_fixed,
            r.exact_rotating,
            r.max_rotating,
            r.experiment_fixed,
            r.experiment_rotating
        ));
    }
    out
}

/// A plain-text rendering for the terminal.
pub fn render(rows: &[Row]) -> String {
    let mut out = String::new();
    out.push_str("Paper Table 2: STIM300 biases 0.023, 0.013 m/s², T = 90 min (5400 s)\n\n");
    out.push_str(&format!(
        "{:<5} {:<4} | {:>9} {:>9} {:>9} | {:>9} {:>9} {:>9} {:>9} {:>9}\n",
        "", "", "paper", "exact", "exper.", "paper", "printed", "exact@T", "max[0,T]", "exper."
    ));
    out.push_str(&format!(
        "{:<10} | {:^29} | {:^49}\n",
        "", "fixed platform", "rotating, ω = 0.63 rad/s"
    ));
    for r in rows {
        out.push_str(&format!(
            "{:<5} {:<4} | {:>9} {:>9.4} {:>9} | {:>9} {:>9.4} {:>9.4} {:>9.4} {:>9}\n",
            r.quantity,
            r.unit,
            r.paper_fixed,
            r.exact_fixed,
            r.experiment_fixed,
            r.paper_rotating,
            r.printed_rotating,
            r.exact_rotating,
            r.max_rotating,
            r.experiment_rotating,
        ));
    }
    out.push_str(
        "\nThe paper's mode-2 velocities are the period mean with the sign flipped (eqs. 24–25), \
         not the value at T nor the peak;\n5400 s is 541.445 periods, so the whole-period formulas \
         do not strictly apply. See docs/open-loop.md §4–5.\n",
    );
    out
}
