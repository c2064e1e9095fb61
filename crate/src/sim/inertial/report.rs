//! One whole INS simulation as `rotmod simulate` prints it with `ins`: a
//! single run (with its noise band) or Monte Carlo statistics, as JSON or
//! CSV. Units: SI (rad, m/s, m).

use serde::{Deserialize, Serialize};

use super::runs::{runs, summarise, InsStats};
use super::{single, InsCurves, InsSingle, Setup};
use crate::error::Error;
use crate::model::ins::{Ins, InsSeries, STATE};
use crate::scenario::Scenario;
use crate::sim::{OnProgress, Simulation};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum InsOutput {
    Single(Box<InsSingle>),
    MonteCarlo(Box<InsStats>),
}

/// What `rotmod simulate` prints with `ins`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InsReport {
    #[serde(flatten)]
    pub result: InsOutput,
}

/// The whole simulation, checked first: one run, or `runs` Monte Carlo runs.
pub fn simulate(
    scn: &Scenario,
    ins: &Ins,
    sim: &Simulation,
    progress: OnProgress,
) -> Result<InsReport, Error> {
    let plan = sim.plan(scn)?;
    sim.check_stored(STATE as u64)?;
    let result = if sim.runs == 1 {
        InsOutput::Single(Box::new(single(scn, ins, sim, &plan, progress)?))
    } else {
        let setup = Setup::new(scn, ins, sim, &plan);
        let all = runs(&setup, 0, sim.runs, progress)?;
        InsOutput::MonteCarlo(Box::new(summarise(&setup, all)))
    };
    Ok(InsReport { result })
}

/// The errors' names in state order, with their units.
const NAMES: [(&str, &str, &str); STATE] = [
    ("attitude", "north", "rad"),
    ("attitude", "east", "rad"),
    ("attitude", "down", "rad"),
    ("velocity", "north", "m/s"),
    ("velocity", "east", "m/s"),
    ("position", "north", "m"),
    ("position", "east", "m"),
];

/// The INS simulation as CSV: the header block (the input, which reads
/// back), then one run as `quantity,axis,t (s),value,unit` rows (each error
/// has its own decimated times), or Monte Carlo as one row per grid time
/// with each error's mean, σ, 5 %, 95 % and analytic σ (units in the
/// columns' names).
pub fn csv(report: &InsReport, scn: &Scenario, sim: &Simulation, ins: &Ins) -> String {
    use std::fmt::Write;
    #[derive(Serialize)]
    struct Input<'a> {
        #[serde(flatten)]
        scenario: &'a Scenario,
        ins: &'a Ins,
        simulation: &'a Simulation,
    }
    let mut text = crate::export::header(
        "simulate, the INS model sampled",
        &Input {
            scenario: scn,
            ins,
            simulation: sim,
        },
    );
    match &report.result {
        InsOutput::Single(one) => {
            text.push_str("quantity,axis,t (s),value,unit\n");
            let c: &InsCurves = &one.curves;
            for (i, (q, a, unit)) in NAMES.iter().enumerate() {
                let curve = c.component(i);
                for (t, v) in curve.t.iter().zip(&curve.v) {
                    let _ = writeln!(text, "{q},{a},{t},{v},{unit}");
                }
            }
        }
        InsOutput::MonteCarlo(st) => {
            text.push_str("t (s)");
            for (q, a, unit) in NAMES {
                for stat in ["mean", "std", "p05", "p95", "envelope"] {
                    let _ = write!(text, ",{q} {a} {stat} ({unit})");
                }
            }
            text.push('\n');
            let stats: [&InsSeries; 5] = [&st.mean, &st.std, &st.p05, &st.p95, &st.envelope];
            for (j, t) in st.t.iter().enumerate() {
                let _ = write!(text, "{t}");
                for c in 0..STATE {
                    for s in stats {
                        let _ = write!(text, ",{}", s.column(c)[j]);
                    }
                }
                text.push('\n');
            }
        }
    }
    text
}
