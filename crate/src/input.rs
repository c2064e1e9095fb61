//! The input document every command reads, and its one strict parser.
//!
//! A document is a JSON object: the scenario's fields (the table below),
//! and the members a command takes beside them — `ins` (the INS model, for
//! every command), `simulation` (`simulate`; `predict` reads its
//! `rotation`, `size` its `rotation` and noise), `requirement` (`size`).
//! The text is read straight into these typed structs, never into a JSON tree
//! first, and strictly: at most [`MAX_INPUT_BYTES`] bytes, an object at the
//! root, nothing but white space after it, no key twice in one object.
//! Errors name the field by its JSON path and say what is allowed.
//!
//! The scenario's fields and what is allowed (SI):
//!
//! | JSON field            | meaning                                   | allowed                  |
//! |-----------------------|-------------------------------------------|--------------------------|
//! | `bias[i]`             | K0, accelerometer bias (m/s²)             | finite, \|b\| ≤ 1e3      |
//! | `scale_factor[i]`     | K1 diagonal (—)                           | finite, \|s\| ≤ 1        |
//! | `misalignment.ij`     | Kα, angle of axis i toward j (rad)        | finite, \|m\| ≤ 1        |
//! | `angle_error`         | Δφ, platform-angle sensor error (rad)     | finite, \|Δφ\| < π       |
//! | `omega`               | ω, rotation rate about y (rad/s)          | 0, or 1e-100 ≤ \|ω\| ≤ 1e4 |
//! | `duration`            | T, mission time (s), required             | 1e-6 ≤ T ≤ 1e8           |
//! | `specific_force[i]`   | A in the instrument frame (m/s²)          | finite, \|A\| ≤ 1e4      |
//! | `model`               | `"complete"` (default) or `"paper17"`     |                          |
//!
//! Absent fields are 0 (`model` is `complete`); unknown fields are errors.
//! `size` and the INS model's Monte Carlo (`simulate`, the grid method)
//! also take a turn-on figure (`bias[i]`, `scale_factor[i]`,
//! `misalignment.ij`, and the gyros' under `ins`) as `{"sigma": σ}`, a
//! random constant of that 1σ (`random`); elsewhere it is refused, the
//! field named.
//! A negative ω turns the platform the other way.

use serde::Deserialize;

use crate::error::Error;
use crate::limits::{ANGLE, ANGLE_ERROR, BIAS, DURATION, FORCE, OMEGA, SCALE};
use crate::models::ins::{Ins, RawIns, Rotating};
use crate::random::{Constant, Figure, RawMisalignment, Slot};
use crate::scenario::{Model, Scenario};
use crate::scheme::Scheme;
use crate::sim::Simulation;
use crate::sizing::Requirement;

/// The largest input text (bytes): a scenario with the longest schemes a
/// comparison may hold is some 40 kB.
pub const MAX_INPUT_BYTES: usize = 1_000_000;

/// A document as it arrives, before validation: the scenario's fields
/// (absent ones are 0, `model` is `complete`) and the members. `S` and `R`
/// are what `simulation` and `requirement` read as: the member itself
/// for the command that takes it, [`NotHere`] for the others.
#[derive(Debug, Clone, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Document<S = NotHere, R = NotHere> {
    pub bias: [Figure; 3],
    pub scale_factor: [Figure; 3],
    pub misalignment: RawMisalignment,
    pub angle_error: f64,
    pub omega: f64,
    pub duration: Option<f64>,
    pub specific_force: [f64; 3],
    pub model: Model,
    pub(crate) ins: Option<RawIns>,
    pub(crate) simulation: Option<S>,
    pub(crate) requirement: Option<R>,
}

impl<S, R> Default for Document<S, R> {
    fn default() -> Self {
        Document {
            bias: [Figure::default(); 3],
            scale_factor: [Figure::default(); 3],
            misalignment: RawMisalignment::default(),
            angle_error: 0.0,
            omega: 0.0,
            duration: None,
            specific_force: [0.0; 3],
            model: Model::default(),
            ins: None,
            simulation: None,
            requirement: None,
        }
    }
}

/// A member the command does not take: reading it is the error, which
/// names the command it belongs to (the field's path is the member's).
#[derive(Debug, Clone, Copy)]
pub enum NotHere {}

impl<'de> Deserialize<'de> for NotHere {
    fn deserialize<D: serde::Deserializer<'de>>(_: D) -> Result<Self, D::Error> {
        Err(serde::de::Error::custom(
            "not a known field here; `simulation` belongs to `rotmod simulate` (and its `rotation` to `predict` and `size` with `ins`), `requirement` to `rotmod size`",
        ))
    }
}

/// The open-loop model's plain scenario: no `ins`, no member.
pub fn parse_scenario(text: &str) -> Result<Scenario, Error> {
    parse::<NotHere, NotHere>(text)?.plain()
}

/// What `predict` and `sweep` read: the scenario and, with `ins`, the INS
/// settings (checked against the scenario: level specific force).
pub fn parse_predict(text: &str) -> Result<(Scenario, Option<Ins>), Error> {
    parse::<NotHere, NotHere>(text)?.predict()
}

/// What `simulate` reads: the scenario, its required `simulation`, and
/// `ins` (the INS model). The scenario is as for `predict` (its `omega` is
/// not used: the rotation scheme sets the motion). With `ins` an axis tilt
/// is not built yet, and asking for one is refused, not ignored; without
/// it gyro noise is refused (it drives the INS model only).
pub fn parse_simulate(text: &str) -> Result<(Scenario, Simulation, Option<Ins>), Error> {
    let (scenario, sim, ins) = parse::<Simulation, NotHere>(text)?.simulate()?;
    if ins.is_none() && !sim.noise.gyro.is_zero() {
        return Err(Error::field(
            "simulation.noise.gyro",
            "gyro noise drives the INS model only; allowed: an `ins` object beside it, or no gyro noise"
                .into(),
        ));
    }
    if ins.is_some() && sim.tilt != [0.0; 2] {
        return Err(Error::field(
            "simulation.tilt",
            "an axis tilt is not available with the INS model yet; allowed: none".into(),
        ));
    }
    Ok((scenario, sim, ins))
}

/// What `predict` reads: the scenario, `ins`, and under `simulation` the
/// scheme the INS model's rotating platform flies (`rotation`, a preset
/// resolved at the scenario's ω; absent, it turns continuously at ω). The
/// open-loop model's closed forms are for continuous rotation alone, so a
/// scheme without `ins` is refused.
pub fn parse_calculation(text: &str) -> Result<Calculation, Error> {
    parse::<PredictSimulation, NotHere>(text)
        .map_err(|e| match e {
            Error::Field { path, message }
                if path.starts_with("simulation.") && message.starts_with("not a known field") =>
            {
                Error::Field {
                    path,
                    message: format!(
                        "{message} (the rest of `simulation` belongs to `rotmod simulate`)"
                    ),
                }
            }
            other => other,
        })?
        .calculation()
}

/// What `predict` reads under `simulation`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PredictSimulation {
    #[serde(deserialize_with = "crate::scheme::read")]
    pub rotation: Scheme,
}

/// A `predict` document read: the scenario, the INS settings when given,
/// and the rotating platform the INS answers set beside the fixed one.
#[derive(Debug, Clone)]
pub struct Calculation {
    pub scenario: Scenario,
    pub ins: Option<Ins>,
    pub rotating: Rotating,
}

impl Calculation {
    /// Continuous rotation at the scenario's ω, with `ins` when given.
    pub fn continuous(scenario: Scenario, ins: Option<Ins>) -> Calculation {
        Calculation {
            scenario,
            ins,
            rotating: Rotating::Continuous,
        }
    }
}

/// [`parse_simulate`] for a caller of the open-loop model alone: `ins` is refused.
pub fn parse_simulate_open_loop(text: &str) -> Result<(Scenario, Simulation), Error> {
    match parse_simulate(text)? {
        (scenario, sim, None) => Ok((scenario, sim)),
        (_, _, Some(_)) => Err(Error::field(
            "ins",
            "not a known field here: this reads the open-loop model's simulation; allowed: no `ins`".into(),
        )),
    }
}

/// [`parse_size`] for a caller of the open-loop model alone: a scenario plus its `requirement`, no `ins`.
pub fn parse_size_open_loop(text: &str) -> Result<(Scenario, Requirement), Error> {
    match parse_size(text)? {
        Sizing {
            scenario,
            requirement,
            ins: None,
            ..
        } => Ok((scenario, requirement)),
        _ => Err(Error::field(
            "ins",
            "not a known field here: this reads the open-loop model's sizing; allowed: no `ins`"
                .into(),
        )),
    }
}

/// A scenario document that may carry `ins`, already read as JSON: the
/// scenario, and the INS settings when present, as [`parse_predict`] reads its
/// text.
pub fn split_ins(value: serde_json::Value) -> Result<(Scenario, Option<Ins>), Error> {
    parse_predict(&value.to_string())
}

/// What `size` reads: the scenario, its required `requirement` (checked),
/// `ins`, the scheme sized (`simulation.rotation`, a preset resolved) and
/// the noise its statistic answers sample (`simulation.noise`, with
/// `sample_rate` and `points`). The open-loop sizing answers for
/// continuous rotation with the signs as entered and no noise: a scheme,
/// worst-case signs or noise without `ins` are refused. A statistic other
/// than the peak needs noise, and noise a statistic other than the peak
/// (absent, it is CEP50).
pub fn parse_size(text: &str) -> Result<Sizing, Error> {
    let sizing = parse::<SizeSimulation, Requirement>(text)?.size()?;
    if sizing.ins.is_none() && sizing.scheme.is_some() {
        return Err(Error::field(
            "simulation.rotation",
            "the open-loop sizing answers for continuous rotation at `omega`; allowed here: no `simulation`, or an `ins` object (the INS model sizes any scheme of constant-rate segments)".into(),
        ));
    }
    if sizing.ins.is_none() && sizing.requirement.signs == Some(crate::sizing::signs::Signs::Worst)
    {
        return Err(Error::field(
            "requirement.signs",
            "\"worst\" is judged on the INS model only for now; allowed here: \"as_entered\" (the open-loop sizing takes the signs as entered), or an `ins` object".into(),
        ));
    }
    if let (None, Some(n)) = (&sizing.ins, &sizing.noise) {
        if n.noise.is_zero() && n.noise.gyro.is_zero() {
            crate::random::refuse(&n.constants)?;
        }
        return Err(Error::field(
            "simulation.noise",
            "sizing with noise is on the INS model for now; allowed here: no noise, or an `ins` object".into(),
        ));
    }
    Ok(sizing)
}

/// What `size` reads under `simulation`: the rotation scheme it sizes and
/// the noise its statistic answers sample (runs and seeds belong to
/// `simulate`).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SizeSimulation {
    #[serde(default, deserialize_with = "read_some")]
    pub rotation: Option<Scheme>,
    #[serde(default)]
    pub noise: Option<crate::sim::noise::Noise>,
    /// Hz; the default [`SIZE_SAMPLE_RATE`].
    #[serde(default)]
    pub sample_rate: Option<f64>,
    /// Output times judged; the default [`SIZE_POINTS`].
    #[serde(default)]
    pub points: Option<usize>,
}

fn read_some<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<Scheme>, D::Error> {
    crate::scheme::read(d).map(Some)
}

/// The sample rate a statistic answer's noise model runs at by default (Hz).
pub const SIZE_SAMPLE_RATE: f64 = 100.0;

/// The output times a statistic answer judges by default.
pub const SIZE_POINTS: usize = 500;

/// The most output times a statistic answer judges.
pub const MAX_SIZE_POINTS: usize = 5000;

/// A `size` document read.
#[derive(Debug, Clone)]
pub struct Sizing {
    pub scenario: Scenario,
    pub requirement: Requirement,
    pub ins: Option<Ins>,
    /// `None`: continuous rotation at the scenario's ω.
    pub scheme: Option<Scheme>,
    /// The noise the statistic answers sample; `None` without noise.
    pub noise: Option<crate::models::ins::sizing::Noisy>,
}

/// Reads `text` strictly (see the module's doc) into a [`Document`]
/// whose members read as `S` and `R`.
fn parse<S, R>(text: &str) -> Result<Document<S, R>, Error>
where
    S: serde::de::DeserializeOwned,
    R: serde::de::DeserializeOwned,
{
    if text.len() > MAX_INPUT_BYTES {
        return Err(Error::field(
            "(root)",
            format!(
                "the input is {} bytes; allowed: at most {MAX_INPUT_BYTES} bytes",
                text.len()
            ),
        ));
    }
    let start = text.trim_start_matches([' ', '\t', '\n', '\r']);
    if let Some(c) = start.chars().next().filter(|c| *c != '{') {
        let what = match c {
            '[' => "a list".to_string(),
            '"' => match serde_json::from_str::<String>(start.trim_end()) {
                Ok(t) => format!("the text \"{}\"", crate::error::printable(&t, 40)),
                Err(_) => "text".to_string(),
            },
            't' | 'f' => "true or false".to_string(),
            'n' => "null".to_string(),
            '-' | '0'..='9' => match serde_json::from_str::<f64>(start.trim_end()) {
                Ok(v) => format!("the number {}", crate::error::shown(v)),
                Err(_) => "a number".to_string(),
            },
            _ => return crate::error::parse_json(text),
        };
        return Err(Error::field(
            "(root)",
            format!("must be an object ({{\"duration\": …}}), not {what}"),
        ));
    }
    crate::error::parse_json(text)
}

impl Document {
    /// The scenario, validated; refuses `ins`: the open-loop model's plain
    /// scenario.
    fn plain(self) -> Result<Scenario, Error> {
        if self.ins.is_some() {
            return Err(Error::field(
                "ins",
                "not a known field here; the INS model is read by `predict`, `simulate`, `size` and `sweep`".into(),
            ));
        }
        self.scenario()
    }

    /// `predict` and `sweep`: the scenario and, with `ins`, the INS settings.
    fn predict(self) -> Result<(Scenario, Option<Ins>), Error> {
        let s = self.scenario()?;
        let ins = self.ins.map(|i| i.validate(&s)).transpose()?;
        Ok((s, ins))
    }
}

impl Document<PredictSimulation, NotHere> {
    /// `predict`: the scenario, `ins`, and the rotating platform.
    fn calculation(self) -> Result<Calculation, Error> {
        let s = self.scenario()?;
        let ins = self.ins.map(|i| i.validate(&s)).transpose()?;
        let scheme = match (self.simulation, &ins) {
            (None, _) => None,
            (Some(_), None) => {
                return Err(Error::field(
                    "simulation.rotation",
                    "the open-loop model predicts continuous rotation at `omega`; allowed: no `simulation`, or an `ins` object (the INS model takes any scheme)".into(),
                ))
            }
            (Some(m), Some(_)) => Some(m.rotation.resolve("simulation.rotation", s.omega)?),
        };
        let rotating = Rotating::of(&s, scheme)?;
        Ok(Calculation {
            scenario: s,
            ins,
            rotating,
        })
    }
}

impl Document<Simulation, NotHere> {
    /// `simulate`: the scenario, its required `simulation`, and `ins`.
    fn simulate(self) -> Result<(Scenario, Simulation, Option<Ins>), Error> {
        let (s, mut constants) = validate(&self)?;
        let sim = self.simulation.ok_or_else(|| {
            Error::field(
                "simulation",
                "is required: {\"sample_rate\": Hz, \"rotation\": {\"kind\": …}, …}".into(),
            )
        })?;
        let ins = ins_with_constants(&s, self.ins, &mut constants)?;
        let mut sim = sim.resolve(s.omega)?;
        // A random constant is drawn once a run, exactly, by the grid
        // method of the INS model's Monte Carlo.
        if let Some(c) = constants.first() {
            let why = if ins.is_none() {
                Some("an `ins` object (the INS model)")
            } else if sim.runs < 2 || sim.method != crate::sim::Method::Grid {
                Some("a Monte Carlo (`simulation.runs` ≥ 2) by the grid method")
            } else if !sim.compare.is_empty() {
                Some("no `simulation.compare` (a comparison runs each scheme once)")
            } else {
                None
            };
            if let Some(why) = why {
                return Err(Error::field(
                    &c.field,
                    format!("a random constant ({{\"sigma\": …}}) is drawn per run; allowed here: a number, or the constant with {why}"),
                ));
            }
        }
        if let Some(c) = constants.first() {
            let max = crate::models::ins::sim::exact::MAX_SEGMENTS;
            if sim.rotation.profile()?.segments_within(s.duration) > max as f64 {
                return Err(Error::field(
                    &c.field,
                    format!("a random constant's response is walked segment by segment; allowed: at most {max} moves and dwells over the mission"),
                ));
            }
        }
        sim.constants = constants;
        Ok((s, sim, ins))
    }
}

impl Document<SizeSimulation, Requirement> {
    /// `size`: the scenario, its required `requirement` (checked), `ins`,
    /// the scheme and the noise.
    fn size(self) -> Result<Sizing, Error> {
        use crate::sizing::Statistic;
        let (s, mut constants) = validate(&self)?;
        let mut req = self.requirement.ok_or_else(|| {
            Error::field(
                "requirement",
                "is required: {\"position\": m, \"velocity\": m/s} (either may be absent)".into(),
            )
        })?;
        req.validate()?;
        let ins = ins_with_constants(&s, self.ins, &mut constants)?;
        let (scheme, figures, rate, points) = match self.simulation {
            None => (None, None, None, None),
            Some(m) => (
                m.rotation
                    .map(|r| r.resolve("simulation.rotation", s.omega))
                    .transpose()?,
                m.noise.filter(|n| !n.is_zero() || !n.gyro.is_zero()),
                m.sample_rate,
                m.points,
            ),
        };
        let noise = if figures.is_none() && constants.is_empty() {
            if let Some(field) = [
                (rate.is_some(), "simulation.sample_rate"),
                (points.is_some(), "simulation.points"),
            ]
            .into_iter()
            .find_map(|(given, f)| given.then_some(f))
            {
                return Err(Error::field(
                    field,
                    "sets how the noise is sampled, and no noise is given; allowed: beside `simulation.noise` or a random constant".into(),
                ));
            }
            None
        } else {
            let noisy = crate::models::ins::sizing::Noisy {
                noise: figures.unwrap_or_default(),
                sample_rate: rate.unwrap_or(SIZE_SAMPLE_RATE),
                points: points.unwrap_or(SIZE_POINTS),
                constants,
            };
            // Its limits checked before any work, as `simulate`'s.
            noisy.simulation(Scheme::Fixed, noisy.noise).plan(&s)?;
            if noisy.points > MAX_SIZE_POINTS {
                return Err(Error::field(
                    "simulation.points",
                    format!(
                        "{} output times; allowed for sizing: 4 to {MAX_SIZE_POINTS} (each is judged by every answer)",
                        noisy.points
                    ),
                ));
            }
            Some(noisy)
        };
        match (req.statistic, noise.is_some()) {
            (Some(Statistic::Peak), true) => {
                return Err(Error::field(
                    "requirement.statistic",
                    "\"peak\" judges the fixed errors alone, and noise or a random constant is given beside it; allowed with them: \"cep50\" or \"r95\"".into(),
                ))
            }
            (Some(st @ (Statistic::Cep50 | Statistic::R95)), false) => {
                return Err(Error::field(
                    "requirement.statistic",
                    format!(
                        "{} is a statistic of the noise, and none is given; allowed: \"peak\", or noise figures under `simulation.noise` or random constants ({{\"sigma\": …}})",
                        st.name()
                    ),
                ))
            }
            (None, true) => req.statistic = Some(Statistic::Cep50),
            _ => {}
        }
        Ok(Sizing {
            scenario: s,
            requirement: req,
            ins,
            scheme,
            noise,
        })
    }
}

impl<S, R> Document<S, R> {
    /// The scenario, refusing a random constant: only `size` takes them.
    fn scenario(&self) -> Result<Scenario, Error> {
        let (s, constants) = validate(self)?;
        crate::random::refuse(&constants)?;
        Ok(s)
    }
}

/// The INS settings, when given, with the gyros' random constants added
/// to the scenario's.
fn ins_with_constants(
    s: &Scenario,
    raw: Option<RawIns>,
    constants: &mut Vec<Constant>,
) -> Result<Option<Ins>, Error> {
    raw.map(|r| {
        let (i, more) = r.validate_with(s)?;
        constants.extend(more);
        Ok(i)
    })
    .transpose()
}

/// Checks a document's scenario fields against `limits`' table; the
/// error names the first offending field by its JSON path. A random
/// constant's value is 0 in the scenario; its 1σ comes back beside it.
fn validate<S, R>(raw: &Document<S, R>) -> Result<(Scenario, Vec<Constant>), Error> {
    let mut constants = Vec::new();
    let misalignment =
        raw.misalignment
            .read("misalignment", &ANGLE, Slot::Misalignment, &mut constants)?;
    let duration = match raw.duration {
        Some(t) => DURATION.check("duration", t)?,
        None => return Err(DURATION.required("duration")),
    };
    let scenario = Scenario {
        bias: crate::random::read3("bias", raw.bias, &BIAS, Slot::Bias, &mut constants)?,
        scale_factor: crate::random::read3(
            "scale_factor",
            raw.scale_factor,
            &SCALE,
            Slot::ScaleFactor,
            &mut constants,
        )?,
        misalignment,
        angle_error: ANGLE_ERROR.check("angle_error", raw.angle_error)?,
        omega: OMEGA.check("omega", raw.omega)?,
        duration,
        specific_force: FORCE.check3("specific_force", raw.specific_force)?,
        model: raw.model,
    };
    Ok((scenario, constants))
}
