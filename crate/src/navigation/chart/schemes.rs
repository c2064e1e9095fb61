//! The scheme comparison: each scheme's horizontal position error at T
//! (one run each on the same sensor and noise, or the mean of its Monte
//! Carlo runs with their 5–95 % as a whisker), as bars on a log scale,
//! with the position budget when there is one.

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;

use crate::chart::bars::{draw_bars, BarsChart};
use crate::chart::to_svg;
use crate::error::Error;
use crate::models::ins::sim::report::InsCompared;
use crate::models::open_loop::report::{Compared, Spread};
use crate::nav::{Horizontal, Quantity};

/// What a bar reads of a compared scheme, either model's (`Compared`,
/// `InsCompared`): its horizontal norms at T and, with runs, their spread.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct SchemeBar {
    pub horizontal: Horizontal,
    #[serde(default)]
    pub spread: Option<Spread>,
}

impl From<&Compared> for SchemeBar {
    fn from(r: &Compared) -> SchemeBar {
        SchemeBar {
            horizontal: r.horizontal,
            spread: r.spread.clone(),
        }
    }
}

impl From<&InsCompared> for SchemeBar {
    fn from(r: &InsCompared) -> SchemeBar {
        SchemeBar {
            horizontal: r.horizontal,
            spread: r.spread.clone(),
        }
    }
}

/// The schemes' names under their bars, in the comparison's order.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SchemesOptions {
    pub labels: Vec<String>,
    /// A position budget (m) drawn across the bars.
    #[serde(default)]
    pub budget: Option<f64>,
    #[serde(default = "crate::chart::unit_scale")]
    pub scale: f64,
}

/// What the chart draws: its lines or bars, title and axes (the tests read it).
pub fn spec(rows: &[SchemeBar], opts: &SchemesOptions) -> BarsChart {
    BarsChart {
        title: if rows.iter().any(|r| r.spread.is_some()) {
            "Position error at T by scheme, mean of the runs".into()
        } else {
            "Position error at T by scheme".into()
        },
        quantity: Quantity::Position,
        labels: opts.labels.clone(),
        // With runs, the mean of their norms (what the whisker spreads).
        values: rows
            .iter()
            .map(|r| {
                r.spread
                    .as_ref()
                    .map_or(r.horizontal.position, |s| s.mean.position)
            })
            .collect(),
        series: vec![],
        scale: opts.scale,
        budget: opts.budget,
        ranges: if rows.iter().all(|r| r.spread.is_some()) {
            rows.iter()
                .filter_map(|r| r.spread.as_ref())
                .map(|s| [s.p05.position, s.p95.position])
                .collect()
        } else {
            Vec::new()
        },
        range_label: "5 % to 95 % of runs".into(),
    }
}

pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    rows: &[SchemeBar],
    opts: &SchemesOptions,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    draw_bars(root, &spec(rows, opts))
}

pub fn svg(
    rows: &[SchemeBar],
    opts: &SchemesOptions,
    width: u32,
    height: u32,
) -> Result<String, Error> {
    let c = spec(rows, opts);
    to_svg(width, height, |root| draw_bars(root, &c))
}
