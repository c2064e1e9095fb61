//! Ready-made inputs, each with its source and how its figures were mapped.
//!
//! The paper's Table 2 preset is a whole scenario. The datasheet presets set
//! only the sensor's errors (bias, scale factor, non-orthogonality), SI, from
//! one figure of the cited datasheet each; the mission (ω, T, A, Δφ) stays
//! the user's. A datasheet gives a magnitude, not a sign or an axis, so each
//! figure is put on every axis (or every one of the six angles) with the
//! same sign; figures a datasheet does not give stay 0, with a note. Noise
//! figures (velocity random walk, bias instability) are not constant errors:
//! they feed only the simulation, each cited in the notes.

use serde::Serialize;

use nalgebra::Vector3;

use crate::scenario::{Misalignment, Scenario, STANDARD_GRAVITY as G};

const MG: f64 = 1e-3 * G;
const UG: f64 = 1e-6 * G;
const PPM: f64 = 1e-6;
const DEG: f64 = std::f64::consts::PI / 180.0;

/// The part of a scenario a preset sets (SI; JSON keys as in `predict`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fields {
    pub bias: [f64; 3],
    pub scale_factor: [f64; 3],
    /// Kα's six angles (rad): a datasheet's one figure on each.
    pub misalignment: Misalignment,
    /// The mission, when the preset is a whole scenario.
    pub omega: Option<f64>,
    pub duration: Option<f64>,
    pub specific_force: Option<[f64; 3]>,
    pub angle_error: Option<f64>,
    /// Datasheet noise figures, SI: white-noise density (m/s/√s) and the
    /// bias-instability floor (m/s², an Allan deviation minimum).
    pub vrw: Option<f64>,
    pub bias_instability: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Preset {
    pub id: &'static str,
    pub name: &'static str,
    /// The document the figures come from.
    pub source: &'static str,
    /// Which datasheet figure went to which input, and what was left out.
    pub notes: Vec<&'static str>,
    pub fields: Fields,
}

fn sensor(bias: f64, scale_factor: f64, misalignment: f64) -> Fields {
    Fields {
        bias: [bias; 3],
        scale_factor: [scale_factor; 3],
        misalignment: Misalignment::uniform(misalignment),
        omega: None,
        duration: None,
        specific_force: None,
        angle_error: None,
        vrw: None,
        bias_instability: None,
    }
}

fn with_noise(mut f: Fields, vrw: f64, bias_instability: Option<f64>) -> Fields {
    f.vrw = Some(vrw);
    f.bias_instability = bias_instability;
    f
}

/// 1 m/s/√h in m/s/√s.
const PER_ROOT_HOUR: f64 = 1.0 / 60.0;

/// Every preset, the paper's case first.
pub fn all() -> Vec<Preset> {
    vec![
        Preset {
            id: "paper-table2",
            name: "Paper, Table 2 (STIM300 on a turntable)",
            source: "Chernyak & Lesiuk, KPI, DOI 10.20535/0203-3771472024307701, Table 2: \
                     STIM300 horizontal channels on an ACUTRONIC AC3306 turntable",
            notes: vec![
                "bias x, z ← the measured residual outputs Δ0x = 0.023 m/s², Δ0z = 0.013 m/s² \
                 (the paper takes them as the additive errors)",
                "ω = 0.63 rad/s (mode 2), T = 90 min, level platform: A = (0, g, 0)",
                "scale factor, non-orthogonality and Δφ are 0, as in the paper's analysis",
            ],
            fields: Fields {
                bias: [0.023, 0.0, 0.013],
                scale_factor: [0.0; 3],
                misalignment: Misalignment::uniform(0.0),
                omega: Some(0.63),
                duration: Some(5400.0),
                specific_force: Some([0.0, G, 0.0]),
                angle_error: Some(0.0),
                vrw: None,
                bias_instability: None,
            },
        },
        Preset {
            id: "stim300",
            name: "Safran Sensonor STIM300 (10 g accelerometers)",
            source: "STIM300 datasheet (Safran Sensonor TS1524), accelerometer table, 10 g range",
            notes: vec![
                "bias ← bias on/off repeatability ±0.75 mg",
                "scale factor ← scale factor accuracy ±300 ppm",
                "non-orthogonality ← misalignment 1 mrad (all six angles)",
                "simulation noise ← velocity random walk 0.06 m/s/√h, bias instability 0.05 mg",
                "not modelled: bias over temperature ±2 mg rms, non-linearity 100 ppm",
            ],
            fields: with_noise(sensor(0.75 * MG, 300.0 * PPM, 1e-3), 0.06 * PER_ROOT_HOUR, Some(0.05 * MG)),
        },
        Preset {
            id: "adis16488",
            name: "Analog Devices ADIS16488A",
            source: "ADIS16488A datasheet (Analog Devices), accelerometer specifications",
            notes: vec![
                "bias ← bias repeatability ±16 mg",
                "scale factor ← sensitivity repeatability ±0.5 %",
                "non-orthogonality ← axis-to-axis misalignment ±0.035°",
                "simulation noise left 0: the in-run bias stability and velocity random walk \
                 figures were not transcribed here; enter them from the datasheet",
            ],
            fields: sensor(16.0 * MG, 0.5e-2, 0.035 * DEG),
        },
        Preset {
            id: "mti300",
            name: "Xsens MTi-300",
            source: "MTi 100-series datasheet (Xsens MT0512P), accelerometer specifications",
            notes: vec![
                "bias ← in-run bias stability 15 µg",
                "non-orthogonality ← alignment error 0.05°",
                "scale factor left 0: the table gives non-linearity (0.1 % FS), not a scale-factor error",
                "simulation noise ← noise density 60 µg/√Hz, in-run bias stability 15 µg",
            ],
            fields: with_noise(sensor(15.0 * UG, 0.0, 0.05 * DEG), 60.0 * UG, Some(15.0 * UG)),
        },
        Preset {
            id: "hg1700",
            name: "Honeywell HG1700 class (tactical)",
            source: "HG1700 IMU brochure (Honeywell N61-1619-000-001), accelerometer performance, 1σ",
            notes: vec![
                "bias ← accelerometer bias 1 mg",
                "scale factor and non-orthogonality left 0: not stated in the brochure",
                "simulation noise ← velocity random walk 0.065 ft/s/√h; no bias-instability figure",
            ],
            fields: with_noise(sensor(1.0 * MG, 0.0, 0.0), 0.065 * 0.3048 * PER_ROOT_HOUR, None),
        },
        Preset {
            id: "asm330lhh",
            name: "Automotive MEMS: ST ASM330LHH",
            source: "ASM330LHH datasheet (STMicroelectronics DocID031239), mechanical characteristics",
            notes: vec![
                "bias ← linear acceleration zero-g level offset accuracy ±20 mg (typical)",
                "scale factor and non-orthogonality left 0: enter your part's sensitivity \
                 tolerance and cross-axis figures",
            ],
            fields: sensor(20.0 * MG, 0.0, 0.0),
        },
    ]
}

/// The preset with this id.
pub fn find(id: &str) -> Option<Preset> {
    all().into_iter().find(|p| p.id == id)
}

impl Preset {
    /// `s` with this preset's sensor errors (bias, scale factor,
    /// non-orthogonality) and everything else — the mission, Δφ, the
    /// model — as `s` has it.
    pub fn sensor_on(&self, s: &Scenario) -> Scenario {
        let f = &self.fields;
        Scenario {
            bias: Vector3::from(f.bias),
            scale_factor: Vector3::from(f.scale_factor),
            misalignment: f.misalignment,
            ..s.clone()
        }
    }
}
