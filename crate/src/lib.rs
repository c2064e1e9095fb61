//! rotmod: how much a platform turning about the vertical axis reduces the
//! navigation errors an INS gets from its accelerometer errors (rotation
//! modulation, after Chernyak & Lesiuk). The maths is in `docs/open-loop.md`;
//! every quantity is SI.
//!
//! - [`input`]: the input document and its one strict parser;
//! - [`limits`]: what each number of the scenario may be, one table;
//! - [`scenario`]: the scenario's fields and what is allowed;
//! - [`earth`]: g₀, the Earth's rate and radius;
//! - [`scheme`]: the rotation schemes as data, and the angle profile each makes;
//! - [`model`]: the navigation models, exact;
//! - [`sim`]: sampled simulation with noise, one run or Monte Carlo;
//! - [`sizing`]: from an error budget to the sensor, the rate and the mission;
//! - [`chart`]: every chart, by name, on any plotters backend;
//! - [`units`]: the units read at the edges, and a datasheet figure's reading;
//! - [`export`]: what every CSV export shares (its header block, units);
//! - [`search`]: the one-dimensional searches the answers share;
//! - `wasm` (WebAssembly only): the JavaScript facade and canvas backend.
//!
//! ```
//! let s = rotmod::Scenario::table2();
//! let p = rotmod::predict(&s);
//! assert!((p.fixed.velocity.x - 124.2).abs() < 0.05);
//! assert!(p.rotating.velocity.x.abs() < 0.03);
//! ```

pub mod chart;
pub mod earth;
pub mod error;
pub mod export;
pub mod input;
pub mod limits;
pub mod math;
pub mod model;
pub mod scenario;
pub mod scheme;
pub mod search;
pub mod sim;
pub mod sizing;
pub mod units;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use earth::STANDARD_GRAVITY;
pub use error::Error;
pub use model::closed_form::BySource;
pub use model::nav::{Horizontal, Nav, Quantity, Series};
pub use model::predict::{curves, predict, Curves, Prediction};
pub use scenario::{Model, Scenario};
