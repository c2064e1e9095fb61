//! The analytic 1σ envelope of a run's noise (docs/open-loop.md §8): the
//! covariance of the very discrete system the simulator integrates,
//! propagated exactly. State per axis: V, S, the Gauss–Markov bias g and
//! the random-walk bias r, on the three axes (a turn about x mixes y with
//! z). Units: SI (σ of V in m/s, of S in m).

use nalgebra::{Matrix3, SMatrix, SVector};

use crate::rotation::Integrand;
use crate::scenario::Scenario;
use crate::sim::grid::GridNoise;
use crate::sim::noise;
use crate::sim::propagation::{intervals, walk, At, Block, Blocks, Propagation, Ramps, Steps};
use crate::sim::{Plan, Simulation};

/// The covariance of one channel's noise state between steps: V and S (N
/// axes each), and per axis the Gauss–Markov bias g and the random-walk
/// bias r. The biases are driven by their own independent noises and never
/// by V or S, so their own covariances stay diagonal (`gg`, `rr`); only the
/// blocks that involve V or S are carried as matrices. Propagating these
/// blocks costs a tenth of the dense 4N × 4N product `F·P·Fᵀ + G·Gᵀ`, and
/// gives the same numbers (a test holds it to the dense form).
struct Channel<const N: usize> {
    vv: SMatrix<f64, N, N>,
    vs: SMatrix<f64, N, N>,
    ss: SMatrix<f64, N, N>,
    vg: SMatrix<f64, N, N>,
    vr: SMatrix<f64, N, N>,
    sg: SMatrix<f64, N, N>,
    sr: SMatrix<f64, N, N>,
    gg: SVector<f64, N>,
    rr: SVector<f64, N>,
}

/// m·diag(v), by scaling columns (a full product would multiply the zeros).
#[inline(always)]
fn scale_columns<const N: usize>(
    m: &SMatrix<f64, N, N>,
    v: &SVector<f64, N>,
) -> SMatrix<f64, N, N> {
    let mut out = *m;
    for (j, x) in v.iter().enumerate() {
        out.column_mut(j).scale_mut(*x);
    }
    out
}

/// One channel's per-step noise coefficients (see `noise::Coefficients`).
struct Drive<const N: usize> {
    decay: SVector<f64, N>,
    drive: SVector<f64, N>,
    walk: SVector<f64, N>,
    white: SVector<f64, N>,
}

impl<const N: usize> Channel<N> {
    fn new(gm_sigma: SVector<f64, N>) -> Channel<N> {
        let z = SMatrix::<f64, N, N>::zeros();
        Channel {
            vv: z,
            vs: z,
            ss: z,
            vg: z,
            vr: z,
            sg: z,
            sr: z,
            gg: gm_sigma.component_mul(&gm_sigma),
            rr: SVector::zeros(),
        }
    }

    /// One step of the simulator's recurrence in the platform frame of
    /// sample k, `e` = R_kᵀ·R_{k+1} the turn over it:
    /// u = Δt/2·(b_k + E·b_{k+1}) + w (b_{k+1} = D·b_k + drive),
    /// V' = V + u, S' = S + Δt·V + Δt/2·u; then re-expressed in the frame
    /// of sample k + 1 (V and S turned by Eᵀ).
    #[inline(always)]
    fn advance(&mut self, e: &SMatrix<f64, N, N>, d: &Drive<N>, dt: f64) {
        let h = 0.5 * dt;
        let i = SMatrix::<f64, N, N>::identity();
        let (r1, fg, fr) = (e, (i + scale_columns(e, &d.decay)) * h, (i + e) * h);
        let drive2 = d.drive.component_mul(&d.drive);
        let walk2 = d.walk.component_mul(&d.walk);
        let white2 = d.white.component_mul(&d.white);
        // Cov(u, u): the biases through F, and the three drives.
        let noise = scale_columns(r1, &((drive2 + walk2) * (h * h))) * r1.transpose()
            + SMatrix::from_diagonal(&white2);
        let uu = scale_columns(&fg, &self.gg) * fg.transpose()
            + scale_columns(&fr, &self.rr) * fr.transpose()
            + noise;
        let vu = self.vg * fg.transpose() + self.vr * fr.transpose();
        let su = self.sg * fg.transpose() + self.sr * fr.transpose();
        // Cov(u, g'), Cov(u, r').
        let ug =
            scale_columns(&fg, &self.gg.component_mul(&d.decay)) + scale_columns(r1, &(drive2 * h));
        let ur = scale_columns(&fr, &self.rr) + scale_columns(r1, &(walk2 * h));
        let vv = self.vv + vu + vu.transpose() + uu;
        let vs = self.vs + self.vv * dt + vu * h + su.transpose() + vu.transpose() * dt + uu * h;
        let ss = self.ss
            + self.vv * (dt * dt)
            + uu * (h * h)
            + (self.vs + self.vs.transpose()) * dt
            + (su + su.transpose()) * h
            + (vu + vu.transpose()) * (dt * h);
        self.sg = scale_columns(&(self.sg + self.vg * dt), &d.decay) + ug * h;
        self.sr = self.sr + self.vr * dt + ur * h;
        self.vg = scale_columns(&self.vg, &d.decay) + ug;
        self.vr += ur;
        self.vv = vv;
        self.vs = vs;
        self.ss = ss;
        self.gg = self.gg.component_mul(&d.decay).component_mul(&d.decay) + drive2;
        self.rr += walk2;
        self.rotate(&e.transpose());
    }

    /// Re-expresses V and S (and their cross-covariances) by `q`.
    #[inline(always)]
    fn rotate(&mut self, q: &SMatrix<f64, N, N>) {
        let qt = q.transpose();
        self.vv = q * self.vv * qt;
        self.vs = q * self.vs * qt;
        self.ss = q * self.ss * qt;
        self.vg = q * self.vg;
        self.vr = q * self.vr;
        self.sg = q * self.sg;
        self.sr = q * self.sr;
    }

    /// The full covariance of (V, S, g, r), M = 4N.
    fn to_dense<const M: usize>(&self) -> SMatrix<f64, M, M> {
        assert_eq!(M, 4 * N);
        let mut p = SMatrix::<f64, M, M>::zeros();
        let mut put = |r: usize, c: usize, b: &SMatrix<f64, N, N>| {
            p.fixed_view_mut::<N, N>(r * N, c * N).copy_from(b);
            p.fixed_view_mut::<N, N>(c * N, r * N)
                .copy_from(&b.transpose());
        };
        put(0, 0, &self.vv);
        put(0, 1, &self.vs);
        put(1, 1, &self.ss);
        put(0, 2, &self.vg);
        put(0, 3, &self.vr);
        put(1, 2, &self.sg);
        put(1, 3, &self.sr);
        put(2, 2, &SMatrix::from_diagonal(&self.gg));
        put(3, 3, &SMatrix::from_diagonal(&self.rr));
        p
    }

    /// The blocks back from `to_dense`'s layout. The biases' own blocks are
    /// diagonal and their cross block zero in every product of the maps
    /// below (they hold exact zeros), so nothing is dropped.
    fn from_dense<const M: usize>(p: &SMatrix<f64, M, M>) -> Channel<N> {
        assert_eq!(M, 4 * N);
        let b = |r: usize, c: usize| p.fixed_view::<N, N>(r * N, c * N).into_owned();
        Channel {
            vv: b(0, 0),
            vs: b(0, 1),
            ss: b(1, 1),
            vg: b(0, 2),
            vr: b(0, 3),
            sg: b(1, 2),
            sr: b(1, 3),
            gg: b(2, 2).diagonal(),
            rr: b(3, 3).diagonal(),
        }
    }
}

impl<const M: usize> Block<M> {
    /// One step in the platform frame of its start, then re-expressed in
    /// the frame of its end (`e` = R_kᵀ·R_{k+1}, the turn over the step);
    /// the same recurrence as `Channel::advance`, as matrices. State order
    /// (V, S, g, r), each N axes.
    fn step<const N: usize>(e: &SMatrix<f64, N, N>, d: &Drive<N>, dt: f64) -> Block<M> {
        assert_eq!(M, 4 * N);
        let h = 0.5 * dt;
        let (i, et) = (SMatrix::<f64, N, N>::identity(), e.transpose());
        let diag = |v: &SVector<f64, N>| SMatrix::<f64, N, N>::from_diagonal(v);
        let ug = (i + e * diag(&d.decay)) * h;
        let ur = (i + e) * h;
        let mut phi = SMatrix::<f64, M, M>::zeros();
        let mut put = |r: usize, c: usize, b: SMatrix<f64, N, N>| {
            phi.fixed_view_mut::<N, N>(r * N, c * N).copy_from(&b);
        };
        put(0, 0, et);
        put(0, 2, et * ug);
        put(0, 3, et * ur);
        put(1, 0, et * dt);
        put(1, 1, et);
        put(1, 2, et * ug * h);
        put(1, 3, et * ur * h);
        put(2, 2, diag(&d.decay));
        put(3, 3, i);
        // Q = Σ_j G_j·G_jᵀ over the three drives (Gauss–Markov, random
        // walk, white), G_j the state's response to that unit normal.
        let mut q = SMatrix::<f64, M, M>::zeros();
        let drives = [
            (e * diag(&d.drive) * h, Some((2, diag(&d.drive)))),
            (e * diag(&d.walk) * h, Some((3, diag(&d.walk)))),
            (diag(&d.white), None),
        ];
        for (u, bias) in drives {
            let mut g = SMatrix::<f64, M, N>::zeros();
            g.fixed_view_mut::<N, N>(0, 0).copy_from(&(et * u));
            g.fixed_view_mut::<N, N>(N, 0).copy_from(&(et * u * h));
            if let Some((row, b)) = bias {
                g.fixed_view_mut::<N, N>(row * N, 0).copy_from(&b);
            }
            q += g * g.transpose();
        }
        Block { phi, q }
    }
}

/// The open-loop envelope's state: the noise state in the platform frame
/// of the current sample, its blocks per (frame, turn), and each frame's
/// platform → instrument turn.
struct OpenLoop {
    channel: Channel<3>,
    drive: Drive<3>,
    tables: Vec<((usize, u64), Blocks<12>)>,
    ramps: Ramps<12>,
    dt: f64,
    out: Vec<[f64; 6]>,
    frames: Vec<Integrand>,
}

impl OpenLoop {
    /// Platform → instrument at `at` (the measured angle's Ĉᵀ).
    fn rot(&self, at: At) -> Matrix3<f64> {
        let f = &self.frames[at.frame];
        let (s, c) = crate::math::sin_cos(at.theta);
        f.turn_matrix(f.measured(c, s))
    }

    /// R_kᵀ·R_{k+1}: the turn over a step, in the platform frame of its start.
    fn turn(&self, from: At, to: At) -> Matrix3<f64> {
        self.rot(from).transpose() * self.rot(to)
    }
}

impl OpenLoop {
    /// The `m`-step maps of steps from `from` turning by `d`.
    fn table(&mut self, from: At, d: f64) -> &mut Blocks<12> {
        // A step's turn in the platform frame depends on the frame and Δθ
        // alone (a turn about y at held β is C_x(β)·C_y(−Δθ)·C_x(β)ᵀ, about x
        // C_x(−Δθ)), not on θ.
        let key = (from.frame, d.to_bits());
        let i = match self.tables.iter().position(|t| t.0 == key) {
            Some(i) => i,
            None => {
                let to = At {
                    theta: from.theta + d,
                    ..from
                };
                let one = Block::step(&self.turn(from, to), &self.drive, self.dt);
                self.tables.push((key, Blocks::new(one)));
                self.tables.len() - 1
            }
        };
        &mut self.tables[i].1
    }
}

impl Steps<12> for OpenLoop {
    fn steady(&mut self, from: At, d: f64, m: u64) -> Block<12> {
        self.table(from, d).block(m)
    }

    fn step(&mut self, from: At, to: At) -> Block<12> {
        Block::step(&self.turn(from, to), &self.drive, self.dt)
    }

    /// A step depends on the frame and the turn alone (`table`), so the
    /// cycles' ramps repeat.
    fn kept_ramps(&mut self) -> Option<&mut Ramps<12>> {
        Some(&mut self.ramps)
    }
}

impl Propagation for OpenLoop {
    fn steady(&mut self, from: At, d: f64, m: u64) {
        let p = self
            .table(from, d)
            .block(m)
            .apply(&self.channel.to_dense::<12>());
        self.channel = Channel::from_dense(&p);
    }

    fn step(&mut self, from: At, to: At) {
        let e = self.turn(from, to);
        self.channel.advance(&e, &self.drive, self.dt);
    }

    fn record(&mut self, _: usize, _: u64, at: At) {
        let r = self.rot(at);
        let (vv, ss) = (
            r * self.channel.vv * r.transpose(),
            r * self.channel.ss * r.transpose(),
        );
        let sd = |m: &Matrix3<f64>, i: usize| m[(i, i)].max(0.0).sqrt();
        self.out.push([
            sd(&vv, 0),
            sd(&vv, 1),
            sd(&vv, 2),
            sd(&ss, 0),
            sd(&ss, 1),
            sd(&ss, 2),
        ]);
    }
}

/// 1σ of V and S from the noise alone, by propagating the covariance of the
/// discrete system the simulator integrates (state: V, S, Gauss–Markov and
/// random-walk biases, three axes each), at the grid's times.
///
/// The state is carried in the platform frame of the current sample,
/// where one step depends only on the turn over it, not on the angle:
/// through a constant-rate segment (fixed, continuous, a dwell, a cruise)
/// the system is time-invariant and advances a whole grid interval at once
/// (`Blocks`); only accelerating segments and the steps that straddle a
/// segment boundary go sample by sample. At each grid point the blocks are
/// turned back to the instrument frame by Ĉᵀ at that sample.
pub fn envelope(scn: &Scenario, sim: &Simulation, plan: &Plan, points: usize) -> Vec<[f64; 6]> {
    let mut state = start(scn, sim, plan, points);
    walk(plan, points, &mut state);
    state.out
}

/// The state both walks start from: the Gauss–Markov biases stationary,
/// the rest zero.
fn start(scn: &Scenario, sim: &Simulation, plan: &Plan, points: usize) -> OpenLoop {
    let dt = plan.dt;
    let n = &sim.noise;
    let c = noise::Coefficients::new(n, dt);
    OpenLoop {
        channel: Channel::new(SVector::from(n.bias_instability)),
        drive: Drive {
            decay: SVector::from(c.decay),
            drive: SVector::from(c.drive),
            walk: SVector::from(c.walk),
            white: SVector::from(c.white),
        },
        tables: Vec::new(),
        ramps: Ramps::default(),
        dt,
        out: Vec::with_capacity(points),
        frames: plan.integrands(scn, sim),
    }
}

/// The same system on the grid of `points` for the grid method: its
/// interval maps, the initial covariance and, at each point, V and S
/// turned from the platform frame of that sample to the instrument frame.
pub fn grid_noise(scn: &Scenario, sim: &Simulation, plan: &Plan, points: usize) -> GridNoise<6> {
    let mut state = start(scn, sim, plan, points);
    let p0 = state.channel.to_dense::<12>();
    let (maps, at) = intervals(plan, points, &mut state);
    let h: Vec<SMatrix<f64, 6, 12>> = at
        .iter()
        .map(|&a| {
            let r = state.rot(a);
            let mut h = SMatrix::<f64, 6, 12>::zeros();
            h.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
            h.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
            h
        })
        .collect();
    GridNoise::new(&p0, &maps, &h)
}
