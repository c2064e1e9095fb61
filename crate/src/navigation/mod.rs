//! Whichever navigation model the input names: the one place the command
//! line and the facade choose between the models, above them.
//!
//! - [`predict`]: the prediction, the open-loop model's with the INS
//!   model's beside it, and its CSV exports;
//! - [`simulation`]: a simulation, a Monte Carlo and the scheme
//!   comparison on either model;
//! - [`sweep`]: the errors over grids of rates and mission times;
//! - [`chart`]: the charts that cover either model.
//!
//! Units: SI.

pub mod chart;
pub mod predict;
pub mod simulation;
pub mod sweep;
