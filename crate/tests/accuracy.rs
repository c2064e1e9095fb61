//! CEP50, R95 and 2DRMS: the exact radii against the circular closed forms
//! (Rayleigh, and the Rice law's own series), against a long Monte Carlo
//! of the test's own normals for offset elliptic errors, and at singular
//! covariances (a line, a point).
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // the test's own numbers use std's functions

use rand::{rngs::StdRng, Rng, SeedableRng};
use rand_distr::StandardNormal;
use rotmod::sim::accuracy::Radii;

fn close(got: f64, want: f64, rel: f64, what: &str) {
    assert!(
        (got - want).abs() <= rel * want.abs().max(1e-300),
        "{what}: {got} against {want}"
    );
}

/// Σ = σ²I, μ = 0: the radius is Rayleigh, P(r) = 1 − e^{−r²/2σ²}.
#[test]
fn circular_errors_have_the_rayleigh_radii() {
    for sigma in [1e-3, 1.0, 2500.0] {
        let r = Radii::exact([0.0, 0.0], [[sigma * sigma, 0.0], [0.0, sigma * sigma]]);
        close(r.cep50, sigma * (2.0 * 2f64.ln()).sqrt(), 1e-9, "CEP50");
        close(r.r95, sigma * (-2.0 * 0.05f64.ln()).sqrt(), 1e-9, "R95");
        close(r.two_drms, 2.0 * 2f64.sqrt() * sigma, 1e-15, "2DRMS");
        // The printed constants.
        close(r.cep50 / sigma, 1.1774, 1e-4, "1.1774 σ");
        close(r.r95 / sigma, 2.4477, 1e-4, "2.4477 σ");
        close(r.two_drms / sigma, 2.8284, 1e-4, "2.8284 σ");
    }
}

/// The Rice law's CDF, 1 − Q₁(ν/σ, r/σ), by Marcum's Q series.
fn rice_cdf(nu: f64, sigma: f64, r: f64) -> f64 {
    let (a, b) = (nu / sigma, r / sigma);
    // Q₁(a, b) = e^{−(a²+b²)/2} Σ_k (a/b)^k I_k(ab); 1 − Q₁ = e^{−(a²+b²)/2} Σ_{k≥1} (b/a)^k I_k(ab).
    let x = a * b;
    // I_k(x) e^{−x} by the series, for moderate x.
    let bessel = |k: u32| {
        let mut term = (0.5 * x).powi(k as i32) / (1..=k).map(f64::from).product::<f64>();
        let mut sum = term;
        for m in 1..400 {
            term *= 0.25 * x * x / (m as f64 * (m + k) as f64);
            sum += term;
        }
        sum
    };
    let mut s = 0.0;
    for k in 1..200 {
        s += (b / a).powi(k) * bessel(k as u32);
    }
    (-(a * a + b * b) / 2.0).exp() * s
}

/// An offset circular error: the radii are the Rice law's quantiles.
#[test]
fn offset_circular_errors_have_the_rice_radii() {
    let (nu, sigma) = (1.5, 1.0);
    let r = Radii::exact([nu * 0.6, nu * 0.8], [[1.0, 0.0], [0.0, 1.0]]);
    close(rice_cdf(nu, sigma, r.cep50), 0.5, 1e-8, "P(CEP50)");
    close(rice_cdf(nu, sigma, r.r95), 0.95, 1e-8, "P(R95)");
    close(r.two_drms, 2.0 * (nu * nu + 2.0).sqrt(), 1e-15, "2DRMS");
}

/// Offset elliptic errors, correlated: the exact radii within the sampling
/// error of 4·10⁶ runs of the test's own normals, and `of_runs` on those
/// runs is that Monte Carlo.
#[test]
fn elliptic_errors_match_a_long_monte_carlo() {
    let mut rng = StdRng::seed_from_u64(7);
    for (mu, sigma) in [
        ([0.0, 0.0], [[9.0, 2.0], [2.0, 1.0]]),
        ([3.0, -1.0], [[4.0, -1.5], [-1.5, 1.0]]),
        ([50.0, 0.0], [[1.0, 0.0], [0.0, 1e-4]]),
    ] {
        let exact = Radii::exact(mu, sigma);
        // Σ = L·Lᵀ, L lower-triangular.
        let l00 = sigma[0][0].sqrt();
        let l10 = sigma[1][0] / l00;
        let l11 = (sigma[1][1] - l10 * l10).max(0.0).sqrt();
        let n = 4_000_000;
        let runs: Vec<[f64; 2]> = (0..n)
            .map(|_| {
                let (a, b): (f64, f64) = (rng.sample(StandardNormal), rng.sample(StandardNormal));
                [mu[0] + l00 * a, mu[1] + l10 * a + l11 * b]
            })
            .collect();
        let mc = Radii::of_runs(&runs);
        // A quantile's standard error, √(p(1−p)/n)/f(r), f the radius's
        // density there (counted from the runs over ±2 % of r); five of them.
        let density = |r: f64| {
            let d = 0.02 * r;
            let c = runs
                .iter()
                .filter(|e| (e[0].hypot(e[1]) - r).abs() <= d)
                .count();
            c as f64 / (n as f64 * 2.0 * d)
        };
        let se = |p: f64, r: f64| (p * (1.0 - p) / n as f64).sqrt() / density(r);
        assert!(
            (mc.cep50 - exact.cep50).abs() <= 5.0 * se(0.5, exact.cep50),
            "CEP50 {} against {}",
            mc.cep50,
            exact.cep50
        );
        assert!(
            (mc.r95 - exact.r95).abs() <= 5.0 * se(0.95, exact.r95),
            "R95 {} against {}",
            mc.r95,
            exact.r95
        );
        close(mc.two_drms, exact.two_drms, 1e-3, "2DRMS");
        // The direct count.
        let inside = runs
            .iter()
            .filter(|e| e[0].hypot(e[1]) <= exact.cep50)
            .count();
        close(
            inside as f64 / n as f64,
            0.5,
            5.0 * 0.5 / (n as f64).sqrt() / 0.5,
            "P(‖e‖ ≤ CEP50)",
        );
    }
}

/// Singular Σ: on a line the radius is the one-dimensional law's, at a
/// point it is ‖μ‖.
#[test]
fn singular_covariances_have_their_own_radii() {
    let point = Radii::exact([3.0, 4.0], [[0.0, 0.0], [0.0, 0.0]]);
    assert_eq!((point.cep50, point.r95, point.two_drms), (5.0, 5.0, 10.0));
    // e = (x, 0), x ~ N(0, 1): P(|x| ≤ r) = 0.5 at r = 0.6745, 0.95 at 1.96.
    let line = Radii::exact([0.0, 0.0], [[1.0, 0.0], [0.0, 0.0]]);
    close(line.cep50, 0.674_489_750_196_081_7, 1e-9, "line CEP50");
    close(line.r95, 1.959_963_984_540_054, 1e-9, "line R95");
    // A line turned by 30°, offset across it by 2: |x₂| = 2 fixed.
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let turned = Radii::exact([-2.0 * s, 2.0 * c], [[c * c, c * s], [c * s, s * s]]);
    // P(x₁² ≤ r² − 4) = 0.5: r = √(0.6745² + 4).
    close(
        turned.cep50,
        (0.674_489_750_196_081_7f64.powi(2) + 4.0).sqrt(),
        1e-9,
        "turned CEP50",
    );
}

/// The radius is the root however its search starts: from no guess, from
/// a guess far to either side and from the answer itself, for offset
/// ellipses of every shape (nearly a line, nearly a circle, the offset
/// along either axis and dominant or not), the same radius to 1e-11, and
/// the probability there is p to 1e-12.
#[test]
fn the_radius_is_the_root_from_any_start() {
    let cases = [
        ([0.0, 0.0], [[4.0, 1.0], [1.0, 0.5]]),
        ([30.0, -5.0], [[4.0, 1.0], [1.0, 0.5]]),
        ([0.1, 0.2], [[1.0, 0.0], [0.0, 1e-6]]),
        ([2.0, 0.0], [[1e-4, 0.0], [0.0, 1.0]]),
        ([-7.0, 7.0], [[9.0, -8.9], [-8.9, 9.0]]),
        ([1e3, 2e3], [[2.5e5, 0.0], [0.0, 2.4e5]]),
    ];
    for (mu, sigma) in cases {
        for p in [0.5, 0.95] {
            let r = Radii::radius(mu, sigma, p);
            close(Radii::within(mu, sigma, r), p, 1e-12, "P at the radius");
            for start in [1e-3 * r, 0.5 * r, r, 2.0 * r, 30.0 * r] {
                close(
                    Radii::radius_near(mu, sigma, p, Some(start)),
                    r,
                    1e-11,
                    &format!("{mu:?} {sigma:?} p {p} from {start}"),
                );
            }
        }
    }
}
