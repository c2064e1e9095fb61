//! The navigation models: what the errors are, exactly.
//!
//! - [`nav`]: the error vectors every model reports;
//! - [`rotation`]: frames and the error integrand δA of the open-loop model;
//! - [`gimbal`] (at home in `scheme`): the two-axis gimbal's poses and segment frames;
//! - [`closed_form`]: its exact V(T), S(T), by source;
//! - [`ins`]: the INS error model (Schuler loop, Earth rate, gyros, alignment), exact;
//! - [`alignment`]: the self-alignment a scheme's mission starts from;
//! - `walk`: its exact path along a scheme, sampled on a grid of the segments;
//! - [`paper`]: the paper's printed formulas, misprints and all;
//! - [`predict`]: a whole prediction at T (fixed beside rotating, peaks,
//!   breakdown, residual bias) and curves;
//! - [`table2`]: the paper's Table 2 beside the exact values;
//! - [`presets`]: ready-made sensors and missions with their sources;
//! - [`rounding`]: what is zero to rounding, the one rule;
//! - [`mission`]: the peak of an error over the whole mission [0, T].
//!
//! The maths is in docs/open-loop.md; every quantity is SI.

pub mod alignment;
pub mod closed_form;
pub mod ins;
pub mod mission;
pub mod nav;
pub mod paper;
pub mod predict;
pub mod predicted;
pub mod presets;
pub mod rotation;
pub mod rounding;
pub mod table2;
pub(crate) mod walk;

pub use crate::scheme::gimbal;
