//! The rotating platform sized: the scheme, the profile it flies, and how
//! the rate band varies it (its own rate, scaled; docs/ins.md §8).

use super::*;

/// The rotating platform sized: its scheme, the profile it flies, and
/// how the rate band varies it.
#[derive(Debug, Clone)]
pub struct Sized {
    pub scheme: Scheme,
    profile: Profile,
}

impl Sized {
    /// `scheme` (continuous rotation at the scenario's ω when `None`),
    /// checked: at most [`MAX_SIZED_SEGMENTS`] moves and dwells over T.
    pub fn new(s: &Scenario, scheme: Option<&Scheme>) -> Result<Sized, Error> {
        let scheme = scheme.cloned().unwrap_or(Scheme::Continuous {
            rate: s.omega,
            acceleration: None,
        });
        let profile = scheme.profile()?;
        let n = profile.segments_within(s.duration);
        if n > MAX_SIZED_SEGMENTS {
            return Err(Error::field(
                "simulation.rotation",
                format!(
                    "the scheme makes {n:.3e} moves and dwells over the mission's {} s; sizing allows at most {MAX_SIZED_SEGMENTS:e} (longer dwells or moves, or a shorter mission)",
                    crate::error::shown(s.duration)
                ),
            ));
        }
        Ok(Sized { scheme, profile })
    }

    /// The profile the scheme flies.
    pub fn profile(&self) -> &Profile {
        &self.profile
    }

    /// The scheme at rate |ω| = `w` (rad/s) in its own sense, when the
    /// scheme has a rate to scan: continuous and reversing rotation, and
    /// sequences whose turns all give a rate (scaled together, the
    /// fastest to `w`). `None` for fixed, indexed and timed schemes.
    pub(super) fn at_rate(&self, w: f64) -> Option<Profile> {
        self.scheme_at_rate(w)?.profile().ok()
    }

    /// The scheme [`Sized::at_rate`] flies.
    pub(super) fn scheme_at_rate(&self, w: f64) -> Option<Scheme> {
        Some(match &self.scheme {
            Scheme::Continuous { rate, acceleration } => Scheme::Continuous {
                rate: if *rate < 0.0 { -w } else { w },
                acceleration: *acceleration,
            },
            Scheme::Reversing {
                turns,
                acceleration,
                ..
            } => Scheme::Reversing {
                rate: w,
                turns: *turns,
                acceleration: *acceleration,
            },
            Scheme::Sequence {
                steps,
                acceleration,
            } => {
                let top = self.sequence_rate(steps)?;
                Scheme::Sequence {
                    steps: steps
                        .iter()
                        .map(|st| Step {
                            rate: st.rate.map(|r| r * (w / top)),
                            ..st.clone()
                        })
                        .collect(),
                    acceleration: *acceleration,
                }
            }
            _ => return None,
        })
    }

    /// The fastest turn of a sequence whose turns all give a rate.
    pub(super) fn sequence_rate(&self, steps: &[Step]) -> Option<f64> {
        steps
            .iter()
            .map(|st| st.rate.map(f64::abs))
            .try_fold(0.0f64, |m, r| r.map(|r| m.max(r)))
            .filter(|&m| m > 0.0)
    }

    /// The sign the scanned rates take (the scheme's sense).
    pub(super) fn sense(&self) -> f64 {
        match self.scheme {
            Scheme::Continuous { rate, .. } if rate < 0.0 => -1.0,
            _ => 1.0,
        }
    }

    /// The highest rate the band scans: `max_rate`, lowered until the
    /// scheme makes at most [`MAX_SIZED_SEGMENTS`] over T (`None`: the
    /// scheme has no rate).
    pub(super) fn rate_cap(&self, s: &Scenario, max_rate: f64) -> Option<f64> {
        let mut cap = max_rate;
        for _ in 0..8 {
            let n = self.at_rate(cap)?.segments_within(s.duration);
            if n <= MAX_SIZED_SEGMENTS {
                return Some(cap);
            }
            cap *= 0.99 * MAX_SIZED_SEGMENTS / n;
        }
        Some(cap)
    }
}
