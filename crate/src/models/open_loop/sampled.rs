//! The open-loop model (docs/open-loop.md §7–8) as the sampled simulation
//! drives it ([`Sampler`]): its state is V, S (x, y, z each, instrument
//! frame); the noiseless path is the run without noise, the noise's
//! response the run of the scenario's noise alone (`Scenario::noise_only`,
//! which skips the deterministic δA), the envelope the covariance
//! propagation of `envelope`. Units: SI (m/s, m).

use nalgebra::Vector3;

use super::envelope::{envelope, grid_noise};
use super::integrator::run;
use super::lanes::noise_lanes;
use crate::nav::{Nav, Series};
use crate::scenario::Scenario;
use crate::sim::grid::GridNoise;
use crate::sim::sampler::Sampler;
use crate::sim::sinks::{Curve, Decimated, Grid, Sink};
use crate::sim::{Plan, Simulation};

/// What every run of one open-loop simulation shares.
pub struct OpenLoop<'a> {
    scenario: &'a Scenario,
    /// The scenario with its fixed errors removed: the noise's response.
    noise_only: Scenario,
    /// The simulation without noise: the noiseless path.
    quiet: Simulation,
    sim: &'a Simulation,
    plan: &'a Plan,
}

impl<'a> OpenLoop<'a> {
    pub fn new(scenario: &'a Scenario, sim: &'a Simulation, plan: &'a Plan) -> OpenLoop<'a> {
        OpenLoop {
            scenario,
            noise_only: scenario.noise_only(),
            quiet: Simulation {
                noise: Default::default(),
                ..sim.clone()
            },
            sim,
            plan,
        }
    }
}

/// V then S, x, y, z each.
fn array(n: &Nav) -> [f64; 6] {
    std::array::from_fn(|c| n.component(c))
}

impl Sampler<6> for OpenLoop<'_> {
    type Final = Nav;
    type Series = Series;
    type Curves = Decimated;

    const NAMES: [(&'static str, &'static str, &'static str); 6] = [
        ("velocity", "x", "m/s"),
        ("velocity", "y", "m/s"),
        ("velocity", "z", "m/s"),
        ("position", "x", "m"),
        ("position", "y", "m"),
        ("position", "z", "m"),
    ];
    const HORIZONTAL: [usize; 2] = [3, 5];

    fn simulation(&self) -> &Simulation {
        self.sim
    }

    fn plan(&self) -> &Plan {
        self.plan
    }

    fn duration(&self) -> f64 {
        self.scenario.duration
    }

    fn path<S: Sink<6>>(
        &self,
        sink: &mut S,
        cancel: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[f64; 6]> {
        run(self.scenario, &self.quiet, self.plan, 0, sink, cancel).map(|n| array(&n))
    }

    fn run<S: Sink<6>>(
        &self,
        seed: u64,
        sink: &mut S,
        cancel: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[f64; 6]> {
        run(self.scenario, self.sim, self.plan, seed, sink, cancel).map(|n| array(&n))
    }

    fn noise_lanes<const L: usize>(
        &self,
        seeds: [u64; L],
        grids: &mut [Grid<6>; L],
        cancel: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[[f64; 6]; L]> {
        noise_lanes::<L>(&self.noise_only, self.sim, self.plan, seeds, grids, cancel)
            .map(|ends| ends.map(|n| array(&n)))
    }

    fn envelope(&self, points: usize) -> Vec<[f64; 6]> {
        envelope(self.scenario, self.sim, self.plan, points)
    }

    fn grid_noise(&self, points: usize) -> GridNoise<6> {
        grid_noise(self.scenario, self.sim, self.plan, points)
    }

    fn final_of(x: &[f64; 6]) -> Nav {
        Nav {
            velocity: Vector3::new(x[0], x[1], x[2]),
            position: Vector3::new(x[3], x[4], x[5]),
        }
    }

    fn series(rows: &[[f64; 6]]) -> Series {
        Series::from_rows(rows)
    }

    fn curves(c: [Curve; 6]) -> Decimated {
        let [v0, v1, v2, s0, s1, s2] = c;
        Decimated {
            velocity: [v0, v1, v2],
            position: [s0, s1, s2],
        }
    }

    fn warnings(&self, _: &Decimated, _: &Decimated) -> Option<Vec<String>> {
        None
    }
}
