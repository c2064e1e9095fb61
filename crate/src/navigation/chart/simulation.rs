//! The simulation chart on whichever model the input names: the result
//! read as that model's, drawn by that model's chart. Values arrive in SI.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::chart::frame::PlotArea;
use crate::error::{parse_json_in, Error};
use crate::navigation::simulation::On;
use crate::scenario::Scenario;
use crate::sim::sinks::Decimated;
use crate::sim::Simulation;
use crate::{
    chart::simulation::Simulated,
    models::{ins::sim_chart as ins, open_loop::sim_chart as open_loop},
};

/// A simulation's result as its chart reads it, on either model.
#[derive(Debug, Clone, PartialEq)]
pub enum AnySimulated {
    OpenLoop(Simulated<Decimated>),
    Ins(Simulated<crate::models::ins::sim::InsCurves>),
}

impl AnySimulated {
    /// `result` (JSON: `{single: …}` or `{stats: …}`) as `on`'s.
    pub fn read(on: On, result: &str) -> Result<AnySimulated, Error> {
        Ok(match on {
            On::OpenLoop => AnySimulated::OpenLoop(parse_json_in(result, "result")?),
            On::Ins(_) => AnySimulated::Ins(parse_json_in(result, "result")?),
        })
    }
}

/// The chart of `result` (read by [`AnySimulated::read`] for `on`) with
/// its options (JSON, the model's: [`open_loop::SimulationOptions`] or
/// [`ins::InsSimulationOptions`]), drawn on `root`, filling it; where its
/// plot area landed.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Scenario,
    on: On,
    sim: &Simulation,
    result: &AnySimulated,
    options: &str,
) -> Result<PlotArea, Error>
where
    DB::ErrorType: 'static,
{
    match (on, result) {
        (On::OpenLoop, AnySimulated::OpenLoop(r)) => {
            open_loop::draw(root, s, sim, r, &parse_json_in(options, "chart")?)
        }
        (On::Ins(i), AnySimulated::Ins(r)) => {
            ins::draw(root, s, i, sim, r, &parse_json_in(options, "chart")?)
        }
        _ => Err(mismatch()),
    }
}

/// [`draw`] as an SVG document of `width` × `height` pixels.
pub fn svg(
    s: &Scenario,
    on: On,
    sim: &Simulation,
    result: &AnySimulated,
    options: &str,
    width: u32,
    height: u32,
) -> Result<String, Error> {
    match (on, result) {
        (On::OpenLoop, AnySimulated::OpenLoop(r)) => {
            open_loop::svg(s, sim, r, &parse_json_in(options, "chart")?, width, height)
        }
        (On::Ins(i), AnySimulated::Ins(r)) => ins::svg(
            s,
            i,
            sim,
            r,
            &parse_json_in(options, "chart")?,
            width,
            height,
        ),
        _ => Err(mismatch()),
    }
}

/// A result read for one model drawn for the other: a caller's mix-up.
fn mismatch() -> Error {
    Error::field(
        "result",
        "is another navigation model's; allowed: the result of this input's model".into(),
    )
}
