//! The charts that cover either model: [`prediction`] (the calculator's
//! charts of one prediction), [`simulation`] (a run or Monte Carlo
//! statistics), [`schemes`] (the scheme comparison), [`sizing_rate`] and
//! [`sizing_time`] (the error at T against the rate and the mission
//! time), [`heatmap`] (the (ω, T) map with the budget contour), [`sensors`]
//! (sensors compared). Built from `crate::chart`'s blocks; values arrive
//! in SI.

pub mod heatmap;
pub mod prediction;
pub mod schemes;
pub mod sensors;
pub mod simulation;
pub mod sizing_rate;
pub mod sizing_time;
