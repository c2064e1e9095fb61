//! The band of a scheme's rates that meet the budget over [0, T] (the
//! shared scan, `sizing::linear::band`) and what breaks each end; beside
//! it the rate with the least position error at T.

use super::bias::dominant;
use super::*;
use crate::sizing::linear::{band, End, Scan};

/// The band of rates of `sized`'s scheme that meet the budget, `None`
/// when the scheme has no rate to scan.
pub(super) fn rate_answer(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    sized: &Sized,
    judge: &Judge,
) -> Option<InsRateAnswer> {
    let cap = sized.rate_cap(s, req.max_rate)?;
    let on = |w: f64| {
        sized
            .at_rate(w)
            .expect("a scanned rate is within the scheme's range")
    };
    let meets = |w: f64| judge.meets(req, &on(w));
    let scan = band(cap, &Scan::FINE, meets, |w| judge.at_t(&on(w)).position);
    let fixed = Profile::turning(0.0);
    let sense = sized.sense();
    // What limits an end is judged just outside it, where the budget breaks.
    let (band, below, above) = match scan.ends {
        None => (None, None, None),
        Some([lo, hi]) => {
            let (lo, below) = match lo {
                End::Bisected { good, bad } => (good, dominant(s, i, req, &on(bad))),
                End::Scan(_) if judge.meets(req, &fixed) => (0.0, None),
                End::Scan(slowest) => (slowest, None),
            };
            let (hi, above) = match hi {
                End::Bisected { good, bad } => (good, dominant(s, i, req, &on(bad))),
                End::Scan(cap) => (cap, None),
            };
            (Some([sense * lo, sense * hi]), below, above)
        }
    };
    let (omega, position) = scan.best;
    let schuler_rate = std::f64::consts::TAU / Dynamics::new(s, i).schuler_period();
    let below_near_schuler = band.is_some_and(|[lo, _]| {
        let r = lo.abs() / schuler_rate;
        below.is_some() && (1.0 / 3.0..=3.0).contains(&r)
    });
    Some(InsRateAnswer {
        schuler_rate,
        below_near_schuler,
        band,
        best: BestRate {
            omega: sense * omega,
            position,
        },
        max_rate: cap,
        limited_below: below,
        limited_above: above,
        scanned: scan.scanned,
    })
}
