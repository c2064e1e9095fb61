//! Sizing on the INS model (docs/ins.md §8): from a horizontal budget —
//! ‖(δv_N, δv_E)‖ and ‖(δr_N, δr_E)‖ held over the whole mission [0, T],
//! the criterion of every answer — to the largest accelerometer bias, the
//! largest gyro bias, the longest mission and the band of rotation rates
//! that meet it, on the exact INS response. Units: SI.
//!
//! - **Biases.** The response is linear in each error: with the bias b
//!   (accelerometers' horizontal pair, or the gyros' three axes) set to
//!   zero the rest gives E(t), and each unit bias adds U_j(t) (the response
//!   with it minus the rest's, alignment included). A bias β·û meets the
//!   budget B while ‖E(t) + β·Σ û_j·U_j(t)‖ ≤ B at every t; at one t that
//!   bounds β by a root of a quadratic. The worst direction û is the one
//!   whose bound, the least over the sampled times, is smallest (searched
//!   on a grid of directions, then refined); along it β is then solved on
//!   the exact peaks (`Dynamics::horizontal_peaks`, the prediction's) by
//!   regula falsi, so feeding the answer back to `predict` puts its peak
//!   on the budget.
//! - **Mission time.** The first crossing of the budget along the exact
//!   path, sampled as the prediction's peaks are (64 samples a turn, 256 a
//!   Schuler period), bisected in the step where it happens.
//! - **Rate.** The rates in (0, max_rate] at all of which the budget holds:
//!   scanned on 24 rates a decade over four decades below the cap (and the
//!   cap), the widest run of meeting rates taken and its ends bisected.
//!   Slow rates leave the biases unmodulated; fast ones multiply the
//!   rotation-axis gyro's scale factor by the rate: the sources that break
//!   the budget just outside the band are named. Beside the band, the rate
//!   with the least position error at T.

use nalgebra::{Vector2, Vector3};
use serde::Serialize;

use super::answers::{Pair, TimeAnswer, CRITERION};
use super::signs::{self, Signs};
use super::Requirement;
use crate::error::Error;
use crate::model::ins::{self, Dynamics, Ins, InsSource, State};
use crate::model::nav::{Horizontal, Quantity};
use crate::model::walk::{self, Walk};
use crate::scenario::{Misalignment, Model, Scenario};
use crate::sim::scheme::{Profile, Scheme, Step};
use crate::sim::{Control, OnProgress};

/// The errors that already break the budget with the bias at zero.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InsFloor {
    /// Their peaks over [0, T].
    pub errors: Horizontal,
    pub quantity: Quantity,
    /// The source that alone peaks closest to breaking the budget.
    pub source: Option<InsSource>,
}

/// The largest bias magnitude on one platform, and its worst direction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InsBiasAnswer {
    /// β (m/s² or rad/s); `None` when no bias of this kind moves the errors.
    pub magnitude: Option<f64>,
    /// The worst-direction bias of that magnitude (instrument axes; the
    /// accelerometers' y as given, it enters no channel).
    pub bias: Option<Vector3<f64>>,
    pub limited_by: Option<Quantity>,
    pub unreachable: Option<InsFloor>,
}

impl InsBiasAnswer {
    /// No bias of this kind moves the errors.
    const NONE: InsBiasAnswer = InsBiasAnswer {
        magnitude: None,
        bias: None,
        limited_by: None,
        unreachable: None,
    };
}

/// The least position error at T over the rates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BestRate {
    pub omega: f64,
    /// ‖(δr_N, δr_E)‖ at T (m).
    pub position: f64,
}

/// The band of rates meeting the budget.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InsRateAnswer {
    /// [lo, hi] (rad/s, the scenario's sense): the widest interval of the
    /// scanned rates at all of which the budget holds, its ends bisected;
    /// lo = 0 when the slowest scanned rate and the fixed platform meet it,
    /// hi = the cap when the cap does. `None` when no scanned rate meets it.
    pub band: Option<[f64; 2]>,
    pub best: BestRate,
    pub max_rate: f64,
    /// The source that alone peaks highest over [0, T] (as a share of the
    /// budget, the band's own criterion) just below the band (too slow: a
    /// bias left unmodulated, or Schuler resonance) and just above it (too
    /// fast: the rotation-axis gyro's scale factor × rate).
    pub limited_below: Option<InsSource>,
    pub limited_above: Option<InsSource>,
    /// The Schuler frequency ω_s = 2π/T_s (rad/s), and whether the band's
    /// lower end lies within a factor of 3 of it: there turning resonates
    /// with the Schuler loop rather than modulating the bias.
    pub schuler_rate: f64,
    pub below_near_schuler: bool,
    /// The rates scanned.
    pub scanned: usize,
}

/// What the INS sizing answers assume, each in words built from the
/// input and the answers (shown beside them on the page).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Assumptions {
    /// The rotation scheme sized.
    pub scheme: String,
    pub noise: &'static str,
    pub vehicle: String,
    pub navigation: &'static str,
    /// How the navigator starts.
    pub initial: &'static str,
    /// How the entered errors' signs are taken.
    pub signs: String,
}

impl Assumptions {
    fn of(i: &Ins, sized: &Sized, rate: Option<&InsRateAnswer>, signs: Signs) -> Assumptions {
        let upper = if rate.is_some_and(|r| r.limited_above == Some(InsSource::GyroScaleFactor))
            && matches!(sized.scheme, Scheme::Continuous { .. })
        {
            ": the band's upper end is that scheme's rotation-axis gyro scale factor × rate, which a reversing or indexed scheme cancels"
        } else {
            ""
        };
        let band = if rate.is_some() {
            " (the rate band scans the same scheme's rate)"
        } else {
            " (no rate band: the scheme has no rate of its own to scan)"
        };
        Assumptions {
            scheme: format!("{}{band}{upper}", sized.scheme.describe()),
            noise: "none: the sensors' fixed errors only, no random walk or bias instability (the Monte Carlo adds noise)",
            vehicle: format!(
                "stationary and level at latitude {} rad, heading {} rad",
                crate::error::shown(i.latitude),
                crate::error::shown(i.heading)
            ),
            navigation: "unaided inertial navigation, the vertical channel aided",
            initial: match i.initial {
                ins::Initial::Given { .. } if i.initial.given() == Some([0.0; ins::STATE]) => {
                    "no initial errors"
                }
                ins::Initial::Given { .. } => "the initial attitude, velocity and position errors given",
                ins::Initial::Aligned(ins::Alignment::None) => "no initial errors",
                ins::Initial::Aligned(ins::Alignment::Static) => "a self-alignment with the platform at rest",
                ins::Initial::Aligned(ins::Alignment::Rotating) => "a self-alignment while turning, over whole turns",
            },
            signs: match signs {
                Signs::AsEntered => "the errors with the signs as entered".to_string(),
                Signs::Worst => format!(
                    "every figure a tolerance ±|value|, judged on the worst choice of its sign (the errors sampled at {} times over [0, T])",
                    WORST_SAMPLES + 1
                ),
            },
        }
    }
}

/// What `rotmod size` reports with `ins`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InsSizing {
    pub model: &'static str,
    pub requirement: Requirement,
    pub criterion: &'static str,
    /// The scenario's own horizontal errors at T, and their peaks over [0, T].
    pub errors: Pair<Horizontal>,
    pub peaks: Pair<Horizontal>,
    pub meets: Pair<bool>,
    /// The accelerometers' horizontal bias.
    pub bias: Pair<InsBiasAnswer>,
    /// The gyros' bias, all three axes.
    pub gyro_bias: Pair<InsBiasAnswer>,
    /// The band of the scheme's rates; `None` for a scheme without a
    /// rate (fixed, indexed, timed moves).
    pub rate: Option<InsRateAnswer>,
    pub duration: Pair<TimeAnswer>,
    pub assumptions: Assumptions,
    /// The prediction's warnings for the scenario as entered (small
    /// angles, a rotation near the Schuler period or a day).
    pub warnings: Vec<String>,
}

/// Samples over [0, T] for the direction searches (the answer itself is
/// solved on the exact peaks).
const DIRECTION_SAMPLES: usize = 4000;
/// Rates a decade, and decades below the cap, of the rate scan.
const PER_DECADE: usize = 24;
const DECADES: usize = 4;

fn full(s: &Scenario) -> Scenario {
    Scenario {
        model: Model::Complete,
        ..s.clone()
    }
}

fn horizontal(x: &State) -> Horizontal {
    Horizontal {
        velocity: crate::math::hypot(x[3], x[4]),
        position: crate::math::hypot(x[5], x[6]),
    }
}

/// The peaks over [0, T] on `p`.
fn peaks(s: &Scenario, i: &Ins, p: &Profile) -> Horizontal {
    Dynamics::new(s, i).horizontal_peaks_on(s, p)
}

/// The states at t = 0 and every sub-step of at most T/n along `p`, from
/// the initial errors (the same times for every scenario on `p`).
fn path(s: &Scenario, i: &Ins, p: &Profile, n: usize) -> Vec<State> {
    let d = Dynamics::new(s, i);
    let x0 = d.initial_on(s, p);
    walk::path(&d, &full(s), p, &x0, s.duration, s.duration / n as f64).1
}

/// The errors at T on `p`.
fn at_t(s: &Scenario, i: &Ins, p: &Profile) -> State {
    Dynamics::new(s, i).at_t_on(&full(s), p, None)
}

/// Which kind of bias an answer sizes.
#[derive(Clone, Copy)]
enum Kind {
    Accelerometer,
    Gyro,
}

impl Kind {
    /// The components sized: instrument x and z for the accelerometers
    /// (y enters no channel), x, y and z for the gyros.
    fn axes(self) -> &'static [usize] {
        match self {
            Kind::Accelerometer => &[0, 2],
            Kind::Gyro => &[0, 1, 2],
        }
    }

    /// (s, i) with this bias's sized components set to `b` (the rest as given).
    fn with(self, s: &Scenario, i: &Ins, b: &Vector3<f64>) -> (Scenario, Ins) {
        let (mut s, mut i) = (s.clone(), *i);
        let target = match self {
            Kind::Accelerometer => &mut s.bias,
            Kind::Gyro => &mut i.gyro.bias,
        };
        for &a in self.axes() {
            target[a] = b[a];
        }
        (s, i)
    }
}

/// The largest β ≥ 0 with ‖e + β·u‖ ≤ budget (‖e‖ ≤ budget): the larger
/// root of ‖u‖²β² + 2(e·u)β + ‖e‖² − B² = 0; ∞ where u = 0.
fn largest(e: Vector2<f64>, u: Vector2<f64>, budget: f64) -> f64 {
    let (a, b, c) = (
        u.norm_squared(),
        e.dot(&u),
        e.norm_squared() - budget * budget,
    );
    if a == 0.0 {
        return f64::INFINITY;
    }
    let disc = (b * b - a * c).max(0.0);
    ((-b + disc.sqrt()) / a).max(0.0)
}

/// The direction's components from its angles (one for a pair of axes, two
/// for three).
fn direction(kind: Kind, angles: (f64, f64)) -> Vector3<f64> {
    let (a, e) = angles;
    match kind {
        Kind::Accelerometer => Vector3::new(crate::math::cos(a), 0.0, crate::math::sin(a)),
        Kind::Gyro => Vector3::new(
            crate::math::cos(e) * crate::math::cos(a),
            crate::math::sin(e),
            crate::math::cos(e) * crate::math::sin(a),
        ),
    }
}

fn bias_answer(s: &Scenario, i: &Ins, req: &Requirement, p: &Profile, kind: Kind) -> InsBiasAnswer {
    let none = InsBiasAnswer::NONE;
    let (rs, ri) = kind.with(s, i, &Vector3::zeros());
    let rest_peaks = peaks(&rs, &ri, p);
    if let Some(floor) = floor_answer(&rs, &ri, req, p, rest_peaks) {
        return floor;
    }
    let (ratio, _) = req.ratio_of(&rest_peaks);
    // The rest and each unit bias's response on the sampled times.
    let n = DIRECTION_SAMPLES;
    let rest = path(&rs, &ri, p, n);
    let units: Vec<Vec<State>> = kind
        .axes()
        .iter()
        .map(|&a| {
            let mut e = Vector3::zeros();
            e[a] = 1.0;
            let (us, ui) = kind.with(s, i, &e);
            path(&us, &ui, p, n)
                .iter()
                .zip(&rest)
                .map(|(x, r)| x - r)
                .collect()
        })
        .collect();
    let budgets: Vec<(Quantity, f64, usize)> = [
        (Quantity::Velocity, req.velocity, 3),
        (Quantity::Position, req.position, 5),
    ]
    .into_iter()
    .filter_map(|(q, b, c)| b.map(|b| (q, b, c)))
    .collect();
    // The bound on β in direction û: the least over times and budgets.
    let bound = |d: &Vector3<f64>| {
        let mut best = (f64::INFINITY, Quantity::Position);
        for &(q, budget, c) in &budgets {
            for (k, r) in rest.iter().enumerate() {
                let pick = |x: &State| Vector2::new(x[c], x[c + 1]);
                let mut u = Vector2::zeros();
                for (j, &a) in kind.axes().iter().enumerate() {
                    u += pick(&units[j][k]) * d[a];
                }
                let b = largest(pick(r), u, budget);
                if b < best.0 {
                    best = (b, q);
                }
            }
        }
        best
    };
    // A grid of directions, then a local refinement of the best.
    let (na, ne) = match kind {
        Kind::Accelerometer => (72, 1),
        Kind::Gyro => (36, 17),
    };
    let angle = |ia: f64, ie: f64| {
        (
            std::f64::consts::TAU * ia / na as f64,
            if ne > 1 {
                std::f64::consts::PI * (ie / (ne - 1) as f64 - 0.5)
            } else {
                0.0
            },
        )
    };
    let mut best = (f64::INFINITY, (0.0, 0.0));
    for ia in 0..na {
        for ie in 0..ne {
            let a = angle(ia as f64, ie as f64);
            let b = bound(&direction(kind, a)).0;
            if b < best.0 {
                best = (b, a);
            }
        }
    }
    if !best.0.is_finite() {
        return none;
    }
    let mut step = (
        std::f64::consts::TAU / na as f64,
        std::f64::consts::PI / 16.0,
    );
    for _ in 0..30 {
        let (a, e) = best.1;
        let mut moved = false;
        let tries: &[(f64, f64)] = match kind {
            Kind::Accelerometer => &[(1.0, 0.0), (-1.0, 0.0)],
            Kind::Gyro => &[(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)],
        };
        for &(da, de) in tries {
            let at = (
                a + da * step.0,
                (e + de * step.1).clamp(-0.5 * std::f64::consts::PI, 0.5 * std::f64::consts::PI),
            );
            let b = bound(&direction(kind, at)).0;
            if b < best.0 {
                best = (b, at);
                moved = true;
            }
        }
        if !moved {
            step = (0.5 * step.0, 0.5 * step.1);
        }
    }
    let d = direction(kind, best.1);
    // β along û on the exact peaks: f(0) ≤ 0 and f(β_sampled) ≥ 0 (the
    // sampled times are some of the mission's); regula falsi (Illinois).
    let excess = |beta: f64| {
        let (bs, bi) = kind.with(s, i, &(d * beta));
        let (r, q) = req.ratio_of(&peaks(&bs, &bi, p));
        (r - 1.0, q)
    };
    let (mut lo, mut hi) = ((0.0, ratio - 1.0), (best.0, excess(best.0).0));
    let mut limited = bound(&d).1;
    for _ in 0..60 {
        if hi.1 <= 0.0 || hi.0 - lo.0 <= 1e-15 * hi.0 {
            break;
        }
        let x = hi.0 - hi.1 * (hi.0 - lo.0) / (hi.1 - lo.1);
        let x = if x > lo.0 && x < hi.0 {
            x
        } else {
            0.5 * (lo.0 + hi.0)
        };
        let (fx, q) = excess(x);
        if fx.abs() <= 1e-13 {
            lo = (x, fx);
            limited = q;
            break;
        }
        if fx > 0.0 {
            hi = (x, fx);
            lo.1 *= 0.5;
        } else {
            lo = (x, fx);
            limited = q;
            hi.1 *= 0.5;
        }
    }
    let beta = if hi.1 <= 0.0 { hi.0 } else { lo.0 };
    let (bs, bi) = kind.with(s, i, &(d * beta));
    InsBiasAnswer {
        magnitude: Some(beta),
        bias: Some(match kind {
            Kind::Accelerometer => bs.bias,
            Kind::Gyro => bi.gyro.bias,
        }),
        limited_by: Some(limited),
        unreachable: None,
    }
}

/// The source that alone comes closest to breaking the budget on `p`,
/// on the answers' own criterion: the largest peak over [0, T] of its
/// horizontal velocity or position error, as a share of the budget.
fn dominant(s: &Scenario, i: &Ins, req: &Requirement, p: &Profile) -> Option<InsSource> {
    let d = Dynamics::new(s, i);
    let mut top = (None, 0.0);
    for src in InsSource::ALL {
        let (r, _) = req.ratio_of(&d.source_peaks_on(&full(s), p, src));
        if r > top.1 {
            top = (Some(src), r);
        }
    }
    top.0
}

/// How the answers judge the errors: the peaks over [0, T] and the
/// errors at T on a profile, as entered or in the worst case over the
/// figures' signs (each figure alone, `figures`).
enum Judge<'a> {
    AsEntered(&'a Scenario, &'a Ins),
    Worst(Vec<(Scenario, Ins)>),
}

impl Judge<'_> {
    fn new<'a>(s: &'a Scenario, i: &'a Ins, signs: Signs) -> Judge<'a> {
        match signs {
            Signs::AsEntered => Judge::AsEntered(s, i),
            Signs::Worst => Judge::Worst(figures(s, i)),
        }
    }

    fn peaks(&self, p: &Profile) -> Horizontal {
        match self {
            Judge::AsEntered(s, i) => peaks(s, i, p),
            Judge::Worst(figs) => worst_peaks(figs, p),
        }
    }

    fn at_t(&self, p: &Profile) -> Horizontal {
        match self {
            Judge::AsEntered(s, i) => horizontal(&at_t(s, i, p)),
            Judge::Worst(figs) => worst_at_t(figs, p),
        }
    }

    /// The figures walked for the longest mission.
    fn figures(&self) -> Vec<(Scenario, Ins)> {
        match self {
            Judge::AsEntered(s, i) => vec![((*s).clone(), **i)],
            Judge::Worst(figs) => figs.clone(),
        }
    }
}

/// The band of rates of `sized`'s scheme that meet the budget, `None`
/// when the scheme has no rate to scan.
fn rate_answer(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    sized: &Sized,
    judge: &Judge,
) -> Option<InsRateAnswer> {
    let cap = sized.rate_cap(s, req.max_rate)?;
    let count = PER_DECADE * DECADES;
    let rates: Vec<f64> = (0..=count)
        .map(|j| {
            if j == count {
                cap
            } else {
                cap * crate::math::powf(10f64, -(DECADES as f64) + j as f64 / PER_DECADE as f64)
            }
        })
        .collect();
    let on = |w: f64| {
        sized
            .at_rate(w)
            .expect("a scanned rate is within the scheme's range")
    };
    let meets = |w: f64| req.ratio_of(&judge.peaks(&on(w))).0 <= 1.0;
    let at_t = |w: f64| judge.at_t(&on(w)).position;
    let ok: Vec<bool> = rates.iter().map(|&w| meets(w)).collect();
    // The widest run of meeting rates (in rad/s).
    let mut run: Option<(usize, usize)> = None;
    let mut j = 0;
    while j < rates.len() {
        if ok[j] {
            let start = j;
            while j + 1 < rates.len() && ok[j + 1] {
                j += 1;
            }
            if run.is_none_or(|(a, b)| rates[j] - rates[start] > rates[b] - rates[a]) {
                run = Some((start, j));
            }
        }
        j += 1;
    }
    // (the last meeting rate, the first failing one) of a band's end.
    let edge = |good: f64, bad: f64| {
        let (mut good, mut bad) = (good, bad);
        for _ in 0..60 {
            let mid = 0.5 * (good + bad);
            if (bad - good).abs() <= 1e-9 * good.abs().max(bad.abs()) {
                break;
            }
            if meets(mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        (good, bad)
    };
    let fixed = Profile::turning(0.0);
    let sense = sized.sense();
    // What limits an end is judged just outside it, where the budget breaks.
    let (band, below, above) = match run {
        None => (None, None, None),
        Some((a, b)) => {
            let (lo, below) = if a > 0 {
                let (good, bad) = edge(rates[a], rates[a - 1]);
                (good, dominant(s, i, req, &on(bad)))
            } else if req.ratio_of(&judge.peaks(&fixed)).0 <= 1.0 {
                (0.0, None)
            } else {
                (rates[0], None)
            };
            let (hi, above) = if b + 1 < rates.len() {
                let (good, bad) = edge(rates[b], rates[b + 1]);
                (good, dominant(s, i, req, &on(bad)))
            } else {
                (cap, None)
            };
            (Some([sense * lo, sense * hi]), below, above)
        }
    };
    // The least position error at T: the best scanned rate, refined by
    // golden section between its neighbours (on a log scale).
    let errs: Vec<f64> = rates.iter().map(|&w| at_t(w)).collect();
    let k = (0..rates.len())
        .min_by(|&a, &b| errs[a].total_cmp(&errs[b]))
        .unwrap_or(0);
    let (la, lb) = (
        crate::math::ln(rates[k.saturating_sub(1)]),
        crate::math::ln(rates[(k + 1).min(rates.len() - 1)]),
    );
    let (x, v) = crate::search::golden_max(&|x: f64| -at_t(crate::math::exp(x)), la, lb, 60);
    let (omega, position) = if -v < errs[k] {
        (crate::math::exp(x), -v)
    } else {
        (rates[k], errs[k])
    };
    let schuler_rate = std::f64::consts::TAU / Dynamics::new(s, i).schuler_period();
    let below_near_schuler = band.is_some_and(|[lo, _]| {
        let r = lo.abs() / schuler_rate;
        below.is_some() && (1.0 / 3.0..=3.0).contains(&r)
    });
    Some(InsRateAnswer {
        schuler_rate,
        below_near_schuler,
        band,
        best: BestRate {
            omega: sense * omega,
            position,
        },
        max_rate: cap,
        limited_below: below,
        limited_above: above,
        scanned: rates.len(),
    })
}

/// All the sizing answers on the INS model for a validated scenario,
/// INS settings and requirement, for continuous rotation at the
/// scenario's ω.
pub fn size(s: &Scenario, i: &Ins, req: &Requirement) -> InsSizing {
    // Never cancelled, and continuous rotation is always sized.
    size_with(s, i, req, None, &mut |_, _| Control::Continue).expect("never cancelled")
}

/// [`size`] for `scheme` (continuous rotation at the scenario's ω when
/// `None`), telling `progress` the parts found of its ten (the peaks and
/// errors, then each answer: a search over the mission) and ending with
/// `Error::Cancelled` when it says stop. Refuses a scheme with more than
/// [`MAX_SIZED_SEGMENTS`] moves and dwells over T.
pub fn size_with(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    scheme: Option<&Scheme>,
    progress: OnProgress,
) -> Result<InsSizing, Error> {
    let sized = Sized::new(s, scheme)?;
    const STEPS: f64 = 10.0;
    let mut done = 0.0;
    let mut step = || {
        let go = progress(done, STEPS);
        done += 1.0;
        if go == Control::Cancel {
            Err(Error::Cancelled)
        } else {
            Ok(())
        }
    };
    let signs = req.signs.unwrap_or(Signs::Worst);
    let judge = Judge::new(s, i, signs);
    let (fixed, rotating) = (Profile::turning(0.0), &sized.profile);
    step()?;
    let peaks_fixed = judge.peaks(&fixed);
    step()?;
    let peaks = Pair {
        fixed: peaks_fixed,
        rotating: judge.peaks(rotating),
    };
    step()?;
    let errors = Pair {
        fixed: judge.at_t(&fixed),
        rotating: judge.at_t(rotating),
    };
    let mut answer = |p: &Profile, kind: Kind| {
        step()?;
        Ok::<_, Error>(match signs {
            Signs::AsEntered => bias_answer(s, i, req, p, kind),
            Signs::Worst => worst_bias_answer(s, i, req, p, kind),
        })
    };
    let bias = Pair {
        fixed: answer(&fixed, Kind::Accelerometer)?,
        rotating: answer(rotating, Kind::Accelerometer)?,
    };
    let gyro_bias = Pair {
        fixed: answer(&fixed, Kind::Gyro)?,
        rotating: answer(rotating, Kind::Gyro)?,
    };
    step()?;
    let rate = rate_answer(s, i, req, &sized, &judge);
    let figs = judge.figures();
    let steps = match signs {
        Signs::AsEntered => 4e6,
        Signs::Worst => WORST_WALK,
    };
    step()?;
    let fixed_time = walk_time(&figs, req, &fixed, steps);
    step()?;
    let duration = Pair {
        fixed: fixed_time,
        rotating: walk_time(&figs, req, rotating, steps),
    };
    step()?;
    let mut warnings = ins::predict(s, i).warnings;
    if let Some(r) = &rate {
        if r.max_rate < req.max_rate {
            warnings.push(format!(
                "the rate band is scanned up to {} rad/s, not the {} rad/s asked: faster, the scheme makes more than {MAX_SIZED_SEGMENTS} moves and dwells over the mission",
                crate::error::shown(r.max_rate),
                crate::error::shown(req.max_rate)
            ));
        }
    }
    Ok(InsSizing {
        assumptions: Assumptions::of(i, &sized, rate.as_ref(), signs),
        warnings,
        model: "ins",
        requirement: *req,
        criterion: CRITERION,
        errors,
        meets: Pair {
            fixed: req.ratio_of(&peaks.fixed).0 <= 1.0,
            rotating: req.ratio_of(&peaks.rotating).0 <= 1.0,
        },
        peaks,
        bias,
        gyro_bias,
        rate,
        duration,
    })
}

/// One scheme against the budget (`rotmod size --schemes`, the page's
/// scheme table): whether it meets it over [0, T] as the answers judge,
/// its peaks, its longest mission and, for a scheme with a rate, the band
/// of its rates that meet it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SchemeVerdict {
    /// The scheme in words.
    pub scheme: String,
    pub meets: bool,
    pub peaks: Horizontal,
    pub duration: TimeAnswer,
    /// `None` for a scheme without a rate of its own.
    pub rate: Option<InsRateAnswer>,
}

/// [`SchemeVerdict`] of `scheme`, on the requirement's signs.
pub fn verdict(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    scheme: &Scheme,
) -> Result<SchemeVerdict, Error> {
    let sized = Sized::new(s, Some(scheme))?;
    let signs = req.signs.unwrap_or(Signs::Worst);
    let judge = Judge::new(s, i, signs);
    let peaks = judge.peaks(&sized.profile);
    let steps = match signs {
        Signs::AsEntered => 4e6,
        Signs::Worst => WORST_WALK,
    };
    Ok(SchemeVerdict {
        scheme: sized.scheme.describe(),
        meets: req.ratio_of(&peaks).0 <= 1.0,
        peaks,
        duration: walk_time(&judge.figures(), req, &sized.profile, steps),
        rate: rate_answer(s, i, req, &sized, &judge),
    })
}

/// A preset scheme's [`SchemeVerdict`], with its id and label.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PresetVerdict {
    pub id: &'static str,
    pub label: &'static str,
    #[serde(flatten)]
    pub verdict: SchemeVerdict,
}

/// [`verdict`] for every preset scheme at the scenario's ω (a preset
/// the mission has too many moves for is left out), telling `progress`
/// the schemes done.
pub fn verdicts(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    progress: OnProgress,
) -> Result<Vec<PresetVerdict>, Error> {
    let presets = crate::sim::scheme::presets(s.omega);
    let mut out = Vec::with_capacity(presets.len());
    for (k, p) in presets.iter().enumerate() {
        if progress(k as f64, presets.len() as f64) == Control::Cancel {
            return Err(Error::Cancelled);
        }
        if let Ok(verdict) = verdict(s, i, req, &p.scheme) {
            out.push(PresetVerdict {
                id: p.id,
                label: p.label,
                verdict,
            });
        }
    }
    Ok(out)
}

/// The most moves and dwells a sized scheme may make over T: every
/// answer walks the mission some hundred times.
pub const MAX_SIZED_SEGMENTS: f64 = 20_000.0;
/// The most moves and dwells the longest-mission search walks.
const MAX_TIME_SEGMENTS: u64 = 200_000;

/// The rotating platform sized: its scheme, the profile it flies, and
/// how the rate band varies it.
#[derive(Debug, Clone)]
pub struct Sized {
    pub scheme: Scheme,
    profile: Profile,
}

impl Sized {
    /// `scheme` (continuous rotation at the scenario's ω when `None`),
    /// checked: at most [`MAX_SIZED_SEGMENTS`] moves and dwells over T.
    pub fn new(s: &Scenario, scheme: Option<&Scheme>) -> Result<Sized, Error> {
        let scheme = scheme.cloned().unwrap_or(Scheme::Continuous {
            rate: s.omega,
            acceleration: None,
        });
        let profile = scheme.profile()?;
        let n = profile.segments_within(s.duration);
        if n > MAX_SIZED_SEGMENTS {
            return Err(Error::field(
                "simulation.rotation",
                format!(
                    "the scheme makes {n:.3e} moves and dwells over the mission's {} s; sizing allows at most {MAX_SIZED_SEGMENTS:e} (longer dwells or moves, or a shorter mission)",
                    crate::error::shown(s.duration)
                ),
            ));
        }
        Ok(Sized { scheme, profile })
    }

    /// The profile the scheme flies.
    pub fn profile(&self) -> &Profile {
        &self.profile
    }

    /// The scheme at rate |ω| = `w` (rad/s) in its own sense, when the
    /// scheme has a rate to scan: continuous and reversing rotation, and
    /// sequences whose turns all give a rate (scaled together, the
    /// fastest to `w`). `None` for fixed, indexed and timed schemes.
    fn at_rate(&self, w: f64) -> Option<Profile> {
        let scheme = match &self.scheme {
            Scheme::Continuous { rate, acceleration } => Scheme::Continuous {
                rate: if *rate < 0.0 { -w } else { w },
                acceleration: *acceleration,
            },
            Scheme::Reversing {
                turns,
                acceleration,
                ..
            } => Scheme::Reversing {
                rate: w,
                turns: *turns,
                acceleration: *acceleration,
            },
            Scheme::Sequence {
                steps,
                acceleration,
            } => {
                let top = self.sequence_rate(steps)?;
                Scheme::Sequence {
                    steps: steps
                        .iter()
                        .map(|st| Step {
                            rate: st.rate.map(|r| r * (w / top)),
                            ..st.clone()
                        })
                        .collect(),
                    acceleration: *acceleration,
                }
            }
            _ => return None,
        };
        scheme.profile().ok()
    }

    /// The fastest turn of a sequence whose turns all give a rate.
    fn sequence_rate(&self, steps: &[Step]) -> Option<f64> {
        steps
            .iter()
            .map(|st| st.rate.map(f64::abs))
            .try_fold(0.0f64, |m, r| r.map(|r| m.max(r)))
            .filter(|&m| m > 0.0)
    }

    /// The sign the scanned rates take (the scheme's sense).
    fn sense(&self) -> f64 {
        match self.scheme {
            Scheme::Continuous { rate, .. } if rate < 0.0 => -1.0,
            _ => 1.0,
        }
    }

    /// The highest rate the band scans: `max_rate`, lowered until the
    /// scheme makes at most [`MAX_SIZED_SEGMENTS`] over T (`None`: the
    /// scheme has no rate).
    fn rate_cap(&self, s: &Scenario, max_rate: f64) -> Option<f64> {
        let mut cap = max_rate;
        for _ in 0..8 {
            let n = self.at_rate(cap)?.segments_within(s.duration);
            if n <= MAX_SIZED_SEGMENTS {
                return Some(cap);
            }
            cap *= 0.99 * MAX_SIZED_SEGMENTS / n;
        }
        Some(cap)
    }
}

/// Times over [0, T] at which the worst case over signs is judged.
const WORST_SAMPLES: usize = 2000;
/// The most steps of the worst-case walk for the longest mission.
const WORST_WALK: f64 = 1e5;

/// The scenario and INS settings with every error figure at zero (the
/// alignment kind kept, given initial errors zeroed).
fn zeroed(s: &Scenario, i: &Ins) -> (Scenario, Ins) {
    let z = Vector3::zeros();
    let s0 = Scenario {
        bias: z,
        scale_factor: z,
        misalignment: Misalignment::default(),
        angle_error: 0.0,
        ..s.clone()
    };
    let mut i0 = *i;
    i0.gyro = ins::Gyro {
        bias: z,
        scale_factor: z,
        misalignment: Misalignment::default(),
    };
    if i0.initial.given().is_some() {
        i0.initial = ins::Initial::from_given([0.0; ins::STATE]);
    }
    (s0, i0)
}

type Slot = for<'a> fn(&'a mut Misalignment) -> &'a mut f64;
const SLOTS: [Slot; 6] = [
    |m| &mut m.xy,
    |m| &mut m.xz,
    |m| &mut m.yx,
    |m| &mut m.yz,
    |m| &mut m.zx,
    |m| &mut m.zy,
];

/// Each nonzero error figure alone, the others zero (`signs` module doc):
/// the accelerometers' and gyros' biases, scale factors and
/// non-orthogonalities per component, the angle-sensor error, and each
/// given initial error; an alignment is each figure's own.
fn figures(s: &Scenario, i: &Ins) -> Vec<(Scenario, Ins)> {
    let (s0, i0) = zeroed(s, i);
    let mut out = Vec::new();
    let mut push = |set: &dyn Fn(&mut Scenario, &mut Ins)| {
        let (mut a, mut b) = (s0.clone(), i0);
        set(&mut a, &mut b);
        out.push((a, b));
    };
    let g = &i.gyro;
    for k in 0..3 {
        if s.bias[k] != 0.0 {
            push(&|a, _| a.bias[k] = s.bias[k]);
        }
        if s.scale_factor[k] != 0.0 {
            push(&|a, _| a.scale_factor[k] = s.scale_factor[k]);
        }
        if g.bias[k] != 0.0 {
            push(&|_, b| b.gyro.bias[k] = g.bias[k]);
        }
        if g.scale_factor[k] != 0.0 {
            push(&|_, b| b.gyro.scale_factor[k] = g.scale_factor[k]);
        }
    }
    for slot in SLOTS {
        let (mut m, mut gm) = (s.misalignment, g.misalignment);
        let (v, gv) = (*slot(&mut m), *slot(&mut gm));
        if v != 0.0 {
            push(&|a, _| *slot(&mut a.misalignment) = v);
        }
        if gv != 0.0 {
            push(&|_, b| *slot(&mut b.gyro.misalignment) = gv);
        }
    }
    if s.angle_error != 0.0 {
        push(&|a, _| a.angle_error = s.angle_error);
    }
    if let Some(given) = i.initial.given() {
        for (k, v) in given.into_iter().enumerate() {
            if v != 0.0 {
                push(&|_, b| {
                    let mut x = [0.0; ins::STATE];
                    x[k] = v;
                    b.initial = ins::Initial::from_given(x);
                });
            }
        }
    }
    out
}

/// Per sampled time over [0, T] on `p` (t = 0 and every sub-step of at
/// most T/n): each figure's horizontal velocity and position error, as
/// the generators of their sign sets.
type Spread = Vec<[Vec<Vector2<f64>>; 2]>;

fn spread(figs: &[(Scenario, Ins)], p: &Profile, n: usize) -> Spread {
    let paths: Vec<Vec<State>> = figs.iter().map(|(s, i)| path(s, i, p, n)).collect();
    let times = paths.first().map_or(0, Vec::len);
    (0..times)
        .map(|k| {
            let of = |c: usize| {
                paths
                    .iter()
                    .map(|p| Vector2::new(p[k][c], p[k][c + 1]))
                    .collect()
            };
            [of(3), of(5)]
        })
        .collect()
}

fn worst_of(gens: &[Vec<Vector2<f64>>; 2]) -> Horizontal {
    Horizontal {
        velocity: signs::worst_norm(&gens[0]),
        position: signs::worst_norm(&gens[1]),
    }
}

/// The worst case over signs of the peaks over [0, T] (sampled).
fn worst_peaks(figs: &[(Scenario, Ins)], p: &Profile) -> Horizontal {
    highest(spread(figs, p, WORST_SAMPLES).iter().map(worst_of))
}

/// The largest velocity and the largest position error of `errors`.
fn highest(errors: impl Iterator<Item = Horizontal>) -> Horizontal {
    errors.fold(
        Horizontal {
            velocity: 0.0,
            position: 0.0,
        },
        |a, b| Horizontal {
            velocity: a.velocity.max(b.velocity),
            position: a.position.max(b.position),
        },
    )
}

/// The answer when the errors other than the sized bias (`rs`, `ri`, whose
/// peaks are `rest`) already break the budget: unreachable, naming the
/// source; none otherwise.
fn floor_answer(
    rs: &Scenario,
    ri: &Ins,
    req: &Requirement,
    p: &Profile,
    rest: Horizontal,
) -> Option<InsBiasAnswer> {
    let (ratio, q) = req.ratio_of(&rest);
    (ratio > 1.0).then(|| InsBiasAnswer {
        magnitude: None,
        bias: None,
        unreachable: Some(InsFloor {
            errors: rest,
            quantity: q,
            source: dominant(rs, ri, req, p),
        }),
        limited_by: Some(q),
    })
}

/// The worst case over signs at T.
fn worst_at_t(figs: &[(Scenario, Ins)], p: &Profile) -> Horizontal {
    let gens = [3, 5].map(|c| {
        figs.iter()
            .map(|(s, i)| {
                let x = at_t(s, i, p);
                Vector2::new(x[c], x[c + 1])
            })
            .collect()
    });
    worst_of(&gens)
}

/// The horizontal errors at T turning continuously at `rate`, judged as
/// the sizing answers judge them: as entered, or in the worst case over
/// the figures' signs.
pub fn at_t_judged(s: &Scenario, i: &Ins, rate: f64, signs: Signs) -> Horizontal {
    at_t_judged_on(s, i, &Profile::turning(rate), signs)
}

/// [`at_t_judged`] on a mission flying `p`.
pub fn at_t_judged_on(s: &Scenario, i: &Ins, p: &Profile, signs: Signs) -> Horizontal {
    Judge::new(s, i, signs).at_t(p)
}

/// The largest bias per axis, ±β on each sized axis with the other
/// figures' signs all free: at each sampled time, on every arc of the
/// joint generators (the rest's and the unit biases', whose arcs do not
/// depend on β), ‖v_s + β·w_s‖ ≤ B bounds β by a root of a quadratic; the
/// least bound over arcs, times and budgets is the answer, and its arc's
/// signs give the worst bias.
fn worst_bias_answer(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    p: &Profile,
    kind: Kind,
) -> InsBiasAnswer {
    let none = InsBiasAnswer::NONE;
    let (rs, ri) = kind.with(s, i, &Vector3::zeros());
    let figs = figures(&rs, &ri);
    let rest = spread(&figs, p, WORST_SAMPLES);
    let rest_peaks = highest(rest.iter().map(worst_of));
    if let Some(floor) = floor_answer(&rs, &ri, req, p, rest_peaks) {
        return floor;
    }
    let (s0, i0) = zeroed(s, i);
    let units: Vec<(Scenario, Ins)> = kind
        .axes()
        .iter()
        .map(|&a| {
            let mut e = Vector3::zeros();
            e[a] = 1.0;
            kind.with(&s0, &i0, &e)
        })
        .collect();
    let unit = spread(&units, p, WORST_SAMPLES);
    let budgets: Vec<(Quantity, f64, usize)> = [
        (Quantity::Velocity, req.velocity, 0),
        (Quantity::Position, req.position, 1),
    ]
    .into_iter()
    .filter_map(|(q, b, c)| b.map(|b| (q, b, c)))
    .collect();
    let mut best: (f64, Vec<f64>, Quantity) = (f64::INFINITY, vec![], Quantity::Position);
    for (r, u) in rest.iter().zip(&unit) {
        for &(q, budget, c) in &budgets {
            let gens: Vec<Vector2<f64>> = r[c].iter().chain(&u[c]).copied().collect();
            let m = r[c].len();
            for pattern in signs::patterns(&gens) {
                let sum = |range: std::ops::Range<usize>| {
                    range.fold(Vector2::zeros(), |acc, k| acc + gens[k] * pattern[k])
                };
                let b = largest(sum(0..m), sum(m..gens.len()), budget);
                if b < best.0 {
                    best = (b, pattern[m..].to_vec(), q);
                }
            }
        }
    }
    if !best.0.is_finite() {
        return none;
    }
    let mut b = Vector3::zeros();
    for (j, &a) in kind.axes().iter().enumerate() {
        b[a] = best.0 * best.1[j];
    }
    InsBiasAnswer {
        magnitude: Some(best.0),
        bias: Some(b),
        limited_by: Some(best.2),
        unreachable: None,
    }
}

/// The first time the budget breaks on `p`, up to `max_duration`, for
/// the worst signs of `figs` (one figure: the errors as they are): every
/// figure walked on one grid of its exact path (a Schuler period in 256
/// steps, a turn of every turning segment in 64, at most `max_steps`
/// steps where the segments allow, at most `MAX_TIME_SEGMENTS` segments),
/// the crossing bisected in its step from the states at its start.
fn walk_time(
    figs: &[(Scenario, Ins)],
    req: &Requirement,
    p: &Profile,
    max_steps: f64,
) -> TimeAnswer {
    let never = TimeAnswer {
        duration: None,
        limited_by: None,
        searched_to: None,
    };
    let Some((s0, i0)) = figs.first() else {
        return never;
    };
    let mut h = Dynamics::new(s0, i0).schuler_period() / 256.0;
    for rate in p.rates() {
        if rate != 0.0 {
            h = h.min(std::f64::consts::TAU / rate.abs() / 64.0);
        }
    }
    h = h.max(req.max_duration / max_steps);
    let walks: Vec<(Dynamics, Scenario, State)> = figs
        .iter()
        .map(|(s, i)| {
            let long = Scenario {
                duration: req.max_duration,
                ..s.clone()
            };
            let d = Dynamics::new(&long, i);
            let x0 = d.initial_on(&long, p);
            (d, full(&long), x0)
        })
        .collect();
    let mut walkers: Vec<Walk> = walks
        .iter()
        .map(|(d, f, x0)| Walk::new(d, f, p, x0, req.max_duration, h))
        .collect();
    let excess = |states: &[State]| {
        let gens = [3, 5].map(|c| {
            states
                .iter()
                .map(|x| Vector2::new(x[c], x[c + 1]))
                .collect()
        });
        let (r, q) = req.ratio_of(&worst_of(&gens));
        (r - 1.0, q)
    };
    loop {
        let reached = walkers[0].time();
        if walkers[0].segments_walked() >= MAX_TIME_SEGMENTS {
            return TimeAnswer {
                searched_to: Some(reached),
                ..never
            };
        }
        let next: Option<Vec<State>> = walkers
            .iter_mut()
            .map(|w| w.advance().map(|(_, x)| x))
            .collect();
        let Some(next) = next else {
            return never;
        };
        if excess(&next).0 > 0.0 {
            let taken: Vec<_> = walkers
                .iter()
                .map(|w| *w.taken().expect("a step was taken"))
                .collect();
            let at = |tau: f64| -> Vec<State> {
                walkers
                    .iter()
                    .zip(&taken)
                    .map(|(w, k)| w.within(k, tau))
                    .collect()
            };
            let (mut good, mut bad) = (0.0, taken[0].dt);
            for _ in 0..200 {
                let mid = 0.5 * (good + bad);
                if mid == good || mid == bad {
                    break;
                }
                if excess(&at(mid)).0 > 0.0 {
                    bad = mid;
                } else {
                    good = mid;
                }
            }
            return TimeAnswer {
                duration: Some(taken[0].t0 + good),
                limited_by: Some(excess(&at(bad)).1),
                searched_to: None,
            };
        }
    }
}
