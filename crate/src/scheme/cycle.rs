//! What one cycle of a scheme does, by Gauss–Legendre quadrature over its
//! segments: the time averages of the harmonics δA is made of, and the
//! drift the turns themselves excite through the gyros' scale factors and
//! non-orthogonality. Angles in rad, times in s.

use super::build::sweep;
use super::{Profile, Segment};

/// The time averages over one cycle of the harmonics δA is made of:
/// ⟨cos θ⟩, ⟨sin θ⟩, ⟨cos 2θ⟩, ⟨sin 2θ⟩, split into the dwells (segments
/// at rest) and the moves, each weighted by its share of the cycle's time.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CycleMeans {
    pub dwells: [f64; 4],
    pub moves: [f64; 4],
    /// The share of the cycle's time spent on this frame.
    pub share: f64,
}

/// Gauss–Legendre, 5 nodes on [−1, 1]: exact to degree 9. On pieces over
/// which 2θ turns by at most π/8 the error is ~1e-17 of the integrand.
pub(crate) fn gauss5() -> ([f64; 5], [f64; 5]) {
    let a = (5.0 - 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0;
    let b = (5.0 + 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0;
    let wa = (322.0 + 13.0 * 70f64.sqrt()) / 900.0;
    let wb = (322.0 - 13.0 * 70f64.sqrt()) / 900.0;
    ([-b, -a, 0.0, a, b], [wb, wa, 128.0 / 225.0, wa, wb])
}

/// One Gauss–Legendre node on a segment: the time into it (s), the
/// turning axis's angle (rad) and rate (rad/s) there, and its weight (s).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Node {
    pub tau: f64,
    pub angle: f64,
    pub rate: f64,
    pub weight: f64,
}

/// The 5-node Gauss–Legendre nodes of `seg` (starting at angle `theta`),
/// on pieces over which the axis turns at most `max_turn` rad: one array a
/// piece, in order.
pub(crate) fn pieces(seg: &Segment, theta: f64, max_turn: f64) -> impl Iterator<Item = [Node; 5]> {
    let (x, w) = gauss5();
    let swept = (seg.rate.abs() + 0.5 * seg.acceleration.abs() * seg.duration) * seg.duration;
    let n = (swept / max_turn).ceil().max(1.0);
    let h = seg.duration / n;
    let seg = *seg;
    (0..n as usize).map(move |i| {
        let mid = (i as f64 + 0.5) * h;
        std::array::from_fn(|k| {
            let tau = mid + 0.5 * h * x[k];
            Node {
                tau,
                angle: theta + seg.rate * tau + 0.5 * seg.acceleration * tau * tau,
                rate: seg.rate + seg.acceleration * tau,
                weight: 0.5 * h * w[k],
            }
        })
    })
}

impl Profile {
    /// `CycleMeans` of the repeating cycle, one per frame (the harmonics
    /// are the frame's, of its turning axis's angle); the prefix, a
    /// spin-up, happens once and leaves no mean. `None` for an endless
    /// cycle (fixed or continuous rotation: there the mean is the
    /// harmonics' own, or the whole δA at rest).
    pub fn cycle_means(&self) -> Option<Vec<CycleMeans>> {
        let period: f64 = self.cycle.iter().map(|s| s.duration).sum();
        if !period.is_finite() {
            return None;
        }
        let mut out = vec![CycleMeans::default(); self.frames.len()];
        let first_cycle = self
            .segments()
            .skip(self.prefix.len())
            .take(self.cycle.len());
        for (seg, theta) in first_cycle {
            let mut sum = [0.0; 4];
            for node in pieces(&seg, theta, std::f64::consts::PI / 16.0).flatten() {
                let (s1, c1) = crate::math::sin_cos(node.angle);
                let (s2, c2) = crate::math::sin_cos(2.0 * node.angle);
                for (acc, v) in sum.iter_mut().zip([c1, s1, c2, s2]) {
                    *acc += node.weight * v;
                }
            }
            let moving = seg.rate != 0.0 || seg.acceleration != 0.0;
            let means = &mut out[seg.frame];
            means.share += seg.duration / period;
            let slot = if moving {
                &mut means.moves
            } else {
                &mut means.dwells
            };
            for (acc, v) in slot.iter_mut().zip(sum) {
                *acc += v / period;
            }
        }
        Some(out)
    }
}

/// What one cycle of a scheme does with the errors that the turns
/// themselves excite: each gyro's scale factor and non-orthogonality
/// times the platform's own rate w. In the instrument frame the attitude
/// drift they drive over [0, t] is `∫₀ᵗ Ĉᵀ·G·w dτ`, for G each unit
/// matrix E_ij (gyro i sensing rate j). Angles in rad, per unit of G.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CycleFacts {
    /// The cycle's length (s).
    pub period: f64,
    /// Net turns per cycle about each gimbal axis: where they are not 0 the
    /// cables wind up, and the axis needs a slip ring.
    pub net_turns: NetTurns,
    /// Whether the cycle's mean of Ĉᵀ is zero (to 1e-9): every constant
    /// bias, accelerometer and gyro, modulated on every axis.
    pub cancels_biases: bool,
    /// Whether `∫Ĉᵀ·E_ij·w dt` over the cycle is zero (to 1e-9) for every
    /// i, j: the turns' own gyro errors cancel for any G.
    pub cancels_turn_errors: bool,
    /// The largest |∫₀ᵗ Ĉᵀ·E_ij·w dτ| within the cycle, per unit scale
    /// factor (i = j) and per unit non-orthogonality (i ≠ j): how far the
    /// attitude swings before a cycle cancels it.
    pub excursion: Excursion,
}

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct NetTurns {
    pub y: f64,
    pub x: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Excursion {
    pub scale_factor: f64,
    pub non_orthogonality: f64,
}

impl Profile {
    /// [`CycleFacts`] of the repeating cycle; `None` for an endless one
    /// (fixed, continuous). Gauss–Legendre on pieces of at most π/64 of
    /// turn, the excursion read at the pieces' ends.
    pub fn cycle_facts(&self) -> Option<CycleFacts> {
        use nalgebra::{Matrix3, Vector3};
        let period: f64 = self.cycle.iter().map(|s| s.duration).sum();
        if !period.is_finite() {
            return None;
        }
        let mut mean = Matrix3::<f64>::zeros();
        let mut drift = [[Vector3::<f64>::zeros(); 3]; 3];
        let mut swing = [0.0f64; 2];
        let mut net = [0.0f64; 2];
        let first_cycle = self
            .segments()
            .skip(self.prefix.len())
            .take(self.cycle.len());
        for (seg, theta) in first_cycle {
            let frame = &self.frames[seg.frame];
            let axis = frame.turn_axis();
            net[frame.axis.index()] += sweep(&seg);
            for piece in pieces(&seg, theta, std::f64::consts::PI / 64.0) {
                for node in piece {
                    let ct = frame.c(crate::scheme::gimbal::cis(node.angle)).transpose();
                    let weight = node.weight;
                    mean += ct * (weight / period);
                    let own = axis * node.rate;
                    for (gi, row) in drift.iter_mut().enumerate() {
                        for (j, d) in row.iter_mut().enumerate() {
                            *d += ct.column(gi) * (own[j] * weight);
                        }
                    }
                }
                for (gi, row) in drift.iter().enumerate() {
                    for (j, d) in row.iter().enumerate() {
                        let k = usize::from(gi != j);
                        swing[k] = swing[k].max(d.norm());
                    }
                }
            }
        }
        let left = drift
            .iter()
            .flatten()
            .map(|d| d.amax())
            .fold(0.0f64, |a, b| if b > a { b } else { a });
        let tau = std::f64::consts::TAU;
        Some(CycleFacts {
            period,
            net_turns: NetTurns {
                y: net[0] / tau,
                x: net[1] / tau,
            },
            cancels_biases: mean.amax() < 1e-9,
            cancels_turn_errors: left < 1e-9,
            excursion: Excursion {
                scale_factor: swing[0],
                non_orthogonality: swing[1],
            },
        })
    }
}
