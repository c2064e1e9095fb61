//! The largest accelerometer or gyro bias under a statistic (module
//! `statistic`): bisected on the output times from the fixed-error
//! answer, an upper bound. Units: SI.

use nalgebra::{Vector2, Vector3};

use super::super::bias::Kind;
use super::super::judge::zeroed;
use super::super::*;
use super::field::{generators, pairs, Field, Vertices};
use super::StatBias;
use crate::models::ins::sim::exact::exact;

/// The largest bias of `kind` on `prof` under the statistic: bisected on
/// the output times from the fixed-error answer `det` (an upper bound:
/// the statistic is at least the fixed errors' norm).
#[allow(clippy::too_many_arguments)]
pub(super) fn stat_bias(
    s: &Scenario,
    i: &Ins,
    prof: &Profile,
    field: &Field,
    kind: Kind,
    det: &InsBiasAnswer,
    signs: Signs,
    budgets: &[(Quantity, f64, usize)],
) -> Result<StatBias, Error> {
    let none = StatBias {
        magnitude: None,
        bias: None,
        limited_by: None,
        unreachable: false,
    };
    let free = signs == Signs::Worst;
    let (rs, ri) = kind.with(s, i, &Vector3::zeros());
    let rest = generators(&rs, &ri, prof, &field.times, signs)?;
    // The sized bias's generators: a unit bias on each axis (signs free),
    // or the fixed-error answer's direction (as entered).
    let (s0, i0) = zeroed(s, i);
    let units: Vec<(Scenario, Ins)> = if free {
        kind.axes()
            .iter()
            .map(|&a| {
                let mut e = Vector3::zeros();
                e[a] = 1.0;
                kind.with(&s0, &i0, &e)
            })
            .collect()
    } else {
        match (det.bias, det.magnitude) {
            (Some(b), Some(m)) if m > 0.0 => vec![kind.with(&s0, &i0, &(b / m))],
            _ => vec![],
        }
    };
    let unit_paths = units
        .iter()
        .map(|(us, ui)| exact(us, ui, prof, &field.times).map(|x| pairs(&x)))
        .collect::<Result<Vec<_>, _>>()?;
    let v: Vec<[Vertices; 2]> = rest
        .iter()
        .enumerate()
        .map(|(j, r)| {
            [0, 1].map(|c| {
                let u: Vec<Vector2<f64>> = unit_paths.iter().map(|p| p[j][c]).collect();
                Vertices::of(&r[c], free, &u)
            })
        })
        .collect();
    let mut hint = 0;
    if field.first_break(&v, 0.0, budgets, &mut hint).is_some() {
        return Ok(StatBias {
            unreachable: true,
            ..none
        });
    }
    let moved = v.iter().any(|x| x.iter().any(Vertices::moved));
    if !moved {
        return Ok(none);
    }
    let mut hi = det.magnitude.filter(|m| *m > 0.0).unwrap_or(1e-9);
    let mut lo = 0.0;
    let mut broke = None;
    for _ in 0..200 {
        match field.first_break(&v, hi, budgets, &mut hint) {
            Some((_, q)) => {
                broke = Some(q);
                break;
            }
            None => {
                lo = hi;
                hi *= 2.0;
            }
        }
    }
    let Some(mut limited) = broke else {
        return Ok(none);
    };
    while hi - lo > 1e-6 * hi {
        let mid = 0.5 * (lo + hi);
        match field.first_break(&v, mid, budgets, &mut hint) {
            Some((_, q)) => {
                hi = mid;
                limited = q;
            }
            None => lo = mid,
        }
    }
    let mut bias = Vector3::zeros();
    match (free, det.bias, det.magnitude) {
        (true, Some(b), _) => {
            for &a in kind.axes() {
                bias[a] = lo * b[a].signum();
            }
        }
        (true, None, _) => {
            for &a in kind.axes() {
                bias[a] = lo;
            }
        }
        (false, Some(b), Some(m)) if m > 0.0 => bias = b * (lo / m),
        _ => {}
    }
    Ok(StatBias {
        magnitude: Some(lo),
        bias: Some(bias),
        limited_by: Some(limited),
        unreachable: false,
    })
}
