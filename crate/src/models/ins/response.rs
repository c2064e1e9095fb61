//! The exact response the answers read: each source alone (its alignment
//! its own), the errors at T and their peaks over [0, T] on any profile,
//! through `models::ins::walk`. Units: SI.

use super::*;

/// What carries one source alone: the accelerometers' scenario, the
/// dynamics with the gyros' errors, and whether the initial errors do.
pub(super) struct Alone {
    accelerometers: Scenario,
    dynamics: Dynamics,
    initial: bool,
}

impl Dynamics {
    /// The errors that carry one source alone (all of them for `None`).
    pub(super) fn alone(&self, s: &Scenario, src: Option<InsSource>) -> Alone {
        use InsSource::*;
        let on = |x: InsSource| src.is_none_or(|s| s == x);
        let zero3 = Vector3::zeros();
        let acc = Scenario {
            bias: if on(AccelerometerBias) { s.bias } else { zero3 },
            scale_factor: if on(AccelerometerScaleFactor) {
                s.scale_factor
            } else {
                zero3
            },
            misalignment: if on(AccelerometerMisalignment) {
                s.misalignment
            } else {
                Misalignment::default()
            },
            model: Model::angle_term(on(AngleError)),
            ..s.clone()
        };
        let mut d = self.clone();
        let g = &mut d.ins.gyro;
        if !on(GyroBias) {
            g.bias = zero3;
        }
        if !on(GyroScaleFactor) {
            g.scale_factor = zero3;
        }
        if !on(GyroMisalignment) {
            g.misalignment = Misalignment::default();
        }
        d.angle_error_on = on(AngleError);
        Alone {
            accelerometers: acc,
            dynamics: d,
            initial: on(Initial),
        }
    }

    /// x(T) at `rate` from θ = 0, from the scenario's initial errors, with
    /// one source alone (or all). An alignment is linear in the sources, so
    /// each source carries the attitude its own alignment leaves, and
    /// `initial` is only the initial errors the user gave.
    pub(crate) fn at_t(&self, s: &Scenario, rate: f64, src: Option<InsSource>) -> State {
        self.at_t_on(s, &Profile::turning(rate), src)
    }

    /// As [`Dynamics::at_t`] for a mission flying `profile`.
    pub(crate) fn at_t_on(&self, s: &Scenario, profile: &Profile, src: Option<InsSource>) -> State {
        let (acc, d, x0) = self.source(s, profile, src);
        crate::models::ins::walk::at_end(&d, &acc, profile, &x0, s.duration)
    }

    /// One source alone (all for `None`) on a mission flying `profile`:
    /// its scenario, dynamics and initial state.
    pub(super) fn source(
        &self,
        s: &Scenario,
        profile: &Profile,
        src: Option<InsSource>,
    ) -> (Scenario, Dynamics, State) {
        let Alone {
            accelerometers: acc,
            dynamics: d,
            initial,
        } = self.alone(s, src);
        let x0 = match self.ins.initial {
            Initial::Given { .. } if !initial => State::zeros(),
            Initial::Given { .. } => self.ins.initial.given().expect("given").into(),
            Initial::Aligned(_) => {
                crate::models::ins::alignment::initial_as_given(&d, &acc, profile)
            }
        };
        (acc, d, x0)
    }

    /// The peaks over [0, T] of the horizontal velocity and position
    /// errors of one source alone on a mission flying `profile` (as
    /// [`Dynamics::horizontal_peaks_on`]).
    pub(crate) fn source_peaks_on(
        &self,
        s: &Scenario,
        profile: &Profile,
        src: InsSource,
    ) -> crate::nav::Horizontal {
        let (acc, d, x0) = self.source(s, profile, Some(src));
        let best = crate::models::ins::walk::peaks_of(
            &d,
            &acc,
            profile,
            &x0,
            s.duration,
            &crate::models::ins::walk::HORIZONTAL_SERIES,
        );
        crate::nav::Horizontal {
            velocity: best[STATE + 1],
            position: best[STATE],
        }
    }

    /// The peaks over [0, T] of the horizontal velocity and position
    /// errors on a mission flying `profile`, sampled and refined as
    /// [`Dynamics::peaks`] does: what sizing judges.
    pub(crate) fn horizontal_peaks_on(
        &self,
        s: &Scenario,
        profile: &Profile,
    ) -> crate::nav::Horizontal {
        let full = Scenario {
            model: Model::Complete,
            ..s.clone()
        };
        let x0 = crate::models::ins::alignment::initial(self, s, profile);
        let best = crate::models::ins::walk::peaks_of(
            self,
            &full,
            profile,
            &x0,
            s.duration,
            &crate::models::ins::walk::HORIZONTAL_SERIES,
        );
        crate::nav::Horizontal {
            velocity: best[STATE + 1],
            position: best[STATE],
        }
    }

    /// The initial state for a mission flying `profile` (the complete
    /// model's forcing), as [`Dynamics::initial`] for continuous rotation.
    pub(crate) fn initial_on(&self, s: &Scenario, profile: &Profile) -> State {
        crate::models::ins::alignment::initial(self, s, profile)
    }

    /// max |·| over [0, T] of each error and of the horizontal norm. The
    /// exact solution is sampled (at least `PER_TURN` samples a rotation
    /// period and `PER_SCHULER` a Schuler period, at most `MAX_SAMPLES`),
    /// and each series' `REFINED` highest local peaks are refined by
    /// golden-section search on the exact solution between their
    /// neighbours, those sampled within the sampling's shortfall of the
    /// highest sample (0.5 % at 32 samples a period of the fastest terms):
    /// a missed peak would need eight others that close to it.
    pub(super) fn peaks(&self, s: &Scenario, rate: f64) -> InsNav {
        Self::peak_nav(&self.peak_series(s, rate))
    }

    /// As [`Dynamics::peaks`] for a mission flying `profile`, from the
    /// initial state its alignment leaves.
    pub(super) fn peaks_on(&self, s: &Scenario, profile: &Profile) -> InsNav {
        let full = Scenario {
            model: Model::Complete,
            ..s.clone()
        };
        let x0 = self.initial_on(s, profile);
        Self::peak_nav(&crate::models::ins::walk::peaks(
            self, &full, profile, &x0, s.duration,
        ))
    }

    /// The peaks of `series_of` as errors, the horizontal norm's beside.
    fn peak_nav(best: &[f64; SERIES]) -> InsNav {
        let mut out = State::zeros();
        out.copy_from_slice(&best[..STATE]);
        InsNav {
            horizontal: best[STATE],
            ..InsNav::of(&out)
        }
    }

    /// max over [0, T] of each of `series_of` (see [`Dynamics::peaks`]).
    pub(super) fn peak_series(&self, s: &Scenario, rate: f64) -> [f64; SERIES] {
        let full = Scenario {
            model: Model::Complete,
            ..s.clone()
        };
        self.peak_series_from(&full, rate, &self.initial(s, rate))
    }

    /// [`Dynamics::peak_series`] from the initial state `x0`, on the
    /// forcing of `s` as given (a source split out keeps its model).
    pub(super) fn peak_series_from(&self, s: &Scenario, rate: f64, x0: &State) -> [f64; SERIES] {
        crate::models::ins::walk::peaks(self, s, &Profile::turning(rate), x0, s.duration)
    }

    /// The state at n + 1 evenly spaced times of [0, t_end] at `rate` from
    /// θ = 0: one step's exact propagator applied n times.
    pub fn grid(&self, s: &Scenario, rate: f64, x0: &State, t_end: f64, n: usize) -> Vec<State> {
        self.grid_from(s, rate, 0.0, x0, t_end, n)
    }

    /// The state at n + 1 evenly spaced times over `span` (s) from `x0`
    /// with the platform at angle θ0 (rad), turning at `rate`.
    pub fn grid_from(
        &self,
        s: &Scenario,
        rate: f64,
        theta0: f64,
        x0: &State,
        span: f64,
        n: usize,
    ) -> Vec<State> {
        let (e, scale) = self.propagator(s, rate, span / n as f64);
        let mut y = self.augmented(x0, theta0, &scale);
        let mut out = Vec::with_capacity(n + 1);
        out.push(*x0);
        for _ in 0..n {
            y = e * y;
            out.push(y.fixed_rows::<STATE>(0).component_mul(&scale));
        }
        out
    }
}
