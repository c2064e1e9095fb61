//! The paper's open-loop model (Chernyak & Lesiuk; docs/open-loop.md): the
//! accelerometer errors δA on the turning platform, integrated once and
//! twice in the instrument frame, V (m/s) and S (m) per axis.
//!
//! - [`closed_form`]: exact V(T), S(T), by source; [`paper`]: the paper's
//!   printed formulas, misprints and all; [`table2`]: its Table 2 beside
//!   the exact values;
//! - [`predict`]: a whole prediction at T (fixed beside rotating, peaks,
//!   breakdown, residual bias) and curves; [`mission`]: the peak of an
//!   error over [0, T]; [`rounding`]: what is zero to rounding;
//! - [`sizing`]: the largest bias, smallest rate and longest mission that
//!   meet a budget;
//! - the sampled simulation: [`sampled`] (the model as the simulation
//!   drives it), [`integrator`] (one run, trapezoidal twice), `blocks`
//!   and [`pipeline`] (the noiseless run in blocks, on two cores),
//!   [`lanes`] (noise runs in lockstep), [`envelope`] (the noise's 1σ),
//!   [`report`] (a whole simulation as `rotmod simulate` prints it);
//! - [`chart`]: V, S over time, fixed and rotating; [`sim_chart`]: a run
//!   beside the closed form.
//!
//! The frames and δA itself are `crate::rotation`, which the INS model's
//! accelerometers share. Units: SI.

pub(crate) mod blocks;
pub mod chart;
pub mod closed_form;
pub mod envelope;
pub mod integrator;
pub mod lanes;
pub mod mission;
pub mod paper;
pub mod pipeline;
pub mod predict;
pub mod report;
pub mod rounding;
pub mod sampled;
pub mod sim_chart;
pub mod sizing;
pub mod table2;
