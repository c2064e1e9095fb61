//! Lockstep noise runs (docs/ins.md §7): a Monte Carlo's runs integrate
//! only their noise from zero (the noiseless path is shared), and L of
//! them advance together, sample by sample, through one angle recurrence.
//! Each lane keeps its own generator streams (run r's, as a lone run
//! draws them) and its own arithmetic, in the same order whatever L: a
//! run's numbers do not depend on how many share its loop. What the lanes
//! share — the platform's angle, frame and measured turn, the transition
//! Φ — is computed once a sample, and the step's matrix-vector products
//! over the lanes are laid out lane-innermost, so the compiler pairs them
//! (f64x2 in WASM SIMD, wider natively).
//!
//! One step of a lane, in the scaled state y (as [`Sampled::step`](crate::models::ins::Sampled)):
//! `y_{k+1} = Φ·(y_k + Δt/2·b_k) + Δt/2·b_{k+1} + w_k`, with b the noise
//! biases' forcing at the sample's measured angle and w the step's white
//! increments at its start. Units: SI outside, scaled inside.

use super::{gyro_seed, Setup};
use crate::models::ins::{NavForcing, State, STATE};
use crate::sim::angles::Angles;
use crate::sim::noise::{self, Normals, Processes};
use crate::sim::sinks::{Grid, Sink};

/// The scaled forcing's rows that noise reaches: φ_N, φ_E, φ_D, δv_N, δv_E.
const FORCED: usize = 5;

/// One lane's noise: the accelerometers' and gyros' processes and normals.
struct Lane {
    acc: Processes,
    acc_normals: Normals,
    gyro: Processes,
    gyro_normals: Normals,
}

impl Lane {
    fn new(setup: &Setup, seed: u64) -> Lane {
        let dt = setup.plan.dt;
        let mut acc_rng = noise::rng(seed);
        let acc = Processes::new(&setup.acc_noise, dt, &mut acc_rng);
        let acc_normals = Normals::new(acc.slots(), &mut acc_rng);
        let mut gyro_rng = noise::rng(gyro_seed(seed));
        let gyro = Processes::new(&setup.sim.noise.gyro.as_processes(), dt, &mut gyro_rng);
        let gyro_normals = Normals::new(gyro.slots(), &mut gyro_rng);
        Lane {
            acc,
            acc_normals,
            gyro,
            gyro_normals,
        }
    }
}

/// (−δω_N, −δω_E, −δω_D, δf_N/√(gR), δf_E/√(gR)): the scaled forcing's
/// first five rows (`Sampled::scaled_forcing`).
#[inline(always)]
fn scaled(u: &NavForcing, inv_v: f64) -> [f64; FORCED] {
    [-u[2], -u[3], -u[4], u[0] * inv_v, u[1] * inv_v]
}

/// `scaled` of L lanes (rows, lanes innermost).
#[inline(always)]
fn scaled_lanes<const L: usize>(u: &[[f64; L]; 5], inv_v: f64) -> [[f64; L]; FORCED] {
    [
        u[2].map(|x| -x),
        u[3].map(|x| -x),
        u[4].map(|x| -x),
        u[0].map(|x| x * inv_v),
        u[1].map(|x| x * inv_v),
    ]
}

impl Setup<'_> {
    /// The noise responses of L runs from zero, seeds `seeds` (a lone
    /// run's streams each), each sampled into its `grids`; x(T) of each,
    /// or `None` when `cancel` (polled every 2^16 samples) says stop.
    pub fn noise_lanes<const L: usize>(
        &self,
        seeds: [u64; L],
        grids: &mut [Grid<STATE>; L],
        cancel: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[State; L]> {
        let (plan, model) = (self.plan, &self.model);
        let h = 0.5 * plan.dt;
        let inv_v = 1.0 / model.velocity_unit();
        let scale = model.unscaled(&State::repeat(1.0));
        let phi = *model.transition();
        let mut lanes: [Lane; L] = std::array::from_fn(|l| Lane::new(self, seeds[l]));
        let mut angles = Angles::new(&plan.profile, plan.dt);
        let first = angles.next();
        let mut f = angles.frame();
        let mut rot = self.measured(f, first);
        // y and b per state row, lanes innermost (b's last two rows are 0).
        let mut y = [[0.0f64; L]; STATE];
        let mut b = [[0.0f64; L]; FORCED];
        for (l, lane) in lanes.iter().enumerate() {
            let b0 = scaled(
                &self.to_nav(f, rot, lane.acc.bias(), lane.gyro.bias()),
                inv_v,
            );
            for i in 0..FORCED {
                b[i][l] = b0[i];
            }
        }
        let record = |grids: &mut [Grid<STATE>; L], k: u64, t: f64, y: &[[f64; L]; STATE]| {
            for (l, g) in grids.iter_mut().enumerate() {
                let x: [f64; STATE] = std::array::from_fn(|i| y[i][l] * scale[i]);
                g.sample(k, t, &x);
            }
        };
        record(grids, 0, 0.0, &y);
        for k in 1..=plan.steps {
            if k & 0xFFFF == 0 && cancel(k) {
                return None;
            }
            let cs = angles.next();
            let f_next = angles.frame();
            let rot_next = self.measured(f_next, cs);
            // Each lane's white increments (at the step's start) and its
            // biases' forcing at the step's end, turned lane by lane in
            // loops over the lanes.
            let mut errors = [[[0.0f64; L]; 3]; 4];
            for (l, lane) in lanes.iter_mut().enumerate() {
                let (wa, ba) = lane.acc.step(lane.acc_normals.take());
                let (wg, bg) = lane.gyro.step(lane.gyro_normals.take());
                for (e, x) in errors.iter_mut().zip([wa, wg, ba, bg]) {
                    for i in 0..3 {
                        e[i][l] = x[i];
                    }
                }
            }
            let [wa, wg, ba, bg] = &errors;
            let white = scaled_lanes(&self.to_nav_lanes(f, rot, wa, wg), inv_v);
            let b_next = scaled_lanes(&self.to_nav_lanes(f_next, rot_next, ba, bg), inv_v);
            (f, rot) = (f_next, rot_next);
            // z = y + h·b, then y = Φ·z + h·b_next + w, lane by lane in the
            // innermost loops.
            let mut z = y;
            for i in 0..FORCED {
                for l in 0..L {
                    z[i][l] += h * b[i][l];
                }
            }
            for (i, yi) in y.iter_mut().enumerate() {
                let mut acc = [0.0f64; L];
                for (j, zj) in z.iter().enumerate() {
                    let p = phi[(i, j)];
                    for l in 0..L {
                        acc[l] += p * zj[l];
                    }
                }
                if i < FORCED {
                    for l in 0..L {
                        acc[l] += h * b_next[i][l] + white[i][l];
                    }
                }
                *yi = acc;
            }
            b = b_next;
            if grids[0].next_k == k {
                let t = if k == plan.steps {
                    self.scenario.duration
                } else {
                    k as f64 * plan.dt
                };
                record(grids, k, t, &y);
            }
        }
        Some(std::array::from_fn(|l| {
            State::from_fn(|i, _| y[i][l] * scale[i])
        }))
    }
}
