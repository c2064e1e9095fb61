//! The input document every command reads, and its one strict parser.
//!
//! A document is a JSON object: the scenario's fields (`scenario`'s table),
//! and the members a command takes beside them — `ins` (the INS model, for
//! every command), `simulation` (`simulate`), `requirement` (`size`). The
//! text is read straight into these typed structs, never into a JSON tree
//! first, and strictly: at most [`MAX_INPUT_BYTES`] bytes, an object at the
//! root, nothing but white space after it, no key twice in one object.
//! Errors name the field by its JSON path and say what is allowed.

use serde::Deserialize;

use crate::error::Error;
use crate::model::ins::{Ins, RawIns};
use crate::scenario::{Misalignment, Model, Scenario};
use crate::sim::scheme::Scheme;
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
    pub bias: [f64; 3],
    pub scale_factor: [f64; 3],
    pub misalignment: Misalignment,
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
            bias: [0.0; 3],
            scale_factor: [0.0; 3],
            misalignment: Misalignment::default(),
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
            "not a known field here; `simulation` belongs to `rotmod simulate`, `requirement` to `rotmod size`",
        ))
    }
}

/// The open-loop model's plain scenario: no `ins`, no member.
pub fn scenario(text: &str) -> Result<Scenario, Error> {
    parse::<NotHere, NotHere>(text)?.plain()
}

/// What `predict` and `sweep` read: the scenario and, with `ins`, the INS
/// settings (checked against the scenario: level specific force).
pub fn predict(text: &str) -> Result<(Scenario, Option<Ins>), Error> {
    parse::<NotHere, NotHere>(text)?.predict()
}

/// What `simulate` reads: the scenario, its required `simulation`, and
/// `ins` (the INS model). The scenario is as for `predict` (its `omega` is
/// not used: the rotation scheme sets the motion). With `ins` an axis tilt
/// is not built yet, and asking for one is refused, not ignored; without
/// it gyro noise is refused (it drives the INS model only).
pub fn simulate(text: &str) -> Result<(Scenario, Simulation, Option<Ins>), Error> {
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

/// [`simulate`] on the open-loop model: `ins` is refused.
pub fn simulate_open_loop(text: &str) -> Result<(Scenario, Simulation), Error> {
    match simulate(text)? {
        (scenario, sim, None) => Ok((scenario, sim)),
        (_, _, Some(_)) => Err(Error::field(
            "ins",
            "not a known field here; the INS model's simulation is `input::simulate`".into(),
        )),
    }
}

/// [`size`] on the open-loop model: a scenario plus its `requirement`, no `ins`.
pub fn size_open_loop(text: &str) -> Result<(Scenario, Requirement), Error> {
    match size(text)? {
        (scenario, req, None, _) => Ok((scenario, req)),
        (_, _, Some(_), _) => Err(Error::field(
            "ins",
            "not a known field here; the INS model's sizing is `input::size`".into(),
        )),
    }
}

/// A scenario document that may carry `ins`, already read as JSON: the
/// scenario, and the INS settings when present, as [`predict`] reads its
/// text.
pub fn split(value: serde_json::Value) -> Result<(Scenario, Option<Ins>), Error> {
    predict(&value.to_string())
}

/// What `size` reads: the scenario, its required `requirement` (checked),
/// `ins`, and the scheme sized (`simulation.rotation`, a preset resolved).
/// The open-loop sizing answers for continuous rotation with the signs as
/// entered: a scheme or worst-case signs without `ins` are refused.
pub fn size(text: &str) -> Result<Sizing, Error> {
    let (s, req, ins, scheme) = parse::<SizeSimulation, Requirement>(text)?.size()?;
    if ins.is_none() && scheme.is_some() {
        return Err(Error::field(
            "simulation.rotation",
            "the open-loop sizing answers for continuous rotation at `omega`; allowed here: no `simulation`, or an `ins` object (the INS model sizes any scheme of constant-rate segments)".into(),
        ));
    }
    if ins.is_none() && req.signs == Some(crate::sizing::signs::Signs::Worst) {
        return Err(Error::field(
            "requirement.signs",
            "\"worst\" is judged on the INS model only for now; allowed here: \"as_entered\" (the open-loop sizing takes the signs as entered), or an `ins` object".into(),
        ));
    }
    Ok((s, req, ins, scheme))
}

/// What `size` reads under `simulation`: the rotation scheme it sizes,
/// alone (sample rates, runs and noise belong to `simulate`).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SizeSimulation {
    #[serde(deserialize_with = "crate::sim::scheme::read")]
    pub rotation: Scheme,
}

/// A `size` document read: the scenario, requirement, INS settings and
/// the scheme sized (`None`: continuous rotation at the scenario's ω).
pub type Sizing = (Scenario, Requirement, Option<Ins>, Option<Scheme>);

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

impl Document<Simulation, NotHere> {
    /// `simulate`: the scenario, its required `simulation`, and `ins`.
    fn simulate(self) -> Result<(Scenario, Simulation, Option<Ins>), Error> {
        let s = self.scenario()?;
        let sim = self.simulation.ok_or_else(|| {
            Error::field(
                "simulation",
                "is required: {\"sample_rate\": Hz, \"rotation\": {\"kind\": …}, …}".into(),
            )
        })?;
        let ins = self.ins.map(|i| i.validate(&s)).transpose()?;
        let sim = sim.resolve(s.omega)?;
        Ok((s, sim, ins))
    }
}

impl Document<SizeSimulation, Requirement> {
    /// `size`: the scenario, its required `requirement` (checked), `ins`
    /// and the scheme.
    fn size(self) -> Result<Sizing, Error> {
        let s = self.scenario()?;
        let req = self.requirement.ok_or_else(|| {
            Error::field(
                "requirement",
                "is required: {\"position\": m, \"velocity\": m/s} (either may be absent)".into(),
            )
        })?;
        req.validate()?;
        let ins = self.ins.map(|i| i.validate(&s)).transpose()?;
        let scheme = self
            .simulation
            .map(|m| m.rotation.resolve("simulation.rotation", s.omega))
            .transpose()?;
        Ok((s, req, ins, scheme))
    }
}

impl<S, R> Document<S, R> {
    fn scenario(&self) -> Result<Scenario, Error> {
        crate::scenario::validate(&crate::scenario::Raw {
            bias: self.bias,
            scale_factor: self.scale_factor,
            misalignment: self.misalignment,
            angle_error: self.angle_error,
            omega: self.omega,
            duration: self.duration,
            specific_force: self.specific_force,
            model: self.model,
        })
    }
}
