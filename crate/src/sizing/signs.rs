//! The worst case over the signs of a datasheet's figures.
//!
//! A datasheet's ±5 °/h bias or ±500 ppm scale factor is a tolerance: it
//! says nothing of the sign. The horizontal error at a time is linear in
//! the figures, e = Σ_k s_k·a_k with a_k the response to figure k alone
//! (a 2-vector: north and east) and s_k = ±1, so its largest norm over all
//! 2^K sign choices is the largest vertex of the zonotope Σ_k [−a_k, a_k]:
//! `max_u Σ_k |u·a_k|` over unit u, reached on one of the 2M arcs between
//! the directions perpendicular to the M nonzero a_k, where the signs are
//! those of u·a_k. Exact: the arcs' sign choices in O(M²) per time
//! (`patterns`), their largest norm in O(M log M) (`worst_norm`). Units:
//! those of the a_k.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// How sizing takes the signs of the entered figures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Signs {
    /// Every figure is a tolerance ±|value|: the worst choice of signs.
    Worst,
    /// The figures as typed (a known unit's calibrated errors).
    AsEntered,
}

/// The sign choices of the arcs of `gens` (module doc): one vector of
/// ±1 per arc, a zero generator taking +1. At least one choice.
pub fn patterns(gens: &[Vector2<f64>]) -> Vec<Vec<f64>> {
    use std::f64::consts::{FRAC_PI_2, TAU};
    let mut cuts: Vec<f64> = gens
        .iter()
        .filter(|g| g.x != 0.0 || g.y != 0.0)
        .flat_map(|g| {
            let a = crate::math::atan2(g.y, g.x);
            [a + FRAC_PI_2, a - FRAC_PI_2]
        })
        .map(|a| a.rem_euclid(TAU))
        .collect();
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let mids: Vec<f64> = if cuts.is_empty() {
        vec![0.0]
    } else {
        (0..cuts.len())
            .map(|j| {
                let next = if j + 1 < cuts.len() {
                    cuts[j + 1]
                } else {
                    cuts[0] + TAU
                };
                0.5 * (cuts[j] + next)
            })
            .collect()
    };
    mids.iter()
        .map(|&m| {
            let (s, c) = crate::math::sin_cos(m);
            gens.iter()
                .map(|g| if c * g.x + s * g.y < 0.0 { -1.0 } else { 1.0 })
                .collect()
        })
        .collect()
}

/// max over all signs of ‖Σ_k s_k·g_k‖: the zonotope's vertices in
/// order. With every generator turned into the half-plane of angles
/// [0, π) (the sign set is symmetric) and sorted by angle, the vertices
/// from Σ_k g_k on are the partial sums with the first j generators
/// flipped, j = 0..M; the other half are their opposites. O(M log M).
pub fn worst_norm(gens: &[Vector2<f64>]) -> f64 {
    const ON_STACK: usize = 48;
    let mut stack = [(0.0, Vector2::zeros()); ON_STACK];
    let mut heap = Vec::new();
    let half: &mut [(f64, Vector2<f64>)] = if gens.len() <= ON_STACK {
        &mut stack[..gens.len()]
    } else {
        heap.resize(gens.len(), (0.0, Vector2::zeros()));
        &mut heap
    };
    // Each with 1 − x/(|x| + y), which grows with the angle over [0, π):
    // a total order without an arctangent. Zero generators are left out.
    let mut m = 0;
    for g in gens.iter().filter(|g| g.x != 0.0 || g.y != 0.0) {
        let g = if g.y < 0.0 || (g.y == 0.0 && g.x < 0.0) {
            -g
        } else {
            *g
        };
        half[m] = (1.0 - g.x / (g.x.abs() + g.y), g);
        m += 1;
    }
    let half = &mut half[..m];
    half.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let mut vertex: Vector2<f64> = half.iter().map(|(_, g)| g).sum();
    let mut best = vertex.norm_squared();
    for (_, g) in half.iter() {
        vertex -= 2.0 * g;
        best = best.max(vertex.norm_squared());
    }
    best.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against every one of the 2^K sign choices, on seeded generators
    /// (some zero, some parallel).
    #[test]
    fn the_arcs_find_the_largest_of_all_sign_choices() {
        let mut state = 0x1234_5678_u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for k in 0..=9 {
            for _ in 0..20 {
                let mut gens: Vec<Vector2<f64>> =
                    (0..k).map(|_| Vector2::new(next(), next())).collect();
                if k > 2 {
                    gens[1] = Vector2::zeros();
                    gens[2] = gens[0] * -2.5;
                }
                let mut brute = 0.0f64;
                for mask in 0..(1u32 << k) {
                    let sum = gens
                        .iter()
                        .enumerate()
                        .fold(Vector2::zeros(), |acc, (j, g)| {
                            acc + g * if mask >> j & 1 == 1 { -1.0 } else { 1.0 }
                        });
                    brute = brute.max(sum.norm());
                }
                let got = worst_norm(&gens);
                assert!(
                    (got - brute).abs() <= 1e-12 * brute.max(1.0),
                    "{k}: {got} vs {brute}"
                );
            }
        }
    }

    /// Beyond the stack's room, against the largest sum over the arcs'
    /// sign choices.
    #[test]
    fn many_generators_agree_with_the_arcs() {
        let gens: Vec<Vector2<f64>> = (0..60)
            .map(|k| {
                let a = 0.37 * k as f64;
                Vector2::new(crate::math::cos(a), crate::math::sin(a)) * (1.0 + (k % 7) as f64)
            })
            .collect();
        let arcs = patterns(&gens)
            .iter()
            .map(|s| {
                gens.iter()
                    .zip(s)
                    .fold(Vector2::zeros(), |acc, (g, s)| acc + g * *s)
                    .norm()
            })
            .fold(0.0, f64::max);
        let got = worst_norm(&gens);
        assert!((got - arcs).abs() <= 1e-12 * arcs, "{got} vs {arcs}");
    }
}
