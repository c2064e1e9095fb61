//! The analytic 1σ of an INS run's noise (docs/ins.md §7): the covariance
//! of the very discrete system the sampled run integrates, propagated
//! exactly. Units: SI (σ of attitude in rad, velocity in m/s, position in m).
//!
//! State (19): the scaled error y (7), the Gauss–Markov biases G and the
//! random-walk biases R of the six sensors (accelerometers x, y, z, then
//! gyros x, y, z), carried in the instrument frame of the current sample,
//! G̃ = Rot_k·G (Rot_k the platform → instrument turn at sample k's
//! measured angle, on each sensor triad). With K = B·N (navigation forcing
//! of instrument vectors, scaled), h = Δt/2, D the decays,
//! T = Rot_{k+1}·D·Rot_kᵀ and E = Rot_{k+1}·Rot_kᵀ, one step of the run is
//!
//! ```text
//! G̃' = T·G̃ + Rot_{k+1}·(drive ⊙ n₁)        R̃' = E·R̃ + Rot_{k+1}·(walk ⊙ n₂)
//! y'  = Φ·y + h·Φ·K·(G̃ + R̃) + h·K·(G̃' + R̃') + K·Rot_k·(white ⊙ n₃)
//! ```
//!
//! linear in (y, G̃, R̃) with independent unit normals n, so P ↦ A·P·Aᵀ + Q.
//! When D commutes with every turn — each sensor's x and z (the axes a
//! turn about y moves) alike on the single-axis platform, all three alike
//! on a two-axis gimbal — T = E·D and Q does not depend on the angle: one
//! step depends on the frame and the turn Δθ alone, and a constant-rate
//! stretch is time-invariant, composed by binary powers
//! (`propagation::Blocks`); at rest it is so for any figures, at the
//! platform's pose. Otherwise a turning or accelerating platform's map
//! goes sample by sample.

use nalgebra::{SMatrix, Vector3};

use super::Setup;
use crate::models::ins::STATE;
use crate::sim::grid::GridNoise;
use crate::sim::noise::Coefficients;
use crate::sim::propagation::{intervals, walk, At, Block, Blocks, Propagation, Ramps, Steps};

/// y, G̃ (6), R̃ (6).
const N: usize = STATE + 12;
type Mat = SMatrix<f64, N, N>;
type Six = SMatrix<f64, 6, 6>;

/// The per-step noise figures of the six sensors.
struct Figures {
    decay: [f64; 6],
    drive: [f64; 6],
    walk: [f64; 6],
    white: [f64; 6],
    /// Stationary σ of the Gauss–Markov biases.
    sigma: [f64; 6],
}

impl Figures {
    fn new(setup: &Setup) -> Figures {
        let n = &setup.sim.noise;
        let (a, g) = (
            Coefficients::new(n, setup.plan.dt),
            Coefficients::new(&n.gyro.as_processes(), setup.plan.dt),
        );
        let join = |x: [f64; 3], y: [f64; 3]| [x[0], x[1], x[2], y[0], y[1], y[2]];
        let on = |c: &Coefficients, s: [f64; 3]| -> [f64; 3] {
            std::array::from_fn(|i| if c.drive[i] > 0.0 { s[i] } else { 0.0 })
        };
        Figures {
            decay: join(a.decay, g.decay),
            drive: join(a.drive, g.drive),
            walk: join(a.walk, g.walk),
            white: join(a.white, g.white),
            sigma: join(on(&a, n.bias_instability), on(&g, n.gyro.bias_instability)),
        }
    }

    /// Whether a step depends on the frame and turn alone (module doc):
    /// each sensor's x and z alike when every segment turns about y with
    /// the inner gimbal at 0 (`single_axis`), all three alike otherwise.
    fn isotropic(&self, single_axis: bool) -> bool {
        [self.decay, self.drive, self.walk, self.white]
            .iter()
            .all(|v| {
                v[0] == v[2] && v[3] == v[5] && (single_axis || (v[0] == v[1] && v[3] == v[4]))
            })
    }
}

/// The platform → instrument turn on both triads.
fn rot6(r: &nalgebra::Matrix3<f64>) -> Six {
    let mut m = Six::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(r);
    m
}

struct Ins<'a> {
    setup: &'a Setup<'a>,
    fig: Figures,
    isotropic: bool,
    /// K: the scaled forcing of instrument-frame (accelerometer, gyro) vectors.
    k: SMatrix<f64, STATE, 6>,
    phi_k: SMatrix<f64, STATE, 6>,
    p: Mat,
    /// The step's blocks per (frame, turn, angle) — the angle 0 when isotropic.
    tables: Vec<((usize, u64, u64), Blocks<N>)>,
    /// Whole ramps' maps, when isotropic.
    ramps: Ramps<N>,
    out: Vec<[f64; STATE]>,
}

impl Ins<'_> {
    /// Rot at `at`, on both triads.
    fn rot(&self, at: At) -> Six {
        rot6(&self.setup.turn_matrix(at.frame, at.theta))
    }

    /// One step's map from `from` to `to` (module doc).
    fn block(&self, from: At, to: At) -> Block<N> {
        let h = 0.5 * self.setup.plan.dt;
        let f = &self.fig;
        let (rot0, rot1) = (self.rot(from), self.rot(to));
        let diag = |v: &[f64; 6]| Six::from_diagonal(&nalgebra::Vector6::from(*v));
        let t = rot1 * diag(&f.decay) * rot0.transpose();
        let e = rot1 * rot0.transpose();
        let k = &self.k;
        let mut a = Mat::zeros();
        a.fixed_view_mut::<STATE, STATE>(0, 0)
            .copy_from(self.setup.model.transition());
        a.fixed_view_mut::<STATE, 6>(0, STATE)
            .copy_from(&((self.phi_k + k * t) * h));
        a.fixed_view_mut::<STATE, 6>(0, STATE + 6)
            .copy_from(&((self.phi_k + k * e) * h));
        a.fixed_view_mut::<6, 6>(STATE, STATE).copy_from(&t);
        a.fixed_view_mut::<6, 6>(STATE + 6, STATE + 6).copy_from(&e);
        let mut g = SMatrix::<f64, N, 18>::zeros();
        let (gm, rw) = (rot1 * diag(&f.drive), rot1 * diag(&f.walk));
        g.fixed_view_mut::<STATE, 6>(0, 0).copy_from(&(k * gm * h));
        g.fixed_view_mut::<STATE, 6>(0, 6).copy_from(&(k * rw * h));
        g.fixed_view_mut::<STATE, 6>(0, 12)
            .copy_from(&(k * rot0 * diag(&f.white)));
        g.fixed_view_mut::<6, 6>(STATE, 0).copy_from(&gm);
        g.fixed_view_mut::<6, 6>(STATE + 6, 6).copy_from(&rw);
        Block {
            phi: a,
            q: g * g.transpose(),
        }
    }
}

impl Ins<'_> {
    /// The table of `m`-step maps for steps from `from` turning by `d`, on
    /// a platform whose steps repeat (isotropic, or at rest).
    fn table(&mut self, from: At, d: f64) -> &mut Blocks<N> {
        let theta = if self.isotropic { 0.0 } else { from.theta };
        let key = (from.frame, d.to_bits(), theta.to_bits());
        let i = match self.tables.iter().position(|(k, _)| *k == key) {
            Some(i) => i,
            None => {
                let start = At { theta, ..from };
                let end = At {
                    theta: theta + d,
                    ..from
                };
                let one = self.block(start, end);
                self.tables.push((key, Blocks::new(one)));
                self.tables.len() - 1
            }
        };
        &mut self.tables[i].1
    }
}

impl Steps<N> for Ins<'_> {
    fn steady(&mut self, from: At, d: f64, m: u64) -> Block<N> {
        if !self.isotropic && d != 0.0 {
            let mut acc = Block::identity();
            for i in 0..m {
                let theta = from.theta + i as f64 * d;
                let to = At {
                    theta: theta + d,
                    ..from
                };
                acc = self.then(&acc, &self.block(At { theta, ..from }, to));
            }
            return acc;
        }
        self.table(from, d).block(m)
    }

    fn step(&mut self, from: At, to: At) -> Block<N> {
        self.block(from, to)
    }

    /// When isotropic a step depends on the frame and the turn alone
    /// (module doc), so the cycles' ramps repeat.
    fn kept_ramps(&mut self) -> Option<&mut Ramps<N>> {
        self.isotropic.then_some(&mut self.ramps)
    }

    /// [`Block::then`] with the zeros of the sensors' rows skipped: a
    /// step's map, and any product of them, holds in the sensor states'
    /// rows only their own 6 × 6 block (they turn with the platform and
    /// decay or walk on their own). The sums are the dense product's, in
    /// its order, less terms that are exactly zero.
    fn then(&self, acc: &Block<N>, next: &Block<N>) -> Block<N> {
        let a = &next.phi;
        let aq = sensor_rows(a, &acc.q);
        Block {
            phi: sensor_rows(a, &acc.phi),
            q: sensor_rows(a, &aq.transpose()).transpose() + next.q,
        }
    }
}

/// a·x for a map `a` whose sensor rows (from `STATE` on) are zero outside
/// their own 6 × 6 diagonal blocks.
fn sensor_rows(a: &Mat, x: &Mat) -> Mat {
    let mut out = Mat::zeros();
    out.fixed_rows_mut::<STATE>(0)
        .copy_from(&(a.fixed_rows::<STATE>(0) * x));
    for s in [STATE, STATE + 6] {
        out.fixed_rows_mut::<6>(s)
            .copy_from(&(a.fixed_view::<6, 6>(s, s) * x.fixed_rows::<6>(s)));
    }
    out
}

impl Propagation for Ins<'_> {
    fn steady(&mut self, from: At, d: f64, m: u64) {
        // Not isotropic: a turning platform's steps differ, one by one; a
        // platform at rest repeats its own pose's step.
        if !self.isotropic && d != 0.0 {
            for i in 0..m {
                let theta = from.theta + i as f64 * d;
                let to = At {
                    theta: theta + d,
                    ..from
                };
                Propagation::step(self, At { theta, ..from }, to);
            }
            return;
        }
        let b = self.table(from, d).block(m);
        self.p = b.apply(&self.p);
    }

    fn step(&mut self, from: At, to: At) {
        let b = self.block(from, to);
        self.p = b.apply(&self.p);
    }

    fn record(&mut self, _: usize, _: u64, _: At) {
        let sd = SMatrix::<f64, STATE, 1>::from_fn(|i, _| self.p[(i, i)].max(0.0).sqrt());
        self.out.push(self.setup.model.unscaled(&sd).into());
    }
}

/// The state both walks start from: the navigation forcing of the
/// sensors, the figures, and the initial covariance (the Gauss–Markov
/// biases stationary, turned to the instrument frame at the first
/// sample; the rest zero).
fn start<'a>(setup: &'a Setup, points: usize) -> Ins<'a> {
    let fig = Figures::new(setup);
    let d = &setup.dynamics;
    let mut k = SMatrix::<f64, STATE, 6>::zeros();
    for c in 0..6 {
        let mut v = [Vector3::zeros(), Vector3::zeros()];
        v[c / 3][c % 3] = 1.0;
        k.set_column(
            c,
            &setup.model.scaled_forcing(&d.to_navigation(&v[0], &v[1])),
        );
    }
    let frames = setup.plan.profile.frames();
    let single_axis = frames.len() == 1 && frames[0].upright();
    let mut state = Ins {
        setup,
        isotropic: fig.isotropic(single_axis),
        phi_k: setup.model.transition() * k,
        k,
        p: Mat::zeros(),
        tables: Vec::new(),
        ramps: Ramps::default(),
        out: Vec::with_capacity(points),
        fig,
    };
    let first = crate::sim::angles::Angles::new(&setup.plan.profile, setup.plan.dt);
    let r0 = state.rot(At {
        frame: first.seg.frame,
        theta: first.theta_at(0.0),
    });
    let sigma2 = nalgebra::Vector6::from(state.fig.sigma).map(|s| s * s);
    state
        .p
        .fixed_view_mut::<6, 6>(STATE, STATE)
        .copy_from(&(r0 * Six::from_diagonal(&sigma2) * r0.transpose()));
    state
}

/// 1σ of the seven errors from the noise alone, at the `points` grid
/// times (`montecarlo::grid_times`), by propagating the covariance of the
/// discrete system the run integrates (module doc).
pub fn envelope(setup: &Setup, points: usize) -> Vec<[f64; STATE]> {
    let mut state = start(setup, points);
    walk(setup.plan, points, &mut state);
    state.out
}

/// The same system on the grid of `points` for the grid method: its
/// interval maps, the initial covariance and the output map (y unscaled
/// to SI).
pub fn grid_noise(setup: &Setup, points: usize) -> GridNoise<STATE> {
    let mut state = start(setup, points);
    let p0 = state.p;
    let (maps, at) = intervals(setup.plan, points, &mut state);
    let scale = setup
        .model
        .unscaled(&crate::models::ins::State::repeat(1.0));
    let mut h = SMatrix::<f64, STATE, N>::zeros();
    for i in 0..STATE {
        h[(i, i)] = scale[i];
    }
    let g = GridNoise::new(&p0, &maps, &vec![h; at.len()]);
    g.with_constants(&constants(setup, points))
}

/// Each random constant's response at its σ at the grid's times, exact
/// (`exact`: the figure alone, its own alignment included).
fn constants(setup: &Setup, points: usize) -> Vec<Vec<[f64; STATE]>> {
    let sim = setup.sim;
    if sim.constants.is_empty() {
        return vec![];
    }
    let times = crate::sim::montecarlo::grid_times(setup.plan, points, setup.scenario.duration);
    let (s0, i0) = crate::models::ins::zeroed(&setup.scenario, &setup.ins);
    sim.constants
        .iter()
        .map(|k| {
            let (s, i) = crate::models::ins::with_constant(&s0, &i0, k.slot, k.sigma);
            crate::models::ins::sim::exact::exact(&s, &i, &setup.plan.profile, &times)
                .expect("the plan's segments are within the chain's")
                .iter()
                .map(|x| std::array::from_fn(|c| x[c]))
                .collect()
        })
        .collect()
}
