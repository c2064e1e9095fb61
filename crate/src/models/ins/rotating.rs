//! The rotating platform the calculator's answers set beside the fixed
//! one: continuous rotation about the vertical at the scenario's ω, or any
//! scheme of segments (`simulation.rotation`), its profile checked before
//! any work. On a scheme every answer is the exact response of
//! `models::ins::walk` along its profile (a ramp on its chord pieces);
//! continuous rotation keeps its one-exponential forms. Units: SI.

use serde::Serialize;

use crate::error::Error;
use crate::scenario::Scenario;
use crate::scheme::{Profile, Scheme};

/// The rotating platform of a prediction.
#[derive(Debug, Clone, PartialEq)]
pub enum Rotating {
    /// About the vertical at the scenario's ω from θ = 0.
    Continuous,
    /// A scheme (a preset already replaced by its scheme) and its profile.
    Scheme { scheme: Scheme, profile: Profile },
}

/// The scheme a prediction's rotating platform flies, as its output
/// names it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InsScheme {
    /// The scheme as read (SI: rad, s, rad/s).
    pub rotation: Scheme,
    /// The scheme in words.
    pub description: String,
}

impl Rotating {
    /// The rotating platform on `scheme` (`None`: continuous at ω), its
    /// profile built and its segments over [0, T] counted: at most
    /// `sim::exact::MAX_SEGMENTS`, or the error naming `simulation.rotation`.
    pub fn of(s: &Scenario, scheme: Option<Scheme>) -> Result<Rotating, Error> {
        let Some(scheme) = scheme else {
            return Ok(Rotating::Continuous);
        };
        let profile = scheme.profile()?;
        let max = crate::models::ins::sim::exact::MAX_SEGMENTS;
        if profile.segments_within(s.duration) > max as f64 {
            return Err(Error::field(
                "simulation.rotation",
                format!("more than {max} moves and dwells over the mission; allowed: at most {max} (a longer cycle or a shorter mission)"),
            ));
        }
        Ok(Rotating::Scheme { scheme, profile })
    }

    /// The profile flown: continuous rotation's at ω, or the scheme's.
    pub fn profile(&self, s: &Scenario) -> Profile {
        match self {
            Rotating::Continuous => Profile::turning(s.omega),
            Rotating::Scheme { profile, .. } => profile.clone(),
        }
    }

    /// The rate of a continuous rotation (the scenario's ω, or the
    /// scheme's when it is one); `None` for any other scheme.
    pub fn continuous_rate(&self, s: &Scenario) -> Option<f64> {
        match self {
            Rotating::Continuous => Some(s.omega),
            Rotating::Scheme {
                scheme: Scheme::Continuous { rate, .. },
                ..
            } => Some(*rate),
            Rotating::Scheme { .. } => None,
        }
    }

    /// The fastest rate the platform turns at (rad/s, ≥ 0).
    pub fn fastest(&self, s: &Scenario) -> f64 {
        match self {
            Rotating::Continuous => s.omega.abs(),
            Rotating::Scheme { profile, .. } => {
                profile.rates().into_iter().fold(0.0, |m, r| m.max(r.abs()))
            }
        }
    }

    /// What the output says the platform flies (`None` for continuous
    /// rotation at ω, which the scenario states).
    pub fn named(&self) -> Option<InsScheme> {
        match self {
            Rotating::Continuous => None,
            Rotating::Scheme { scheme, .. } => Some(InsScheme {
                rotation: scheme.clone(),
                description: scheme.describe(),
            }),
        }
    }
}
