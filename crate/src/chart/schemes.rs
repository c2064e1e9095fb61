//! The scheme comparison: each scheme's horizontal position error at T
//! (one run each on the same sensor and noise), as bars on a log scale.

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;

use super::bars::{draw_bars, BarsChart};
use super::to_svg;
use crate::error::Error;
use crate::model::nav::Quantity;
use crate::sim::report::Compared;

/// The schemes' names under their bars, in the comparison's order.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SchemesOptions {
    pub labels: Vec<String>,
    #[serde(default = "super::unit_scale")]
    pub scale: f64,
}

/// What the chart draws: its lines or bars, title and axes (the tests read it).
pub fn spec(rows: &[Compared], opts: &SchemesOptions) -> BarsChart {
    BarsChart {
        title: "Position error at T by scheme".into(),
        quantity: Quantity::Position,
        labels: opts.labels.clone(),
        values: rows.iter().map(|r| r.horizontal.position).collect(),
        series: vec![],
        scale: opts.scale,
        budget: None,
    }
}

pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    rows: &[Compared],
    opts: &SchemesOptions,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    draw_bars(root, &spec(rows, opts))
}

pub fn svg(
    rows: &[Compared],
    opts: &SchemesOptions,
    width: u32,
    height: u32,
) -> Result<String, Error> {
    let c = spec(rows, opts);
    to_svg(width, height, |root| draw_bars(root, &c))
}
