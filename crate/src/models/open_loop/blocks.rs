//! The noiseless open-loop run in blocks (docs/open-loop.md §7): V's
//! increments Δt·(δA_k + δA_{k+1})/2 a window of the angle recurrence at a
//! time (`Increments`), and their trapezoid sums in sample order into a
//! sink (`Sums`). One thread runs both in turn (`blocks`); the pipeline
//! runs them on two. Every operation is the sample loop's on the same
//! values, so the numbers are, to the bit. Units: SI.

use nalgebra::Vector3;

use crate::nav::Nav;
use crate::rotation::Harmonics;
use crate::sim::angles::{Angles, RESYNC, WINDOWS};
use crate::sim::sinks::{Clock, Sink};

/// V and S as a sink's six components.
#[inline(always)]
pub(crate) fn six(v: &Vector3<f64>, s: &Vector3<f64>) -> [f64; 6] {
    [v.x, v.y, v.z, s.x, s.y, s.z]
}

/// Samples in a block: a window of the angles at most.
const BLOCK: usize = RESYNC as usize;

/// V's increments Δt·(δA_k + δA_{k+1})/2 of a noiseless run, a window of
/// the angles at a time (the first half of its block loop, [`blocks`]):
/// the angles of up to four windows side by side, then δA from its
/// harmonics over each window (loops the compiler pairs), then the
/// increments.
pub(crate) struct Increments<'a> {
    angles: Angles<'a>,
    harmonics: Vec<Harmonics>,
    /// δA at the last sample done, k.
    d: Vector3<f64>,
    k: u64,
    steps: u64,
    /// Δt/2 (s).
    half: f64,
    c: [f64; WINDOWS * BLOCK],
    sn: [f64; WINDOWS * BLOCK],
    da: [[f64; BLOCK]; 3],
}

impl<'a> Increments<'a> {
    /// From sample 0, whose δA is `d`, to sample `steps`, Δt apart.
    pub(crate) fn new(
        angles: Angles<'a>,
        harmonics: Vec<Harmonics>,
        d: Vector3<f64>,
        steps: u64,
        dt: f64,
    ) -> Self {
        Increments {
            angles,
            harmonics,
            d,
            k: 0,
            steps,
            half: 0.5 * dt,
            c: [0.0; WINDOWS * BLOCK],
            sn: [0.0; WINDOWS * BLOCK],
            da: [[0.0; BLOCK]; 3],
        }
    }

    /// The increments of the samples after the last done, axis i's into
    /// `inc[i]` (all as long), as many as fit up to the run's end: returns
    /// how many (0 at the end).
    pub(crate) fn fill(&mut self, inc: [&mut [f64]; 3]) -> usize {
        let half = self.half;
        let room = inc[0].len();
        let [i0, i1, i2] = inc;
        let mut n = 0;
        while self.k < self.steps {
            let left = (self.steps - self.k) as usize;
            let m = (room - n).min(WINDOWS * BLOCK).min(left);
            if m == 0 || (m < WINDOWS * BLOCK && m < left) {
                // Room for less than four windows: the next call's.
                break;
            }
            let windows = self.angles.fill(&mut self.c[..m], &mut self.sn[..m]);
            for win in windows.iter() {
                debug_assert!(win.len <= BLOCK);
                let len = win.len.min(BLOCK);
                let (c, sn) = (&self.c[win.at..][..len], &self.sn[win.at..][..len]);
                let h = self.harmonics[win.frame].coefficients();
                let da = &mut self.da;
                for (j, (&c, &s)) in c.iter().zip(sn).enumerate() {
                    let (c2, s2) = (c * c - s * s, 2.0 * c * s);
                    for (i, da) in da.iter_mut().enumerate() {
                        da[j] = h[0][i] + h[1][i] * c + h[2][i] * s + h[3][i] * c2 + h[4][i] * s2;
                    }
                }
                let at = n + win.at;
                for (i, inc) in [&mut *i0, &mut *i1, &mut *i2].into_iter().enumerate() {
                    let (inc, da) = (&mut inc[at..at + len], &da[i][..len]);
                    inc[0] = (self.d[i] + da[0]) * half;
                    for j in 1..len {
                        inc[j] = (da[j - 1] + da[j]) * half;
                    }
                    self.d[i] = da[len - 1];
                }
            }
            let filled = windows.len();
            n += filled;
            self.k += filled as u64;
        }
        n
    }
}

/// The trapezoid sums of a noiseless run in sample order (the second half
/// of its block loop): `V_{k+1} = V_k + inc_k`,
/// `S_{k+1} = S_k + Δt·(V_k + V_{k+1})/2`, the three axes' chains side by
/// side, a block at a time into the sink.
pub(crate) struct Sums {
    v: [f64; 3],
    s: [f64; 3],
    /// The last sample summed.
    k: u64,
    clock: Clock,
    out: [[f64; BLOCK]; 6],
}

impl Sums {
    /// From sample 0, V = S = 0.
    pub(crate) fn new(clock: Clock) -> Sums {
        Sums {
            v: [0.0; 3],
            s: [0.0; 3],
            k: 0,
            clock,
            out: [[0.0; BLOCK]; 6],
        }
    }

    /// Sums the samples after the last, axis i's increments in `inc[i]`
    /// (all as long), feeding `sink`; false if `cancel` said stop (polled
    /// where the sample loop polls it, at every 2^16th sample).
    pub(crate) fn add<S: Sink>(
        &mut self,
        inc: [&[f64]; 3],
        sink: &mut S,
        cancel: &mut dyn FnMut(u64) -> bool,
    ) -> bool {
        let multiple = (self.k + inc[0].len() as u64) & !0xFFFF;
        if multiple > self.k && cancel(multiple) {
            return false;
        }
        let half = 0.5 * self.clock.dt;
        // In registers through the loop, not through `self`.
        let ([mut v0, mut v1, mut v2], [mut s0, mut s1, mut s2]) = (self.v, self.s);
        let [o0, o1, o2, o3, o4, o5] = &mut self.out;
        for ((i0, i1), i2) in inc[0]
            .chunks(BLOCK)
            .zip(inc[1].chunks(BLOCK))
            .zip(inc[2].chunks(BLOCK))
        {
            let n = i0.len().min(i1.len()).min(i2.len()).min(BLOCK);
            for j in 0..n {
                let v_next = v0 + i0[j];
                s0 += (v0 + v_next) * half;
                v0 = v_next;
                let v_next = v1 + i1[j];
                s1 += (v1 + v_next) * half;
                v1 = v_next;
                let v_next = v2 + i2[j];
                s2 += (v2 + v_next) * half;
                v2 = v_next;
                (o0[j], o1[j], o2[j], o3[j], o4[j], o5[j]) = (v0, v1, v2, s0, s1, s2);
            }
            let rows = [&o0[..n], &o1[..n], &o2[..n], &o3[..n], &o4[..n], &o5[..n]];
            sink.samples(self.k + 1, self.clock, rows);
            self.k += n as u64;
        }
        (self.v, self.s) = ([v0, v1, v2], [s0, s1, s2]);
        true
    }

    /// V and S at the last sample summed.
    pub(crate) fn nav(&self) -> Nav {
        Nav {
            velocity: self.v.into(),
            position: self.s.into(),
        }
    }
}

/// `run_split`'s loop for a run without noise or a second sink, a block of
/// samples at a time: [`Increments`], then [`Sums`]. The numbers are the
/// sample loop's: the same operations on the same values, less the noise
/// terms' additions of +0, which change nothing here (V and S start at +0
/// and a sum is −0 only when both its terms are, so they never are −0,
/// and ±0 added to them leaves them as they are).
pub(crate) fn blocks<S: Sink>(
    mut increments: Increments,
    mut sums: Sums,
    sink: &mut S,
    cancel: &mut dyn FnMut(u64) -> bool,
) -> Option<Nav> {
    let mut inc = [[0.0; WINDOWS * BLOCK]; 3];
    loop {
        let [i0, i1, i2] = &mut inc;
        let n = increments.fill([i0, i1, i2]);
        if n == 0 {
            return Some(sums.nav());
        }
        if !sums.add([&inc[0][..n], &inc[1][..n], &inc[2][..n]], sink, cancel) {
            return None;
        }
    }
}
