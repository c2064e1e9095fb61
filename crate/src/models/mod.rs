//! The navigation models, each in its own folder: what its errors are,
//! exactly, and what the shared simulation, sizing and charts need of it.
//!
//! - [`open_loop`]: the paper's open-loop model — the accelerometer
//!   errors integrated in the instrument frame (docs/open-loop.md);
//! - [`ins`]: the INS error model — the Schuler loop, the Earth rate,
//!   gyros and alignment (docs/ins.md).
//!
//! A model gives the shared layers what they ask: `sim::sampler::Sampler`
//! for the sampled simulation and its Monte Carlo, `sizing::linear::Sizable`
//! for sizing; `navigation` is where the input's choice of model is
//! dispatched. Every quantity is SI.

pub mod ins;
pub mod open_loop;
