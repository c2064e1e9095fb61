//! Sizing on the INS model (docs/ins.md §8): from a horizontal budget —
//! ‖(δv_N, δv_E)‖ and ‖(δr_N, δr_E)‖ held over the whole mission [0, T],
//! the criterion of every answer — to the largest accelerometer bias, the
//! largest gyro bias, the longest mission and the band of rotation rates
//! that meet it, on the exact INS response. Units: SI.
//!
//! - **Biases.** The response is linear in each error: with the bias b
//!   (accelerometers' horizontal pair, or the gyros' three axes) set to
//!   zero the rest gives E(t), and each unit bias adds U_j(t) (the response
//!   with it minus the rest's, alignment included). A bias β·û meets the
//!   budget B while ‖E(t) + β·Σ û_j·U_j(t)‖ ≤ B at every t; at one t that
//!   bounds β by a root of a quadratic. The worst direction û is the one
//!   whose bound, the least over the sampled times, is smallest (searched
//!   on a grid of directions, then refined); along it β is then solved on
//!   the exact peaks (`Dynamics::horizontal_peaks`, the prediction's) by
//!   regula falsi, so feeding the answer back to `predict` puts its peak
//!   on the budget.
//! - **Mission time.** The first crossing of the budget along the exact
//!   path, sampled as the prediction's peaks are (64 samples a turn, 256 a
//!   Schuler period), bisected in the step where it happens.
//! - **Rate.** The rates in (0, max_rate] at all of which the budget holds:
//!   scanned on 24 rates a decade over four decades below the cap (and the
//!   cap), the widest run of meeting rates taken and its ends bisected.
//!   Slow rates leave the biases unmodulated; fast ones multiply the
//!   rotation-axis gyro's scale factor by the rate: the sources that break
//!   the budget just outside the band are named. Beside the band, the rate
//!   with the least position error at T.

use nalgebra::Vector3;
use serde::Serialize;

mod bias;
mod judge;
mod rate;
mod sized;
mod statistic;
mod time;

use bias::{bias_answer, worst_bias_answer, Kind};
use judge::Judge;
pub use judge::{at_t_judged, at_t_judged_on};
use rate::rate_answer;
pub use sized::Sized;
pub use statistic::{
    statistic_rates, Breaks, LeastFloor, Noisy, Rates, SourceValue, StatBias, StatRate,
    StatisticAnswer,
};
use time::walk_time;

use crate::error::Error;
use crate::models::ins::walk::{self, Walk};
use crate::models::ins::{self, Dynamics, Ins, InsOutside, InsSource, Outside, State};
use crate::nav::{Horizontal, Quantity};
use crate::scenario::{Misalignment, Model, Scenario};
use crate::scheme::{Profile, Scheme, Step};
use crate::sim::{Control, OnProgress};
use crate::sizing::signs::{self, Signs};
use crate::sizing::Requirement;
use crate::sizing::{Pair, TimeAnswer, CRITERION};

/// The errors that already break the budget with the bias at zero.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InsFloor {
    /// Their peaks over [0, T].
    pub errors: Horizontal,
    pub quantity: Quantity,
    /// The source that alone peaks closest to breaking the budget.
    pub source: Option<InsSource>,
}

/// The largest bias magnitude on one platform, and its worst direction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InsBiasAnswer {
    /// β (m/s² or rad/s); `None` when no bias of this kind moves the errors.
    pub magnitude: Option<f64>,
    /// The worst-direction bias of that magnitude (instrument axes; the
    /// accelerometers' y as given, it enters no channel).
    pub bias: Option<Vector3<f64>>,
    pub limited_by: Option<Quantity>,
    pub unreachable: Option<InsFloor>,
}

impl InsBiasAnswer {
    /// No bias of this kind moves the errors.
    const NONE: InsBiasAnswer = InsBiasAnswer {
        magnitude: None,
        bias: None,
        limited_by: None,
        unreachable: None,
    };
}

/// The least position error at T over the rates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BestRate {
    pub omega: f64,
    /// ‖(δr_N, δr_E)‖ at T (m).
    pub position: f64,
}

/// The band of rates meeting the budget.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InsRateAnswer {
    /// [lo, hi] (rad/s, the scenario's sense): the widest interval of the
    /// scanned rates at all of which the budget holds, its ends bisected;
    /// lo = 0 when the slowest scanned rate and the fixed platform meet it,
    /// hi = the cap when the cap does. `None` when no scanned rate meets it.
    pub band: Option<[f64; 2]>,
    pub best: BestRate,
    pub max_rate: f64,
    /// The source that alone peaks highest over [0, T] (as a share of the
    /// budget, the band's own criterion) just below the band (too slow: a
    /// bias left unmodulated, or Schuler resonance) and just above it (too
    /// fast: the rotation-axis gyro's scale factor × rate).
    pub limited_below: Option<InsSource>,
    pub limited_above: Option<InsSource>,
    /// The Schuler frequency ω_s = 2π/T_s (rad/s), and whether the band's
    /// lower end lies within a factor of 3 of it: there turning resonates
    /// with the Schuler loop rather than modulating the bias.
    pub schuler_rate: f64,
    pub below_near_schuler: bool,
    /// The rates scanned.
    pub scanned: usize,
}

/// What the INS sizing answers assume, each in words built from the
/// input and the answers (shown beside them on the page).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Assumptions {
    /// The rotation scheme sized.
    pub scheme: String,
    pub noise: &'static str,
    pub vehicle: String,
    pub navigation: &'static str,
    /// How the navigator starts.
    pub initial: &'static str,
    /// How the entered errors' signs are taken.
    pub signs: String,
}

impl Assumptions {
    fn of(i: &Ins, sized: &Sized, rate: Option<&InsRateAnswer>, signs: Signs) -> Assumptions {
        let upper = if rate.is_some_and(|r| r.limited_above == Some(InsSource::GyroScaleFactor))
            && matches!(sized.scheme, Scheme::Continuous { .. })
        {
            ": the band's upper end is that scheme's rotation-axis gyro scale factor × rate, which a reversing or indexed scheme cancels"
        } else {
            ""
        };
        let band = if rate.is_some() {
            " (the rate band scans the same scheme's rate)"
        } else {
            " (no rate band: the scheme has no rate of its own to scan)"
        };
        Assumptions {
            scheme: format!("{}{band}{upper}", sized.scheme.describe()),
            noise: "none: the sensors' fixed errors only, no random walk or bias instability (the Monte Carlo adds noise)",
            vehicle: format!(
                "stationary and level at latitude {} rad, heading {} rad",
                crate::error::shown(i.latitude),
                crate::error::shown(i.heading)
            ),
            navigation: "unaided inertial navigation, the vertical channel aided",
            initial: match i.initial {
                ins::Initial::Given { .. } if i.initial.given() == Some([0.0; ins::STATE]) => {
                    "no initial errors"
                }
                ins::Initial::Given { .. } => "the initial attitude, velocity and position errors given",
                ins::Initial::Aligned(ins::Alignment::None) => "no initial errors",
                ins::Initial::Aligned(ins::Alignment::Static) => "a self-alignment with the platform at rest",
                ins::Initial::Aligned(ins::Alignment::Rotating) => "a self-alignment while turning, over whole turns",
            },
            signs: match signs {
                Signs::AsEntered => "the errors with the signs as entered".to_string(),
                Signs::Worst => format!(
                    "every figure a tolerance ±|value|, judged on the worst choice of its sign (the errors sampled at {} times over [0, T])",
                    WORST_SAMPLES + 1
                ),
            },
        }
    }
}

/// What `rotmod size` reports with `ins`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InsSizing {
    pub model: &'static str,
    pub requirement: Requirement,
    pub criterion: &'static str,
    /// The scenario's own horizontal errors at T, and their peaks over [0, T].
    pub errors: Pair<Horizontal>,
    pub peaks: Pair<Horizontal>,
    pub meets: Pair<bool>,
    /// The accelerometers' horizontal bias.
    pub bias: Pair<InsBiasAnswer>,
    /// The gyros' bias, all three axes.
    pub gyro_bias: Pair<InsBiasAnswer>,
    /// Where a platform's attitude error over [0, T], the figures as
    /// entered, leaves the small-angle model ([`outside_on`]).
    pub outside: InsOutside,
    /// The band of the scheme's rates; `None` for a scheme without a
    /// rate (fixed, indexed, timed moves).
    pub rate: Option<InsRateAnswer>,
    pub duration: Pair<TimeAnswer>,
    pub assumptions: Assumptions,
    /// The prediction's warnings for the scenario as entered (small
    /// angles, a rotation near the Schuler period or a day).
    pub warnings: Vec<String>,
    /// With noise beside the requirement: the answers judged on its
    /// statistic (CEP50 or R95), fixed errors and noise together.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub statistic: Option<StatisticAnswer>,
}

fn full(s: &Scenario) -> Scenario {
    Scenario {
        model: Model::Complete,
        ..s.clone()
    }
}

fn horizontal(x: &State) -> Horizontal {
    Horizontal {
        velocity: crate::math::hypot(x[3], x[4]),
        position: crate::math::hypot(x[5], x[6]),
    }
}

/// The peaks over [0, T] on `p`.
fn peaks(s: &Scenario, i: &Ins, p: &Profile) -> Horizontal {
    Dynamics::new(s, i).horizontal_peaks_on(s, p)
}

/// The states at t = 0 and every sub-step of at most T/n along `p`, from
/// the initial errors (the same times for every scenario on `p`).
fn path(s: &Scenario, i: &Ins, p: &Profile, n: usize) -> Vec<State> {
    let d = Dynamics::new(s, i);
    let x0 = d.initial_on(s, p);
    walk::path(&d, &full(s), p, &x0, s.duration, s.duration / n as f64).1
}

/// The errors at T on `p`.
fn at_t(s: &Scenario, i: &Ins, p: &Profile) -> State {
    Dynamics::new(s, i).at_t_on(&full(s), p, None)
}

/// All the sizing answers on the INS model for a validated scenario,
/// INS settings and requirement, for continuous rotation at the
/// scenario's ω.
pub fn size(s: &Scenario, i: &Ins, req: &Requirement) -> InsSizing {
    // Never cancelled, and continuous rotation is always sized.
    size_with(s, i, req, None, &mut |_, _| Control::Continue).expect("never cancelled")
}

/// [`size`] for `scheme` (continuous rotation at the scenario's ω when
/// `None`), telling `progress` the parts found of its ten (the peaks and
/// errors, then each answer: a search over the mission) and ending with
/// `Error::Cancelled` when it says stop. Refuses a scheme with more than
/// [`MAX_SIZED_SEGMENTS`] moves and dwells over T.
pub fn size_with(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    scheme: Option<&Scheme>,
    progress: OnProgress,
) -> Result<InsSizing, Error> {
    size_noisy(s, i, req, scheme, None, Rates::Scanned, progress)
}

/// Each call one step of `steps` told to `progress`, and
/// `Error::Cancelled` once it says stop.
fn stepper<'a>(progress: OnProgress<'a>, steps: f64) -> impl FnMut() -> Result<(), Error> + 'a {
    let mut done = 0.0;
    move || {
        let go = progress(done, steps);
        done += 1.0;
        if go == Control::Cancel {
            Err(Error::Cancelled)
        } else {
            Ok(())
        }
    }
}

/// [`size_with`], and with `noisy` the answers judged on the
/// requirement's statistic as well (`statistic`; five parts more, and the
/// rates its band judges unless `rates` leaves them apart).
pub fn size_noisy(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    scheme: Option<&Scheme>,
    noisy: Option<&Noisy>,
    rates: Rates,
    progress: OnProgress,
) -> Result<InsSizing, Error> {
    let sized = Sized::new(s, scheme)?;
    // With noise, the statistic's answers and its band's judged rates.
    let steps = match (noisy, rates) {
        (None, _) => 10.0,
        (Some(_), Rates::Apart) => 15.0,
        (Some(_), Rates::Scanned) => 15.0 + statistic::STAT_SCAN_JUDGED,
    };
    let mut step = stepper(progress, steps);
    let signs = req.signs.unwrap_or(Signs::Worst);
    let judge = Judge::new(s, i, signs);
    let (fixed, rotating) = (Profile::turning(0.0), sized.profile());
    let InsPeaks {
        errors,
        peaks,
        meets,
        ..
    } = judged(&judge, req, &fixed, rotating, &mut step)?;
    let outside = outside_on(s, i, rotating);
    let mut answer = |p: &Profile, kind: Kind| {
        step()?;
        Ok::<_, Error>(match signs {
            Signs::AsEntered => bias_answer(s, i, req, p, kind),
            Signs::Worst => worst_bias_answer(s, i, req, p, kind),
        })
    };
    let bias = Pair {
        fixed: answer(&fixed, Kind::Accelerometer)?,
        rotating: answer(rotating, Kind::Accelerometer)?,
    };
    let gyro_bias = Pair {
        fixed: answer(&fixed, Kind::Gyro)?,
        rotating: answer(rotating, Kind::Gyro)?,
    };
    step()?;
    let rate = rate_answer(s, i, req, &sized, &judge);
    let figs = judge.figures();
    let steps = match signs {
        Signs::AsEntered => 4e6,
        Signs::Worst => WORST_WALK,
    };
    step()?;
    let fixed_time = walk_time(&figs, req, &fixed, steps);
    step()?;
    let duration = Pair {
        fixed: fixed_time,
        rotating: walk_time(&figs, req, rotating, steps),
    };
    step()?;
    let mut warnings = ins::predict(s, i).warnings;
    if let Some(r) = &rate {
        if r.max_rate < req.max_rate {
            warnings.push(format!(
                "the rate band is scanned up to {} rad/s, not the {} rad/s asked: faster, the scheme makes more than {MAX_SIZED_SEGMENTS} moves and dwells over the mission",
                crate::error::shown(r.max_rate),
                crate::error::shown(req.max_rate)
            ));
        }
    }
    let mut out = InsSizing {
        assumptions: Assumptions::of(i, &sized, rate.as_ref(), signs),
        warnings,
        model: "ins",
        requirement: *req,
        criterion: CRITERION,
        errors,
        meets,
        peaks,
        bias,
        gyro_bias,
        outside,
        rate,
        duration,
        statistic: None,
    };
    if let Some(n) = noisy {
        out.statistic = Some(statistic::statistic_answer(
            s, i, req, &sized, n, &out, rates, &mut step,
        )?);
        out.assumptions.noise = if n.constants.is_empty() {
            "the noise figures beside the requirement, in its statistic's answers (`statistic`); the answers above take the fixed errors alone"
        } else {
            "the noise figures and the random constants beside the requirement, in its statistic's answers (`statistic`); the answers above take the signed figures alone"
        };
    }
    Ok(out)
}

/// The exact-path samples the rate band's scan takes when the figures are
/// taken as entered (each scanned rate's peaks over [0, T] on their grid,
/// at most `MAX_SAMPLES` each), the part of [`size_with`] whose work
/// grows with the rates scanned; 0 where no rate is scanned or the
/// worst case's sampled peaks judge it. A caller times the answers by it
/// before they start (`rotmod size` prints the estimate).
pub fn scan_samples(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    scheme: Option<&Scheme>,
) -> Result<f64, Error> {
    if req.signs.unwrap_or(Signs::Worst) == Signs::Worst {
        return Ok(0.0);
    }
    let sized = Sized::new(s, scheme)?;
    let Some(cap) = sized.rate_cap(s, req.max_rate) else {
        return Ok(0.0);
    };
    let d = Dynamics::new(s, i);
    Ok(crate::sizing::linear::Scan::FINE
        .rates(cap)
        .into_iter()
        .filter_map(|w| sized.at_rate(w))
        .map(|p| s.duration / walk::peak_grid(&d, &p, s.duration).0)
        .sum())
}

/// The part of [`InsSizing`] a comparison of sensors shows: the errors
/// at T, their peaks over [0, T] and whether each platform meets the
/// budget, judged as the answers judge them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InsPeaks {
    pub model: &'static str,
    pub errors: Pair<Horizontal>,
    pub peaks: Pair<Horizontal>,
    pub meets: Pair<bool>,
    /// Where a platform's attitude error leaves the small-angle model.
    pub outside: InsOutside,
}

/// [`InsPeaks`] for `scheme` (continuous rotation at the scenario's ω when
/// `None`): the first answers of [`size_with`] alone.
pub fn peaks_of(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    scheme: Option<&Scheme>,
) -> Result<InsPeaks, Error> {
    let sized = Sized::new(s, scheme)?;
    let judge = Judge::new(s, i, req.signs.unwrap_or(Signs::Worst));
    Ok(InsPeaks {
        outside: outside_on(s, i, sized.profile()),
        ..judged(
            &judge,
            req,
            &Profile::turning(0.0),
            sized.profile(),
            &mut || Ok(()),
        )?
    })
}

/// Where each platform's attitude error over [0, T] leaves the
/// small-angle model with the figures as entered, the fixed platform and
/// `rotating`: their peaks found as the prediction's. With the signs free
/// a worse choice may leave it sooner; as entered, it already has.
pub fn outside_on(s: &Scenario, i: &Ins, rotating: &Profile) -> InsOutside {
    let full = Scenario {
        model: crate::scenario::Model::Complete,
        ..s.clone()
    };
    let d = Dynamics::new(s, i);
    let on = |p: &Profile| {
        let x0 = d.initial_on(&full, p);
        let top = walk::peaks_of(&d, &full, p, &x0, s.duration, &[0, 1, 2]);
        Outside::of(top[0].max(top[1]).max(top[2]))
    };
    InsOutside {
        fixed: on(&Profile::turning(0.0)),
        rotating: on(rotating),
    }
}

/// The peaks over [0, T] and the errors at T on both platforms as `judge`
/// takes them, and whether each meets `req`; `step` before each part
/// (the progress of [`size_with`], which may stop it).
fn judged(
    judge: &Judge,
    req: &Requirement,
    fixed: &Profile,
    rotating: &Profile,
    step: &mut dyn FnMut() -> Result<(), Error>,
) -> Result<InsPeaks, Error> {
    step()?;
    let peaks_fixed = judge.peaks(fixed);
    step()?;
    let peaks = Pair {
        fixed: peaks_fixed,
        rotating: judge.peaks(rotating),
    };
    step()?;
    Ok(InsPeaks {
        model: "ins",
        errors: Pair {
            fixed: judge.at_t(fixed),
            rotating: judge.at_t(rotating),
        },
        meets: Pair {
            fixed: req.ratio_of(&peaks.fixed).0 <= 1.0,
            rotating: req.ratio_of(&peaks.rotating).0 <= 1.0,
        },
        peaks,
        outside: InsOutside::default(),
    })
}

/// One scheme against the budget (`rotmod size --schemes`, the page's
/// scheme table): whether it meets it over [0, T] as the answers judge,
/// its peaks, its longest mission and, for a scheme with a rate, the band
/// of its rates that meet it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SchemeVerdict {
    /// The scheme in words.
    pub scheme: String,
    pub meets: bool,
    pub peaks: Horizontal,
    pub duration: TimeAnswer,
    /// `None` for a scheme without a rate of its own.
    pub rate: Option<InsRateAnswer>,
}

/// [`SchemeVerdict`] of `scheme`, on the requirement's signs.
pub fn verdict(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    scheme: &Scheme,
) -> Result<SchemeVerdict, Error> {
    let sized = Sized::new(s, Some(scheme))?;
    let signs = req.signs.unwrap_or(Signs::Worst);
    let judge = Judge::new(s, i, signs);
    let peaks = judge.peaks(sized.profile());
    let steps = match signs {
        Signs::AsEntered => 4e6,
        Signs::Worst => WORST_WALK,
    };
    Ok(SchemeVerdict {
        scheme: sized.scheme.describe(),
        meets: req.ratio_of(&peaks).0 <= 1.0,
        peaks,
        duration: walk_time(&judge.figures(), req, sized.profile(), steps),
        rate: rate_answer(s, i, req, &sized, &judge),
    })
}

/// A preset scheme's [`SchemeVerdict`], with its id and label.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PresetVerdict {
    pub id: &'static str,
    pub label: &'static str,
    #[serde(flatten)]
    pub verdict: SchemeVerdict,
}

/// [`verdict`] for every preset scheme at the scenario's ω (a preset
/// the mission has too many moves for is left out), telling `progress`
/// the schemes done.
pub fn verdicts(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    progress: OnProgress,
) -> Result<Vec<PresetVerdict>, Error> {
    let presets = crate::scheme::presets(s.omega);
    let mut out = Vec::with_capacity(presets.len());
    for (k, p) in presets.iter().enumerate() {
        if progress(k as f64, presets.len() as f64) == Control::Cancel {
            return Err(Error::Cancelled);
        }
        if let Ok(verdict) = verdict(s, i, req, &p.scheme) {
            out.push(PresetVerdict {
                id: p.id,
                label: p.label,
                verdict,
            });
        }
    }
    Ok(out)
}

/// The most moves and dwells a sized scheme may make over T: every
/// answer walks the mission some hundred times.
pub const MAX_SIZED_SEGMENTS: f64 = 20_000.0;

/// The most moves and dwells the longest-mission search walks.
const MAX_TIME_SEGMENTS: u64 = 200_000;

/// Times over [0, T] at which the worst case over signs is judged.
const WORST_SAMPLES: usize = 2000;

/// The most steps of the worst-case walk for the longest mission.
const WORST_WALK: f64 = 1e5;
