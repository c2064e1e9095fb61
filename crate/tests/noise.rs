//! The normal generator against rand_distr's, and the noise processes' laws.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rotmod::sim::noise::{self, normal, Noise, Processes};

fn moments(xs: &[f64]) -> [f64; 4] {
    let n = xs.len() as f64;
    let m = xs.iter().sum::<f64>() / n;
    let c = |p: i32| xs.iter().map(|x| (x - m).powi(p)).sum::<f64>() / n;
    let v = c(2);
    [m, v, c(3) / v.powf(1.5), c(4) / (v * v)]
}

/// 4e6 draws, one at a time and in the simulation's blocks: mean 0, variance 1, skew 0, kurtosis 3, tails P(|x| > 2, 3, 4),
/// each within 5 standard errors, and rand_distr's generator beside it
/// within the same bounds.
#[test]
fn ziggurat_draws_are_standard_normal() {
    let n = 4_000_005; // whole steps of nine
    let mut r = noise::rng(99);
    let ours: Vec<f64> = (0..n).map(|_| normal(&mut r)).collect();
    // The simulation's form: interleaved streams, drawn in blocks.
    let mut block = noise::Normals::new([true; noise::SLOTS], &mut r);
    let blocks: Vec<f64> = (0..n / noise::SLOTS)
        .flat_map(|_| block.take().to_vec())
        .collect();
    let mut s = rand::rngs::StdRng::seed_from_u64(99);
    let theirs: Vec<f64> = (0..n).map(|_| StandardNormal.sample(&mut s)).collect();
    let se = |var: f64| (var / n as f64).sqrt();
    for xs in [&ours, &blocks, &theirs] {
        let [m, v, skew, kurt] = moments(xs);
        assert!(m.abs() < 5.0 * se(1.0), "mean {m}");
        assert!((v - 1.0).abs() < 5.0 * se(2.0), "variance {v}");
        assert!(skew.abs() < 5.0 * se(6.0), "skew {skew}");
        assert!((kurt - 3.0).abs() < 5.0 * se(24.0), "kurtosis {kurt}");
        for (k, p) in [
            (2.0, 0.045500263896),
            (3.0, 0.002699796063),
            (4.0, 6.334248e-5),
        ] {
            let got = xs.iter().filter(|x| x.abs() > k).count() as f64 / n as f64;
            assert!(
                (got - p).abs() < 5.0 * (p * (1.0 - p) / n as f64).sqrt(),
                "P(|x| > {k}) = {got}, want {p}"
            );
        }
    }
    // The far tail is reached (beyond the ziggurat's R = 3.65).
    assert!(ours.iter().any(|x| x.abs() > 4.5));
    assert!(blocks.iter().any(|x| x.abs() > 4.5));
}

#[test]
fn gauss_markov_starts_and_stays_stationary() {
    let n = Noise {
        bias_instability: [2e-3, 0.0, 0.0],
        correlation_time: [10.0, 1.0, 1.0],
        ..Default::default()
    };
    let (mut sum2_start, mut sum2_end) = (0.0, 0.0);
    let runs = 4000;
    for seed in 0..runs {
        let mut r = noise::rng(seed);
        let mut p = Processes::new(&n, 0.1, &mut r);
        sum2_start += p.bias()[0].powi(2);
        let mut z = noise::Normals::new(p.slots(), &mut r);
        for _ in 0..500 {
            let _ = p.step(z.take());
        }
        sum2_end += p.bias()[0].powi(2);
    }
    for s2 in [sum2_start, sum2_end] {
        let sd = (s2 / runs as f64).sqrt();
        assert!((sd / 2e-3 - 1.0).abs() < 0.05, "σ {sd}");
    }
}
