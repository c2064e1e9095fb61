//! The grid method: Monte Carlo runs sampled exactly at the output grid
//! (docs/open-loop.md §8, docs/ins.md §7).
//!
//! A model's noise is a linear system driven by independent unit normals,
//! per sample `s' = A_k·s + B_k·n_k` (its envelope's state: m numbers).
//! Between grid points j − 1 and j it is therefore exactly
//! `s_j = Φ_j·s_{j−1} + w_j`, `w_j ~ N(0, Q_j)` independent of all before,
//! where `(Φ_j, Q_j)` is the composition of the per-sample maps
//! (`propagation::intervals`). Drawing `w_j = L_j·ξ_j` with `L_j·L_jᵀ = Q_j`
//! and `s_0 = L_0·ξ_0` (`L_0·L_0ᵀ` the initial covariance) gives runs whose
//! joint law at the grid points is that of the per-sample runs; a run's
//! noise in the model's output components is `y_j = H_j·s_j`.
//!
//! `L` is a pivoted Cholesky factor of Q scaled to a unit diagonal, so a
//! singular Q (a sensor without noise, a state the noise does not reach)
//! has fewer columns than states; a pivot under [`RANK_TOLERANCE`] of its
//! own variance ends it. Maps, factors and outputs are kept by rows with
//! their exact zeros dropped (the models' block structure).
//!
//! Run r draws from its own stream (`run_seed(seed, r)`): ξ_0, then each
//! interval's ξ_j in order, so a run's numbers do not depend on which
//! share computes it. A share's runs advance together, interval by
//! interval, and their statistics at each point are kept as a
//! [`Summary`] that merges exactly across shares. Units: the model's.

use nalgebra::SMatrix;

use super::noise::Stream;
use super::propagation::Block;
use super::summary::Summary;
use super::summary::CHUNK;
use super::{run_seed, Control, OnProgress};
use crate::error::Error;

/// A pivot under this fraction of its state's own variance ends a factor:
/// the variance it leaves out is at most this much of any state's.
pub const RANK_TOLERANCE: f64 = 1e-13;

/// Pivots whose remaining variances differ by less than this fraction
/// are a tie ([`factor`]).
const PIVOT_TIE: f64 = 1e-9;

/// Runs advanced together through one interval (their states stay in the
/// first-level cache).
const BLOCK: usize = 128;

/// A matrix by rows, its exact zeros dropped.
#[derive(Debug, Clone, Default, PartialEq)]
struct Rows {
    /// Row i's entries are `start[i]..start[i + 1]`.
    start: Vec<u32>,
    col: Vec<u16>,
    val: Vec<f64>,
}

impl Rows {
    fn new(rows: usize, cols: usize, at: impl Fn(usize, usize) -> f64) -> Rows {
        let mut r = Rows {
            start: Vec::with_capacity(rows + 1),
            ..Rows::default()
        };
        r.start.push(0);
        for i in 0..rows {
            for c in 0..cols {
                let v = at(i, c);
                if v != 0.0 {
                    r.col.push(c as u16);
                    r.val.push(v);
                }
            }
            r.start.push(r.col.len() as u32);
        }
        r
    }

    fn rows(&self) -> usize {
        self.start.len() - 1
    }

    /// Row i of `out` (stride `n`, its first `len` entries) plus row i of
    /// this matrix times `x` (state-major, stride `n`), for every row.
    #[inline]
    fn add_product(&self, x: &[f64], out: &mut [f64], n: usize, len: usize) {
        for i in 0..self.rows() {
            let row = &mut out[i * n..i * n + len];
            for e in self.start[i] as usize..self.start[i + 1] as usize {
                let (a, k) = (self.val[e], self.col[e] as usize);
                for (o, v) in row.iter_mut().zip(&x[k * n..k * n + len]) {
                    *o += a * v;
                }
            }
        }
    }
}

impl Rows {
    /// This matrix with `extra` rows after its own, each given by its
    /// (column, value) entries.
    fn with_rows(&self, extra: &[Vec<(usize, f64)>]) -> Rows {
        let mut r = self.clone();
        for row in extra {
            for &(c, v) in row {
                if v != 0.0 {
                    r.col.push(c as u16);
                    r.val.push(v);
                }
            }
            r.start.push(r.val.len() as u32);
        }
        r
    }

    /// Each row i with the entries `extra(i)` after its own (columns past
    /// its own).
    fn with_entries(&self, extra: impl Fn(usize) -> Vec<(usize, f64)>) -> Rows {
        let mut r = Rows {
            start: vec![0],
            ..Rows::default()
        };
        for i in 0..self.rows() {
            let own = self.start[i] as usize..self.start[i + 1] as usize;
            r.col.extend_from_slice(&self.col[own.clone()]);
            r.val.extend_from_slice(&self.val[own]);
            for (c, v) in extra(i) {
                if v != 0.0 {
                    r.col.push(c as u16);
                    r.val.push(v);
                }
            }
            r.start.push(r.val.len() as u32);
        }
        r
    }
}

/// `L` with `L·Lᵀ = q` (module doc): m rows, as many columns as the rank.
fn factor<const M: usize>(q: &SMatrix<f64, M, M>) -> (Rows, usize) {
    let d: Vec<f64> = (0..M).map(|i| q[(i, i)].max(0.0).sqrt()).collect();
    let mut perm: Vec<usize> = (0..M).filter(|&i| d[i] > 0.0).collect();
    let n = perm.len();
    let c = |i: usize, j: usize| q[(i, j)] / (d[i] * d[j]);
    // Remaining diagonal of the scaled matrix, and L's columns (scaled),
    // entry t of column k for the state at perm position t.
    let mut diag: Vec<f64> = perm.iter().map(|&i| c(i, i)).collect();
    let mut cols: Vec<Vec<f64>> = Vec::new();
    for k in 0..n {
        // The last of the largest, ties taken within `PIVOT_TIE` so that
        // a Q that differs by rounding draws its runs the same way.
        let largest = diag[k..n].iter().fold(f64::NEG_INFINITY, |m, &d| m.max(d));
        if largest <= RANK_TOLERANCE {
            break;
        }
        let p = (k..n)
            .rfind(|&t| diag[t] >= largest * (1.0 - PIVOT_TIE))
            .expect("the largest is one of them");
        perm.swap(k, p);
        diag.swap(k, p);
        for col in &mut cols {
            col.swap(k, p);
        }
        let lkk = diag[k].sqrt();
        let mut col = vec![0.0; n];
        col[k] = lkk;
        for t in k + 1..n {
            let dot: f64 = cols.iter().map(|l| l[t] * l[k]).sum();
            col[t] = (c(perm[t], perm[k]) - dot) / lkk;
            diag[t] -= col[t] * col[t];
        }
        cols.push(col);
    }
    let rank = cols.len();
    let mut at = vec![vec![0.0; rank]; M];
    for (k, col) in cols.iter().enumerate() {
        for t in k..n {
            at[perm[t]][k] = d[perm[t]] * col[t];
        }
    }
    (Rows::new(M, rank, |i, k| at[i][k]), rank)
}

/// One interval: s ↦ Φ·s + L·ξ.
#[derive(Debug, Clone)]
struct Map {
    phi: Rows,
    l: Rows,
    rank: usize,
}

/// A model's noise on the grid, ready to sample (module doc).
#[derive(Debug, Clone)]
pub struct GridNoise<const W: usize> {
    m: usize,
    /// L_0 and its rank.
    start: (Rows, usize),
    /// `None` where two points share a sample.
    maps: Vec<Option<Map>>,
    out: Vec<Rows>,
    /// The covariance of the outputs at each point, W × W, propagated
    /// through the same maps.
    cov: Vec<SMatrix<f64, W, W>>,
    /// The initial covariance, m × m, row-major.
    p0: Vec<f64>,
}

impl<const W: usize> GridNoise<W> {
    /// From the initial covariance `p0`, the interval maps (`maps[j − 1]`
    /// takes point j − 1 to j) and each point's output map `h[j]`.
    pub fn new<const M: usize>(
        p0: &SMatrix<f64, M, M>,
        maps: &[Block<M>],
        h: &[SMatrix<f64, W, M>],
    ) -> GridNoise<W> {
        assert_eq!(maps.len() + 1, h.len());
        let identity = SMatrix::<f64, M, M>::identity();
        let mut p = *p0;
        let mut cov = vec![h[0] * p * h[0].transpose()];
        let maps = maps
            .iter()
            .zip(&h[1..])
            .map(|(b, hj)| {
                let same = b.phi == identity && b.q.iter().all(|&x| x == 0.0);
                if !same {
                    p = b.apply(&p);
                }
                cov.push(hj * p * hj.transpose());
                (!same).then(|| {
                    let (l, rank) = factor(&b.q);
                    Map {
                        phi: Rows::new(M, M, |i, k| b.phi[(i, k)]),
                        l,
                        rank,
                    }
                })
            })
            .collect();
        GridNoise {
            m: M,
            start: factor(p0),
            maps,
            out: h
                .iter()
                .map(|hj| Rows::new(W, M, |i, k| hj[(i, k)]))
                .collect(),
            cov,
            p0: p0.transpose().iter().copied().collect(),
        }
    }

    /// The outputs' covariance between points `j` ≤ `k`,
    /// `Cov(y_k, y_j) = H_k·Φ_{k←j}·P_j·H_jᵀ`, propagated through the maps
    /// as the runs are drawn (for a test to hold the runs' joint law to).
    pub fn cross_covariance(&self, j: usize, k: usize) -> SMatrix<f64, W, W> {
        use nalgebra::DMatrix;
        let m = self.m;
        let dense = |r: &Rows, cols: usize| {
            let mut d = DMatrix::<f64>::zeros(r.rows(), cols);
            for i in 0..r.rows() {
                for e in r.start[i] as usize..r.start[i + 1] as usize {
                    d[(i, r.col[e] as usize)] = r.val[e];
                }
            }
            d
        };
        let mut p = DMatrix::from_row_slice(m, m, &self.p0);
        for map in self.maps[..j].iter().flatten() {
            let (phi, l) = (dense(&map.phi, m), dense(&map.l, map.rank));
            p = &phi * &p * phi.transpose() + &l * l.transpose();
        }
        let mut x = &p * dense(&self.out[j], m).transpose();
        for map in self.maps[j..k].iter().flatten() {
            x = dense(&map.phi, m) * x;
        }
        let c = dense(&self.out[k], m) * x;
        SMatrix::from_fn(|a, b| c[(a, b)])
    }

    pub fn points(&self) -> usize {
        self.out.len()
    }

    /// With random constants (`crate::random`): each one more state, a
    /// unit normal drawn at the start (after L_0's draws) and kept, whose
    /// output at point j is `responses[k][j]` (the response to that figure
    /// at its σ). The outputs' covariance gains Σ_k a_k·a_kᵀ.
    pub fn with_constants(mut self, responses: &[Vec<[f64; W]>]) -> GridNoise<W> {
        let (m, k) = (self.m, responses.len());
        if k == 0 {
            return self;
        }
        let unit = |base: usize| -> Vec<Vec<(usize, f64)>> {
            (0..k).map(|c| vec![(base + c, 1.0)]).collect()
        };
        let rank = self.start.1;
        self.start = (self.start.0.with_rows(&unit(rank)), rank + k);
        for map in self.maps.iter_mut().flatten() {
            map.phi = map.phi.with_rows(&unit(m));
            map.l = map.l.with_rows(&vec![vec![]; k]);
        }
        for (j, out) in self.out.iter_mut().enumerate() {
            *out = out.with_entries(|i| (0..k).map(|c| (m + c, responses[c][j][i])).collect());
            for r in responses {
                let a = SMatrix::<f64, W, 1>::from(r[j]);
                self.cov[j] += a * a.transpose();
            }
        }
        let n = m + k;
        let mut p0 = vec![0.0; n * n];
        for x in 0..m {
            p0[x * n..x * n + m].copy_from_slice(&self.p0[x * m..(x + 1) * m]);
        }
        for c in m..n {
            p0[c * n + c] = 1.0;
        }
        self.p0 = p0;
        self.m = n;
        self
    }

    /// The outputs' covariance at each point (W × W).
    pub fn covariance(&self) -> &[SMatrix<f64, W, W>] {
        &self.cov
    }

    /// Runs `first..first + count` of `total` (`first` a whole number of
    /// [`CHUNK`]s), their noise at every point summarised; progress in
    /// run-intervals done of `count × points`.
    pub fn share(
        &self,
        seed: u64,
        first: usize,
        count: usize,
        total: usize,
        progress: OnProgress,
    ) -> Result<Summary<W>, Error> {
        if first % CHUNK != 0 || first + count > total {
            return Err(Error::field(
                "first",
                format!(
                    "{first} for {count} of {total} runs; allowed: a multiple of {CHUNK}, the share within the runs"
                ),
            ));
        }
        let mut summary = Summary::new(self.points(), total, count);
        let mut state = Batch::new(self, seed, first, count);
        let mut y = vec![0.0; W * count];
        let points = self.points();
        for j in 0..points {
            state.advance(self, j, &mut y);
            summary.record(j, &y);
            if progress(((j + 1) * count) as f64, (points * count) as f64) == Control::Cancel {
                return Err(Error::Cancelled);
            }
        }
        Ok(summary)
    }

    /// Run `run`'s noise at every point (for a test to hold it to the
    /// per-sample runs).
    pub fn run(&self, seed: u64, run: usize) -> Vec<[f64; W]> {
        let mut state = Batch::new(self, seed, run, 1);
        let mut y = vec![0.0; W];
        (0..self.points())
            .map(|j| {
                state.advance(self, j, &mut y);
                std::array::from_fn(|c| y[c])
            })
            .collect()
    }
}

/// The states of a share's runs in blocks of [`BLOCK`], each state-major
/// (state k of the block's runs contiguous), and their streams.
struct Batch {
    s: Vec<f64>,
    next: Vec<f64>,
    /// One block's normals, draw-major.
    xi: Vec<f64>,
    /// One block's draws of one run.
    draws: Vec<f64>,
    /// One block's outputs, component-major.
    y: Vec<f64>,
    streams: Vec<Stream>,
    count: usize,
    m: usize,
}

impl Batch {
    fn new<const W: usize>(g: &GridNoise<W>, seed: u64, first: usize, count: usize) -> Batch {
        let rank = g
            .maps
            .iter()
            .flatten()
            .map(|m| m.rank)
            .chain([g.start.1])
            .max()
            .unwrap_or(0);
        let size = count.div_ceil(BLOCK) * BLOCK * g.m;
        Batch {
            s: vec![0.0; size],
            next: vec![0.0; BLOCK * g.m],
            xi: vec![0.0; BLOCK * rank],
            draws: vec![0.0; rank],
            y: vec![0.0; BLOCK * W],
            streams: (0..count)
                .map(|r| Stream::new(run_seed(seed, first + r)))
                .collect(),
            count,
            m: g.m,
        }
    }

    /// To point j (the start at j = 0), and every run's output there into
    /// `y` (W × count, component-major).
    fn advance<const W: usize>(&mut self, g: &GridNoise<W>, j: usize, y: &mut [f64]) {
        let m = self.m;
        // Φ (none at the start, from zero), L and its rank; nothing where
        // two points share a sample.
        let step = if j == 0 {
            Some((None, &g.start.0, g.start.1))
        } else {
            g.maps[j - 1]
                .as_ref()
                .map(|map| (Some(&map.phi), &map.l, map.rank))
        };
        for (b, first) in (0..self.count).step_by(BLOCK).enumerate() {
            let len = BLOCK.min(self.count - first);
            let s = &mut self.s[b * BLOCK * m..(b + 1) * BLOCK * m];
            if let Some((phi, l, rank)) = step {
                let draws = &mut self.draws[..rank];
                for (r, stream) in self.streams[first..first + len].iter_mut().enumerate() {
                    stream.fill(draws);
                    for (c, x) in draws.iter().enumerate() {
                        self.xi[c * BLOCK + r] = *x;
                    }
                }
                self.next.fill(0.0);
                if let Some(phi) = phi {
                    phi.add_product(s, &mut self.next, BLOCK, len);
                }
                l.add_product(&self.xi, &mut self.next, BLOCK, len);
                s.copy_from_slice(&self.next);
            }
            self.y.fill(0.0);
            g.out[j].add_product(s, &mut self.y, BLOCK, len);
            for c in 0..W {
                let to = c * self.count + first;
                y[to..to + len].copy_from_slice(&self.y[c * BLOCK..c * BLOCK + len]);
            }
        }
    }
}
