//! Rotation schemes as data, and the angle profile θ(t) each one makes
//! (docs/open-loop.md §7): fixed, continuous, reversing and indexed about
//! the vertical, and sequences of steps about either axis of a two-axis
//! gimbal (`model::gimbal`), with instantaneous rate changes or
//! constant-acceleration ramps. Rates in rad/s, angles in rad, times in s,
//! accelerations in rad/s².

use crate::error::{shown, Error};
use crate::model::gimbal::{Axis, Frame};

/// A rotation scheme, described by data (JSON `{"kind": "continuous", "rate": 0.63}`).
/// Rates in rad/s, angles in rad, times in s, accelerations in rad/s².
/// `acceleration` (optional, > 0) replaces instantaneous rate changes by
/// constant-acceleration ramps.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum Scheme {
    /// The platform does not turn.
    Fixed,
    /// At `rate` from t = 0 (spun up from rest when `acceleration` is given).
    Continuous {
        rate: f64,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        acceleration: Option<f64>,
    },
    /// `turns` turns at +`rate`, then `turns` at −`rate`, repeating. With a
    /// finite acceleration the platform lingers near each reversal angle;
    /// after whole turns every reversal is at the same angle, so the bias is
    /// left unmodulated there and its velocity grows with T. A fractional
    /// number of turns is worse: each leg's cruise leaves ~|b|/ω behind.
    Reversing {
        rate: f64,
        turns: f64,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        acceleration: Option<f64>,
    },
    /// Dwell `dwell` s at each of `angles` in turn (then back to the first),
    /// moving between them in `transition` s, or, without it, as fast as
    /// `acceleration` allows; every move accelerates for half its time and
    /// decelerates for the other half. The moves go by the signed differences
    /// of the listed angles, so a list never winds up a cable. A move leaves
    /// the bias it sweeps over unmodulated; a move back over the same angles
    /// adds to it rather than cancelling (0°, 180°, 0° grows with T), while
    /// 0°, 180°, 360°, 180° pairs every move with its opposite.
    Indexed {
        angles: Vec<f64>,
        dwell: f64,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        transition: Option<f64>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        acceleration: Option<f64>,
    },
    /// `steps` in turn, then again from the first. Each turns one gimbal
    /// axis — `y`, the vertical (outer), or `x`, the platform's level x
    /// (inner) — by its signed `angle`, at `rate` (ramping at
    /// `acceleration` when given) or in `duration` s at a constant rate,
    /// then dwells `dwell` s. A single-axis scheme leaves the vertical
    /// gyro's and accelerometer's biases unmodulated; turning about x too
    /// turns them over. With both axes each must come back to its start
    /// angle, by whole turns, once a cycle (or the poses would drift from
    /// cycle to cycle).
    Sequence {
        steps: Vec<Step>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        acceleration: Option<f64>,
    },
    /// A preset named in the input (`{"preset": "dual8"}`), as read: the
    /// input layer replaces it by the preset's scheme at the scenario's
    /// rate ([`Scheme::resolve`]) before anything uses it.
    #[serde(skip)]
    Preset(String),
}

/// Reads `simulation.rotation` (and each of `compare`): a scheme, or
/// `{"preset": "<id>"}` naming one of [`presets`].
pub fn read<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Scheme, D::Error> {
    use serde::de::Error as _;
    use serde::Deserialize as _;
    // Read whole first, to tell a preset from a scheme; a scheme's own
    // error keeps its path inside the object.
    let v = serde_json::Value::deserialize(d)?;
    if let Some(id) = v.as_object().and_then(|o| o.get("preset")) {
        if v.as_object().is_some_and(|o| o.len() > 1) {
            return Err(D::Error::custom(
                "a preset takes no other field; allowed: {\"preset\": \"<id>\"} alone, or a scheme with its \"kind\"",
            ));
        }
        return match id.as_str() {
            Some(id) => Ok(Scheme::Preset(id.to_string())),
            None => Err(D::Error::custom(
                "a preset is named by its id, as text (rotmod schemes lists them)",
            )),
        };
    }
    serde_path_to_error::deserialize::<_, Scheme>(v).map_err(|e| {
        let inner = e.path().to_string();
        D::Error::custom(crate::error::at_path(&inner, &e.into_inner().to_string()))
    })
}

/// [`read`] for a list of schemes.
pub fn read_all<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<Scheme>, D::Error> {
    use serde::Deserialize as _;
    #[derive(serde::Deserialize)]
    struct One(#[serde(deserialize_with = "read")] Scheme);
    Ok(Vec::<One>::deserialize(d)?
        .into_iter()
        .map(|o| o.0)
        .collect())
}

impl Scheme {
    /// The scheme in words, its numbers SI (rad/s, s).
    pub fn describe(&self) -> String {
        match self {
            Scheme::Fixed => "a fixed platform".into(),
            Scheme::Continuous { rate, .. } => format!(
                "continuous one-way rotation about the vertical at {} rad/s",
                shown(*rate)
            ),
            Scheme::Reversing { rate, turns, .. } => format!(
                "reversing rotation about the vertical, {} {} each way at {} rad/s",
                shown(*turns),
                if *turns == 1.0 { "turn" } else { "turns" },
                shown(*rate)
            ),
            Scheme::Indexed {
                angles,
                dwell,
                transition,
                ..
            } => format!(
                "indexed about the vertical: {} positions, {} s dwells, {}",
                angles.len(),
                shown(*dwell),
                match transition {
                    Some(t) => format!("{} s moves", shown(*t)),
                    None => "moves as fast as the acceleration allows".into(),
                }
            ),
            Scheme::Sequence { steps, .. } => {
                let about = |a: Axis| steps.iter().filter(|s| s.axis == a).count();
                format!(
                    "a sequence of {} turns, {} about the vertical (y) and {} about the level x",
                    steps.len(),
                    about(Axis::Y),
                    about(Axis::X)
                )
            }
            Scheme::Preset(id) => format!("the preset {}", crate::error::printable(id, 40)),
        }
    }

    /// The scheme itself, a named preset replaced by its scheme at the
    /// calculator's rate `omega`; errors name `path`.
    pub fn resolve(self, path: &str, omega: f64) -> Result<Scheme, Error> {
        match self {
            Scheme::Preset(id) => preset(&format!("{path}.preset"), &id, omega),
            other => Ok(other),
        }
    }
}

/// One step of a [`Scheme::Sequence`]: a turn of `angle` rad about `axis`
/// at `rate` rad/s or in `duration` s (exactly one of them), then a dwell
/// of `dwell` s.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    #[serde(default)]
    pub axis: Axis,
    pub angle: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration: Option<f64>,
    #[serde(default)]
    pub dwell: f64,
}

/// A piece of the angle profile: θ(τ) = θ0 + ω0·τ + α·τ²/2 for 0 ≤ τ <
/// duration, θ the angle of the axis its `frame` turns (an index into
/// `Profile::frames`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub frame: usize,
    pub duration: f64,
    pub rate: f64,
    pub acceleration: f64,
}

/// θ(t) as a list of segments: `prefix` once, then `cycle` repeated forever
/// (`cycle` of one infinite segment for fixed and continuous rotation).
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    // Built only by `Scheme::profile`, which guarantees a non-empty cycle of
    // positive durations (so walking it always ends).
    /// The gimbal's pose (α, β) at t = 0.
    pub(crate) start: [f64; 2],
    pub(crate) prefix: Vec<Segment>,
    pub(crate) cycle: Vec<Segment>,
    /// The gimbal frames the segments turn on (`[Frame::UPRIGHT]` for every
    /// single-axis scheme); the cycle leaves each at its angle mod 2π.
    pub(crate) frames: Vec<Frame>,
}

/// The most angles an indexed scheme may list.
pub const MAX_INDEXED_ANGLES: usize = 64;
/// The fastest any scheme may turn (rad/s), at every instant of a move.
pub const MAX_RATE: f64 = 1e4;
/// The slowest a reversing leg or a sequence step may turn (rad/s).
pub const MIN_RATE: f64 = 1e-6;
/// Ramps' angular acceleration (rad/s²), from … to.
pub const ACCELERATION: (f64, f64) = (1e-6, 1e6);
/// A dwell's, a transition's or a step's duration (s), from … to.
pub const TIME: (f64, f64) = (1e-6, 1e6);
/// A reversing scheme's turns each way, from … to.
pub const TURNS: (f64, f64) = (1e-6, 1e4);
/// The most segments (moves, ramps, dwells) a scheme may make over a
/// mission: each costs the simulator a restart of its angle recurrence,
/// so this bounds that work as the sample caps bound the rest.
pub const MAX_SEGMENTS: f64 = 1e7;
/// The most steps a sequence may list.
pub const MAX_SEQUENCE_STEPS: usize = 64;

/// The angle swept by a segment (rad).
fn sweep(s: &Segment) -> f64 {
    s.rate * s.duration + 0.5 * s.acceleration * s.duration * s.duration
}

/// `v` checked to lie in [lo, hi]; the error names `path`, the unit and
/// the range.
fn within(path: &str, v: f64, (lo, hi): (f64, f64), unit: &str) -> Result<f64, Error> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(Error::field(
            path,
            format!(
                "{} is out of range; allowed: {lo:e} ≤ value ≤ {hi:e} {unit}",
                shown(v)
            ),
        ))
    }
}

/// A move of `angle` rad in `time` s, accelerating half the time, peaks
/// at 2|angle|/time: refused past [`MAX_RATE`].
fn move_rate(path: &str, angle: f64, time: f64) -> Result<(), Error> {
    let peak = 2.0 * angle.abs() / time;
    if peak <= MAX_RATE {
        return Ok(());
    }
    Err(Error::field(
        path,
        format!(
            "a move of {} rad in {} s peaks at {} rad/s; allowed: at most {MAX_RATE:e} rad/s (a longer time)", shown(angle), shown(time), shown(peak)
        ),
    ))
}

/// A move of `angle` rad in `time` s: accelerate half the time, decelerate the other half.
fn bang_bang(angle: f64, time: f64, out: &mut Vec<Segment>) {
    let alpha = 4.0 * angle / (time * time);
    out.push(Segment {
        frame: 0,
        duration: 0.5 * time,
        rate: 0.0,
        acceleration: alpha,
    });
    out.push(Segment {
        frame: 0,
        duration: 0.5 * time,
        rate: 0.5 * alpha * time,
        acceleration: -alpha,
    });
}

/// A leg of `angle` rad (signed) at |rate| ≤ `rate`, ramping at `accel` if given.
fn leg(angle: f64, rate: f64, accel: Option<f64>, out: &mut Vec<Segment>) {
    let sign = angle.signum();
    let (angle, rate) = (angle.abs(), rate.abs());
    match accel {
        None => out.push(Segment {
            frame: 0,
            duration: angle / rate,
            rate: sign * rate,
            acceleration: 0.0,
        }),
        Some(a) if rate * rate / a >= angle => {
            bang_bang(sign * angle, 2.0 * (angle / a).sqrt(), out)
        }
        Some(a) => {
            let ramp = rate / a;
            out.push(Segment {
                frame: 0,
                duration: ramp,
                rate: 0.0,
                acceleration: sign * a,
            });
            out.push(Segment {
                frame: 0,
                duration: (angle - rate * ramp) / rate,
                rate: sign * rate,
                acceleration: 0.0,
            });
            out.push(Segment {
                frame: 0,
                duration: ramp,
                rate: sign * rate,
                acceleration: -sign * a,
            });
        }
    }
}

impl Scheme {
    /// The angle profile, after checking every number (errors name
    /// `simulation.rotation.*`).
    pub fn profile(&self) -> Result<Profile, Error> {
        const P: &str = "simulation.rotation";
        let accel = |a: &Option<f64>| -> Result<Option<f64>, Error> {
            a.map(|a| within(&format!("{P}.acceleration"), a, ACCELERATION, "rad/s²"))
                .transpose()
        };
        let forever = |rate| Segment {
            frame: 0,
            duration: f64::INFINITY,
            rate,
            acceleration: 0.0,
        };
        match self {
            Scheme::Fixed => Ok(Profile {
                start: [0.0, 0.0],
                frames: vec![Frame::UPRIGHT],
                prefix: vec![],
                cycle: vec![forever(0.0)],
            }),
            Scheme::Continuous { rate, acceleration } => {
                if !(rate.is_finite() && rate.abs() <= 1e4) {
                    return Err(Error::field(
                        &format!("{P}.rate"),
                        format!(
                            "{} is out of range; allowed: |value| ≤ 1e4 rad/s",
                            shown(*rate)
                        ),
                    ));
                }
                let prefix = match accel(acceleration)? {
                    Some(a) if *rate != 0.0 => vec![Segment {
                        frame: 0,
                        duration: rate.abs() / a,
                        rate: 0.0,
                        acceleration: rate.signum() * a,
                    }],
                    _ => vec![],
                };
                Ok(Profile {
                    start: [0.0, 0.0],
                    frames: vec![Frame::UPRIGHT],
                    prefix,
                    cycle: vec![forever(*rate)],
                })
            }
            Scheme::Reversing {
                rate,
                turns,
                acceleration,
            } => {
                let rate = within(&format!("{P}.rate"), *rate, (MIN_RATE, MAX_RATE), "rad/s")?;
                let turns = within(&format!("{P}.turns"), *turns, TURNS, "turns")?;
                let a = accel(acceleration)?;
                let angle = std::f64::consts::TAU * turns;
                let mut cycle = Vec::new();
                leg(angle, rate, a, &mut cycle);
                leg(-angle, rate, a, &mut cycle);
                Ok(Profile {
                    start: [0.0, 0.0],
                    frames: vec![Frame::UPRIGHT],
                    prefix: vec![],
                    cycle,
                })
            }
            Scheme::Indexed {
                angles,
                dwell,
                transition,
                acceleration,
            } => {
                if !(2..=MAX_INDEXED_ANGLES).contains(&angles.len()) {
                    return Err(Error::field(
                        &format!("{P}.angles"),
                        format!(
                            "{} angles; allowed: 2 to {MAX_INDEXED_ANGLES}",
                            angles.len()
                        ),
                    ));
                }
                for (i, a) in angles.iter().enumerate() {
                    if !(a.is_finite() && a.abs() <= 1e3) {
                        return Err(Error::field(
                            &format!("{P}.angles[{i}]"),
                            format!("{} is out of range; allowed: |value| ≤ 1e3 rad", shown(*a)),
                        ));
                    }
                }
                let dwell = within(&format!("{P}.dwell"), *dwell, TIME, "s")?;
                let (transition, a) = match (transition, accel(acceleration)?) {
                    (Some(t), None) => (Some(within(&format!("{P}.transition"), *t, TIME, "s")?), None),
                    (None, Some(a)) => (None, Some(a)),
                    _ => {
                        return Err(Error::field(P, "an indexed scheme needs exactly one of transition (s) or acceleration (rad/s²)".into()))
                    }
                };
                let mut cycle = Vec::new();
                for (i, &from) in angles.iter().enumerate() {
                    let to = angles[(i + 1) % angles.len()];
                    cycle.push(Segment {
                        frame: 0,
                        duration: dwell,
                        rate: 0.0,
                        acceleration: 0.0,
                    });
                    let step = to - from;
                    if step != 0.0 {
                        let time = transition.unwrap_or_else(|| {
                            2.0 * (step.abs() / a.expect("checked above")).sqrt()
                        });
                        let which = if transition.is_some() {
                            "transition"
                        } else {
                            "acceleration"
                        };
                        move_rate(&format!("{P}.{which}"), step, time)?;
                        bang_bang(step, time, &mut cycle);
                    }
                }
                Ok(Profile {
                    start: [angles[0], 0.0],
                    frames: vec![Frame::UPRIGHT],
                    prefix: vec![],
                    cycle,
                })
            }
            Scheme::Sequence {
                steps,
                acceleration,
            } => sequence(steps, accel(acceleration)?),
            Scheme::Preset(id) => Err(Error::field(
                &format!("{P}.preset"),
                format!(
                    "\"{}\" was not resolved to its scheme (the input layer does that)",
                    crate::error::printable(id, 40)
                ),
            )),
        }
    }
}

/// The profile of a [`Scheme::Sequence`], after checking every step.
fn sequence(steps: &[Step], accel: Option<f64>) -> Result<Profile, Error> {
    const P: &str = "simulation.rotation.steps";
    if !(1..=MAX_SEQUENCE_STEPS).contains(&steps.len()) {
        return Err(Error::field(
            P,
            format!("{} steps; allowed: 1 to {MAX_SEQUENCE_STEPS}", steps.len()),
        ));
    }
    let mut pose = [0.0f64; 2];
    let mut frames: Vec<Frame> = Vec::new();
    let mut cycle = Vec::new();
    let mut turned = [false; 2];
    for (i, step) in steps.iter().enumerate() {
        let at = |f: &str| format!("{P}[{i}].{f}");
        if !(step.angle.is_finite() && step.angle.abs() <= 1e3) {
            return Err(Error::field(
                &at("angle"),
                format!(
                    "{} is out of range; allowed: |value| ≤ 1e3 rad",
                    shown(step.angle)
                ),
            ));
        }
        if step.dwell != 0.0 {
            within(&at("dwell"), step.dwell, TIME, "s (or 0)")?;
        }
        let a = step.axis.index();
        let frame = Frame {
            axis: step.axis,
            held: pose[1 - a],
        };
        let index = match frames.iter().position(|f| *f == frame) {
            Some(j) => j,
            None => {
                frames.push(frame);
                frames.len() - 1
            }
        };
        let from = cycle.len();
        match (step.rate, step.duration) {
            (Some(rate), None) => {
                within(&at("rate"), rate, (MIN_RATE, MAX_RATE), "rad/s")?;
                if step.angle != 0.0 {
                    leg(step.angle, rate, accel, &mut cycle);
                }
            }
            (None, Some(time)) => {
                let time = within(&at("duration"), time, TIME, "s")?;
                if step.angle.abs() / time > MAX_RATE {
                    return Err(Error::field(
                        &at("duration"),
                        format!(
                            "{} rad in {} s is {} rad/s; allowed: at most {MAX_RATE:e} rad/s (a longer duration)",
                            shown(step.angle),
                            shown(time),
                            shown(step.angle.abs() / time)
                        ),
                    ));
                }
                if step.angle != 0.0 {
                    cycle.push(Segment {
                        frame: 0,
                        duration: time,
                        rate: step.angle / time,
                        acceleration: 0.0,
                    });
                }
            }
            _ => {
                return Err(Error::field(
                    &format!("{P}[{i}]"),
                    "a step needs exactly one of rate (rad/s) or duration (s)".into(),
                ))
            }
        }
        if step.dwell > 0.0 {
            cycle.push(Segment {
                frame: 0,
                duration: step.dwell,
                rate: 0.0,
                acceleration: 0.0,
            });
        }
        if cycle.len() == from {
            return Err(Error::field(
                &format!("{P}[{i}]"),
                "the step neither turns nor dwells; allowed: an angle ≠ 0 or a dwell > 0 s".into(),
            ));
        }
        for seg in &mut cycle[from..] {
            seg.frame = index;
        }
        turned[a] |= step.angle != 0.0;
        pose[a] += step.angle;
    }
    if turned[0] && turned[1] {
        for (a, name) in [(0, "y"), (1, "x")] {
            let turns = pose[a] / std::f64::consts::TAU;
            if (turns - turns.round()).abs() > 1e-9 {
                return Err(Error::field(
                    P,
                    format!(
                        "the {name} steps turn {:.6} rad in a cycle; allowed: whole turns \
                         (a multiple of 2π) when both axes turn, so that every cycle \
                         repeats the same poses",
                        pose[a]
                    ),
                ));
            }
        }
    }
    Ok(Profile {
        start: [0.0, 0.0],
        frames,
        prefix: vec![],
        cycle,
    })
}

/// Where the gimbal is at one time ([`Profile::motion_at`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// (α, β), rad.
    pub pose: [f64; 2],
    /// The frame of the segment holding t (index into `Profile::frames`).
    pub frame: usize,
    /// The rate of its turning axis, rad/s.
    pub rate: f64,
}

impl Profile {
    /// The gimbal frames the segments turn on.
    pub fn frames(&self) -> &[Frame] {
        &self.frames
    }

    /// The pose at t = 0.
    pub fn start(&self) -> [f64; 2] {
        self.start
    }

    /// θ and dθ/dt at time t of the axis turning then: the reference the
    /// tests hold the simulator's angle recurrence to.
    pub fn at(&self, t: f64) -> (f64, f64) {
        let m = self.motion_at(t);
        let a = self.frames[m.frame].axis.index();
        (m.pose[a], m.rate)
    }

    /// The pose, frame and rate at time t, by walking the segments from
    /// the start.
    pub fn motion_at(&self, t: f64) -> Motion {
        let mut pose = self.start;
        let mut start = 0.0;
        let frames = &self.frames;
        let eval = |seg: &Segment, tau: f64, mut pose: [f64; 2]| {
            pose[frames[seg.frame].axis.index()] +=
                seg.rate * tau + 0.5 * seg.acceleration * tau * tau;
            Motion {
                pose,
                frame: seg.frame,
                rate: seg.rate + seg.acceleration * tau,
            }
        };
        for seg in &self.prefix {
            if t < start + seg.duration {
                return eval(seg, t - start, pose);
            }
            pose = eval(seg, seg.duration, pose).pose;
            start += seg.duration;
        }
        let period: f64 = self.cycle.iter().map(|s| s.duration).sum();
        if period.is_finite() && t - start >= period {
            let n = ((t - start) / period).floor();
            for seg in &self.cycle {
                pose[frames[seg.frame].axis.index()] += n * sweep(seg);
            }
            start += n * period;
        }
        for seg in self.cycle.iter().cycle() {
            if t < start + seg.duration {
                return eval(seg, t - start, pose);
            }
            pose = eval(seg, seg.duration, pose).pose;
            start += seg.duration;
        }
        unreachable!("the cycle repeats without end")
    }

    /// How many segments the profile makes over [0, T] (at most: whole
    /// cycles counted), without walking them.
    pub fn segments_within(&self, duration: f64) -> f64 {
        let mut t = 0.0;
        for (i, seg) in self.prefix.iter().enumerate() {
            t += seg.duration;
            if t >= duration {
                return (i + 1) as f64;
            }
        }
        let period: f64 = self.cycle.iter().map(|s| s.duration).sum();
        let cycles = if period.is_finite() {
            ((duration - t) / period).ceil().max(1.0)
        } else {
            1.0
        };
        self.prefix.len() as f64 + cycles * self.cycle.len() as f64
    }

    /// Checks that the profile makes at most [`MAX_SEGMENTS`] segments
    /// over [0, T]; the error names `path`.
    pub fn check_segments(&self, path: &str, duration: f64) -> Result<(), Error> {
        let n = self.segments_within(duration);
        if n <= MAX_SEGMENTS {
            return Ok(());
        }
        Err(Error::field(
            path,
            format!(
                "the scheme makes {n:.3e} moves and dwells over the mission's {} s; allowed: at most {MAX_SEGMENTS:e} (longer dwells or moves, or a shorter mission)", shown(duration)
            ),
        ))
    }

    /// How often the turns repeat (s): the cycle's length, or one turn of
    /// continuous rotation; none for a fixed platform.
    pub fn repeat_period(&self) -> Option<f64> {
        let period: f64 = self.cycle.iter().map(|s| s.duration).sum();
        if period.is_finite() {
            return Some(period);
        }
        let rate = self.cycle[0].rate;
        (rate != 0.0).then(|| std::f64::consts::TAU / rate.abs())
    }

    /// Continuous rotation at `rate` (rad/s) about the vertical from
    /// θ = 0: one endless segment (what `Scheme::Continuous` makes,
    /// unchecked, for the model's own use).
    pub(crate) fn turning(rate: f64) -> Profile {
        Profile {
            start: [0.0, 0.0],
            frames: vec![Frame::UPRIGHT],
            prefix: vec![],
            cycle: vec![Segment {
                frame: 0,
                duration: f64::INFINITY,
                rate,
                acceleration: 0.0,
            }],
        }
    }

    /// The rates its segments turn at (rad/s), once each: a ramp's at
    /// both its ends.
    pub fn rates(&self) -> Vec<f64> {
        let mut out: Vec<f64> = Vec::new();
        for s in self.prefix.iter().chain(&self.cycle) {
            let end = s.rate + s.acceleration * s.duration;
            for r in [s.rate, end] {
                if r.is_finite() && !out.contains(&r) {
                    out.push(r);
                }
            }
        }
        out
    }

    /// Whether every segment turns at a constant rate (no ramps).
    pub fn constant_rate(&self) -> bool {
        self.prefix
            .iter()
            .chain(&self.cycle)
            .all(|s| s.acceleration == 0.0)
    }

    /// Every segment in order — the prefix, then the cycle without end —
    /// with its turning axis's angle at its start (rad).
    pub fn segments(&self) -> impl Iterator<Item = (Segment, f64)> + '_ {
        let mut pose = self.start;
        self.prefix
            .iter()
            .chain(self.cycle.iter().cycle())
            .map(move |seg| {
                let a = self.frames[seg.frame].axis.index();
                let theta = pose[a];
                pose[a] += sweep(seg);
                (*seg, theta)
            })
    }
}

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
                    let ct = frame.c(crate::model::gimbal::cis(node.angle)).transpose();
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

/// A preset as `rotmod schemes` lists it: the preset, its scheme as
/// `simulation.rotation` takes it, and its cycle's facts.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Listed {
    pub id: &'static str,
    pub label: &'static str,
    pub source: &'static str,
    pub rotation: Scheme,
    pub cycle: Option<CycleFacts>,
}

/// Every preset at rate `omega`, for `rotmod schemes`.
pub fn listing(omega: f64) -> Result<Vec<Listed>, Error> {
    presets(omega)
        .into_iter()
        .map(|p| {
            let cycle = p.scheme.profile()?.cycle_facts();
            Ok(Listed {
                id: p.id,
                label: p.label,
                source: p.source,
                rotation: p.scheme,
                cycle,
            })
        })
        .collect()
}

/// A ready-made scheme for the page's list and `rotmod schemes`: its id,
/// its name, where its order comes from, and the scheme itself at the
/// calculator's rate.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SchemePreset {
    pub id: &'static str,
    pub label: &'static str,
    pub source: &'static str,
    pub scheme: Scheme,
}

/// A preset no longer offered, for old links and inputs that name it: its
/// scheme opens as a custom one, with `note` saying why.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RetiredPreset {
    pub id: &'static str,
    pub label: &'static str,
    pub note: &'static str,
    pub scheme: Scheme,
}

/// A turn in the notation of the strapdown literature: a half turn about
/// the IMU's own vertical (`z`, rotmod's `y`) or its level `x`, signed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BodyTurn {
    Z(f64),
    X(f64),
}

/// Half turns given about the IMU's own axes (as PSINS writes them) as
/// rotmod's gimbal steps: an x turn is about the platform's own x, the
/// inner axis, either way; a z turn is about the outer axis, fixed to the
/// base, and the IMU's z points down while the inner gimbal is at π, so
/// there a body z+ is an outer y−.
pub fn from_body(turns: &[BodyTurn]) -> Vec<(Axis, f64)> {
    let mut flipped = false;
    turns
        .iter()
        .map(|t| match *t {
            BodyTurn::X(sign) => {
                flipped = !flipped;
                (Axis::X, sign)
            }
            BodyTurn::Z(sign) => (Axis::Y, if flipped { -sign } else { sign }),
        })
        .collect()
}

/// The 8-position order of PSINS `demos/test_RSINS_2_axis.m`, its rows 1–8.
fn psins_eight() -> Vec<BodyTurn> {
    use BodyTurn::{X, Z};
    vec![
        Z(1.0),
        X(-1.0),
        Z(1.0),
        X(-1.0),
        X(-1.0),
        Z(1.0),
        X(-1.0),
        Z(1.0),
    ]
}

/// The 16-position order, PSINS `demos/test_RSINS_2_axis.m` rows 1–16:
/// the eight, then the eight with every sign reversed.
fn psins_sixteen() -> Vec<BodyTurn> {
    let eight = psins_eight();
    let reversed = eight.iter().map(|t| match *t {
        BodyTurn::Z(s) => BodyTurn::Z(-s),
        BodyTurn::X(s) => BodyTurn::X(-s),
    });
    eight.iter().copied().chain(reversed).collect()
}

/// The improved 16-position order of the same demo: rows 9–16 taken in
/// the order 10, 9, 12, 11, 14, 13, 16, 15.
fn psins_sixteen_improved() -> Vec<BodyTurn> {
    let rows = psins_sixteen();
    let mut out = rows[..8].to_vec();
    out.extend([10, 9, 12, 11, 14, 13, 16, 15].iter().map(|&r| rows[r - 1]));
    out
}

/// The preset schemes at rate `omega` (rad/s; the reversing scheme turns
/// at 0.63 rad/s when `omega` is 0). The indexed ones dwell 30 s and move
/// in 4 s; the dual-axis ones turn each half turn in 4 s and dwell 30 s.
pub fn presets(omega: f64) -> Vec<SchemePreset> {
    use std::f64::consts::PI;
    let indexed = |angles: Vec<f64>| Scheme::Indexed {
        angles,
        dwell: 30.0,
        transition: Some(4.0),
        acceleration: None,
    };
    let reversing_rate = if omega == 0.0 { 0.63 } else { omega.abs() };
    vec![
        SchemePreset {
            id: "continuous",
            label: "Continuous at the calculator’s ω",
            source: "one way about the vertical, at the calculator's rate",
            scheme: Scheme::Continuous {
                rate: omega,
                acceleration: None,
            },
        },
        SchemePreset {
            id: "reversing",
            label: "Reversing: 1 turn each way",
            source: "one turn at +ω, one at −ω, about the vertical",
            scheme: Scheme::Reversing {
                rate: reversing_rate,
                turns: 1.0,
                acceleration: None,
            },
        },
        SchemePreset {
            id: "two",
            label: "Two-position 0°/180° (back and forth)",
            source: "indexed about the vertical, 30 s dwells, 4 s moves",
            scheme: indexed(vec![0.0, PI]),
        },
        SchemePreset {
            id: "two_balanced",
            label: "Two-position 0°/180°/360°/180°",
            source: "indexed about the vertical, every move paired with its opposite",
            scheme: indexed(vec![0.0, PI, 2.0 * PI, PI]),
        },
        SchemePreset {
            id: "four",
            label: "Four-position 0°/180°/90°/270°",
            source: "indexed about the vertical, 30 s dwells, 4 s moves",
            scheme: indexed(vec![0.0, PI, 0.5 * PI, 1.5 * PI]),
        },
        SchemePreset {
            id: "dual8",
            label: "Dual-axis 8-position (PSINS)",
            source: concat!(
                "PSINS toolbox (Yan Gongmin, Northwestern Polytechnical University), demos/test_RSINS_2_axis.m, ",
                "rows 1–8, about the IMU's axes: z+ x− z+ x− x− z+ x− z+"
            ),
            scheme: dual(&from_body(&psins_eight())),
        },
        SchemePreset {
            id: "dual16",
            label: "Dual-axis 16-position (Yuan et al. 2012)",
            source: concat!(
                "the 16-position order (Yuan et al., 2012) as PSINS toolbox demos/test_RSINS_2_axis.m lists it, ",
                "rows 1–16: z+ x− z+ x− x− z+ x− z+ z− x+ z− x+ x+ z− x+ z−"
            ),
            scheme: dual(&from_body(&psins_sixteen())),
        },
        SchemePreset {
            id: "dual16i",
            label: "Dual-axis improved 16-position (PSINS)",
            source: concat!(
                "PSINS toolbox, demos/test_RSINS_2_axis.m, the improved 16-position order (rows 9–16 as ",
                "10, 9, 12, 11, 14, 13, 16, 15): z+ x− z+ x− x− z+ x− z+ x+ z− x+ z− z− x+ z− x+"
            ),
            scheme: dual(&from_body(&psins_sixteen_improved())),
        },
        SchemePreset {
            id: "fixed",
            label: "Fixed",
            source: "the platform does not turn",
            scheme: Scheme::Fixed,
        },
    ]
}

/// The presets no longer offered: rotmod's own dual-axis orders, which
/// the literature's beat on the gyros' non-orthogonality and scale
/// factors (docs/ins.md, the dual-axis schemes).
pub fn retired_presets() -> Vec<RetiredPreset> {
    use Axis::{X, Y};
    let eight = [
        (X, 1.0),
        (Y, 1.0),
        (X, 1.0),
        (Y, 1.0),
        (X, -1.0),
        (Y, -1.0),
        (X, -1.0),
        (Y, -1.0),
    ];
    let swapped = eight.iter().map(|&(axis, sign)| {
        let other = if axis == Y { X } else { Y };
        (other, sign)
    });
    let sixteen: Vec<_> = eight.iter().copied().chain(swapped).collect();
    vec![
        RetiredPreset {
            id: "eight",
            label: "Dual-axis 8-position (x and y, 180° each)",
            note: "an order of rotmod's own (x+ y+ x+ y+ x− y− x− y−), no longer offered: it leaves what the gyros' non-orthogonality makes of the turns; the literature's 8-position (dual8) cancels it",
            scheme: dual(&eight),
        },
        RetiredPreset {
            id: "sixteen",
            label: "Dual-axis 16-position (x and y, 180° each)",
            note: "an order of rotmod's own (its 8-position, then again with the axes swapped), no longer offered: the literature's orders (dual8, dual16, dual16i) do better on the gyros' scale factors and non-orthogonality",
            scheme: dual(&sixteen),
        },
    ]
}

/// The scheme a preset id names at rate `omega`; a retired id gives its
/// old sequence. The error names `path` and the ids allowed.
pub fn preset(path: &str, id: &str, omega: f64) -> Result<Scheme, Error> {
    if let Some(p) = presets(omega).into_iter().find(|p| p.id == id) {
        return Ok(p.scheme);
    }
    if let Some(p) = retired_presets().into_iter().find(|p| p.id == id) {
        return Ok(p.scheme);
    }
    let ids: Vec<&str> = presets(omega).iter().map(|p| p.id).collect();
    Err(Error::field(
        path,
        format!(
            "\"{}\" is not a preset; allowed: {}",
            crate::error::printable(id, 40),
            ids.join(", ")
        ),
    ))
}

/// A dual-axis preset: each half turn in 4 s at a constant rate, then a
/// 30 s dwell (as the indexed presets).
fn dual(turns: &[(Axis, f64)]) -> Scheme {
    Scheme::Sequence {
        steps: turns
            .iter()
            .map(|&(axis, sign)| Step {
                axis,
                angle: sign * std::f64::consts::PI,
                rate: None,
                duration: Some(4.0),
                dwell: 30.0,
            })
            .collect(),
        acceleration: None,
    }
}
