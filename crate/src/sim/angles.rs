//! The platform angle at the samples — the angle of the gimbal axis the
//! current segment turns, its frame `frame()` — as e^{iθ_{k+1}} =
//! e^{iθ_k}·e^{iΔθ_k}, a complex recurrence along the scheme's profile (with a chirp factor
//! e^{iα·Δt²} under constant acceleration α), recomputed exactly from the
//! profile every 256 samples and at every segment boundary, so rounding
//! never accumulates over more than 256 products. Angles in rad, times in s.

use crate::scheme::{Profile, Segment};

/// e^{iθ_k} for k = 0, 1, 2, … along a profile.
#[derive(Clone)]
pub(crate) struct Angles<'a> {
    profile: &'a Profile,
    dt: f64,
    k: u64,
    // The current segment, its start time, the pose at its start and its
    // turning axis's angle then; `next` indexes prefix then cycle.
    pub(crate) seg: Segment,
    seg_start: f64,
    pose: [f64; 2],
    seg_theta: f64,
    next: usize,
    z: (f64, f64),
    w: (f64, f64),
    chirp: (f64, f64),
    exact_in: u64,
}

pub(crate) const RESYNC: u64 = 256;

/// The windows [`Angles::fill`] fills at most.
pub(crate) const WINDOWS: usize = 4;

/// Samples `at..at + len` of a buffer `Angles::fill` filled, all in the
/// profile's frame `frame`.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Window {
    pub at: usize,
    pub len: usize,
    pub frame: usize,
}

/// What `Angles::fill` filled: its first `count` windows.
pub(crate) struct Windows {
    window: [Window; WINDOWS],
    count: usize,
}

impl Windows {
    pub(crate) fn iter(&self) -> impl Iterator<Item = &Window> {
        self.window[..self.count].iter()
    }

    /// The samples filled.
    pub(crate) fn len(&self) -> usize {
        self.window[..self.count].iter().map(|w| w.len).sum()
    }
}

pub(crate) fn mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

pub(crate) fn cis(x: f64) -> (f64, f64) {
    let (s, c) = crate::math::sin_cos(x);
    (c, s)
}

impl<'a> Angles<'a> {
    pub(crate) fn new(profile: &'a Profile, dt: f64) -> Angles<'a> {
        let mut a = Angles {
            profile,
            dt,
            k: 0,
            seg: Segment {
                frame: 0,
                duration: 0.0,
                rate: 0.0,
                acceleration: 0.0,
            },
            seg_start: 0.0,
            pose: profile.start,
            seg_theta: 0.0,
            next: 0,
            z: (1.0, 0.0),
            w: (1.0, 0.0),
            chirp: (1.0, 0.0),
            exact_in: 0,
        };
        a.advance_segment();
        a
    }

    fn segment(&self, i: usize) -> Segment {
        let p = self.profile;
        if i < p.prefix.len() {
            p.prefix[i]
        } else {
            p.cycle[(i - p.prefix.len()) % p.cycle.len()]
        }
    }

    fn advance_segment(&mut self) {
        let old = self.seg;
        // The placeholder before the first segment has a zero duration.
        self.pose[self.axis()] +=
            old.rate * old.duration + 0.5 * old.acceleration * old.duration * old.duration;
        self.seg_start += old.duration;
        self.seg = self.segment(self.next);
        self.next += 1;
        self.seg_theta = self.pose[self.axis()];
    }

    fn axis(&self) -> usize {
        self.profile.frames[self.seg.frame].axis.index()
    }

    /// The frame (index into the profile's) of the sample `next` last
    /// gave: between resyncs every sample lies in the current segment.
    #[inline(always)]
    pub(crate) fn frame(&self) -> usize {
        self.seg.frame
    }

    /// (cos θ_k, sin θ_k), then k += 1. Inlined into the sample loop; the
    /// exact recomputation, once every 256 samples, is not.
    #[inline(always)]
    pub(crate) fn next(&mut self) -> (f64, f64) {
        if self.exact_in == 0 {
            self.resync();
        }
        let out = self.z;
        self.z = mul(self.z, self.w);
        self.w = mul(self.w, self.chirp);
        self.exact_in -= 1;
        self.k += 1;
        out
    }

    /// `next` for up to [`WINDOWS`] windows, a window being the samples
    /// from one exact recomputation of the recurrence to the next, as many
    /// whole ones as fit in `c` and `s` (their lengths equal; the first
    /// cut short if it does not fit): fills them with cos θ, sin θ and
    /// returns the windows, in order, each in one segment. The numbers are
    /// `next`'s; the windows' recurrences, independent of each other, run
    /// side by side where they are as long (a product's latency is most of
    /// a sample's cost).
    pub(crate) fn fill(&mut self, c: &mut [f64], s: &mut [f64]) -> Windows {
        let mut out = Windows {
            window: [Window::default(); WINDOWS],
            count: 0,
        };
        let mut starts = [((0.0, 0.0), (0.0, 0.0), (0.0, 0.0)); WINDOWS];
        let mut at = 0;
        // A window recomputed but left for the next call.
        let mut next = None;
        while at < c.len() && out.count < WINDOWS {
            if self.exact_in == 0 {
                self.resync();
            }
            let len = (c.len() - at).min(self.exact_in as usize);
            if out.count > 0 && len < self.exact_in as usize {
                // A window cut short would put the later ones out of step.
                next = Some((self.z, self.w, self.chirp));
                break;
            }
            starts[out.count] = (self.z, self.w, self.chirp);
            out.window[out.count] = Window {
                at,
                len,
                frame: self.seg.frame,
            };
            out.count += 1;
            self.exact_in -= len as u64;
            self.k += len as u64;
            at += len;
        }
        let ws = &out.window[..out.count];
        let steady = starts[..out.count]
            .iter()
            .all(|&(_, w, chirp)| chirp == (1.0, 0.0) && w.0 != 0.0 && w.1 != 0.0);
        if out.count == WINDOWS && steady && ws.iter().all(|w| w.len == ws[0].len) {
            // No acceleration: w·1 is w to the bit (w·(1, 0) adds ±0 to
            // w's nonzero parts) and needs no multiplying.
            let n = ws[0].len;
            let mut z: [_; WINDOWS] = std::array::from_fn(|i| starts[i].0);
            let w: [_; WINDOWS] = std::array::from_fn(|i| starts[i].1);
            for j in 0..n {
                for i in 0..WINDOWS {
                    (c[i * n + j], s[i * n + j]) = z[i];
                    z[i] = mul(z[i], w[i]);
                }
            }
            (self.z, self.w) = (z[WINDOWS - 1], w[WINDOWS - 1]);
        } else {
            for (win, &(mut z, mut w, chirp)) in ws.iter().zip(&starts) {
                let span = win.at..win.at + win.len;
                for (c, s) in c[span.clone()].iter_mut().zip(&mut s[span]) {
                    (*c, *s) = z;
                    z = mul(z, w);
                    w = mul(w, chirp);
                }
                (self.z, self.w) = (z, w);
            }
        }
        if let Some((z, w, chirp)) = next {
            (self.z, self.w, self.chirp) = (z, w, chirp);
        }
        out
    }

    /// The platform's rate (rad/s) at the sample `next` last gave: between
    /// resyncs every sample lies in the current segment.
    #[inline(always)]
    pub(crate) fn rate_last(&self) -> f64 {
        let t = (self.k - 1) as f64 * self.dt;
        self.seg.rate + self.seg.acceleration * (t - self.seg_start)
    }

    /// The time of the sample `next` last gave (s).
    #[inline(always)]
    pub(crate) fn t_last(&self) -> f64 {
        (self.k - 1) as f64 * self.dt
    }

    /// Whether half a step either side of the sample `next` last gave
    /// reaches out of its segment (where the rate may jump).
    #[inline(always)]
    pub(crate) fn straddles(&self) -> bool {
        let (t, h) = (self.t_last(), 0.5 * self.dt);
        t - h < self.seg_start || t + h > self.seg_end()
    }

    pub(crate) fn seg_end(&self) -> f64 {
        self.seg_start + self.seg.duration
    }

    /// Moves to the segment holding t (t not before the current one).
    pub(crate) fn seek(&mut self, t: f64) {
        while t >= self.seg_end() {
            self.advance_segment();
        }
    }

    /// θ at t, for t in the current segment.
    pub(crate) fn theta_at(&self, t: f64) -> f64 {
        let (tau, s) = (t - self.seg_start, self.seg);
        self.seg_theta + s.rate * tau + 0.5 * s.acceleration * tau * tau
    }

    /// θ_k, its step and chirp factors recomputed from the profile.
    #[inline(never)]
    fn resync(&mut self) {
        let t = self.span();
        let (tau, seg) = (t - self.seg_start, self.seg);
        self.z = cis(self.theta_at(t));
        let dt = self.dt;
        self.w = cis((seg.rate + seg.acceleration * tau) * dt + 0.5 * seg.acceleration * dt * dt);
        self.chirp = cis(seg.acceleration * dt * dt);
    }

    /// A resync's bookkeeping: to sample k's segment, and how many samples
    /// the recurrence runs before the next (the sample past a segment's
    /// end is recomputed exactly). Returns t_k.
    fn span(&mut self) -> f64 {
        let t = self.k as f64 * self.dt;
        self.seek(t);
        let left = ((self.seg_end() - t) / self.dt).floor();
        self.exact_in = if left.is_finite() {
            (left as u64).clamp(1, RESYNC)
        } else {
            RESYNC
        };
        t
    }
}

/// (cos θ_k, sin θ_k) for k < count, as the simulator generates them (the
/// tests check the recurrence against `Profile::at`).
pub fn platform_angles(profile: &Profile, dt: f64, count: usize) -> Vec<(f64, f64)> {
    let mut a = Angles::new(profile, dt);
    (0..count).map(|_| a.next()).collect()
}
