//! Sensors compared on one mission: each sensor's horizontal position error
//! at T, fixed beside rotating, as grouped bars on a log scale with the
//! budget. A sensor is the scenario as entered or a preset's sensor errors
//! on the scenario's mission (`Preset::sensor_on`). On the INS model each
//! bar is judged as the sizing is: by default the worst over the figures'
//! signs (`requirement.signs`).

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;

use crate::chart::bars::{draw_bars, BarsChart, MAX_BARS};
use crate::chart::to_svg;
use crate::error::Error;
use crate::models::open_loop::closed_form;
use crate::nav::{Horizontal, Quantity};
use crate::presets;
use crate::scenario::Scenario;
use crate::scheme::Profile;
use crate::sizing::signs::Signs;
use crate::sizing::Requirement;

/// The id that stands for the scenario as entered.
pub const ENTERED: &str = "entered";

/// Which sensors, by preset id (or `ENTERED`), in order.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorsOptions {
    pub sensors: Vec<String>,
    #[serde(default = "crate::chart::unit_scale")]
    pub scale: f64,
}

/// What the chart draws: its lines or bars, title and axes (the tests read it).
pub fn spec(
    s: &Scenario,
    req: &Requirement,
    opts: &SensorsOptions,
    ins: Option<&crate::models::ins::Ins>,
) -> Result<BarsChart, Error> {
    spec_on(s, req, opts, ins, None)
}

/// [`spec`] with the rotating bars on the INS model flying `rotating`
/// (continuous rotation at ω when `None`).
pub fn spec_on(
    s: &Scenario,
    req: &Requirement,
    opts: &SensorsOptions,
    ins: Option<&crate::models::ins::Ins>,
    rotating: Option<&Profile>,
) -> Result<BarsChart, Error> {
    let turning = Profile::turning(s.omega);
    let rotating = rotating.unwrap_or(&turning);
    let fixed = Profile::turning(0.0);
    if opts.sensors.len() * 2 > MAX_BARS {
        return Err(Error::field(
            "chart.sensors",
            format!(
                "{} sensors; allowed: at most {}",
                opts.sensors.len(),
                MAX_BARS / 2
            ),
        ));
    }
    // On the INS model the bars are judged as the sizing answers are.
    let signs = req.signs.unwrap_or(Signs::Worst);
    let (mut labels, mut values) = (Vec::new(), Vec::new());
    for (i, id) in opts.sensors.iter().enumerate() {
        // The bars are labelled with the sensor's name, not its id.
        let (sensor, gyros, name) = if id == ENTERED {
            (s.clone(), ins.copied(), "as entered".to_string())
        } else {
            let p = presets::find(id).ok_or_else(|| {
                Error::field(
                    &format!("chart.sensors[{i}]"),
                    format!("{id:?} is not a preset; allowed: {ENTERED:?} or a preset's id"),
                )
            })?;
            (
                p.sensor_on(s),
                ins.map(|i| p.gyros_on(i)),
                p.compared_name(ins.is_some()),
            )
        };
        let at = |omega: f64, p: &Profile| match &gyros {
            Some(i) => crate::models::ins::sizing::at_t_judged_on(&sensor, i, p, signs),
            None => {
                Horizontal::of(&closed_form::by_source_with(&sensor, omega, s.duration).total())
            }
        };
        labels.push(name);
        values.push(at(0.0, &fixed).position);
        values.push(at(s.omega, rotating).position);
    }
    Ok(BarsChart {
        title: if ins.is_some() && signs == Signs::Worst {
            "Position error at T by sensor, worst over its figures' signs".into()
        } else {
            "Position error at T by sensor".into()
        },
        quantity: Quantity::Position,
        labels,
        values,
        series: vec!["fixed".into(), "rotating".into()],
        scale: opts.scale,
        budget: req.position,
        ranges: Vec::new(),
        range_label: String::new(),
    })
}

pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Scenario,
    req: &Requirement,
    opts: &SensorsOptions,
    ins: Option<&crate::models::ins::Ins>,
    rotating: Option<&Profile>,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    draw_bars(root, &spec_on(s, req, opts, ins, rotating)?)
}

pub fn svg(
    s: &Scenario,
    req: &Requirement,
    opts: &SensorsOptions,
    ins: Option<&crate::models::ins::Ins>,
    rotating: Option<&Profile>,
    width: u32,
    height: u32,
) -> Result<String, Error> {
    let c = spec_on(s, req, opts, ins, rotating)?;
    to_svg(width, height, |root| draw_bars(root, &c))
}
