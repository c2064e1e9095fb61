//! From a scheme to its profile, every field checked against its limits
//! (the errors name the field, the unit and the range): the moves,
//! reversals, ramps and sequences as segments. Rates in rad/s, angles in
//! rad, times in s, accelerations in rad/s².

use super::{Profile, Scheme, Segment, Step};
use crate::error::{shown, Error};
use crate::limits;
use crate::scheme::gimbal::Frame;

/// The most angles an indexed scheme may list.
pub const MAX_INDEXED_ANGLES: usize = 64;
/// The fastest any scheme may turn (rad/s), at every instant of a move
/// (`limits::SCHEME_RATE`'s largest).
pub const MAX_RATE: f64 = limits::SCHEME_RATE.max;
/// The slowest a reversing leg or a sequence step may turn (rad/s).
pub const MIN_RATE: f64 = limits::SCHEME_MIN_RATE;
/// The most segments (moves, ramps, dwells) a scheme may make over a
/// mission: each costs the simulator a restart of its angle recurrence,
/// so this bounds that work as the sample caps bound the rest.
pub const MAX_SEGMENTS: f64 = 1e7;
/// The most steps a sequence may list.
pub const MAX_SEQUENCE_STEPS: usize = 64;

/// The angle swept by a segment (rad).
pub(super) fn sweep(s: &Segment) -> f64 {
    s.rate * s.duration + 0.5 * s.acceleration * s.duration * s.duration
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
            a.map(|a| limits::SCHEME_ACCELERATION.check(&format!("{P}.acceleration"), a))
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
                let rate = limits::SCHEME_RATE.check(&format!("{P}.rate"), *rate)?;
                let turns = limits::SCHEME_TURNS.check(&format!("{P}.turns"), *turns)?;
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
                let dwell = limits::SCHEME_TIME.check(&format!("{P}.dwell"), *dwell)?;
                let (transition, a) = match (transition, accel(acceleration)?) {
                    (Some(t), None) => (Some(limits::SCHEME_TIME.check(&format!("{P}.transition"), *t)?), None),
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
            limits::SCHEME_DWELL.check(&at("dwell"), step.dwell)?;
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
                limits::SCHEME_RATE.check(&at("rate"), rate)?;
                if step.angle != 0.0 {
                    leg(step.angle, rate, accel, &mut cycle);
                }
            }
            (None, Some(time)) => {
                let time = limits::SCHEME_TIME.check(&at("duration"), time)?;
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
