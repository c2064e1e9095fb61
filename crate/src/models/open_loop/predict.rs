//! A whole prediction at T from the closed forms: rotating beside fixed, the
//! paper's printed values, the breakdown by source, the period mean, the
//! residual equivalent bias, the peaks over [0, T] and curves for plotting.
//!
//! With the rotation period P = 2π/|ω|, δA(t) = r + (zero-mean terms at ω, 2ω),
//! so `V(t) = r·t + periodic` and `S(t) = r·t²/2 + d·t + periodic`:
//! - residual equivalent bias `r = V(P)/P` (m/s²), the mean of δA over a period:
//!   what the rotation leaves unmodulated (`closed_form::period_mean`, the
//!   same per-source formulas with the period-mean kernel);
//! - period-mean velocity `V̄ = S(P)/P` (m/s), the mean of V over the first
//!   period, and the position drift rate `d = V̄ − r·P/2`.
//!
//! Both come from the closed forms' own per-source formulas (docs/open-loop.md §9).
//! Units: SI.

use nalgebra::Vector3;
use serde::Serialize;

use super::closed_form::{self, BySource, Source};
use super::paper::{self, Corrections};
use super::rounding;
use crate::error::Error;
use crate::nav::{horizontal, Nav, Quantity, Series};
use crate::scenario::Scenario;
use crate::search::{refine_max, window_times};

/// Fixed ÷ rotating: at T for the horizontal (x–z) norm, and on the peak
/// over [0, T] for the largest horizontal component (the fixed platform's
/// peaks are its values at T). `None` where the rotating error is zero to
/// rounding (`rounding`): a ratio to a zero is no result.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Improvement {
    pub velocity: Option<f64>,
    pub position: Option<f64>,
    pub peak_velocity: Option<f64>,
    pub peak_position: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PaperValues {
    /// Eqs. (18)–(24) as printed; `None` for ω = 0, where they divide by zero.
    pub rotating: Option<Nav>,
    /// Eqs. (7)–(8), read with A.
    pub fixed: Nav,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Breakdown {
    pub rotating: BySource,
    pub fixed: BySource,
}

/// Everything `rotmod predict` reports; the JSON keys are these field names.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Prediction {
    /// V(T), S(T) on the turning platform, under the scenario's model.
    pub rotating: Nav,
    /// The same with ω = 0.
    pub fixed: Nav,
    pub paper: PaperValues,
    pub by_source: Breakdown,
    /// 2π/|ω| (s); `None` when ω = 0.
    pub period: Option<f64>,
    /// Mean of V over the first rotation period (m/s); `None` when ω = 0.
    pub mean_velocity: Option<Vector3<f64>>,
    /// Mean of δA over one rotation period (m/s²); all of δA when ω = 0.
    pub residual_bias: Vector3<f64>,
    /// max |V(t)|, max |S(t)| per axis over [0, T], rotating.
    pub max_abs: Nav,
    pub improvement: Improvement,
    /// Which source dominates the rotating horizontal position error at T;
    /// `None` when every source leaves zero.
    pub shares: Option<Shares>,
    /// The entries that are not 0 but zero to rounding (`rounding`), by
    /// their CSV keys (`rotating.velocity.x`,
    /// `by_source.rotating.bias.position.z`); their numbers stay as computed.
    pub zero_to_rounding: Vec<String>,
    /// Whether T is a whole number of turns: where the modulated terms
    /// cancel, and the rotating errors they leave are zero.
    pub whole_turns: bool,
}

/// Each source's own horizontal position error at T (rotating) as a share
/// of the four added up, and the largest: what the page's breakdown shows.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Shares {
    pub bias: f64,
    pub scale_factor: f64,
    pub misalignment: f64,
    pub angle_error: f64,
    pub dominant: Source,
}

impl Shares {
    pub fn of(b: &BySource) -> Option<Shares> {
        let q = Quantity::Position;
        let norm = |src| horizontal(q.of(b.get(src)));
        let sum: f64 = Source::ALL.into_iter().map(norm).sum();
        (sum > 0.0).then(|| Shares {
            bias: norm(Source::Bias) / sum,
            scale_factor: norm(Source::ScaleFactor) / sum,
            misalignment: norm(Source::Misalignment) / sum,
            angle_error: norm(Source::AngleError) / sum,
            dominant: b.dominant(q).0,
        })
    }
}

/// fixed ÷ rotating, unless the rotating error is zero to rounding against `scale`.
fn ratio(fixed: f64, rotating: f64, scale: f64) -> Option<f64> {
    let r = fixed / rotating;
    (!rounding::is_zero(rotating, scale) && r.is_finite()).then_some(r)
}

/// The CSV keys of the totals and the breakdown that are not 0 but zero
/// to rounding (an exact 0 needs no word).
fn zero_keys(s: &Scenario, rot: &BySource, fix: &BySource) -> Vec<String> {
    let t = s.duration;
    let mut out = Vec::new();
    let mut check = |key: &str, n: &Nav, scale: rounding::Scale| {
        for (q, v, sc) in [
            ("velocity", &n.velocity, scale.velocity),
            ("position", &n.position, scale.position),
        ] {
            for (i, axis) in ["x", "y", "z"].iter().enumerate() {
                let x = v[i];
                if x != 0.0 && rounding::is_zero(x, sc[i]) {
                    out.push(format!("{key}.{q}.{axis}"));
                }
            }
        }
    };
    for (mode, b) in [("rotating", rot), ("fixed", fix)] {
        check(mode, &b.total(), rounding::Scale::of(s, None, t));
        for src in Source::ALL {
            let name = serde_json::to_value(src).expect("a source name");
            let name = name.as_str().expect("a source name");
            check(
                &format!("by_source.{mode}.{name}"),
                b.get(src),
                rounding::Scale::of(s, Some(src), t),
            );
        }
    }
    out
}

/// The full prediction for a validated scenario (the open-loop model).
pub fn predict(s: &Scenario) -> Prediction {
    let t = s.duration;
    let rot = closed_form::by_source(s, t);
    let fix = closed_form::by_source_with(s, 0.0, t);
    let (rotating, fixed) = (rot.total(), fix.total());
    let modulation = Modulation::of(s);
    let peaks = max_abs(s, &modulation);
    let (scale_v, scale_s) = rounding::Scale::of(s, None, t).horizontal();
    // The largest horizontal component's magnitude.
    let largest = |v: &Vector3<f64>| v.x.abs().max(v.z.abs());
    Prediction {
        rotating,
        fixed,
        paper: PaperValues {
            rotating: paper::rotating(s, Corrections::PRINTED),
            fixed: paper::fixed(s),
        },
        by_source: Breakdown {
            rotating: rot,
            fixed: fix,
        },
        period: modulation.period,
        mean_velocity: modulation.period.map(|_| modulation.mean_velocity),
        residual_bias: modulation.residual,
        max_abs: peaks,
        improvement: Improvement {
            velocity: ratio(
                horizontal(&fixed.velocity),
                horizontal(&rotating.velocity),
                scale_v,
            ),
            position: ratio(
                horizontal(&fixed.position),
                horizontal(&rotating.position),
                scale_s,
            ),
            peak_velocity: ratio(largest(&fixed.velocity), largest(&peaks.velocity), scale_v),
            peak_position: ratio(largest(&fixed.position), largest(&peaks.position), scale_s),
        },
        shares: Shares::of(&rot),
        zero_to_rounding: zero_keys(s, &rot, &fix),
        whole_turns: rounding::whole_turns(s.omega, t),
    }
}

/// The secular parts of V and S (module doc).
pub(crate) struct Modulation {
    pub period: Option<f64>,
    pub residual: Vector3<f64>,
    pub mean_velocity: Vector3<f64>,
    pub drift: Vector3<f64>,
}

impl Modulation {
    pub fn of(s: &Scenario) -> Modulation {
        if s.omega == 0.0 {
            let v = closed_form::at(s, s.duration).velocity / s.duration;
            return Modulation {
                period: None,
                residual: v,
                mean_velocity: Vector3::zeros(),
                drift: Vector3::zeros(),
            };
        }
        let p = std::f64::consts::TAU / s.omega.abs();
        let residual = closed_form::period_mean(s);
        let mean_velocity = closed_form::at(s, p).position / p;
        Modulation {
            period: Some(p),
            residual,
            mean_velocity,
            drift: mean_velocity - residual * (0.5 * p),
        }
    }
}

/// One of the six series whose peak is wanted: V or S on an axis.
#[derive(Clone, Copy)]
struct Component {
    position: bool,
    axis: usize,
}

impl Component {
    fn of(&self, n: &Nav) -> f64 {
        if self.position {
            n.position[self.axis]
        } else {
            n.velocity[self.axis]
        }
    }
}

/// Windows that must hold the extremes of g + periodic on [a, b] when g is
/// monotone there: a period at each end (f(t + P) − f(t) has one sign).
fn end_windows(a: f64, b: f64, period: Option<f64>, out: &mut Vec<(f64, f64)>) {
    match period {
        Some(p) if p < b - a => {
            out.push((a, a + p));
            out.push((b - p, b));
        }
        _ => out.push((a, b)),
    }
}

/// max |V|, |S| per axis over [0, T]. Each component's windows come from
/// its secular part: r·t for V (monotone), r·t²/2 + d·t for S (monotone on
/// each side of its vertex). Windows shared by components are sampled once.
fn max_abs(s: &Scenario, m: &Modulation) -> Nav {
    let t_end = s.duration;
    let mut wanted: Vec<((f64, f64), Component)> = Vec::new();
    for axis in 0..3 {
        let mut add = |position: bool, w: &[(f64, f64)]| {
            wanted.extend(w.iter().map(|&win| (win, Component { position, axis })));
        };
        let mut w = Vec::new();
        end_windows(0.0, t_end, m.period, &mut w);
        add(false, &w);
        w.clear();
        let (r, d) = (m.residual[axis], m.drift[axis]);
        let vertex = -d / r;
        if m.period.is_some() && r != 0.0 && vertex > 0.0 && vertex < t_end {
            end_windows(0.0, vertex, m.period, &mut w);
            end_windows(vertex, t_end, m.period, &mut w);
        } else {
            end_windows(0.0, t_end, m.period, &mut w);
        }
        add(true, &w);
    }
    let mut windows: Vec<(f64, f64)> = wanted.iter().map(|w| w.0).collect();
    windows.sort_by(|a, b| a.partial_cmp(b).expect("finite window bounds"));
    windows.dedup();

    let mut out = Nav::default();
    let at = |t: f64| closed_form::at(s, t);
    for &(lo, hi) in &windows {
        let ts = window_times(lo, hi);
        let navs: Vec<Nav> = ts.iter().map(|&t| at(t)).collect();
        for (_, c) in wanted.iter().filter(|(w, _)| *w == (lo, hi)) {
            let ys: Vec<f64> = navs.iter().map(|n| c.of(n).abs()).collect();
            let (_, best) = refine_max(&|t| c.of(&at(t)).abs(), &ts, &ys);
            let slot = if c.position {
                &mut out.position[c.axis]
            } else {
                &mut out.velocity[c.axis]
            };
            *slot = slot.max(best);
        }
    }
    out
}

/// The most points `curves` will compute (13 arrays of f64: ~100 MB at the cap).
pub const MAX_CURVE_POINTS: usize = crate::limits::CURVE_POINTS.max as usize;

/// Curves at `n` evenly spaced times in [0, T], rotating and fixed.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Curves {
    pub t: Vec<f64>,
    pub rotating: Series,
    pub fixed: Series,
}

/// A point count as a caller may send it (a JS number): a whole number in
/// 2..=MAX_CURVE_POINTS, or an error naming `points`.
pub fn points(n: f64) -> Result<usize, Error> {
    if !(n.is_finite() && n.fract() == 0.0) {
        return Err(Error::field("points", format!("{n} is not a whole number")));
    }
    if !crate::limits::CURVE_POINTS.allows(n) {
        return Err(Error::field(
            "points",
            format!(
                "{n} is out of range; allowed: {}",
                crate::limits::CURVE_POINTS.allowed()
            ),
        ));
    }
    Ok(n as usize)
}

/// O(n) evaluation of the closed forms on a grid; `n` is checked by
/// [`points`] before anything is allocated.
pub fn curves(s: &Scenario, n: usize) -> Result<Curves, Error> {
    let n = points(n as f64)?;
    let new_series = || Series::with_capacity(n);
    let mut c = Curves {
        t: Vec::with_capacity(n),
        rotating: new_series(),
        fixed: new_series(),
    };
    let step = s.duration / (n - 1) as f64;
    for i in 0..n {
        let t = if i == n - 1 {
            s.duration
        } else {
            step * i as f64
        };
        c.t.push(t);
        let rot = closed_form::by_source_with(s, s.omega, t).total();
        let fix = closed_form::by_source_with(s, 0.0, t).total();
        c.rotating.push(&rot);
        c.fixed.push(&fix);
    }
    Ok(c)
}

/// V(t), S(t) at time t (s) on the turning platform, for 0 ≤ t ≤ T.
pub fn at(s: &Scenario, t: f64) -> Result<Nav, Error> {
    Ok(closed_form::at(s, s.check_time(t)?))
}

/// Points enough to resolve the oscillation in an export: 40 a turn,
/// 2001 at least, 200 001 at most.
pub fn export_points(s: &Scenario) -> usize {
    let turns = s.omega.abs() * s.duration / std::f64::consts::TAU;
    ((40.0 * turns).ceil() as usize + 1).clamp(2001, 200_001)
}
