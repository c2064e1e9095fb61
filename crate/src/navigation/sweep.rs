//! Horizontal errors over grids of rotation rates and mission times, the
//! grid axes (`a:b:n[:log|:lin]`) and the CSV of `rotmod sweep`. Rates in
//! rad/s (the scenario's sense), times in s, errors in m/s and m.

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::models::open_loop::closed_form::{self, BySource};
use crate::nav::{horizontal, Horizontal, Nav};
use crate::scenario::Scenario;
use crate::sim::{parallel, Control, OnProgress};

/// A grid axis `a:b:n`, spaced logarithmically (`a:b:n:log`, the default
/// for rates when a > 0) or linearly (`:lin`).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepAxis {
    pub values: Vec<f64>,
    pub log: bool,
}

/// The most points one sweep axis may have, and the most grid cells.
pub const MAX_AXIS: usize = 2000;
pub const MAX_CELLS: usize = 1_000_000;

/// The largest rate (rad/s) and mission time (s) a sweep axis may reach.
pub const MAX_SWEEP_RATE: f64 = 1e4;
/// The smallest rate above 0 a sweep axis may hold (rad/s), the scenario's.
pub const MIN_SWEEP_RATE: f64 = 1e-100;
pub const MAX_SWEEP_DURATION: f64 = 1e8;

impl SweepAxis {
    /// A rotation-rate axis (log by default, up to `MAX_SWEEP_RATE`).
    /// Its rates are 0 or at least the scenario's smallest |ω| (1e-100
    /// rad/s), below which the closed forms' b/ω² overflow.
    pub fn omega(name: &str, text: &str) -> Result<SweepAxis, Error> {
        let axis = SweepAxis::parse(name, text, true, MAX_SWEEP_RATE)?;
        match axis.values.iter().find(|w| **w != 0.0 && **w < MIN_SWEEP_RATE) {
            Some(w) => Err(Error::field(
                name,
                format!(
                    "a rate of {} rad/s is out of range; allowed: 0, or {MIN_SWEEP_RATE:e} ≤ rate ≤ {MAX_SWEEP_RATE:e} rad/s",
                    crate::error::shown(*w)
                ),
            )),
            None => Ok(axis),
        }
    }

    /// A mission-time axis (linear by default, up to `MAX_SWEEP_DURATION`).
    pub fn duration(name: &str, text: &str) -> Result<SweepAxis, Error> {
        SweepAxis::parse(name, text, false, MAX_SWEEP_DURATION)
    }

    /// Parses `a:b:n[:log|:lin]`; `name` (the flag) goes in the error.
    pub fn parse(name: &str, text: &str, default_log: bool, max: f64) -> Result<SweepAxis, Error> {
        let bad = |why: String| {
            Error::field(
                name,
                format!("\"{}\": {why}", crate::error::printable(text, 60)),
            )
        };
        let parts: Vec<&str> = text.split(':').collect();
        if !(3..=4).contains(&parts.len()) {
            return Err(bad("expected a:b:n or a:b:n:log or a:b:n:lin".into()));
        }
        let num = |s: &str, what: &str| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| bad(format!("{what} {s:?} is not a number")))
        };
        let (a, b) = (num(parts[0], "start")?, num(parts[1], "end")?);
        let n: usize = parts[2]
            .trim()
            .parse()
            .map_err(|_| bad(format!("count {:?} is not a whole number", parts[2])))?;
        let log = match parts.get(3).map(|s| s.trim()) {
            None => default_log && a > 0.0,
            Some("log") => true,
            Some("lin") => false,
            Some(other) => return Err(bad(format!("spacing {other:?}: allowed log or lin"))),
        };
        SweepAxis::new(name, a, b, n, log, max)
    }

    /// n values from a to b inclusive; checks 0 ≤ a < b ≤ max (0 < a for
    /// log), 2 ≤ n ≤ MAX_AXIS; or a single value `a:a:1`.
    pub fn new(
        name: &str,
        a: f64,
        b: f64,
        n: usize,
        log: bool,
        max: f64,
    ) -> Result<SweepAxis, Error> {
        let lo = if log { f64::MIN_POSITIVE } else { 0.0 };
        let single = n == 1 && a == b;
        if !(a >= lo && (a < b || single) && b <= max) {
            let low = if log { "0 <" } else { "0 ≤" };
            return Err(Error::field(
                name,
                format!(
                    "{}:{} is out of range; allowed: {low} start < end ≤ {max:e} (or start:start:1)",
                    crate::error::shown(a),
                    crate::error::shown(b)
                ),
            ));
        }
        if !(single || (2..=MAX_AXIS).contains(&n)) {
            return Err(Error::field(
                name,
                format!(
                    "{n} points is out of range; allowed: 2 ≤ n ≤ {MAX_AXIS} (1 when start = end)"
                ),
            ));
        }
        if single {
            return Ok(SweepAxis {
                values: vec![a],
                log,
            });
        }
        let values = (0..n)
            .map(|i| {
                let f = i as f64 / (n - 1) as f64;
                if i == n - 1 {
                    b
                } else if log {
                    a * crate::math::powf(b / a, f)
                } else {
                    a + (b - a) * f
                }
            })
            .collect();
        Ok(SweepAxis { values, log })
    }
}

/// Horizontal errors over a grid of rates and mission times.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    /// Rates (rad/s, the scenario's sense).
    pub omega: Vec<f64>,
    /// Mission times (s).
    pub duration: Vec<f64>,
    /// ‖V_h‖ at each (duration i, rate j), row-major by duration (m/s).
    pub velocity: Vec<Vec<f64>>,
    /// ‖S_h‖ likewise (m).
    pub position: Vec<Vec<f64>>,
    /// The fixed platform's errors per duration.
    pub fixed: Vec<Horizontal>,
}

/// The sweep's rates in the scenario's sense, its cell count checked.
fn rates(s: &Scenario, omega: &SweepAxis, duration: &SweepAxis) -> Result<Vec<f64>, Error> {
    let cells = omega.values.len() * duration.values.len();
    if cells > MAX_CELLS {
        return Err(Error::field(
            "sweep",
            format!("{cells} cells is out of range; allowed: ≤ {MAX_CELLS} (rates × durations)"),
        ));
    }
    let sense = if s.omega < 0.0 { -1.0 } else { 1.0 };
    Ok(omega.values.iter().map(|w| sense * w).collect())
}

/// The sweep; the cell count is checked by the caller through `SweepAxis`'s
/// limits (≤ MAX_AXIS² cells would be 4e6: `sweep` refuses above MAX_CELLS).
pub fn sweep(s: &Scenario, omega: &SweepAxis, duration: &SweepAxis) -> Result<Sweep, Error> {
    let omegas = rates(s, omega, duration)?;
    let mut velocity = Vec::with_capacity(duration.values.len());
    let mut position = Vec::with_capacity(duration.values.len());
    let mut fixed = Vec::with_capacity(duration.values.len());
    for &t in &duration.values {
        let (mut v, mut p) = (
            Vec::with_capacity(omegas.len()),
            Vec::with_capacity(omegas.len()),
        );
        for &w in &omegas {
            let h = Horizontal::of(&closed_form::by_source_with(s, w, t).total());
            v.push(h.velocity);
            p.push(h.position);
        }
        velocity.push(v);
        position.push(p);
        fixed.push(Horizontal::of(
            &closed_form::by_source_with(s, 0.0, t).total(),
        ));
    }
    Ok(Sweep {
        omega: omegas,
        duration: duration.values.clone(),
        velocity,
        position,
        fixed,
    })
}

/// The same on the INS model: ‖(δv_N, δv_E)‖ and ‖(δr_N, δr_E)‖ at each
/// (T, ω), exact. Along a linear time axis one propagator of the axis's
/// step carries each rate's state from one time to the next (the states at
/// a + k·Δ, the axis's values to rounding); a log axis propagates each
/// cell from the start.
pub fn sweep_ins(
    s: &Scenario,
    ins: &crate::models::ins::Ins,
    omega: &SweepAxis,
    duration: &SweepAxis,
) -> Result<Sweep, Error> {
    sweep_ins_on(s, ins, omega, duration, 1, &mut |_, _| Control::Continue)
}

/// [`sweep_ins`] with its rates' columns shared over up to `threads`
/// threads (the same numbers whatever the count), `progress` told the
/// columns done of all; a cancel ends it with `Error::Cancelled`.
pub fn sweep_ins_on(
    s: &Scenario,
    ins: &crate::models::ins::Ins,
    omega: &SweepAxis,
    duration: &SweepAxis,
    threads: usize,
    progress: OnProgress,
) -> Result<Sweep, Error> {
    let omegas = rates(s, omega, duration)?;
    let times = &duration.values;
    // The rates' columns, then the fixed platform's.
    let all: Vec<f64> = omegas.iter().copied().chain([0.0]).collect();
    let mut columns = parallel::map(&all, threads, progress, |&w, p| {
        if p(0.0, 1.0) == Control::Cancel {
            return Err(Error::Cancelled);
        }
        let column = crate::models::ins::horizontal_at(s, ins, w, times, !duration.log);
        p(1.0, 1.0);
        Ok(column)
    })?;
    let fixed = columns.pop().unwrap_or_default();
    let pick = |f: fn(&Horizontal) -> f64| -> Vec<Vec<f64>> {
        (0..times.len())
            .map(|i| columns.iter().map(|c| f(&c[i])).collect())
            .collect()
    };
    Ok(Sweep {
        velocity: pick(|h| h.velocity),
        position: pick(|h| h.position),
        omega: omegas,
        duration: times.clone(),
        fixed,
    })
}

/// One quantity's horizontal error at T per rate: the total and each source.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct SourceLines {
    pub total: Vec<f64>,
    pub bias: Vec<f64>,
    pub scale_factor: Vec<f64>,
    pub misalignment: Vec<f64>,
    pub angle_error: Vec<f64>,
}

impl SourceLines {
    fn push(&mut self, b: &BySource, pick: impl Fn(&Nav) -> f64) {
        self.total.push(pick(&b.total()));
        self.bias.push(pick(&b.bias));
        self.scale_factor.push(pick(&b.scale_factor));
        self.misalignment.push(pick(&b.misalignment));
        self.angle_error.push(pick(&b.angle_error));
    }
}

/// The horizontal errors at the scenario's T against the rate, split by
/// source: where the modulated bias (falling as 1/ω) gives way to what
/// rotation leaves of scale factor, non-orthogonality and the angle error.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SourceSweep {
    pub omega: Vec<f64>,
    pub velocity: SourceLines,
    pub position: SourceLines,
}

pub fn sources_over_rate(s: &Scenario, omega: &SweepAxis) -> SourceSweep {
    let sense = if s.omega < 0.0 { -1.0 } else { 1.0 };
    let mut out = SourceSweep {
        omega: omega.values.iter().map(|w| sense * w).collect(),
        velocity: SourceLines::default(),
        position: SourceLines::default(),
    };
    for &w in &out.omega {
        let b = closed_form::by_source_with(s, w, s.duration);
        out.velocity.push(&b, |n| horizontal(&n.velocity));
        out.position.push(&b, |n| horizontal(&n.position));
    }
    out
}

/// `sweep` of `s` as CSV: the header block, then one row per cell, each
/// column's unit in its name.
pub fn csv(sw: &Sweep, s: &Scenario) -> String {
    csv_of(sw, "sweep, the horizontal errors at T over (ω, T)", s)
}

/// `sweep_ins` of `s` with `ins` as CSV (the header's input holds both).
pub fn csv_ins(sw: &Sweep, s: &Scenario, ins: &crate::models::ins::Ins) -> String {
    #[derive(Serialize)]
    struct Input<'a> {
        #[serde(flatten)]
        scenario: &'a Scenario,
        ins: &'a crate::models::ins::Ins,
    }
    csv_of(
        sw,
        "sweep, the INS model's horizontal errors at T over (ω, T)",
        &Input { scenario: s, ins },
    )
}

fn csv_of(sw: &Sweep, what: &str, input: &impl Serialize) -> String {
    let mut out = crate::export::header(what, input);
    out.push_str(
        "omega (rad/s),duration (s),velocity (m/s),position (m),fixed velocity (m/s),fixed position (m)\n",
    );
    for (i, t) in sw.duration.iter().enumerate() {
        for (j, w) in sw.omega.iter().enumerate() {
            out.push_str(&format!(
                "{w},{t},{},{},{},{}\n",
                crate::export::cell(sw.velocity[i][j]),
                crate::export::cell(sw.position[i][j]),
                crate::export::cell(sw.fixed[i].velocity),
                crate::export::cell(sw.fixed[i].position)
            ));
        }
    }
    out
}
