//! The simulation chart: one quantity on one axis of a sampled run — the
//! sample path with its analytic ±1σ band about the noiseless path, or the
//! Monte Carlo mean with its 5/95 % band and the mean ± analytic 1σ — beside
//! the closed form: at the scheme's rate when it turns continuously, and on
//! request continuous rotation at the calculator's ω and the fixed
//! platform. Times in s, V in m/s, S in m or km.

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;

use super::axes::significant;
use super::frame::{Frame, Look};
use super::lines::{draw_lines, Line, LinesChart};
use super::window::Window;
use super::{palette, to_svg};
use crate::error::Error;
use crate::model::nav::Quantity;
use crate::scenario::Scenario;
use crate::sim::montecarlo::{Band, StatsCurves};
use crate::sim::scheme::Scheme;
use crate::sim::sinks::{Curve, Decimated};
use crate::sim::Simulation;

/// Which quantity and axis, and what beside the run.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationOptions {
    pub quantity: Quantity,
    /// 0, 1, 2: x, y, z.
    pub axis: usize,
    #[serde(default)]
    pub log: bool,
    /// Continuous rotation (when the scheme is another) and the fixed
    /// platform, closed form, beside the run.
    #[serde(default)]
    pub beside: bool,
    #[serde(default = "super::unit_scale")]
    pub scale: f64,
    /// The time window drawn (s); the whole mission without one.
    #[serde(default)]
    pub window: Option<Window>,
}

/// What was simulated, as the facade's `simulateOne` (`{single: …}`) and
/// `simulationStats` (`{stats: …}`) give it; only what the chart draws is read.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Simulated {
    Single(Box<OneRun>),
    Stats(Box<Runs>),
}

/// A single run's decimated path and its band (with noise).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct OneRun {
    pub curves: Decimated,
    #[serde(default)]
    pub band: Option<Band>,
}

/// Monte Carlo statistics as decimated curves.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Runs {
    pub curves: StatsCurves<Decimated>,
}

/// Points of the closed-form curves drawn beside a run.
const REFERENCE_POINTS: usize = 2001;

/// The rate of the closed form beside a run: the scheme's when it turns
/// continuously, else the calculator's ω.
pub fn reference_rate(s: &Scenario, sim: &Simulation) -> f64 {
    match sim.rotation {
        Scheme::Continuous { rate, .. } => rate,
        _ => s.omega,
    }
}

/// A simulated curve: its points are a min/max decimation.
fn line(label: String, color: RGBColor, look: Look, c: &Curve) -> Line {
    Line {
        label,
        color: palette::hex(color),
        look,
        t: c.t.clone(),
        v: c.v.clone(),
        hi: None,
        extremes: true,
    }
}

/// The area between `lo` and `hi` (on the same times).
fn area(label: String, color: RGBColor, lo: &Curve, hi: &Curve) -> Line {
    Line {
        hi: Some(hi.v.clone()),
        ..line(label, color, Look::Area, lo)
    }
}

/// One component of a run's curves, as the chart draws them.
pub(crate) enum RunCurves {
    /// The sample path and, with noise, the noiseless path ∓ 1σ.
    Single {
        path: Curve,
        band: Option<(Curve, Curve)>,
    },
    /// Monte Carlo: the 5 and 95 % of runs, their mean, and mean ∓ 1σ.
    Stats {
        p05: Curve,
        p95: Curve,
        mean: Curve,
        low: Curve,
        high: Curve,
    },
}

/// Pushes a run's lines onto `out` (`a` names the component in labels,
/// `color` is the run's); returns what was run, for the title.
pub(crate) fn run_lines(
    curves: RunCurves,
    a: &str,
    color: RGBColor,
    runs: usize,
    out: &mut Vec<Line>,
) -> String {
    let light = |label: String, c: &Curve| line(label, palette::ENVELOPE, Look::Light, c);
    match curves {
        RunCurves::Single { path, band } => {
            out.push(line(format!("sample path {a}"), color, Look::Line, &path));
            if let Some((low, high)) = band {
                out.push(light(
                    "±1σ (analytic, about the noiseless path)".to_string(),
                    &low,
                ));
                out.push(light(String::new(), &high));
            }
            "one sample path".to_string()
        }
        RunCurves::Stats {
            p05,
            p95,
            mean,
            low,
            high,
        } => {
            out.push(area(
                "5 % to 95 % of runs".into(),
                palette::BAND,
                &p05,
                &p95,
            ));
            out.push(line(
                format!("Monte Carlo mean {a}"),
                color,
                Look::Line,
                &mean,
            ));
            out.push(light(
                "mean ± 1σ (analytic, by covariance propagation)".to_string(),
                &low,
            ));
            out.push(light(String::new(), &high));
            format!("{runs} runs")
        }
    }
}

/// The chart's lines (see the module doc).
fn lines(
    s: &Scenario,
    sim: &Simulation,
    result: &Simulated,
    opts: &SimulationOptions,
) -> Result<(String, Vec<Line>), Error> {
    if opts.axis > 2 {
        return Err(Error::field(
            "chart.axis",
            format!(
                "{} is out of range; allowed: 0, 1 or 2 (x, y, z)",
                opts.axis
            ),
        ));
    }
    let (q, axis) = (opts.quantity, opts.axis);
    let a = ["x", "y", "z"][axis];
    // Component c of V x, y, z, S x, y, z.
    let c = match q {
        Quantity::Velocity => axis,
        Quantity::Position => 3 + axis,
    };
    let pick = |d: &Decimated| d.component(c).clone();
    let continuous = matches!(sim.rotation, Scheme::Continuous { .. });
    let mut out = Vec::new();
    if continuous || opts.beside {
        let omega = reference_rate(s, sim);
        let reference = crate::curves(&Scenario { omega, ..s.clone() }, REFERENCE_POINTS)?;
        let series = |rotating: bool| {
            let series = if rotating {
                &reference.rotating
            } else {
                &reference.fixed
            };
            Curve {
                t: reference.t.clone(),
                v: series.column(c).to_vec(),
            }
        };
        let label = if continuous {
            format!("closed form {a}")
        } else {
            format!(
                "continuous at {} rad/s, closed form {a}",
                significant(omega.abs(), 3)
            )
        };
        out.push(line(label, palette::CLOSED_FORM, Look::Line, &series(true)));
        if opts.beside {
            let fixed = format!("fixed platform, closed form {a}");
            out.push(line(
                fixed,
                palette::platform(false, axis),
                Look::Line,
                &series(false),
            ));
        }
    }
    let curves = match result {
        Simulated::Single(one) => RunCurves::Single {
            path: pick(&one.curves),
            band: one.band.as_ref().map(|b| (pick(&b.low), pick(&b.high))),
        },
        Simulated::Stats(runs) => {
            let c = &runs.curves;
            RunCurves::Stats {
                p05: pick(&c.p05),
                p95: pick(&c.p95),
                mean: pick(&c.mean),
                low: pick(&c.envelope_low),
                high: pick(&c.envelope_high),
            }
        }
    };
    let what = run_lines(curves, a, palette::platform(true, axis), sim.runs, &mut out);
    let name = match q {
        Quantity::Velocity => "Velocity",
        Quantity::Position => "Position",
    };
    Ok((format!("{name} error, {what}"), out))
}

/// What the chart draws: its lines or bars, title and axes (the tests read it).
pub fn spec(
    s: &Scenario,
    sim: &Simulation,
    result: &Simulated,
    opts: &SimulationOptions,
) -> Result<LinesChart, Error> {
    let (title, lines) = lines(s, sim, result, opts)?;
    Ok(LinesChart {
        title,
        quantity: opts.quantity.into(),
        duration: s.duration,
        lines,
        log: opts.log,
        scale: opts.scale,
        window: opts.window,
    })
}

/// Draws the chart on `root`, filling it; where its plot area landed.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Scenario,
    sim: &Simulation,
    result: &Simulated,
    opts: &SimulationOptions,
) -> Result<Frame, Error>
where
    DB::ErrorType: 'static,
{
    draw_lines(root, &spec(s, sim, result, opts)?)
}

/// The chart as an SVG document.
pub fn svg(
    s: &Scenario,
    sim: &Simulation,
    result: &Simulated,
    opts: &SimulationOptions,
    width: u32,
    height: u32,
) -> Result<String, Error> {
    let c = spec(s, sim, result, opts)?;
    to_svg(width, height, |root| draw_lines(root, &c).map(|_| ()))
}
