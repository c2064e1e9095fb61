//! One whole INS simulation as `rotmod simulate` prints it with `ins`: a
//! single run (with its noise band) or Monte Carlo statistics, as JSON or
//! CSV. Units: SI (rad, m/s, m).

use serde::{Deserialize, Serialize};

use super::runs::InsStats;
use super::{single, InsFinal, InsSingle, Setup};
use crate::error::Error;
use crate::models::ins::{Dynamics, Ins, InsBreakdown, InsBySource, InsSeries, Outside, STATE};
use crate::nav::Horizontal;
use crate::scenario::Scenario;
use crate::scheme::Profile;
use crate::scheme::Scheme;
use crate::sim::compare::{at_t, Row, RowAccuracy, Spread, Stat};
use crate::sim::montecarlo::{final_spread, monte_carlo};
use crate::sim::sampler::Sampler;
use crate::sim::{OnProgress, Simulation};

/// One INS run or its Monte Carlo.
pub type InsOutput = crate::sim::montecarlo::Output<InsSingle, InsStats>;

/// What `rotmod simulate` prints with `ins`: the run or Monte Carlo and,
/// when asked, the scheme comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InsReport {
    #[serde(flatten)]
    pub result: InsOutput,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub comparison: Option<Vec<InsCompared>>,
    /// The scheme's errors at T without noise, exact, when it turns at
    /// constant rates (`exact::at_end`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub exact: Option<InsFinal>,
}

/// One compared scheme on the INS model: its errors at T, the horizontal
/// norms ‖(δv_N, δv_E)‖, ‖(δr_N, δr_E)‖ and the heading error φ_D there.
/// With noise and `runs` > 1, each over the scheme's Monte Carlo runs:
/// `final` the runs' mean, `horizontal` the mean of their norms, `heading`
/// the mean of φ_D, and `spread` / `heading_spread` their spread.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InsCompared {
    pub rotation: Scheme,
    pub r#final: InsFinal,
    pub horizontal: Horizontal,
    /// φ_D at T (rad).
    pub heading: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spread: Option<Spread>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading_spread: Option<Stat>,
    /// Where the scheme's errors at T leave the small-angle model.
    #[serde(default)]
    pub warnings: Vec<String>,
    /// The same, for its numbers to be marked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outside: Option<Outside>,
    /// CEP50, R95 and 2DRMS of the horizontal position at T.
    pub accuracy: RowAccuracy,
    /// The errors at T without noise split by source, exact: on the
    /// scheme (`rotating`) and, for what the scheme did to each, on the
    /// fixed platform (`fixed`). The noiseless runs converge to their sum.
    pub by_source: InsBreakdown,
}

/// The warning for a scheme whose attitude error at T (`f`) exceeds the
/// small angle the model is trusted at.
fn at_t_warnings(f: &InsFinal) -> Vec<String> {
    crate::models::ins::small_angle_warning("at T", largest_angle(f))
        .into_iter()
        .collect()
}

/// The largest |attitude error| at T (rad).
fn largest_angle(f: &InsFinal) -> f64 {
    f.attitude.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

fn norms(x: &InsFinal) -> Horizontal {
    Horizontal {
        velocity: crate::math::hypot(x.velocity[0], x.velocity[1]),
        position: x.horizontal_position(),
    }
}

/// `rotation` then each of `compare` on the INS model (`compare::compare`).
pub fn compare(
    scn: &Scenario,
    ins: &Ins,
    sim: &Simulation,
    threads: usize,
    progress: OnProgress,
) -> Result<Vec<InsCompared>, Error> {
    crate::sim::compare::compare(scn, sim, sim.noisy(), threads, progress, |row, share| {
        compared(scn, ins, &row, share)
    })
}

/// One scheme's row of the comparison (see [`InsCompared`]).
fn compared(scn: &Scenario, ins: &Ins, row: &Row, share: OnProgress) -> Result<InsCompared, Error> {
    let setup = Setup::new(scn, ins, row.sim, row.plan);
    let (all, accuracy) = at_t(&setup, row, row.sim.noisy(), share)?;
    // The complete model, as the exact response at T (`exact::at_end`).
    let whole = Scenario {
        model: crate::scenario::Model::Complete,
        ..scn.clone()
    };
    let d = Dynamics::new(&whole, ins);
    let by_source = InsBreakdown {
        rotating: InsBySource::on(&d, &whole, &row.scheme.profile()?),
        fixed: InsBySource::on(&d, &whole, &Profile::turning(0.0)),
    };
    Ok(if row.single {
        let f = InsFinal::from_array(&all[0]);
        InsCompared {
            rotation: row.scheme.clone(),
            horizontal: norms(&f),
            heading: f.attitude[2],
            warnings: at_t_warnings(&f),
            outside: Outside::of(largest_angle(&f)),
            r#final: f,
            spread: None,
            heading_spread: None,
            accuracy,
            by_source,
        }
    } else {
        let finals: Vec<InsFinal> = all.iter().map(InsFinal::from_array).collect();
        let (mean, _) = final_spread(&all);
        let spread = Spread::of_norms(&finals.iter().map(norms).collect::<Vec<_>>());
        let heading = Stat::of(finals.iter().map(|f| f.attitude[2]).collect());
        let mean = InsFinal::from_array(&mean);
        InsCompared {
            rotation: row.scheme.clone(),
            warnings: at_t_warnings(&mean),
            outside: Outside::of(largest_angle(&mean)),
            r#final: mean,
            horizontal: spread.mean,
            heading: heading.mean,
            spread: Some(spread),
            heading_spread: Some(heading),
            accuracy,
            by_source,
        }
    })
}

/// The whole simulation, checked first: one run, or `runs` Monte Carlo
/// runs, and the scheme comparison when `compare` lists schemes.
pub fn simulate(
    scn: &Scenario,
    ins: &Ins,
    sim: &Simulation,
    threads: usize,
    progress: OnProgress,
) -> Result<InsReport, Error> {
    let plan = sim.plan(scn)?;
    sim.check_stored(STATE as u64)?;
    let result = if sim.runs == 1 {
        InsOutput::Single(Box::new(single(scn, ins, sim, &plan, threads, progress)?))
    } else {
        let setup = Setup::new(scn, ins, sim, &plan);
        InsOutput::MonteCarlo(Box::new(monte_carlo(&setup, threads, progress)?))
    };
    let comparison = if sim.compare.is_empty() {
        None
    } else {
        Some(compare(scn, ins, sim, threads, progress)?)
    };
    Ok(InsReport {
        exact: super::exact::at_end(scn, ins, &sim.rotation)?,
        result,
        comparison,
    })
}

/// The INS comparison as a CSV table: each scheme as its JSON, its
/// horizontal norms and heading error at T (the runs' means), and with runs
/// the spread of |δr|ₕ and of φ_D.
pub fn comparison_table(rows: &[InsCompared]) -> String {
    use std::fmt::Write;
    let runs = !rows.is_empty() && rows.iter().all(|r| r.spread.is_some());
    let mut text =
        String::from("scheme,velocity horizontal (m/s),position horizontal (m),heading (rad)");
    if runs {
        text.push_str(",runs,position std (m),position p05 (m),position p95 (m),heading std (rad)");
    }
    text.push_str(crate::export::accuracy_header(runs));
    text.push('\n');
    for r in rows {
        let scheme = serde_json::to_string(&r.rotation)
            .unwrap_or_default()
            .replace('"', "\"\"");
        let _ = write!(
            text,
            "\"{scheme}\",{},{},{}",
            r.horizontal.velocity,
            r.horizontal.position,
            crate::export::cell(r.heading)
        );
        if let (true, Some(s), Some(h)) = (runs, &r.spread, &r.heading_spread) {
            let _ = write!(
                text,
                ",{},{},{},{},{}",
                s.runs, s.std.position, s.p05.position, s.p95.position, h.std
            );
        }
        text.push_str(&crate::export::accuracy_cells(&r.accuracy, runs));
        text.push('\n');
    }
    text
}

/// The CSV header block with the input as `rotmod simulate` reads it,
/// its random constants as `{"sigma": σ}`.
fn header(what: &str, scn: &Scenario, sim: &Simulation, ins: &Ins) -> String {
    #[derive(Serialize)]
    struct Input<'a> {
        #[serde(flatten)]
        scenario: &'a Scenario,
        ins: &'a Ins,
        simulation: &'a Simulation,
    }
    let input = Input {
        scenario: scn,
        ins,
        simulation: sim,
    };
    if sim.constants.is_empty() {
        return crate::export::header(what, &input);
    }
    // The random constants where the input gave them, as it gave them
    // (their values in the scenario are 0).
    let mut input = serde_json::to_value(input).unwrap_or_default();
    for c in &sim.constants {
        crate::random::put(&mut input, c.slot, c.sigma);
    }
    crate::export::header(what, &input)
}

/// The comparison alone as CSV: the header block, then [`comparison_table`].
pub fn comparison_csv(rows: &[InsCompared], scn: &Scenario, sim: &Simulation, ins: &Ins) -> String {
    header("simulate, the INS model's scheme comparison", scn, sim, ins) + &comparison_table(rows)
}

/// The INS simulation as CSV: the header block (the input, which reads
/// back), then one run as `quantity,axis,t (s),value,unit` rows (each error
/// has its own decimated times), or Monte Carlo as one row per grid time
/// with each error's mean, σ, 5 %, 95 % and analytic σ (units in the
/// columns' names).
pub fn csv(report: &InsReport, scn: &Scenario, sim: &Simulation, ins: &Ins) -> String {
    let mut text = header("simulate, the INS model sampled", scn, sim, ins);
    match &report.result {
        InsOutput::Single(one) => {
            let curves = (0..STATE).map(|i| one.curves.component(i));
            text.push_str(&crate::export::curve_rows(
                &<Setup as Sampler<STATE>>::NAMES,
                curves.map(|c| (c.t.as_slice(), c.v.as_slice())),
            ));
        }
        InsOutput::MonteCarlo(st) => {
            let stats: [&InsSeries; 5] = [&st.mean, &st.std, &st.p05, &st.p95, &st.envelope];
            let table = crate::export::named_statistics_table(
                &<Setup as Sampler<STATE>>::NAMES,
                &st.t,
                &|c, k, j| stats[k].column(c)[j],
            );
            text.push_str(&crate::export::with_accuracy(table, &st.accuracy));
        }
    }
    if let Some(rows) = &report.comparison {
        text.push('\n');
        text.push_str(&comparison_table(rows));
    }
    text
}
