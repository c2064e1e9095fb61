//! The exact INS response to a scheme of constant-rate segments
//! (docs/ins.md §4): on each segment — fixed, a dwell, a constant-rate turn
//! about either gimbal axis — the forcing is a degree-2 trigonometric
//! polynomial in the turning axis's angle, so the error advances by one
//! matrix exponential of the augmented system; the segments chain
//! (`models::ins::walk`), the state carried across each boundary and the
//! harmonics restarted at the new segment's angle. Ramps (finite
//! acceleration) have no such form: the walk takes them as chord pieces,
//! second order in the piece, so [`at_end`] calls none of them exact. The
//! noiseless sampled run converges to this at second order in Δt
//! (tested). Units: SI.

use super::InsFinal;
use crate::error::Error;
use crate::models::ins::walk::Walk;
use crate::models::ins::{Dynamics, Ins, State};
use crate::scenario::{Model, Scenario};
use crate::scheme::{Profile, Scheme};

/// The most segments the chain walks: a 5400-s mission of 1-s steps
/// forty times over (a matrix-vector product each).
pub const MAX_SEGMENTS: u64 = 200_000;

/// x at each of `times` (s, ascending, within [0, ∞)), from the initial
/// errors or alignment `ins.initial` gives at the profile's start: exact
/// on constant-rate segments, a ramp on its chord pieces.
pub fn exact(
    scn: &Scenario,
    ins: &Ins,
    profile: &Profile,
    times: &[f64],
) -> Result<Vec<State>, Error> {
    let s = Scenario {
        model: Model::Complete,
        ..scn.clone()
    };
    if times.windows(2).any(|w| w[1] < w[0]) || times.iter().any(|t| t.is_nan() || *t < 0.0) {
        return Err(Error::field("times", "must be ascending and ≥ 0 s".into()));
    }
    let Some(&last) = times.last() else {
        return Ok(vec![]);
    };
    if profile.segments_within(last) > MAX_SEGMENTS as f64 {
        return Err(Error::field(
            "simulation.rotation",
            format!("more than {MAX_SEGMENTS} segments before the last time; allowed: fewer (a longer cycle or a shorter mission)"),
        ));
    }
    let d = Dynamics::new(&s, ins);
    let x0 = crate::models::ins::alignment::initial(&d, &s, profile);
    let mut walk = Walk::new(&d, &s, profile, &x0, last, f64::INFINITY);
    let mut out = Vec::with_capacity(times.len());
    let mut here = x0;
    for &t in times {
        while walk.time() < t {
            match walk.advance() {
                Some((_, x)) => here = x,
                None => break,
            }
        }
        out.push(match walk.taken() {
            Some(_) if t < walk.time() => walk.inside(t),
            _ => here,
        });
    }
    Ok(out)
}

/// The errors at T of `scheme` without noise, exact, when every segment
/// turns at a constant rate (`None` for a scheme with ramps, or with more
/// segments than the chain walks): what the sampled run converges to.
pub fn at_end(scn: &Scenario, ins: &Ins, scheme: &Scheme) -> Result<Option<InsFinal>, Error> {
    let profile = scheme.profile()?;
    if !profile.constant_rate() {
        return Ok(None);
    }
    Ok(exact(scn, ins, &profile, &[scn.duration])
        .ok()
        .map(|x| InsFinal::of(&x[0])))
}
