//! Lockstep noise runs of the open-loop model (docs/open-loop.md §8): a
//! Monte Carlo's runs integrate only their noise (the noiseless path is
//! shared, `Scenario::noise_only`), and L of them advance together,
//! sample by sample, through one angle recurrence.
//!
//! What the lanes share — the platform's angle, frame, measured turn and
//! δA of the noise-only scenario (zero) — is computed once a sample. Each
//! lane keeps its own generator streams, seeded as a lone run's, and its
//! own arithmetic in a lone run's order ([`integrator::run`](super::run)):
//!
//! `V_{k+1} = V_k + Δt·(d_k + d_{k+1})/2 + ΔV_white`, `S_{k+1} = S_k + Δt·(V_k + V_{k+1})/2`,
//!
//! with d the noise bias turned to the instrument frame; so a run's numbers
//! are a lone run's to the bit, whatever L. The state is laid out
//! lane-innermost, so the compiler pairs the lanes' arithmetic (f64x2 in
//! WASM SIMD and SSE2, wider natively where the target has it). Units: SI.

use nalgebra::Vector3;

use super::angles::Angles;
use super::noise::{self, Normals, Processes};
use super::sinks::{Grid, Sink};
use super::{Plan, Simulation};
use crate::model::nav::Nav;
use crate::model::rotation::Integrand;
use crate::scenario::Scenario;

/// How many runs share a loop. Callgrind, 8 runs of 10⁵ samples with
/// every noise term (the generator's share fixed at 177 M instructions):
/// 389 M instructions one by one, 345 M in twos, 329 M in fours, 319 M in
/// eights; four, as the INS lanes, where the lanes' state (nine f64 a
/// lane) still fits the vector registers.
pub const LANES: usize = 4;

/// A vector per lane: component i of lane l at `[i][l]`.
type Lanes<const L: usize> = [[f64; L]; 3];

/// The noise responses of L runs of `scn` (noise-only: its δA is zero),
/// from seeds `seeds` (each as a lone run draws it), each sampled into its
/// `grids`; V(T), S(T) of each, or `None` when `cancel` (polled every
/// 2^16 samples) says stop.
pub fn noise_lanes<const L: usize>(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    seeds: [u64; L],
    grids: &mut [Grid; L],
    cancel: &mut dyn FnMut(u64) -> bool,
) -> Option<[Nav; L]> {
    let frames = plan.integrands(scn, sim);
    let harmonics: Vec<_> = frames.iter().map(Integrand::harmonics).collect();
    let dt = plan.dt;
    let half = 0.5 * dt;
    let mut angles = Angles::new(&plan.profile, dt);
    let mut procs: [(Processes, Normals); L] = std::array::from_fn(|l| {
        let mut rng = noise::rng(seeds[l]);
        let proc = Processes::new(&sim.noise, dt, &mut rng);
        let normals = Normals::new(proc.slots(), &mut rng);
        (proc, normals)
    });
    let (has_bias, has_white) = (procs[0].0.has_bias(), procs[0].0.has_white());
    let (c0, s0) = angles.next();
    let mut f = angles.frame();
    let mut rot = frames[f].measured(c0, s0);
    let zero: Lanes<L> = [[0.0; L]; 3];
    let mut bias = zero;
    for (l, (proc, _)) in procs.iter().enumerate() {
        for (i, b) in proc.bias().into_iter().enumerate() {
            bias[i][l] = b;
        }
    }
    // The lanes' d: δA (shared) plus the noise bias, instrument frame.
    let with = |dq: Vector3<f64>, nb: &Lanes<L>| -> Lanes<L> {
        std::array::from_fn(|i| std::array::from_fn(|l| dq[i] + nb[i][l]))
    };
    let turned = |f: usize, rot: (f64, f64), x: &Lanes<L>, on: bool| {
        if on {
            frames[f].to_instrument_lanes(rot, x)
        } else {
            zero
        }
    };
    let mut d = with(harmonics[f].at(c0, s0), &turned(f, rot, &bias, has_bias));
    let (mut v, mut s) = (zero, zero);
    let record = |grids: &mut [Grid; L], k: u64, t: f64, v: &Lanes<L>, s: &Lanes<L>| {
        for (l, g) in grids.iter_mut().enumerate() {
            g.sample(
                k,
                t,
                &[v[0][l], v[1][l], v[2][l], s[0][l], s[1][l], s[2][l]],
            );
        }
    };
    record(grids, 0, 0.0, &v, &s);
    for k in 1..=plan.steps {
        if k & 0xFFFF == 0 && cancel(k) {
            return None;
        }
        let mut white = zero;
        if has_bias || has_white {
            for (l, (proc, normals)) in procs.iter_mut().enumerate() {
                let (w, b) = proc.step(normals.take());
                for i in 0..3 {
                    white[i][l] = w[i];
                    bias[i][l] = b[i];
                }
            }
        }
        let white = turned(f, rot, &white, has_white);
        let (c, sn) = angles.next();
        f = angles.frame();
        rot = frames[f].measured(c, sn);
        let d_next = with(harmonics[f].at(c, sn), &turned(f, rot, &bias, has_bias));
        for i in 0..3 {
            for l in 0..L {
                let v_next = v[i][l] + (d[i][l] + d_next[i][l]) * half + white[i][l];
                s[i][l] += (v[i][l] + v_next) * half;
                v[i][l] = v_next;
            }
        }
        d = d_next;
        if grids[0].next_k == k {
            let t = if k == plan.steps {
                scn.duration
            } else {
                k as f64 * dt
            };
            record(grids, k, t, &v, &s);
        }
    }
    Some(std::array::from_fn(|l| Nav {
        velocity: Vector3::new(v[0][l], v[1][l], v[2][l]),
        position: Vector3::new(s[0][l], s[1][l], s[2][l]),
    }))
}
