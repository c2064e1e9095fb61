//! An independent INS reference for the tests: Runge–Kutta on the
//! equations of docs/ins.md §3 with the forcing built from the gimbal's
//! matrices along pieces of the scheme as the test writes it (its own
//! poses, its own matrices, its own quadrature for the alignment).

use super::gyro_matrix;
use nalgebra::{Matrix3, Vector3};
use rotmod::models::ins::{Ins, State};
use rotmod::scheme::Scheme;
use rotmod::Scenario;
use serde_json::{json, Value};

pub fn cy(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

pub fn cx(b: f64) -> Matrix3<f64> {
    let (s, c) = b.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// A step as the test reads it: axis (0 = y, 1 = x), angle, turn time, dwell.
pub type TestStep = (usize, f64, f64, f64);

/// A piece of the gimbal's motion: start pose (α, β), rates and
/// accelerations at its start (per axis), duration.
#[derive(Debug, Clone, Copy)]
pub struct Piece {
    pub pose: [f64; 2],
    pub rate: [f64; 2],
    pub accel: [f64; 2],
    pub duration: f64,
}

impl Piece {
    fn at(&self, tau: f64) -> ([f64; 2], [f64; 2]) {
        let f = |k: usize| {
            (
                self.pose[k] + self.rate[k] * tau + 0.5 * self.accel[k] * tau * tau,
                self.rate[k] + self.accel[k] * tau,
            )
        };
        let (a, b) = (f(0), f(1));
        ([a.0, b.0], [a.1, b.1])
    }

    fn end(&self) -> [f64; 2] {
        self.at(self.duration).0
    }
}

/// One cycle of constant-rate pieces of `steps`.
pub fn cycle_of_steps(steps: &[TestStep]) -> Vec<Piece> {
    let mut out = Vec::new();
    let mut pose = [0.0f64; 2];
    for &(axis, angle, time, dwell) in steps {
        for (rate, d) in [(angle / time, time), (0.0, dwell)] {
            if d == 0.0 {
                continue;
            }
            let mut r = [0.0; 2];
            r[axis] = rate;
            let p = Piece {
                pose,
                rate: r,
                accel: [0.0; 2],
                duration: d,
            };
            pose = p.end();
            out.push(p);
        }
    }
    out
}

/// One cycle of an indexed scheme about the vertical: `dwell` s at each
/// angle, moving to the next in `transition` s, accelerating half the
/// time and decelerating the other half.
pub fn cycle_of_indexed(angles: &[f64], dwell: f64, transition: f64) -> Vec<Piece> {
    let mut out = Vec::new();
    for (i, &from) in angles.iter().enumerate() {
        let to = angles[(i + 1) % angles.len()];
        out.push(Piece {
            pose: [from, 0.0],
            rate: [0.0; 2],
            accel: [0.0; 2],
            duration: dwell,
        });
        let a = 4.0 * (to - from) / (transition * transition);
        let half = 0.5 * transition;
        out.push(Piece {
            pose: [from, 0.0],
            rate: [0.0; 2],
            accel: [a, 0.0],
            duration: half,
        });
        out.push(Piece {
            pose: [0.5 * (from + to), 0.0],
            rate: [a * half, 0.0],
            accel: [-a, 0.0],
            duration: half,
        });
    }
    out
}

/// The cycle repeated (each repeat shifted by the poses it leaves) until `t_end`.
pub fn repeat(cycle: &[Piece], t_end: f64) -> Vec<Piece> {
    let first = cycle[0].pose;
    let last = cycle.last().unwrap().end();
    let shift = [last[0] - first[0], last[1] - first[1]];
    let (mut out, mut t, mut n) = (Vec::new(), 0.0, 0.0);
    loop {
        for p in cycle {
            let mut q = *p;
            q.pose = [p.pose[0] + n * shift[0], p.pose[1] + n * shift[1]];
            q.duration = q.duration.min(t_end - t);
            out.push(q);
            t += q.duration;
            if t >= t_end {
                return out;
            }
        }
        n += 1.0;
    }
}

/// The same steps as a scheme the library reads.
pub fn as_scheme(steps: &[TestStep]) -> Scheme {
    let steps: Vec<Value> = steps
        .iter()
        .map(|&(axis, angle, time, dwell)| {
            let axis = ["y", "x"][axis];
            json!({"axis": axis, "angle": angle, "duration": time, "dwell": dwell})
        })
        .collect();
    serde_json::from_value(json!({"kind": "sequence", "steps": steps})).unwrap()
}

/// Every error source, at 40° N, heading 0.4, starting as `initial` says.
pub fn every_source(duration: f64, initial: Value) -> (Scenario, Ins) {
    let doc = json!({
        "bias": [2e-3, -1.5e-3, 1e-3], "scale_factor": [1e-4, -2e-4, 3e-4],
        "misalignment": {"xy": 1e-4, "xz": -2e-4, "yx": 5e-5, "yz": 1.5e-4, "zx": -1e-4, "zy": 2e-4},
        "angle_error": 3e-4,
        "omega": 0.63, "duration": duration, "specific_force": [0, 9.80665, 0],
        "ins": {
            "latitude": 0.7, "heading": 0.4,
            "gyro": {"bias": [2e-6, 3e-6, -1e-6], "scale_factor": [1e-4, 5e-4, -2e-4],
                     "misalignment": {"xy": 1e-4, "xz": 3e-5, "yx": -5e-5, "yz": 2e-4, "zx": 1e-4, "zy": -2e-4}},
            "initial": initial
        }
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    (s, i.unwrap())
}

/// |got − want| ≤ tol × the largest of want's attitude, velocity or
/// position components, per group.
pub fn close(got: &State, want: &State, tol: f64, what: &str) {
    for (lo, n) in [(0, 3), (3, 2), (5, 2)] {
        let scale = (lo..lo + n).map(|i| want[i].abs()).fold(0.0, f64::max);
        for i in lo..lo + n {
            assert!(
                (got[i] - want[i]).abs() <= tol * scale,
                "{what}: state[{i}] {} vs {} (scale {scale})",
                got[i],
                want[i]
            );
        }
    }
}

pub struct Reference {
    pub s: Scenario,
    pub ins: Ins,
}

impl Reference {
    /// The forcing (δf_N, δf_E, δω_N, δω_E, δω_D) at pose (α, β) turning
    /// at (α̇, β̇): δA = Ĉᵀ(C·A + K·C·A + K0) − A and
    /// δΩ = Ĉᵀ(C·Ω + G·(C·Ω + w) + G0) − Ω, w = −α̇·C_x(β)·ŷ − β̇·x̂,
    /// C = C_x(β)·C_y(α), Ĉ = C_x(β)·C_y(α + Δφ).
    pub fn forcing(&self, pose: [f64; 2], rates: [f64; 2]) -> [f64; 5] {
        let (s, i) = (&self.s, &self.ins);
        let [a, b] = pose;
        let c = cx(b) * cy(a);
        let chat_t = (cx(b) * cy(a + s.angle_error)).transpose();
        let k = s.error_matrix();
        let gy = &i.gyro;
        let g_mat = gyro_matrix(gy);
        let acc = s.specific_force;
        let da = chat_t * (c * acc + k * c * acc + s.bias) - acc;
        let (sl, cl) = i.latitude.sin_cos();
        let (sp, cp) = i.heading.sin_cos();
        let w = i.earth_rate * Vector3::new(cl * cp, sl, -cl * sp);
        let own = -rates[0] * (cx(b) * Vector3::y()) - rates[1] * Vector3::x();
        let dw = chat_t * (c * w + g_mat * (c * w + own) + gy.bias) - w;
        [
            cp * da.x - sp * da.z,
            sp * da.x + cp * da.z,
            cp * dw.x - sp * dw.z,
            sp * dw.x + cp * dw.z,
            -dw.y,
        ]
    }

    pub fn derivative(&self, x: &State, pose: [f64; 2], rates: [f64; 2]) -> State {
        let i = &self.ins;
        let u = self.forcing(pose, rates);
        let (sl, cl) = i.latitude.sin_cos();
        let ws = i.earth_rate * sl;
        let (r, g) = (i.radius, self.s.specific_force.y);
        let [pn, pe, pd, vn, ve, rn, _] = [x[0], x[1], x[2], x[3], x[4], x[5], x[6]];
        State::from([
            -ws * pe + ve / r - ws * rn / r - u[2],
            ws * pn + i.earth_rate * cl * pd - vn / r - u[3],
            -i.earth_rate * cl * pe - i.latitude.tan() * ve / r - i.earth_rate * cl * rn / r - u[4],
            g * pe - 2.0 * ws * ve + u[0],
            -g * pn + 2.0 * ws * vn + u[1],
            vn,
            ve,
        ])
    }

    /// RK4 along the pieces, steps of at most 0.004 rad of turn and 2 s.
    pub fn integrate_pieces(&self, x0: State, pieces: &[Piece]) -> State {
        let mut x = x0;
        self.walk_pieces(&mut x, pieces, &mut |_, _| {});
        x
    }

    /// The largest horizontal position and velocity error over the RK4
    /// nodes along the pieces (steps as [`Reference::integrate_pieces`]).
    pub fn peaks_pieces(&self, x0: State, pieces: &[Piece]) -> (f64, f64) {
        let mut x = x0;
        let mut top = (x0[5].hypot(x0[6]), x0[3].hypot(x0[4]));
        self.walk_pieces(&mut x, pieces, &mut |_, y| {
            top = (top.0.max(y[5].hypot(y[6])), top.1.max(y[3].hypot(y[4])));
        });
        top
    }

    /// RK4 from `x` along the pieces, `node(t, x)` at every step's end.
    pub fn walk_pieces(&self, x: &mut State, pieces: &[Piece], node: &mut dyn FnMut(f64, &State)) {
        let mut start = 0.0;
        for p in pieces {
            let rate = p.rate[0].abs().max(p.rate[1].abs())
                + 0.5 * (p.accel[0].abs().max(p.accel[1].abs())) * p.duration;
            let n = ((rate * p.duration / 0.004).ceil() as usize)
                .max((p.duration / 2.0).ceil() as usize)
                .max(1);
            let h = p.duration / n as f64;
            for j in 0..n {
                let t = j as f64 * h;
                let f = |x: &State, tau: f64| {
                    let (pose, rates) = p.at(tau);
                    self.derivative(x, pose, rates)
                };
                let k1 = f(x, t);
                let k2 = f(&(*x + k1 * (0.5 * h)), t + 0.5 * h);
                let k3 = f(&(*x + k2 * (0.5 * h)), t + 0.5 * h);
                let k4 = f(&(*x + k3 * h), t + h);
                *x += (k1 + 2.0 * k2 + 2.0 * k3 + k4) * (h / 6.0);
                node(start + t + h, x);
            }
            start += p.duration;
        }
    }

    /// RK4 along `steps` repeated to the scenario's duration.
    pub fn integrate(&self, x0: State, steps: &[TestStep]) -> State {
        self.integrate_pieces(x0, &repeat(&cycle_of_steps(steps), self.s.duration))
    }

    /// The levelling and gyrocompass attitude of a forcing mean ū.
    pub fn level_and_gyrocompass(&self, u: &[f64; 5]) -> [f64; 3] {
        let i = &self.ins;
        let (sl, cl) = i.latitude.sin_cos();
        let g = self.s.specific_force.y;
        let phi_n = u[1] / g;
        let phi_e = -u[0] / g;
        [
            phi_n,
            phi_e,
            (u[3] - i.earth_rate * sl * phi_n) / (i.earth_rate * cl),
        ]
    }

    /// The attitude an alignment over `cycle` leaves (docs/ins.md §3): the
    /// levelling and gyrocompass attitude of the cycle's mean forcing ū,
    /// and, with `centred`, plus the cycle's mean of the running integral
    /// I(t) = ∫₀ᵗ(δω − δω̄)dτ, built node by node (not as the weighted
    /// integral the library takes): composite Simpson on each piece, I at
    /// a panel's midpoint by the three-point rule h/12·(5, 8, −1).
    pub fn aligned(&self, cycle: &[Piece], centred: bool) -> State {
        let period: f64 = cycle.iter().map(|p| p.duration).sum();
        // Per piece: its node spacing and its forcing at 2n + 1 nodes.
        let sampled: Vec<(f64, Vec<[f64; 5]>)> = cycle
            .iter()
            .map(|p| {
                let rate = p.rate[0].abs().max(p.rate[1].abs())
                    + 0.5 * (p.accel[0].abs().max(p.accel[1].abs())) * p.duration;
                let n = ((rate * p.duration / 0.002).ceil() as usize).max(4);
                let h = p.duration / (2 * n) as f64;
                let u = (0..=2 * n)
                    .map(|j| {
                        let (pose, rates) = p.at(j as f64 * h);
                        self.forcing(pose, rates)
                    })
                    .collect();
                (h, u)
            })
            .collect();
        let simpson = |h: f64, f: &dyn Fn(usize) -> f64, n2: usize| {
            (0..=n2)
                .map(|j| {
                    let w = if j == 0 || j == n2 {
                        1.0
                    } else if j % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    w * f(j)
                })
                .sum::<f64>()
                * h
                / 3.0
        };
        let mut mean = [0.0; 5];
        for (h, u) in &sampled {
            for (k, m) in mean.iter_mut().enumerate() {
                *m += simpson(*h, &|j| u[j][k], u.len() - 1) / period;
            }
        }
        let base = self.level_and_gyrocompass(&mean);
        let mut phi = base;
        if centred {
            let mut start = [0.0f64; 3];
            let mut sum = [0.0f64; 3];
            for (h, u) in &sampled {
                for k in 0..3 {
                    let f = |j: usize| u[j][k + 2] - mean[k + 2];
                    let mut running = vec![start[k]];
                    for m in 0..(u.len() - 1) / 2 {
                        let (f0, f1, f2) = (f(2 * m), f(2 * m + 1), f(2 * m + 2));
                        let at = running[2 * m];
                        running.push(at + h / 12.0 * (5.0 * f0 + 8.0 * f1 - f2));
                        running.push(at + h / 3.0 * (f0 + 4.0 * f1 + f2));
                    }
                    sum[k] += simpson(*h, &|j| running[j], u.len() - 1);
                    start[k] = *running.last().unwrap();
                }
            }
            for k in 0..3 {
                phi[k] += sum[k] / period;
            }
        }
        State::from([phi[0], phi[1], phi[2], 0.0, 0.0, 0.0, 0.0])
    }
}
