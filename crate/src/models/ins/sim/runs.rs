//! The INS model (docs/ins.md §7) as the sampled simulation drives it
//! ([`Sampler`]), for the Monte Carlo (`montecarlo`): the noiseless path
//! from the initial errors or the alignment, the noise's response from
//! zero (run r's streams from `run_seed(seed, r)`), and the covariance
//! envelope (`envelope`); the state's seven errors named as
//! [`InsFinal`], [`InsSeries`], [`InsCurves`]. Units: SI (rad, m/s, m).

use super::envelope::{envelope, grid_noise};
use super::{resonance_warnings, small_angle_warnings, InsCurves, InsFinal, Setup};
use crate::models::ins::{InsSeries, STATE};
use crate::sim::grid::GridNoise;
use crate::sim::montecarlo::{Runs, Stats, StatsCurves};
use crate::sim::sampler::Sampler;
use crate::sim::sinks::{Curve, Grid, Sink};
use crate::sim::{Plan, Simulation};

/// Numbers per grid point and per run's final values: the state's seven.
pub const WIDTH: usize = STATE;

/// Runs of the INS model on the grid (`montecarlo::Runs`).
pub type InsRuns = Runs<STATE>;
/// Monte Carlo statistics of the INS model.
pub type InsStats = Stats<InsSeries, InsFinal, InsCurves>;
/// Their plot-faithful curves.
pub type InsStatsCurves = StatsCurves<InsCurves>;

impl Sampler<STATE> for Setup<'_> {
    type Final = InsFinal;
    type Series = InsSeries;
    type Curves = InsCurves;

    const NAMES: [(&'static str, &'static str, &'static str); STATE] = [
        ("attitude", "north", "rad"),
        ("attitude", "east", "rad"),
        ("attitude", "down", "rad"),
        ("velocity", "north", "m/s"),
        ("velocity", "east", "m/s"),
        ("position", "north", "m"),
        ("position", "east", "m"),
    ];
    const HORIZONTAL: [usize; 2] = [5, 6];

    fn simulation(&self) -> &Simulation {
        self.sim
    }

    fn plan(&self) -> &Plan {
        self.plan
    }

    fn duration(&self) -> f64 {
        self.scenario.duration
    }

    fn path<S: Sink<STATE>>(
        &self,
        sink: &mut S,
        cancel: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[f64; STATE]> {
        self.run(0, false, sink, cancel).map(Into::into)
    }

    fn run<S: Sink<STATE>>(
        &self,
        seed: u64,
        sink: &mut S,
        cancel: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[f64; STATE]> {
        Setup::run(self, seed, true, sink, cancel).map(Into::into)
    }

    fn noise_lanes<const L: usize>(
        &self,
        seeds: [u64; L],
        grids: &mut [Grid<STATE>; L],
        cancel: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[[f64; STATE]; L]> {
        Setup::noise_lanes(self, seeds, grids, cancel).map(|ends| ends.map(Into::into))
    }

    fn envelope(&self, points: usize) -> Vec<[f64; STATE]> {
        envelope(self, points)
    }

    fn grid_noise(&self, points: usize) -> GridNoise<STATE> {
        grid_noise(self, points)
    }

    fn final_of(x: &[f64; STATE]) -> InsFinal {
        InsFinal::from_array(x)
    }

    fn series(rows: &[[f64; STATE]]) -> InsSeries {
        InsSeries::from_rows(rows)
    }

    fn curves(c: [Curve; STATE]) -> InsCurves {
        InsCurves::from_array(c)
    }

    fn warnings(&self, p05: &InsCurves, p95: &InsCurves) -> Option<Vec<String>> {
        Some(
            [
                small_angle_warnings([p05, p95], "the runs"),
                resonance_warnings(self.plan, &self.dynamics),
            ]
            .concat(),
        )
    }
}
