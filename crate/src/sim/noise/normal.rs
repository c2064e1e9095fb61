//! Standard normals for the noise, seeded and portable.
//!
//! The generator is Xoshiro256++ seeded by SplitMix64 (the same stream on
//! every platform, unlike `SmallRng`). Normals come from a 256-layer
//! ziggurat (Marsaglia & Tsang's RNOR), two from each 64-bit draw: of each
//! 32-bit half, 8 bits pick the layer and 24 give the signed abscissa
//! (2⁻²³ of a layer's width, ample for noise), and the fast path is an
//! integer compare (rand_distr's ziggurat was slower, and the INS
//! simulation draws up to fifteen a sample); the tests hold this one's
//! moments and tails to the same bounds as rand_distr's.
//! A seed gives the same numbers natively and in WASM.

use std::sync::OnceLock;

use rand::{RngCore, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// The seeded generator every noise draw comes from.
pub type Rng = Xoshiro256PlusPlus;

pub fn rng(seed: u64) -> Rng {
    Xoshiro256PlusPlus::seed_from_u64(seed)
}

/// Layers of the ziggurat, its tail start R and each layer's area V
/// (Marsaglia & Tsang's 256-layer constants).
const LAYERS: usize = 256;
const ZIG_R: f64 = 3.654_152_885_361_009;
const ZIG_V: f64 = 4.928_673_233_99e-3;

#[derive(Debug)]
struct Tables {
    /// Layer edges x_i (x_0 is the base layer's pseudo-width, x_256 = 0).
    x: [f64; LAYERS + 1],
    /// ⌊2²³·x_{i+1}/x_i⌋: |j| below it (j a signed 24-bit draw) is inside
    /// the curve for sure, the fast path's integer test.
    k: [u32; LAYERS],
    /// x_i/2²³: turns j into an abscissa.
    w: [f64; LAYERS],
    /// f(x_i) = e^{−x_i²/2}, for the wedge test.
    f: [f64; LAYERS + 1],
}

/// 2²³: the signed 24-bit abscissa's scale.
const TWO23: f64 = 8388608.0;

fn tables() -> &'static Tables {
    static T: OnceLock<Tables> = OnceLock::new();
    T.get_or_init(|| {
        let mut x = [0.0; LAYERS + 1];
        let mut f = crate::math::exp(-0.5 * ZIG_R * ZIG_R);
        x[0] = ZIG_V / f;
        x[1] = ZIG_R;
        for i in 2..LAYERS {
            x[i] = (-2.0 * crate::math::ln(ZIG_V / x[i - 1] + f)).sqrt();
            f = crate::math::exp(-0.5 * x[i] * x[i]);
        }
        let (mut k, mut w) = ([0u32; LAYERS], [0.0; LAYERS]);
        for i in 0..LAYERS {
            k[i] = (x[i + 1] / x[i] * TWO23) as u32;
            w[i] = x[i] / TWO23;
        }
        let f = x.map(|x| crate::math::exp(-0.5 * x * x));
        Tables { x, k, w, f }
    })
}

/// A uniform in (0, 1), never 0 (for logarithms).
fn open01(rng: &mut Rng) -> f64 {
    ((rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
}

/// A standard normal draw.
#[inline]
pub fn normal(rng: &mut Rng) -> f64 {
    normal_from(tables(), rng)
}

/// A standard normal draw with the tables in hand (one per 64-bit draw:
/// the lone draws are rare, a rejection's redraw or a process's start).
#[inline(always)]
fn normal_from(t: &Tables, rng: &mut Rng) -> f64 {
    loop {
        if let Some(x) = from_bits(t, rng.next_u64() as u32, rng) {
            return x;
        }
    }
}

/// The ziggurat on 32 random bits: the low 8 pick the layer, the high 24
/// are the signed abscissa j; `rng` only for the rare wedge and tail
/// tests. `None`: rejected, draw again.
#[inline(always)]
fn from_bits(t: &Tables, bits: u32, rng: &mut Rng) -> Option<f64> {
    let j = (bits as i32) >> 8;
    let i = (bits & 0xFF) as usize;
    if j.unsigned_abs() < t.k[i] {
        return Some(j as f64 * t.w[i]);
    }
    slow(t, j, i, rng)
}

#[cold]
fn slow(t: &Tables, j: i32, i: usize, rng: &mut Rng) -> Option<f64> {
    let u = j as f64 / TWO23;
    if i == 0 {
        // The tail beyond R (Marsaglia's method).
        loop {
            let x = crate::math::ln(open01(rng)) / ZIG_R;
            let y = crate::math::ln(open01(rng));
            if -2.0 * y >= x * x {
                return Some(if u < 0.0 { x - ZIG_R } else { ZIG_R - x });
            }
        }
    }
    // The wedge: under the curve between f(x_i) and f(x_{i+1})?
    let x = u * t.x[i];
    let y = t.f[i + 1] + open01(rng) * (t.f[i] - t.f[i + 1]);
    let under = squeeze(t, i, x.abs(), y).unwrap_or_else(|| y < crate::math::exp(-0.5 * x * x));
    under.then_some(x)
}

/// Whether (x, y) of layer i's wedge (x_{i+1} ≤ x ≤ x_i) lies under
/// f = e^{−x²/2}, where straight lines decide it for sure: f is convex
/// beyond 1 (its tangents at the layer's ends below it, the chord above)
/// and concave within (the other way round). `None` within a margin of
/// the lines, far above the rounding of them and of exp, and on the layer
/// across x = 1: then only exp decides. So the answer is always exp's, and
/// most wedge draws skip it.
fn squeeze(t: &Tables, i: usize, x: f64, y: f64) -> Option<bool> {
    const MARGIN: f64 = 1e-12;
    let (a, b, fa, fb) = (t.x[i + 1], t.x[i], t.f[i + 1], t.f[i]);
    let chord = fa + (fb - fa) * (x - a) / (b - a);
    let (ta, tb) = (fa * (1.0 - a * (x - a)), fb * (1.0 - b * (x - b)));
    // Comparisons, not f64::max and min, which are calls in WASM.
    let (below, above) = if a >= 1.0 {
        (if ta > tb { ta } else { tb }, chord)
    } else if b <= 1.0 {
        (chord, if ta < tb { ta } else { tb })
    } else {
        return None;
    };
    if y < below - MARGIN {
        Some(true)
    } else if y > above + MARGIN {
        Some(false)
    } else {
        None
    }
}

/// The normals one step can use: white, Gauss–Markov and random walk on
/// each of three axes.
pub const SLOTS: usize = 9;

/// Steps a block of normals covers: a multiple of four, so that a block
/// is whole groups of draws (one from each stream) and the numbers are the
/// same whatever the block; 64 keeps the INS lane loop's eight blocks in
/// the first-level cache, where 256 did not.
const BLOCK_STEPS: usize = 64;

/// Independent generator streams a block interleaves: two overlap the
/// chains; four ran no faster natively and slower in WASM (V8 spills the
/// sixteen state words).
const LANES: usize = 2;

const _: () = assert!(BLOCK_STEPS % (2 * LANES) == 0);

/// Standard normals drawn ahead in blocks from two interleaved streams:
/// each Xoshiro step depends on the one before, so one stream is bound by
/// that chain's latency; independent ones keep the core busy. The drawn
/// normals, in order, are the active slots of step after step; entries
/// 4m + 2l and 4m + 2l + 1 of a block's normals come from stream l's m-th
/// draw; the streams are seeded from the caller's generator.
pub struct Normals {
    steps: Vec<[f64; SLOTS]>,
    /// Where the block's m-th normal goes in `steps` (flattened): its
    /// step's active slots in order; empty when every slot is drawn.
    places: Vec<u32>,
    pos: usize,
    lanes: [Rng; LANES],
}

impl Normals {
    /// Blocks of `BLOCK_STEPS` steps, drawing the `slots` that are true; the
    /// streams' seeds taken from `rng`.
    pub fn new(slots: [bool; SLOTS], rng: &mut Rng) -> Normals {
        let active: Vec<usize> = (0..SLOTS).filter(|&i| slots[i]).collect();
        let places = if active.len() == SLOTS {
            vec![]
        } else {
            (0..BLOCK_STEPS)
                .flat_map(|k| active.iter().map(move |&slot| (k * SLOTS + slot) as u32))
                .collect()
        };
        Normals {
            steps: vec![[0.0; SLOTS]; BLOCK_STEPS],
            places,
            pos: BLOCK_STEPS,
            lanes: std::array::from_fn(|_| Rng::seed_from_u64(rng.next_u64())),
        }
    }

    /// The next step's normals (zero in the inactive slots).
    #[inline]
    pub fn take(&mut self) -> &[f64; SLOTS] {
        if self.pos == BLOCK_STEPS {
            self.fill();
        }
        self.pos += 1;
        &self.steps[self.pos - 1]
    }

    fn fill(&mut self) {
        let out = self.steps.as_flattened_mut();
        if self.places.is_empty() {
            // Every slot drawn: the draws are the steps, in place.
            let n = out.len();
            draw(&mut self.lanes, out, n, |m| m);
        } else {
            // Straight to the active slots (the inactive stay 0).
            let places = &self.places;
            draw(&mut self.lanes, out, places.len(), |m| places[m] as usize);
        }
        self.pos = 0;
    }
}

/// One run's normals in any count, from two interleaved streams seeded
/// from `rng(seed)` (as `Normals` seeds its own): what the grid method
/// draws a run's interval noise from.
pub struct Stream {
    lanes: [Rng; LANES],
}

impl Stream {
    pub fn new(seed: u64) -> Stream {
        let mut base = rng(seed);
        Stream {
            lanes: std::array::from_fn(|_| Rng::seed_from_u64(base.next_u64())),
        }
    }

    /// Fills `out` with the stream's next normals, in order.
    #[inline]
    pub fn fill(&mut self, out: &mut [f64]) {
        let n = out.len();
        draw(&mut self.lanes, out, n, |m| m);
    }
}

/// `count` normals into `out`, the m-th at `place(m)`, two from each
/// draw: normals 4j + 2l and 4j + 2l + 1 from stream l's j-th draw (low
/// half, then high half).
#[inline(always)]
fn draw(lanes: &mut [Rng; LANES], out: &mut [f64], count: usize, place: impl Fn(usize) -> usize) {
    let t = tables();
    // The streams by value: a call that borrowed them, however rare, would
    // keep their state in memory through the loop, and each draw's chain
    // through a store and a load; the redraws take a stream and give it back.
    let mut rngs = lanes.clone();
    let whole = count / (2 * LANES) * (2 * LANES);
    for m in (0..whole).step_by(2 * LANES) {
        let bits: [u64; LANES] = std::array::from_fn(|l| rngs[l].next_u64());
        for l in 0..LANES {
            for half in 0..2 {
                let b = (bits[l] >> (32 * half)) as u32;
                out[place(m + 2 * l + half)] = match fast(t, b) {
                    Some(x) => x,
                    None => {
                        let (x, rng) = redraw(t, b, rngs[l].clone());
                        rngs[l] = rng;
                        x
                    }
                };
            }
        }
    }
    for (i, m) in (whole..count).enumerate() {
        out[place(m)] = normal_from(t, &mut rngs[i % LANES]);
    }
    *lanes = rngs;
}

/// The ziggurat's fast path on 32 bits (`from_bits` without its slow
/// part): `None` where the wedge, the tail or a redraw must decide.
#[inline(always)]
fn fast(t: &Tables, bits: u32) -> Option<f64> {
    let j = (bits as i32) >> 8;
    let i = (bits & 0xFF) as usize;
    (j.unsigned_abs() < t.k[i]).then(|| j as f64 * t.w[i])
}

/// What `from_bits` gives for `bits` past the fast path, drawing again
/// from `rng` where it rejects; the stream handed back.
#[cold]
#[inline(never)]
fn redraw(t: &Tables, bits: u32, mut rng: Rng) -> (f64, Rng) {
    let j = (bits as i32) >> 8;
    let i = (bits & 0xFF) as usize;
    let x = match slow(t, j, i, &mut rng) {
        Some(x) => x,
        None => normal_from(t, &mut rng),
    };
    (x, rng)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The block fill gives the numbers of its definition: stream l's m-th
    /// draw feeds entries 4m + 2l (low half) and 4m + 2l + 1 (high half),
    /// each through `from_bits`, which redraws from the same stream where
    /// it rejects. Over 10⁶ normals (some 10⁴ redraws, wedges and tails
    /// among them) and an odd-length remainder.
    #[test]
    fn block_fill_is_the_definition() {
        let t = tables();
        for seed in [1u64, 42, 0xDEAD_BEEF] {
            let mut base = rng(seed);
            let mut lanes: [Rng; LANES] = std::array::from_fn(|_| rng(base.next_u64()));
            let mut want_lanes = lanes.clone();
            let mut got = vec![0.0; 1_000_003];
            let n = got.len();
            draw(&mut lanes, &mut got, n, |m| m);
            let mut want = Vec::with_capacity(got.len());
            let whole = got.len() / (2 * LANES) * (2 * LANES);
            while want.len() < whole {
                let bits: [u64; LANES] = std::array::from_fn(|l| want_lanes[l].next_u64());
                for (l, rng) in want_lanes.iter_mut().enumerate() {
                    for half in [bits[l] as u32, (bits[l] >> 32) as u32] {
                        let x = from_bits(t, half, rng).unwrap_or_else(|| normal_from(t, rng));
                        want.push(x);
                    }
                }
            }
            for i in whole..got.len() {
                want.push(normal_from(t, &mut want_lanes[(i - whole) % LANES]));
            }
            assert!(got
                .iter()
                .zip(&want)
                .all(|(a, b)| a.to_bits() == b.to_bits()));
            // The streams end where the definition's do.
            for l in 0..LANES {
                assert_eq!(lanes[l].next_u64(), want_lanes[l].next_u64());
            }
        }
    }

    /// With some slots off, each step holds the stream's next normals in
    /// its active slots, in slot order, and zeros elsewhere: the block's
    /// normals are those of every slot drawn, placed.
    #[test]
    fn a_step_holds_the_next_normals_in_its_active_slots() {
        let pattern = [true, false, true, true, false, false, true, true, false];
        let n = pattern.iter().filter(|&&on| on).count();
        let mut seeds = rng(9);
        let mut z = Normals::new(pattern, &mut seeds);
        let mut seeds = rng(9);
        let mut lanes: [Rng; LANES] = std::array::from_fn(|_| rng(seeds.next_u64()));
        let steps = 3 * BLOCK_STEPS + 7;
        // One draw for all four blocks: the numbers do not depend on
        // where the blocks end.
        let mut want = vec![0.0; n * BLOCK_STEPS * 4];
        let len = want.len();
        draw(&mut lanes, &mut want, len, |m| m);
        let mut next = want.iter();
        for k in 0..steps {
            let step = *z.take();
            for (slot, on) in pattern.into_iter().enumerate() {
                let x = if on { *next.next().unwrap() } else { 0.0 };
                assert_eq!(step[slot].to_bits(), x.to_bits(), "step {k}, slot {slot}");
            }
        }
    }

    /// The squeeze answers as exp does wherever it answers, on a grid of
    /// every layer's wedge, points near the curve included; and it answers
    /// most of them.
    #[test]
    fn the_squeeze_never_disagrees_with_exp() {
        let t = tables();
        let (mut asked, mut answered) = (0u32, 0u32);
        for i in 1..LAYERS {
            let (a, b, fa, fb) = (t.x[i + 1], t.x[i], t.f[i + 1], t.f[i]);
            for p in 0..=40 {
                let x = a + (b - a) * p as f64 / 40.0;
                let f = crate::math::exp(-0.5 * x * x);
                let ys = (0..=40).map(|q| fb + (fa - fb) * q as f64 / 40.0).chain([
                    f,
                    f * (1.0 + 1e-14),
                    f * (1.0 - 1e-14),
                    f * (1.0 + 1e-9),
                    f * (1.0 - 1e-9),
                ]);
                for y in ys {
                    asked += 1;
                    if let Some(under) = squeeze(t, i, x, y) {
                        answered += 1;
                        assert_eq!(under, y < f, "layer {i}, x {x}, y {y}");
                    }
                }
            }
        }
        assert!(
            answered as f64 > 0.8 * asked as f64,
            "{answered} of {asked}"
        );
    }
}
