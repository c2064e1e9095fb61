//! The calculator's charts of one prediction, by kind: the open-loop
//! model's (`calculator`: velocity or position, whole or zoomed) and, when
//! the scenario has INS settings, the INS model's (`ins`: position,
//! velocity or heading, fixed against rotating). One entry draws either,
//! chosen by the options' own fields (`shown` names an INS chart).

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::chart::{to_svg, PlotArea};
use crate::error::{parse_json_in, Error};
use crate::input::Calculation;
use crate::models::ins::chart::{self as ins, InsChartOptions};
use crate::models::open_loop::chart::{self as calculator, ChartOptions};

/// A calculator chart's options, read: the open-loop model's or the INS
/// model's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PredictionChart {
    OpenLoop(ChartOptions),
    Ins(InsChartOptions),
}

impl PredictionChart {
    /// The options (JSON): with `shown`, an INS chart's; else the
    /// open-loop model's. Errors name `chart`.
    pub fn read(options: &str) -> Result<PredictionChart, Error> {
        let value: serde_json::Value = parse_json_in(options, "chart")?;
        Ok(if value.get("shown").is_some() {
            PredictionChart::Ins(parse_json_in(options, "chart")?)
        } else {
            PredictionChart::OpenLoop(parse_json_in(options, "chart")?)
        })
    }
}

/// The chart of `c` (with `ins`, an INS chart of its platforms) on `root`, filling it;
/// where its plot area landed.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    c: &Calculation,
    chart: &PredictionChart,
) -> Result<PlotArea, Error>
where
    DB::ErrorType: 'static,
{
    match chart {
        PredictionChart::OpenLoop(o) => calculator::draw(root, &c.scenario, o),
        PredictionChart::Ins(o) => ins::draw(
            root,
            &c.scenario,
            crate::models::ins::required(c.ins.as_ref())?,
            &c.rotating,
            o,
        ),
    }
}

/// The same chart as an SVG document of `width` × `height` pixels.
pub fn svg(
    c: &Calculation,
    chart: &PredictionChart,
    width: u32,
    height: u32,
) -> Result<String, Error> {
    to_svg(width, height, |root| draw(root, c, chart).map(|_| ()))
}
