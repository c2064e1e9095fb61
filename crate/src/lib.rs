//! rotmod: how much a platform turning about the vertical axis reduces the
//! navigation errors an INS gets from its accelerometer errors (rotation
//! modulation, after Chernyak & Lesiuk). The maths is in `SPEC.md`; every
//! quantity is SI.
//!
//! ```
//! let s = rotmod::Scenario::table2();
//! let p = rotmod::predict(&s);
//! assert!((p.fixed.velocity.x - 124.2).abs() < 0.05);
//! assert!(p.rotating.velocity.x.abs() < 0.03);
//! ```

pub mod closed_form;
pub mod error;
pub mod montecarlo;
pub mod noise;
pub mod paper;
pub mod plot;
pub mod predict;
pub mod presets;
pub mod rotation;
pub mod scenario;
pub mod sim;
pub mod size;
pub mod sweep_plot;
pub mod table2;

#[cfg(target_arch = "wasm32")]
pub mod canvas;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use closed_form::{BySource, Nav};
pub use error::Error;
pub use predict::{curves, predict, Curves, Prediction};
pub use scenario::{Model, Scenario, STANDARD_GRAVITY};
