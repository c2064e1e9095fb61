//! The two-axis gimbal (docs/open-loop.md §7, docs/ins.md §1): the outer
//! axis is the instrument frame's y (vertical), the inner axis is the
//! platform's own x (level: a turn about the vertical keeps it level, and
//! the inner gimbal turns about it). With the outer angle α and the inner
//! angle β, the instrument frame П maps to the platform by
//!
//! `C(α, β) = C_x(β)·C_y(α)`,  `C_y(α) = [[cos α, 0, sin α], [0, 1, 0], [−sin α, 0, cos α]]`,
//! `C_x(β) = [[1, 0, 0], [0, cos β, −sin β], [0, sin β, cos β]]`,
//!
//! both of the form e^{angle·[axis×]}, so that, as for the single axis, the
//! platform's own rate in its frame is `−α̇·C_x(β)·ŷ − β̇·x̂`. The outer
//! angle sensor reads α + Δφ; the inner one is taken as exact. Then
//! `Ĉᵀ·C = C_y(Δφ)ᵀ` at every pose, as for the single axis.
//!
//! A scheme's segment turns one axis while the other holds its angle; a
//! [`Frame`] names the turning axis and the held angle. With β = 0 and
//! turns about y it is the single-axis platform of the paper. Angles in rad.

use nalgebra::{Matrix3, Vector3};

/// The gimbal axis a segment turns about: `y` (outer, vertical) or `x` (inner, level).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Default, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase", try_from = "String")]
pub enum Axis {
    #[default]
    Y,
    X,
}

impl TryFrom<String> for Axis {
    type Error = String;
    fn try_from(name: String) -> Result<Axis, String> {
        crate::error::named(&name, &[("y", Axis::Y), ("x", Axis::X)])
    }
}

impl Axis {
    /// The axis's place in a pose (α, β): 0 for y, 1 for x.
    pub fn index(self) -> usize {
        match self {
            Axis::Y => 0,
            Axis::X => 1,
        }
    }
}

/// A segment's gimbal: the axis that turns and the other axis's held angle (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    pub axis: Axis,
    pub held: f64,
}

impl Frame {
    /// Turning about y with the inner gimbal at 0: the single-axis platform.
    pub const UPRIGHT: Frame = Frame {
        axis: Axis::Y,
        held: 0.0,
    };

    /// Whether this is the single-axis platform (`UPRIGHT`).
    pub fn upright(&self) -> bool {
        self.axis == Axis::Y && self.held == 0.0
    }

    /// (α, β) with the turning axis at `angle`.
    pub fn pose(&self, angle: f64) -> [f64; 2] {
        match self.axis {
            Axis::Y => [angle, self.held],
            Axis::X => [self.held, angle],
        }
    }

    /// C(α, β) with the turning axis at (cos, sin) of its angle.
    pub fn c(&self, (c, s): (f64, f64)) -> Matrix3<f64> {
        match self.axis {
            Axis::Y => cx(cis(self.held)) * cy((c, s)),
            Axis::X => cx((c, s)) * cy(cis(self.held)),
        }
    }

    /// The platform's own rate per unit rate of the turning axis, in the
    /// platform frame: `−C_x(β)·ŷ` about y, `−x̂` about x.
    pub fn turn_axis(&self) -> Vector3<f64> {
        match self.axis {
            Axis::Y => {
                let (s, c) = crate::math::sin_cos(self.held);
                -Vector3::new(0.0, c, s)
            }
            Axis::X => -Vector3::x(),
        }
    }
}

/// (cos x, sin x).
pub fn cis(x: f64) -> (f64, f64) {
    let (s, c) = crate::math::sin_cos(x);
    (c, s)
}

/// C_y at (cos α, sin α).
pub fn cy((c, s): (f64, f64)) -> Matrix3<f64> {
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// C_x at (cos β, sin β).
pub fn cx((c, s): (f64, f64)) -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The platform's rate is what differentiating C says: Ċ·Cᵀ = −[w×]
    /// with w the platform's rate in its own frame.
    #[test]
    fn turn_axis_is_the_derivative_of_the_pose() {
        let h = 1e-6;
        for frame in [
            Frame::UPRIGHT,
            Frame {
                axis: Axis::Y,
                held: 0.7,
            },
            Frame {
                axis: Axis::X,
                held: -1.1,
            },
        ] {
            let th = 0.4;
            let dc = (frame.c(cis(th + h)) - frame.c(cis(th - h))) / (2.0 * h);
            let w = dc * frame.c(cis(th)).transpose();
            // −[w×] has (2,1) = w_x... read the axial vector back.
            let axial = -Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
            assert!(
                (axial - frame.turn_axis()).amax() < 1e-9,
                "{frame:?}: {axial} against {}",
                frame.turn_axis()
            );
        }
    }
}
