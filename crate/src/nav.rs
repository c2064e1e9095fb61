//! The navigation errors every model reports, in the instrument frame:
//! velocity V (m/s) and position S (m) per axis x, y, z, with y the rotation
//! axis (vertical for a cruising vehicle), so x–z is the horizontal plane.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Velocity and position errors (m/s, m), instrument frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Nav {
    pub velocity: Vector3<f64>,
    pub position: Vector3<f64>,
}

impl std::ops::Add for Nav {
    type Output = Nav;
    fn add(self, o: Nav) -> Nav {
        Nav {
            velocity: self.velocity + o.velocity,
            position: self.position + o.position,
        }
    }
}

impl Nav {
    /// Component c: V x, y, z then S x, y, z.
    pub fn component(&self, c: usize) -> f64 {
        if c < 3 {
            self.velocity[c]
        } else {
            self.position[c - 3]
        }
    }
}

/// ‖(v_x, v_z)‖: the horizontal norm (the platform turns about y). A
/// square root, not `hypot`: the peak searches over a mission take it
/// millions of times, libm's hypot costs several times a square root, and the
/// checked inputs keep every error far from where x² over- or underflows
/// matters (|S| < 1e17 m).
#[inline]
pub fn horizontal(v: &Vector3<f64>) -> f64 {
    (v.x * v.x + v.z * v.z).sqrt()
}

/// The horizontal norms of a `Nav` (m/s, m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Horizontal {
    pub velocity: f64,
    pub position: f64,
}

impl Horizontal {
    pub fn of(n: &Nav) -> Horizontal {
        Horizontal {
            velocity: horizontal(&n.velocity),
            position: horizontal(&n.position),
        }
    }

    pub fn get(&self, q: Quantity) -> f64 {
        match q {
            Quantity::Velocity => self.velocity,
            Quantity::Position => self.position,
        }
    }
}

/// Velocity or position: which of a `Nav`'s two errors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    Velocity,
    Position,
}

impl Quantity {
    pub fn of(self, n: &Nav) -> &Vector3<f64> {
        match self {
            Quantity::Velocity => &n.velocity,
            Quantity::Position => &n.position,
        }
    }
}

/// V and S per axis over a list of times.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Series {
    pub velocity: [Vec<f64>; 3],
    pub position: [Vec<f64>; 3],
}

impl Series {
    pub fn with_capacity(n: usize) -> Series {
        Series {
            velocity: std::array::from_fn(|_| Vec::with_capacity(n)),
            position: std::array::from_fn(|_| Vec::with_capacity(n)),
        }
    }

    pub fn push(&mut self, n: &Nav) {
        for k in 0..3 {
            self.velocity[k].push(n.velocity[k]);
            self.position[k].push(n.position[k]);
        }
    }

    /// Component c: V x, y, z then S x, y, z.
    pub fn column(&self, c: usize) -> &[f64] {
        if c < 3 {
            &self.velocity[c]
        } else {
            &self.position[c - 3]
        }
    }

    /// Rows of the six components (V x, y, z, S x, y, z), one a time.
    pub fn from_rows(rows: &[[f64; 6]]) -> Series {
        let col = |c: usize| rows.iter().map(|r| r[c]).collect::<Vec<f64>>();
        Series {
            velocity: [col(0), col(1), col(2)],
            position: [col(3), col(4), col(5)],
        }
    }
}
