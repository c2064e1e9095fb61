//! One sampled run (docs/open-loop.md §7): at each sample k (t_k = k·Δt,
//! Δt = T/n, n = round(T·f_s)) the platform's true angle θ_k comes from the
//! scheme, the triad's error is δA(θ_k) (`model::rotation`, with the axis
//! tilt) plus its noise bias b_k rotated to the instrument frame by
//! `Ĉᵀ = C(θ_k)ᵀ·C(Δφ)ᵀ`, and the trapezoidal rule integrates it twice,
//! second order in Δt:
//!
//! `V_{k+1} = V_k + Δt·(δA_k + δA_{k+1})/2 + ΔV_white`, `S_{k+1} = S_k + Δt·(V_k + V_{k+1})/2`,
//!
//! the white noise entering as a velocity increment per step, rotated like
//! the bias. On a two-axis gimbal each segment's frame has its own δA
//! and turn (`model::gimbal`), θ_k then the angle of the axis turning.
//! Memory is O(1): every sample goes to a [`Sink`]. Units: SI.

use nalgebra::Vector3;

use super::angles::{Angles, RESYNC, WINDOWS};
use super::noise::{self, Processes};
use super::sinks::{Clock, Discard, Sink};
use super::{Plan, Simulation};
use crate::model::nav::Nav;
use crate::model::rotation::Integrand;
use crate::scenario::Scenario;

/// Runs one simulation, feeding every sample to `sink`; returns V(T), S(T).
/// `cancel` is polled every 2^16 samples and stops the run when it says so.
pub fn run<S: Sink>(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    seed: u64,
    sink: &mut S,
    cancel: &mut dyn FnMut(u64) -> bool,
) -> Option<Nav> {
    run_split(scn, sim, plan, seed, sink, &mut Discard, cancel)
}

/// As `run`, and feeds `quiet` the noiseless path, integrated in the same
/// loop from the same δA without the noise (the numbers a noiseless run
/// gives, to the bit: its noise terms are exact zeros).
pub fn run_split<S: Sink, Q: Sink>(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    seed: u64,
    sink: &mut S,
    quiet: &mut Q,
    cancel: &mut dyn FnMut(u64) -> bool,
) -> Option<Nav> {
    run_from(
        scn,
        sim,
        plan,
        seed,
        Start::default(),
        plan.steps,
        sink,
        quiet,
        cancel,
    )
}

/// Where a stretch of a run starts: sample k and V, S there (by default
/// the run's own start: 0, and zero).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Start {
    pub k: u64,
    pub state: Nav,
}

/// Samples `start.k..=end` of a noiseless run (`sim.noise` zero), from the
/// state at `start.k`, which must be a sample where the angles are
/// recomputed exactly ([`Angles::from_resync`]); sample `start.k` itself
/// goes to the sinks only when it is 0 (otherwise it ended the stretch
/// before). The numbers are those of the whole run over the same samples,
/// to the bit: the angles are, and so is every operation after them.
/// Returns V, S at `end`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn run_from<S: Sink, Q: Sink>(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    seed: u64,
    start: Start,
    end: u64,
    sink: &mut S,
    quiet: &mut Q,
    cancel: &mut dyn FnMut(u64) -> bool,
) -> Option<Nav> {
    let frames = plan.integrands(scn, sim);
    let harmonics: Vec<_> = frames.iter().map(Integrand::harmonics).collect();
    let dt = plan.dt;
    let (mut angles, k0) = Angles::from_resync(&plan.profile, dt, start.k);
    debug_assert!(k0 == start.k, "a stretch starts where the angles resync");
    // A noisy stretch would restart its streams.
    debug_assert!(k0 == 0 || sim.noise.is_zero());
    let mut rng = noise::rng(seed);
    let mut proc = Processes::new(&sim.noise, dt, &mut rng);
    let (has_bias, has_white) = (proc.has_bias(), proc.has_white());
    let mut normals = noise::Normals::new(proc.slots(), &mut rng);
    let (mut v, mut s) = (start.state.velocity, start.state.position);
    let (c0, s0) = angles.next();
    let mut f = angles.frame();
    let mut b = Vector3::from(proc.bias());
    let mut rot = frames[f].measured(c0, s0);
    let noise_bias = |f: usize, rot: (f64, f64), b: Vector3<f64>| {
        if has_bias {
            frames[f].to_instrument(rot, b)
        } else {
            Vector3::zeros()
        }
    };
    let mut dq = harmonics[f].at(c0, s0);
    let mut d = dq + noise_bias(f, rot, b);
    let (mut vq, mut sq) = (v, s);
    if k0 == 0 {
        sink.sample(0, 0.0, &six(&v, &s));
        quiet.sample(0, 0.0, &six(&vq, &sq));
    }
    let half = 0.5 * dt;
    if !has_bias && !has_white && !Q::USED {
        let clock = Clock {
            dt,
            steps: plan.steps,
            duration: scn.duration,
        };
        let state = Nav {
            velocity: v,
            position: s,
        };
        let start = Start { k: k0, state };
        return blocks(&mut angles, &harmonics, dq, start, end, clock, sink, cancel);
    }
    for k in k0 + 1..=end {
        if k & 0xFFFF == 0 && cancel(k) {
            return None;
        }
        let white = if has_bias || has_white {
            let (w, bias) = proc.step(normals.take());
            if has_bias {
                b = Vector3::from(bias);
            }
            if has_white {
                frames[f].to_instrument(rot, Vector3::from(w))
            } else {
                Vector3::zeros()
            }
        } else {
            Vector3::zeros()
        };
        let (c, sn) = angles.next();
        f = angles.frame();
        rot = frames[f].measured(c, sn);
        let dq_next = harmonics[f].at(c, sn);
        let d_next = dq_next + noise_bias(f, rot, b);
        let v_next = v + (d + d_next) * half + white;
        s += (v + v_next) * half;
        v = v_next;
        d = d_next;
        let t = if k == plan.steps {
            scn.duration
        } else {
            k as f64 * dt
        };
        sink.sample(k, t, &six(&v, &s));
        if Q::USED {
            let vq_next = vq + (dq + dq_next) * half;
            sq += (vq + vq_next) * half;
            vq = vq_next;
            dq = dq_next;
            quiet.sample(k, t, &six(&vq, &sq));
        }
    }
    Some(Nav {
        velocity: v,
        position: s,
    })
}

/// V and S as a sink's six components.
#[inline(always)]
fn six(v: &Vector3<f64>, s: &Vector3<f64>) -> [f64; 6] {
    [v.x, v.y, v.z, s.x, s.y, s.z]
}

/// Samples in a block: a window of the angles at most.
const BLOCK: usize = RESYNC as usize;

/// `run_from`'s loop for a run without noise or a second sink, a block of
/// samples at a time: the angles, then δA at each (loops the compiler
/// pairs), then the two trapezoid sums in sample order, then the sink.
/// The numbers are the sample loop's: the same operations on the same
/// values, less the noise terms' additions of +0, which change nothing
/// here (V and S start at +0 and a sum is −0 only when both its terms
/// are, so they never are −0, and ±0 added to them leaves them as they
/// are). `d` is δA at sample `start.k`.
#[allow(clippy::too_many_arguments)]
fn blocks<S: Sink>(
    angles: &mut Angles,
    harmonics: &[crate::model::rotation::Harmonics],
    mut d: Vector3<f64>,
    start: Start,
    end: u64,
    clock: Clock,
    sink: &mut S,
    cancel: &mut dyn FnMut(u64) -> bool,
) -> Option<Nav> {
    let half = 0.5 * clock.dt;
    let (mut v, mut s) = (start.state.velocity, start.state.position);
    let mut k = start.k;
    let (mut c, mut sn) = ([0.0; WINDOWS * BLOCK], [0.0; WINDOWS * BLOCK]);
    let (mut da, mut inc) = ([[0.0; BLOCK]; 3], [[0.0; BLOCK]; 3]);
    let mut out = [[0.0; BLOCK]; 6];
    while k < end {
        let m = c.len().min((end - k) as usize);
        let windows = angles.fill(&mut c[..m], &mut sn[..m]);
        let filled = windows.len() as u64;
        // Cancellation is polled where the sample loop polls it.
        let multiple = (k + filled) & !0xFFFF;
        if multiple > k && cancel(multiple) {
            return None;
        }
        for win in windows.iter() {
            let (c, sn) = (&c[win.at..][..win.len], &sn[win.at..][..win.len]);
            debug_assert!(win.len <= BLOCK);
            let n = win.len.min(BLOCK);
            let h = harmonics[win.frame].coefficients();
            for (j, (&c, &s)) in c.iter().zip(sn).enumerate() {
                let (c2, s2) = (c * c - s * s, 2.0 * c * s);
                for (i, da) in da.iter_mut().enumerate() {
                    da[j] = h[0][i] + h[1][i] * c + h[2][i] * s + h[3][i] * c2 + h[4][i] * s2;
                }
            }
            // V's increments Δt·(δA_k + δA_{k+1})/2, then the sums in
            // sample order, the three axes side by side (chains the
            // processor overlaps).
            for (i, (inc, da)) in inc.iter_mut().zip(&da).enumerate() {
                inc[0] = (d[i] + da[0]) * half;
                for j in 1..n {
                    inc[j] = (da[j - 1] + da[j]) * half;
                }
                d[i] = da[n - 1];
            }
            let ([v0, v1, v2], [s0, s1, s2]) = (&mut v.data.0[0], &mut s.data.0[0]);
            let [i0, i1, i2] = &inc;
            let [o0, o1, o2, o3, o4, o5] = &mut out;
            for j in 0..n {
                let v_next = *v0 + i0[j];
                *s0 += (*v0 + v_next) * half;
                *v0 = v_next;
                let v_next = *v1 + i1[j];
                *s1 += (*v1 + v_next) * half;
                *v1 = v_next;
                let v_next = *v2 + i2[j];
                *s2 += (*v2 + v_next) * half;
                *v2 = v_next;
                (o0[j], o1[j], o2[j], o3[j], o4[j], o5[j]) = (*v0, *v1, *v2, *s0, *s1, *s2);
            }
            sink.samples(k + 1, clock, std::array::from_fn(|i| &out[i][..n]));
            k += n as u64;
        }
    }
    Some(Nav {
        velocity: v,
        position: s,
    })
}
