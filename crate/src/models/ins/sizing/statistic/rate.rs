//! The band of the sized scheme's rates under a statistic (module
//! `statistic`): the rates in (0, cap] at which the statistic stays
//! within the budget at every output time, fixed errors and noise
//! together, and beside it the rates at which the noise alone does. Each
//! rate propagates its own noise covariance, tens of times the cost of a
//! fixed-error judgement, so the scan is the shared one ([`band`]) at
//! [`STAT_SCAN`] (four rates a decade, the ends bisected to 2 %), and a
//! rate is judged by bounds first: the statistic is at least the noise's
//! alone (Anderson's inequality: a shift lowers a centred Gaussian's
//! measure of a disc), so a rate whose noise alone breaks the budget
//! fails without its fixed errors. What breaks the budget just outside
//! an end is said: the noise (its largest term named), the fixed errors,
//! or the two together. Units: SI.

use std::cell::RefCell;

use serde::Serialize;

use super::super::*;
use super::field::{platform, vertices};
use super::Noisy;
use crate::sizing::linear::{band, End, Scan};

/// How the statistic's band is searched.
pub const STAT_SCAN: Scan = Scan {
    per_decade: 4,
    decades: 4,
    tolerance: 0.02,
    refine: 0,
};

/// The most rates the band judges: the scan's and two bisections to its
/// tolerance between neighbouring rates, and what breaks outside them.
pub const STAT_SCAN_JUDGED: f64 = 29.0;

/// Why the budget breaks at a rate.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Breaks {
    /// The noise alone breaks it; its largest term, in words.
    Noise { largest: Option<String> },
    /// The fixed errors alone break it.
    FixedErrors,
    /// Neither alone does; the two together do.
    Together,
}

/// The rate with the least statistic of the noise alone, and that value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LeastFloor {
    pub omega: f64,
    /// The noise alone's statistic, its largest value over the output
    /// times.
    pub floor: Horizontal,
}

/// The sized scheme's band of rates under the statistic.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StatRate {
    /// [lower end, upper end] (rad/s, in the scheme's sense; a lower end
    /// of 0 when the fixed platform meets the budget too), `None` when no
    /// scanned rate meets it. A bisected end is within 2 % of the true one.
    pub band: Option<[f64; 2]>,
    /// What breaks the budget just outside each bisected end.
    pub limited_below: Option<Breaks>,
    pub limited_above: Option<Breaks>,
    /// The widest run of scanned rates at which the noise alone meets the
    /// budget (rad/s, in the scheme's sense; unrefined), `None` when at
    /// none: no rate can meet it, whatever the fixed errors.
    pub noise_band: Option<[f64; 2]>,
    /// The scanned rate whose noise alone leaves the least.
    pub least_floor: LeastFloor,
    /// The highest rate scanned (rad/s).
    pub max_rate: f64,
    /// The rates judged (the scan's and the ends' bisections).
    pub judged: usize,
    /// Rates a decade of the scan.
    pub per_decade: usize,
}

/// One rate judged: the noise alone's statistic and, where the budget
/// breaks, why.
#[derive(Debug, Clone, PartialEq)]
struct Judged {
    omega: f64,
    floor: Horizontal,
    breaks: Option<Breaks>,
}

/// One rate `omega` judged: `scheme` flying `profile`.
#[allow(clippy::too_many_arguments)]
fn judged_on(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    scheme: &Scheme,
    profile: &Profile,
    noisy: &Noisy,
    p: f64,
    omega: f64,
) -> Result<Judged, Error> {
    let signs = req.signs.unwrap_or(Signs::Worst);
    let budgets = crate::sizing::linear::budgets(req);
    let (field, _) = platform(s, i, scheme, profile, noisy, p, false)?;
    let floor = field.floor();
    let breaks = if req.ratio_of(&floor).0 > 1.0 {
        Some(Breaks::Noise { largest: None })
    } else {
        let v = vertices(s, i, profile, &field.times, signs)?;
        let mut hint = 0;
        field.first_break(&v, 0.0, &budgets, &mut hint).map(|_| {
            let alone = v
                .iter()
                .any(|vj| budgets.iter().any(|&(_, b, c)| vj[c].largest_norm(0.0) > b));
            if alone {
                Breaks::FixedErrors
            } else {
                Breaks::Together
            }
        })
    };
    Ok(Judged {
        omega,
        floor,
        breaks,
    })
}

/// The band (module doc) of `sized`'s scheme under the statistic of
/// probability `p`, `None` when the scheme has no rate to scan;
/// `fixed_meets` whether the fixed platform meets the budget (judged
/// here when `None`).
#[allow(clippy::too_many_arguments)]
pub(super) fn stat_rate(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    sized: &Sized,
    noisy: &Noisy,
    p: f64,
    fixed_meets: Option<bool>,
    step: &mut dyn FnMut() -> Result<(), Error>,
) -> Result<Option<StatRate>, Error> {
    let Some(cap) = sized.rate_cap(s, req.max_rate) else {
        return Ok(None);
    };
    let on = |w: f64| -> Result<(Scheme, Profile), Error> {
        let scheme = sized
            .scheme_at_rate(w)
            .expect("a scanned rate is within the scheme's range");
        let profile = scheme.profile()?;
        Ok((scheme, profile))
    };
    let judge = |w: f64| -> Result<Judged, Error> {
        let (scheme, profile) = on(w)?;
        judged_on(s, i, req, &scheme, &profile, noisy, p, w)
    };
    let fixed_meets = match fixed_meets {
        Some(m) => m,
        None => {
            let fixed = judged_on(
                s,
                i,
                req,
                &Scheme::Fixed,
                &Profile::turning(0.0),
                noisy,
                p,
                0.0,
            )?;
            fixed.breaks.is_none()
        }
    };
    // The band's closures answer plain values: the first error stops the
    // work and is returned after the scan.
    let failed: RefCell<Option<Error>> = RefCell::new(None);
    let step = RefCell::new(step);
    let judged: RefCell<Vec<Judged>> = RefCell::new(Vec::new());
    let at = |w: f64| -> Option<Judged> {
        if failed.borrow().is_some() {
            return None;
        }
        if let Some(j) = judged.borrow().iter().find(|j| j.omega == w) {
            return Some(j.clone());
        }
        match (step.borrow_mut())().and_then(|()| judge(w)) {
            Ok(j) => {
                judged.borrow_mut().push(j.clone());
                Some(j)
            }
            Err(e) => {
                *failed.borrow_mut() = Some(e);
                None
            }
        }
    };
    let scan = band(
        cap,
        &STAT_SCAN,
        |w| at(w).is_some_and(|j| j.breaks.is_none()),
        |w| at(w).map_or(f64::INFINITY, |j| j.floor.position),
    );
    if let Some(e) = failed.into_inner() {
        return Err(e);
    }
    let judged = judged.into_inner();
    let of = |w: f64| {
        judged
            .iter()
            .find(|j| j.omega == w)
            .expect("every rate the scan names was judged")
    };
    // Why the budget breaks just outside an end; the noise's largest term
    // named, from each term's own covariance at that rate.
    let why = |w: f64| -> Result<Option<Breaks>, Error> {
        Ok(match &of(w).breaks {
            Some(Breaks::Noise { .. }) => {
                let (scheme, profile) = on(w)?;
                let (_, alone) = platform(s, i, &scheme, &profile, noisy, p, true)?;
                let largest = alone
                    .iter()
                    .max_by(|a, b| req.ratio_of(&a.1).0.total_cmp(&req.ratio_of(&b.1).0))
                    .map(|(name, _)| name.clone());
                Some(Breaks::Noise { largest })
            }
            other => other.clone(),
        })
    };
    let sense = sized.sense();
    let (band, below, above) = match scan.ends {
        None => (None, None, None),
        Some([lo, hi]) => {
            let (lo, below) = match lo {
                End::Bisected { good, bad } => (good, why(bad)?),
                End::Scan(_) if fixed_meets => (0.0, None),
                End::Scan(slowest) => (slowest, None),
            };
            let (hi, above) = match hi {
                End::Bisected { good, bad } => (good, why(bad)?),
                End::Scan(cap) => (cap, None),
            };
            (Some([sense * lo, sense * hi]), below, above)
        }
    };
    // The noise alone's run, on the scanned rates alone.
    let rates = STAT_SCAN.rates(cap);
    let mut noise_band: Option<[f64; 2]> = None;
    let mut start = None;
    for (k, &w) in rates.iter().enumerate() {
        let within = req.ratio_of(&of(w).floor).0 <= 1.0;
        match (within, start) {
            (true, None) => start = Some(k),
            (false, Some(a)) => {
                widest(&mut noise_band, rates[a], rates[k - 1]);
                start = None;
            }
            _ => {}
        }
    }
    if let Some(a) = start {
        widest(&mut noise_band, rates[a], cap);
    }
    let (omega, _) = scan.best;
    Ok(Some(StatRate {
        band,
        limited_below: below,
        limited_above: above,
        noise_band: noise_band.map(|b| b.map(|w| sense * w)),
        least_floor: LeastFloor {
            omega: sense * omega,
            floor: of(omega).floor,
        },
        max_rate: cap,
        judged: judged.len(),
        per_decade: STAT_SCAN.per_decade,
    }))
}

/// Keeps the wider of `run` and [lo, hi] (in rad/s).
fn widest(run: &mut Option<[f64; 2]>, lo: f64, hi: f64) {
    if run.is_none_or(|[a, b]| hi - lo > b - a) {
        *run = Some([lo, hi]);
    }
}
