//! The band of a scheme's rates that meet the budget over [0, T]: 24 rates
//! a decade over four decades below the cap, the widest meeting run, its
//! ends bisected and what breaks each named; beside it the rate with the
//! least position error at T.

use super::bias::dominant;
use super::*;

/// Rates a decade, and decades below the cap, of the rate scan.
pub(super) const PER_DECADE: usize = 24;

pub(super) const DECADES: usize = 4;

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
    let count = PER_DECADE * DECADES;
    let rates: Vec<f64> = (0..=count)
        .map(|j| {
            if j == count {
                cap
            } else {
                cap * crate::math::powf(10f64, -(DECADES as f64) + j as f64 / PER_DECADE as f64)
            }
        })
        .collect();
    let on = |w: f64| {
        sized
            .at_rate(w)
            .expect("a scanned rate is within the scheme's range")
    };
    let meets = |w: f64| req.ratio_of(&judge.peaks(&on(w))).0 <= 1.0;
    let at_t = |w: f64| judge.at_t(&on(w)).position;
    let ok: Vec<bool> = rates.iter().map(|&w| meets(w)).collect();
    // The widest run of meeting rates (in rad/s).
    let mut run: Option<(usize, usize)> = None;
    let mut j = 0;
    while j < rates.len() {
        if ok[j] {
            let start = j;
            while j + 1 < rates.len() && ok[j + 1] {
                j += 1;
            }
            if run.is_none_or(|(a, b)| rates[j] - rates[start] > rates[b] - rates[a]) {
                run = Some((start, j));
            }
        }
        j += 1;
    }
    // (the last meeting rate, the first failing one) of a band's end.
    let edge = |good: f64, bad: f64| {
        let (mut good, mut bad) = (good, bad);
        for _ in 0..60 {
            let mid = 0.5 * (good + bad);
            if (bad - good).abs() <= 1e-9 * good.abs().max(bad.abs()) {
                break;
            }
            if meets(mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        (good, bad)
    };
    let fixed = Profile::turning(0.0);
    let sense = sized.sense();
    // What limits an end is judged just outside it, where the budget breaks.
    let (band, below, above) = match run {
        None => (None, None, None),
        Some((a, b)) => {
            let (lo, below) = if a > 0 {
                let (good, bad) = edge(rates[a], rates[a - 1]);
                (good, dominant(s, i, req, &on(bad)))
            } else if req.ratio_of(&judge.peaks(&fixed)).0 <= 1.0 {
                (0.0, None)
            } else {
                (rates[0], None)
            };
            let (hi, above) = if b + 1 < rates.len() {
                let (good, bad) = edge(rates[b], rates[b + 1]);
                (good, dominant(s, i, req, &on(bad)))
            } else {
                (cap, None)
            };
            (Some([sense * lo, sense * hi]), below, above)
        }
    };
    // The least position error at T: the best scanned rate, refined by
    // golden section between its neighbours (on a log scale).
    let errs: Vec<f64> = rates.iter().map(|&w| at_t(w)).collect();
    let k = (0..rates.len())
        .min_by(|&a, &b| errs[a].total_cmp(&errs[b]))
        .unwrap_or(0);
    let (la, lb) = (
        crate::math::ln(rates[k.saturating_sub(1)]),
        crate::math::ln(rates[(k + 1).min(rates.len() - 1)]),
    );
    let (x, v) = crate::search::golden_max(&|x: f64| -at_t(crate::math::exp(x)), la, lb, 60);
    let (omega, position) = if -v < errs[k] {
        (crate::math::exp(x), -v)
    } else {
        (rates[k], errs[k])
    };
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
        scanned: rates.len(),
    })
}
