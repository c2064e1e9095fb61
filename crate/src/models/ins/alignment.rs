//! The self-alignment a scheme's mission starts from (docs/ins.md §3).
//!
//! `static`: the platform held at the scheme's first pose, at rest: the
//! alignment sees the forcing there. `rotating`: aligned while the scheme
//! runs its first cycle — whole turns for continuous rotation, both legs
//! of a reversing scheme, every position of an indexed or dual-axis
//! sequence (a multi-position alignment) — so it sees the cycle's mean
//! forcing ū and settles at the centre of the attitude oscillation the
//! modulated gyro errors drive: with the cycle's length T_c,
//!
//! `ū = (1/T_c)·∫₀^T_c u dt`,
//! `⟨∫₀ᵗ (u − ū) dτ⟩ = (1/T_c)·∫₀^T_c (T_c − t)·u dt − ū·T_c/2`,
//!
//! the second by exchanging the order of integration. Continuous rotation
//! has it in closed form ([`Dynamics::seen_turning`]); every other cycle is
//! integrated piecewise by 5-node Gauss–Legendre on pieces over which 2θ
//! turns by at most π/8, where the error is ~1e-16 of the integrand, ramps
//! included (the rate enters u affinely: `u = (H₀ + θ̇·H₁)·z(θ)`). A
//! scheme that spins up from rest (a prefix before its cycle) was aligned
//! at rest: static. A fixed platform aligns statically either way. Units:
//! SI.

use crate::models::ins::{z_at, Alignment, Dynamics, NavForcing, Seen, State};
use crate::scenario::{Model, Scenario};
use crate::scheme::{pieces, Profile};

/// The initial state `ins.initial` gives for a mission flying `profile`
/// (the accelerometers' δA of the complete model, as every INS run's).
pub fn initial(d: &Dynamics, s: &Scenario, profile: &Profile) -> State {
    let s = &Scenario {
        model: Model::Complete,
        ..s.clone()
    };
    d.initial_with(|kind| seen(d, s, profile, kind))
}

/// As [`initial`] on the forcing of `s` as given (a source split out
/// keeps its model, so each source carries its own alignment).
pub fn initial_as_given(d: &Dynamics, s: &Scenario, profile: &Profile) -> State {
    d.initial_with(|kind| seen(d, s, profile, kind))
}

/// What an alignment of `kind` sees before a mission flying `profile`.
pub fn seen(d: &Dynamics, s: &Scenario, profile: &Profile, kind: Alignment) -> Seen {
    let frames = profile.frames();
    let (first, theta0) = profile
        .segments()
        .next()
        .expect("a profile's cycle is never empty");
    let frame = &frames[first.frame];
    let at_rest = || d.seen_static(s, frame, theta0);
    if kind != Alignment::Rotating || !profile.prefix.is_empty() {
        return at_rest();
    }
    let period: f64 = profile.cycle.iter().map(|g| g.duration).sum();
    if !period.is_finite() {
        // Fixed or continuous: one endless segment.
        return if first.rate == 0.0 {
            at_rest()
        } else {
            d.seen_turning(s, first.rate, frame, theta0)
        };
    }
    let harmonics: Vec<_> = frames
        .iter()
        .map(|f| {
            let h0 = d.forcing_harmonics_in(s, 0.0, f);
            (h0, d.forcing_harmonics_in(s, 1.0, f) - h0)
        })
        .collect();
    let (mut mean, mut weighted) = (NavForcing::zeros(), NavForcing::zeros());
    let mut start = 0.0;
    for (seg, theta) in profile.segments().take(profile.cycle.len()) {
        let (h0, h1) = &harmonics[seg.frame];
        for node in pieces(&seg, theta, std::f64::consts::PI / 16.0).flatten() {
            let u = (h0 + h1 * node.rate) * z_at(node.angle);
            mean += u * node.weight;
            weighted += u * (node.weight * (period - start - node.tau));
        }
        start += seg.duration;
    }
    mean /= period;
    Seen {
        mean,
        centre: weighted / period - mean * (0.5 * period),
    }
}
