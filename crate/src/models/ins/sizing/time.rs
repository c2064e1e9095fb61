//! The longest mission: the first time the budget breaks along the exact
//! path, every figure walked on one grid, the crossing bisected in its
//! step.

use nalgebra::Vector2;

use super::judge::worst_of;
use super::*;
use crate::sizing::linear::crossing;

/// The first time the budget breaks on `p`, up to `max_duration`, for
/// the worst signs of `figs` (one figure: the errors as they are): every
/// figure walked on one grid of its exact path (a Schuler period in 256
/// steps, a turn of every turning segment in 64, at most `max_steps`
/// steps where the segments allow, at most `MAX_TIME_SEGMENTS` segments),
/// the crossing bisected in its step from the states at its start.
pub(super) fn walk_time(
    figs: &[(Scenario, Ins)],
    req: &Requirement,
    p: &Profile,
    max_steps: f64,
) -> TimeAnswer {
    let never = TimeAnswer {
        duration: None,
        limited_by: None,
        searched_to: None,
    };
    let Some((s0, i0)) = figs.first() else {
        return never;
    };
    let mut h = Dynamics::new(s0, i0).schuler_period() / 256.0;
    for rate in p.rates() {
        if rate != 0.0 {
            h = h.min(std::f64::consts::TAU / rate.abs() / 64.0);
        }
    }
    h = h.max(req.max_duration / max_steps);
    let walks: Vec<(Dynamics, Scenario, State)> = figs
        .iter()
        .map(|(s, i)| {
            let long = Scenario {
                duration: req.max_duration,
                ..s.clone()
            };
            let d = Dynamics::new(&long, i);
            let x0 = d.initial_on(&long, p);
            (d, full(&long), x0)
        })
        .collect();
    let mut walkers: Vec<Walk> = walks
        .iter()
        .map(|(d, f, x0)| Walk::new(d, f, p, x0, req.max_duration, h))
        .collect();
    let excess = |states: &[State]| {
        let gens = [3, 5].map(|c| {
            states
                .iter()
                .map(|x| Vector2::new(x[c], x[c + 1]))
                .collect()
        });
        let (r, q) = req.ratio_of(&worst_of(&gens));
        (r - 1.0, q)
    };
    loop {
        let reached = walkers[0].time();
        if walkers[0].segments_walked() >= MAX_TIME_SEGMENTS {
            return TimeAnswer {
                searched_to: Some(reached),
                ..never
            };
        }
        let next: Option<Vec<State>> = walkers
            .iter_mut()
            .map(|w| w.advance().map(|(_, x)| x))
            .collect();
        let Some(next) = next else {
            return never;
        };
        if excess(&next).0 > 0.0 {
            let taken: Vec<_> = walkers
                .iter()
                .map(|w| *w.taken().expect("a step was taken"))
                .collect();
            let at = |tau: f64| -> Vec<State> {
                walkers
                    .iter()
                    .zip(&taken)
                    .map(|(w, k)| w.within(k, tau))
                    .collect()
            };
            let (good, bad) = crossing(taken[0].dt, |tau| excess(&at(tau)).0 > 0.0);
            return TimeAnswer {
                duration: Some(taken[0].t0 + good),
                limited_by: Some(excess(&at(bad)).1),
                searched_to: None,
            };
        }
    }
}
