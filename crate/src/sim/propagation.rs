//! A linear system's covariance carried through a run, exactly: the map
//! of m steps `P ↦ Φ·P·Φᵀ + Q` ([`Block`]), m steps of a time-invariant
//! step composed by binary powers (`Blocks`), the maps of whole ramps
//! that a scheme's cycles repeat (`Ramps`), and the walk over a run's
//! samples that takes constant-rate stretches whole and reads the grid
//! (`walk`). Each model's envelope supplies its own step; units are the
//! model's.

use nalgebra::SMatrix;

use super::angles::Angles;
use super::Plan;

/// The covariance map of m steps, `P ↦ Φ·P·Φᵀ + Q`.
#[derive(Clone, Copy)]
pub struct Block<const M: usize> {
    pub phi: SMatrix<f64, M, M>,
    pub q: SMatrix<f64, M, M>,
}

impl<const M: usize> Block<M> {
    /// No step: Φ = I, Q = 0.
    pub fn identity() -> Block<M> {
        Block {
            phi: SMatrix::identity(),
            q: SMatrix::zeros(),
        }
    }

    /// `self`, then `next`.
    pub fn then(&self, next: &Block<M>) -> Block<M> {
        Block {
            phi: next.phi * self.phi,
            q: next.phi * self.q * next.phi.transpose() + next.q,
        }
    }

    pub fn apply(&self, p: &SMatrix<f64, M, M>) -> SMatrix<f64, M, M> {
        self.phi * p * self.phi.transpose() + self.q
    }
}

/// Steps of one constant turn per step: a time-invariant system, so m
/// steps compose from the powers Φ^(2^j) by binary expansion, exactly (to
/// rounding). A few composed blocks are kept, as the grid's intervals
/// repeat two lengths.
pub(crate) struct Blocks<const M: usize> {
    powers: Vec<Block<M>>,
    kept: Vec<(u64, Block<M>)>,
    slot: usize,
}

const KEPT_BLOCKS: usize = 4;

impl<const M: usize> Blocks<M> {
    pub fn new(one: Block<M>) -> Blocks<M> {
        Blocks {
            powers: vec![one],
            kept: Vec::with_capacity(KEPT_BLOCKS),
            slot: 0,
        }
    }

    pub fn block(&mut self, m: u64) -> Block<M> {
        if let Some((_, b)) = self.kept.iter().find(|(n, _)| *n == m) {
            return *b;
        }
        let bits = 64 - m.leading_zeros() as usize;
        while self.powers.len() < bits {
            let last = self.powers[self.powers.len() - 1];
            self.powers.push(last.then(&last));
        }
        let mut out: Option<Block<M>> = None;
        for (j, p) in self.powers.iter().enumerate().take(bits) {
            if m >> j & 1 == 1 {
                out = Some(out.map_or(*p, |o| o.then(p)));
            }
        }
        let out = out.expect("m ≥ 1");
        if self.kept.len() < KEPT_BLOCKS {
            self.kept.push((m, out));
        } else {
            self.kept[self.slot] = (m, out);
            self.slot = (self.slot + 1) % KEPT_BLOCKS;
        }
        out
    }
}

/// The last sample k ≤ `steps` with k·Δt < `end` (as the simulator
/// assigns samples to segments), or `steps` when the segment outlasts T.
fn last_sample(end: f64, dt: f64, steps: u64) -> u64 {
    if end.is_nan() || end / dt > steps as f64 {
        return steps;
    }
    let mut last = ((end / dt).ceil() as u64).saturating_sub(1);
    while last > 0 && last as f64 * dt >= end {
        last -= 1;
    }
    while last < steps && ((last + 1) as f64 * dt) < end {
        last += 1;
    }
    last
}

/// Where the platform is at a sample: the gimbal frame (an index into the
/// profile's frames) and the angle θ of the axis it turns (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct At {
    pub frame: usize,
    pub theta: f64,
}

/// A covariance carried through a run by [`walk`]: whole stretches of a
/// constant-rate segment at once, other steps one by one, and read at the
/// grid's samples.
pub(crate) trait Propagation {
    /// `m` ≥ 1 steps from `from`, each turning the frame's axis by `d` (rad).
    fn steady(&mut self, from: At, d: f64, m: u64);
    /// One step turning the platform from `from` to `to`.
    fn step(&mut self, from: At, to: At);
    /// Grid point j is sample k, the platform at `at` (called once per grid
    /// point, in order; a sample may hold several when points > steps + 1).
    fn record(&mut self, j: usize, k: u64, at: At);
    /// The steps of an accelerating stretch through the poses `at` in
    /// turn; `whole` when they are every step of their segment (no grid
    /// point inside).
    fn ramp(&mut self, at: &[At], whole: bool) {
        let _ = whole;
        for w in at.windows(2) {
            self.step(w[0], w[1]);
        }
    }
}

/// Walks a run's samples segment by segment, not sample by sample: through
/// a constant-rate segment (fixed, continuous, a dwell, a cruise) in
/// `steady` stretches that end at grid points or at the segment's last
/// sample; accelerating segments and the steps that straddle a segment
/// boundary (by the exact turn across it) one `step` at a time. Grid point
/// j is sample ⌊j·steps/(points − 1)⌋, as `sinks::Grid` takes them.
pub(crate) fn walk(plan: &Plan, points: usize, p: &mut impl Propagation) {
    let dt = plan.dt;
    let grid_k = |j: usize| (j as u128 * plan.steps as u128 / (points as u128 - 1)) as u64;
    let mut j = 0usize;
    // Records every grid point at sample k; the next grid point's sample.
    let mut record = |p: &mut dyn FnMut(usize, u64), k: u64| {
        while j < points && grid_k(j) == k {
            p(j, k);
            j += 1;
        }
        if j < points {
            grid_k(j)
        } else {
            u64::MAX
        }
    };
    let mut angles = Angles::new(&plan.profile, dt);
    let at = |angles: &Angles, t: f64| At {
        frame: angles.seg.frame,
        theta: angles.theta_at(t),
    };
    let mut k = 0u64;
    let mut poses = Vec::new();
    let start = at(&angles, 0.0);
    let mut next = record(&mut |j, k| p.record(j, k, start), 0);
    while k < plan.steps {
        let seg = angles.seg;
        // The last sample in this segment (samples at t_k = k·Δt as the
        // simulator counts them), and at most the last one.
        let last = last_sample(angles.seg_end(), dt, plan.steps).max(k);
        if seg.acceleration == 0.0 {
            while k < last {
                let stop = last.min(next);
                p.steady(at(&angles, k as f64 * dt), seg.rate * dt, stop - k);
                k = stop;
                let here = at(&angles, k as f64 * dt);
                next = record(&mut |j, k| p.record(j, k, here), k);
            }
        } else {
            let first = k;
            while k < last {
                let stop = last.min(next);
                poses.clear();
                poses.extend((k..=stop).map(|i| at(&angles, i as f64 * dt)));
                p.ramp(&poses, k == first && stop == last);
                k = stop;
                let here = poses[poses.len() - 1];
                next = record(&mut |j, k| p.record(j, k, here), k);
            }
        }
        if k == plan.steps {
            break;
        }
        // The step out of the segment, by the exact turn across the boundary.
        let (t0, t1) = (k as f64 * dt, (k + 1) as f64 * dt);
        let from = at(&angles, t0);
        angles.seek(t1);
        let here = at(&angles, t1);
        p.step(from, here);
        k += 1;
        next = record(&mut |j, k| p.record(j, k, here), k);
    }
}

/// A model's noise system as maps, step by step: what [`intervals`]
/// composes between grid points. `steady` is `m` ≥ 1 steps from `from`,
/// each turning the frame's axis by `d` (rad); `step` one step from `from`
/// to `to`.
pub(crate) trait Steps<const M: usize> {
    fn steady(&mut self, from: At, d: f64, m: u64) -> Block<M>;
    fn step(&mut self, from: At, to: At) -> Block<M>;
    /// `acc`, then `next`: [`Block::then`], or the same with the zeros of
    /// the model's maps skipped.
    fn then(&self, acc: &Block<M>, next: &Block<M>) -> Block<M> {
        acc.then(next)
    }
    /// The model's kept ramps, when its step map depends on the frame and
    /// the turn alone ([`Ramps`]); `None` to take every ramp step by step.
    fn kept_ramps(&mut self) -> Option<&mut Ramps<M>> {
        None
    }
    /// A whole accelerating segment's steps through the poses `at`, as one
    /// map (a kept ramp's, or composed and kept), or `None` without
    /// [`Steps::kept_ramps`].
    fn segment(&mut self, at: &[At]) -> Option<Block<M>> {
        let mut ramps = std::mem::take(self.kept_ramps()?);
        let b = ramps.map(at, || self.chain(at));
        *self.kept_ramps().expect("kept above") = ramps;
        Some(b)
    }
    /// The steps through the poses `at`, composed in order.
    fn chain(&mut self, at: &[At]) -> Block<M> {
        let mut acc = self.step(at[0], at[1]);
        for w in at[1..].windows(2) {
            let b = self.step(w[0], w[1]);
            acc = self.then(&acc, &b);
        }
        acc
    }
}

/// The maps of whole accelerating segments, for a model whose step map
/// depends on the frame and the turn over the step alone (its state
/// carried in the frame of the current sample): a scheme's cycles repeat
/// their ramps, so a segment whose steps turn by the same angles as one
/// composed before takes its map. "The same" is to [`SAME_TURNS`] of the
/// largest step, above what the sums of the segments' start times and
/// angles round to over a long run, far below any effect on the maps.
#[derive(Default)]
pub(crate) struct Ramps<const M: usize> {
    kept: Vec<Ramp<M>>,
}

/// Two segments' steps are the same turns when each pair differs by at
/// most this fraction of the largest.
pub(crate) const SAME_TURNS: f64 = 1e-9;

/// The ramps kept at most; a scheme's cycle has a few, a scheme whose
/// cycle is not a whole number of samples none that repeat.
const KEPT_RAMPS: usize = 64;

struct Ramp<const M: usize> {
    frame: usize,
    turns: Vec<f64>,
    largest: f64,
    block: Block<M>,
}

impl<const M: usize> Ramps<M> {
    /// The map of the segment through the poses `at`: a kept one whose
    /// turns are the same, else `compose()`'s, kept.
    pub fn map(&mut self, at: &[At], compose: impl FnOnce() -> Block<M>) -> Block<M> {
        let frame = at[0].frame;
        let turns: Vec<f64> = at.windows(2).map(|w| w[1].theta - w[0].theta).collect();
        let same = |r: &Ramp<M>| {
            r.frame == frame
                && r.turns.len() == turns.len()
                && r.turns
                    .iter()
                    .zip(&turns)
                    .all(|(a, b)| (a - b).abs() <= SAME_TURNS * r.largest)
        };
        if let Some(r) = self.kept.iter().find(|r| same(r)) {
            return r.block;
        }
        let block = compose();
        if self.kept.len() < KEPT_RAMPS {
            let largest = turns.iter().fold(0.0f64, |m, t| m.max(t.abs()));
            self.kept.push(Ramp {
                frame,
                turns,
                largest,
                block,
            });
        }
        block
    }
}

/// The maps a run's noise state goes through between the grid's points:
/// entry j (j ≥ 1) takes grid point j − 1 to point j (the identity where
/// two points share a sample); with where the platform is at each of the
/// `points` points. The same walk as the envelope's, so the composed maps
/// are those of the very steps the runs take.
pub(crate) fn intervals<const M: usize>(
    plan: &Plan,
    points: usize,
    steps: &mut impl Steps<M>,
) -> (Vec<Block<M>>, Vec<At>) {
    struct Compose<'a, S, const M: usize> {
        steps: &'a mut S,
        acc: Option<Block<M>>,
        maps: Vec<Block<M>>,
        at: Vec<At>,
    }
    impl<S: Steps<M>, const M: usize> Compose<'_, S, M> {
        fn add(&mut self, b: Block<M>) {
            self.acc = Some(match &self.acc {
                Some(a) => self.steps.then(a, &b),
                None => b,
            });
        }
    }
    impl<S: Steps<M>, const M: usize> Propagation for Compose<'_, S, M> {
        fn steady(&mut self, from: At, d: f64, m: u64) {
            let b = self.steps.steady(from, d, m);
            self.add(b);
        }
        fn step(&mut self, from: At, to: At) {
            let b = self.steps.step(from, to);
            self.add(b);
        }
        fn ramp(&mut self, at: &[At], whole: bool) {
            match whole.then(|| self.steps.segment(at)).flatten() {
                Some(b) => self.add(b),
                None => {
                    for w in at.windows(2) {
                        self.step(w[0], w[1]);
                    }
                }
            }
        }
        fn record(&mut self, j: usize, _: u64, at: At) {
            if j > 0 {
                let b = self.acc.take().unwrap_or_else(Block::identity);
                self.maps.push(b);
            }
            self.at.push(at);
        }
    }
    let mut c = Compose {
        steps,
        acc: None,
        maps: Vec::with_capacity(points),
        at: Vec::with_capacity(points),
    };
    walk(plan, points, &mut c);
    (c.maps, c.at)
}
