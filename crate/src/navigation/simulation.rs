//! A simulation on whichever navigation model the input names: the one
//! place the command line and the facade choose between the open-loop
//! model (`models::open_loop::report`) and the INS model (`models::ins::sim`). Each result is one
//! of the two models' own, serialised as that model's JSON (untagged).
//! Units: SI.

use serde::{Deserialize, Serialize};

use crate::error::{parse_json_in, Error};
use crate::models::ins::sim::report::{self as ins_report, InsCompared, InsOutput, InsReport};
use crate::models::ins::sim::{InsSingle, Setup};
use crate::models::ins::{Ins, STATE};
use crate::models::open_loop::report::{self, Compared, Output, Single};
use crate::models::open_loop::sampled::OpenLoop;
use crate::scenario::Scenario;
use crate::sim::montecarlo::{grid_share, runs, summarise, summarise_grid, Runs};
use crate::sim::sampler::Sampler;
use crate::sim::summary::Summary;
use crate::sim::{Method, OnProgress, Plan, Simulation};

/// The navigation model a simulation runs on.
#[derive(Debug, Clone, Copy)]
pub enum On<'a> {
    /// The paper's open-loop model (docs/open-loop.md).
    OpenLoop,
    /// The INS error model with its settings (docs/ins.md).
    Ins(&'a Ins),
}

impl<'a> On<'a> {
    /// The model a scenario's optional `ins` names.
    pub fn of(ins: Option<&'a Ins>) -> On<'a> {
        ins.map_or(On::OpenLoop, On::Ins)
    }

    /// Numbers in the model's state (a grid point of a Monte Carlo run).
    pub fn width(self) -> usize {
        match self {
            On::OpenLoop => 6,
            On::Ins(_) => STATE,
        }
    }

    /// Whether this is the INS model.
    pub fn is_ins(self) -> bool {
        matches!(self, On::Ins(_))
    }
}

/// One run, decimated (`report::single`, `inertial::single`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum AnySingle {
    OpenLoop(Box<Single>),
    Ins(Box<InsSingle>),
}

/// The scheme comparison's rows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum AnyCompared {
    OpenLoop(Vec<Compared>),
    Ins(Vec<InsCompared>),
}

/// What `rotmod simulate` prints: the model's own report.
#[derive(Debug, Clone, PartialEq)]
pub enum AnyReport {
    OpenLoop(report::Report),
    Ins(Box<InsReport>),
}

impl Serialize for AnyReport {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            AnyReport::OpenLoop(r) => r.serialize(s),
            AnyReport::Ins(r) => r.serialize(s),
        }
    }
}

/// Checks the settings and the work for `on`, before anything is
/// allocated (`Simulation::plan`, and the INS model's wider state).
pub fn plan(scn: &Scenario, on: On, sim: &Simulation) -> Result<Plan, Error> {
    let plan = sim.plan(scn)?;
    sim.check_stored(on.width() as u64)?;
    Ok(plan)
}

/// One run of `sim` on `on`, decimated, on up to `threads` threads.
pub fn single(
    scn: &Scenario,
    on: On,
    sim: &Simulation,
    plan: &Plan,
    threads: usize,
    progress: OnProgress,
) -> Result<AnySingle, Error> {
    Ok(match on {
        On::OpenLoop => {
            AnySingle::OpenLoop(Box::new(report::single(scn, sim, plan, threads, progress)?))
        }
        On::Ins(i) => AnySingle::Ins(Box::new(crate::models::ins::sim::single(
            scn, i, sim, plan, threads, progress,
        )?)),
    })
}

/// Monte Carlo runs `first..first + count`, flat: by `samples`, the
/// values run-major × points × width on the output grid; by `grid`, the
/// share's summary (`summary::Summary::to_flat`, `first` a whole number of
/// `summary::CHUNK`s); and the finals count × width.
pub fn runs_flat(
    scn: &Scenario,
    on: On,
    sim: &Simulation,
    plan: &Plan,
    first: usize,
    count: usize,
    progress: OnProgress,
) -> Result<(Vec<f64>, Vec<f64>), Error> {
    fn flat<M: Sampler<W>, const W: usize>(
        model: &M,
        first: usize,
        count: usize,
        progress: OnProgress,
    ) -> Result<(Vec<f64>, Vec<f64>), Error> {
        Ok(match model.simulation().method {
            Method::Samples => {
                let r = runs(model, first, count, progress)?;
                let finals = r.flat_finals();
                (r.values, finals)
            }
            Method::Grid => grid_share(model, first, count, progress)?.to_flat(),
        })
    }
    match on {
        On::OpenLoop => flat(&OpenLoop::new(scn, sim, plan), first, count, progress),
        On::Ins(i) => flat(&Setup::new(scn, i, sim, plan), first, count, progress),
    }
}

/// The Monte Carlo statistics, as JSON, of every run's [`runs_flat`]
/// output concatenated in run order (checked against `sim`'s counts).
pub fn stats_json(
    scn: &Scenario,
    on: On,
    sim: &Simulation,
    plan: &Plan,
    values: Vec<f64>,
    finals: &[f64],
) -> Result<String, Error> {
    fn stats<M: Sampler<W>, const W: usize>(
        model: &M,
        values: Vec<f64>,
        finals: &[f64],
    ) -> Result<String, Error> {
        let sim = model.simulation();
        let text = match sim.method {
            Method::Samples => {
                serde_json::to_string(&summarise(model, Runs::from_flat(sim, values, finals)?))
            }
            Method::Grid => {
                let s = Summary::from_flat(sim.points, sim.runs, &values, finals)?;
                serde_json::to_string(&summarise_grid(model, s))
            }
        };
        text.map_err(|e| Error::Internal(format!("cannot write the statistics: {e}")))
    }
    match on {
        On::OpenLoop => stats(&OpenLoop::new(scn, sim, plan), values, finals),
        On::Ins(i) => stats(&Setup::new(scn, i, sim, plan), values, finals),
    }
}

/// `rotation` and each of `compare` on `on`: one run each, or each
/// scheme's Monte Carlo (`report::compare`, `inertial::report::compare`).
pub fn compare(
    scn: &Scenario,
    on: On,
    sim: &Simulation,
    threads: usize,
    progress: OnProgress,
) -> Result<AnyCompared, Error> {
    Ok(match on {
        On::OpenLoop => AnyCompared::OpenLoop(report::compare(scn, sim, threads, progress)?),
        On::Ins(i) => AnyCompared::Ins(ins_report::compare(scn, i, sim, threads, progress)?),
    })
}

/// The whole simulation as `rotmod simulate` runs it.
pub fn simulate(
    scn: &Scenario,
    on: On,
    sim: &Simulation,
    threads: usize,
    progress: OnProgress,
) -> Result<AnyReport, Error> {
    Ok(match on {
        On::OpenLoop => AnyReport::OpenLoop(report::simulate(scn, sim, threads, progress)?),
        On::Ins(i) => AnyReport::Ins(Box::new(ins_report::simulate(
            scn, i, sim, threads, progress,
        )?)),
    })
}

impl AnyReport {
    /// `rotmod simulate --format csv` of the report `on` made.
    pub fn csv(&self, scn: &Scenario, on: On, sim: &Simulation) -> Result<String, Error> {
        match (self, on) {
            (AnyReport::OpenLoop(r), On::OpenLoop) => Ok(report::csv(r, scn, sim)),
            (AnyReport::Ins(r), On::Ins(i)) => Ok(ins_report::csv(r, scn, sim, i)),
            _ => Err(Error::Internal(
                "a report written as the other model's CSV".into(),
            )),
        }
    }
}

/// The CSV of a result and a comparison handed back as JSON (what the
/// page ran: `result` from [`single`] or [`stats_json`], `comparison`
/// from [`compare`]); either may be absent. As `rotmod simulate --format
/// csv` writes it; a comparison alone has its header and its table.
pub fn csv_of(
    scn: &Scenario,
    on: On,
    sim: &Simulation,
    result: Option<&str>,
    comparison: Option<&str>,
) -> Result<String, Error> {
    match on {
        On::Ins(i) => {
            let rows: Option<Vec<InsCompared>> = comparison
                .map(|c| parse_json_in(c, "comparison"))
                .transpose()?;
            let Some(result) = result else {
                return Ok(ins_report::comparison_csv(
                    &rows.unwrap_or_default(),
                    scn,
                    sim,
                    i,
                ));
            };
            let result: InsOutput = parse_json_in(result, "result")?;
            let report = InsReport {
                result,
                comparison: rows,
                exact: None,
            };
            Ok(ins_report::csv(&report, scn, sim, i))
        }
        On::OpenLoop => {
            let rows: Option<Vec<Compared>> = comparison
                .map(|c| parse_json_in(c, "comparison"))
                .transpose()?;
            let Some(result) = result else {
                return Ok(report::comparison_csv(
                    rows.as_deref().unwrap_or(&[]),
                    scn,
                    sim,
                ));
            };
            let result: Output = parse_json_in(result, "result")?;
            let report = report::Report {
                result,
                comparison: rows,
            };
            Ok(report::csv(&report, scn, sim))
        }
    }
}
