//! What the sampled simulation asks of a navigation error model, so that
//! the Monte Carlo, its statistics and their plot-faithful curves are
//! written once for every model ([`montecarlo`](super::montecarlo)).
//!
//! A model's error is a state of `W` numbers (the open-loop model's six:
//! V x, y, z, S x, y, z; the INS model's seven: attitude N, E, D, velocity
//! N, E, position N, E), advanced sample by sample under the scheme of a
//! [`Plan`]. The model is linear in its noise: a run is the noiseless path
//! plus the noise's response from zero, and the noise's covariance is
//! propagated without sampling. A model gives those (and a whole run), and
//! names its state's components (its result types). Units: SI.

use serde::de::DeserializeOwned;
use serde::Serialize;

use super::grid::GridNoise;
use super::sinks::{Curve, Grid, Sink};
use super::{Plan, Simulation};

/// One navigation error model as the sampled simulation drives it: its
/// noiseless path, its noise's response in lockstep lanes, the noise's 1σ
/// envelope, and the names of its state.
pub trait Sampler<const W: usize>: Sync {
    /// The errors at one time, named (the JSON's `final`).
    type Final: Clone + std::fmt::Debug + PartialEq + Serialize + DeserializeOwned;
    /// Each error over a list of times, named.
    type Series: Clone + std::fmt::Debug + PartialEq + Serialize + DeserializeOwned;
    /// Each error as a decimated curve of its own times, named.
    type Curves: Clone + std::fmt::Debug + PartialEq + Default + Serialize + DeserializeOwned;

    /// Each component's quantity, axis and SI unit, in state order (the
    /// CSV's names).
    const NAMES: [(&'static str, &'static str, &'static str); W];
    /// The two components of the horizontal position error, in state
    /// order (what CEP and R95 measure).
    const HORIZONTAL: [usize; 2];

    fn simulation(&self) -> &Simulation;
    fn plan(&self) -> &Plan;
    /// The mission's length T (s): the last sample's time.
    fn duration(&self) -> f64;

    /// The noiseless path into `sink`, from its first sample at t = 0;
    /// the state at T, or `None` when `cancel` (polled every 2^16
    /// samples) says stop.
    fn path<S: Sink<W>>(
        &self,
        sink: &mut S,
        cancel: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[f64; W]>;

    /// One whole run with noise, the streams `seed` starts, into `sink`;
    /// the state at T, or `None` when `cancel` says stop.
    fn run<S: Sink<W>>(
        &self,
        seed: u64,
        sink: &mut S,
        cancel: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[f64; W]>;

    /// The noise's response from zero of L runs, seeds `seeds` (each the
    /// streams a lone run with that seed draws), each sampled into its
    /// grid; the state at T of each, or `None` when `cancel` says stop.
    fn noise_lanes<const L: usize>(
        &self,
        seeds: [u64; L],
        grids: &mut [Grid<W>; L],
        cancel: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[[f64; W]; L]>;

    /// The noise's 1σ per component at `points` grid times
    /// (`montecarlo::grid_times`), without sampling.
    fn envelope(&self, points: usize) -> Vec<[f64; W]>;

    /// The noise as a linear system on the grid of `points`: its interval
    /// maps, ready for the grid method to sample, with the outputs'
    /// covariance at each point (`grid::GridNoise`).
    fn grid_noise(&self, points: usize) -> GridNoise<W>;

    fn final_of(x: &[f64; W]) -> Self::Final;
    fn series(rows: &[[f64; W]]) -> Self::Series;
    fn curves(c: [Curve; W]) -> Self::Curves;

    /// What the runs' 5 % and 95 % curves say about the model's validity,
    /// or `None` for a model that has no such limit (the JSON then has no
    /// `warnings`).
    fn warnings(&self, p05: &Self::Curves, p95: &Self::Curves) -> Option<Vec<String>>;
}
