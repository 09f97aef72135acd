//! The agent's base pose and the camera mounted on it: the shared [`Intrinsics`] from the field
//! of view and `world_from_camera` of a base pose, by the one optical convention of
//! [`grapheqa_core::world_from_mounted_camera`] (x right, y down, z forward; world z-up).

use glam::Affine3A;
use grapheqa_core::{Intrinsics, world_from_mounted_camera};
use grapheqa_proto::geometry::finite_f32;
use grapheqa_proto::v1;
use serde::{Deserialize, Serialize};

use crate::SimError;

/// The agent's base on the floor: metres, yaw about +z (0 faces +x).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BasePose {
    pub x: f32,
    pub y: f32,
    pub yaw_rad: f32,
}

impl BasePose {
    pub fn new(x: f32, y: f32, yaw_rad: f32) -> Self {
        Self { x, y, yaw_rad }
    }

    pub fn position(&self) -> glam::Vec2 {
        glam::Vec2::new(self.x, self.y)
    }

    /// Reads a wire pose, refusing missing values and values that are not finite as the f32 the
    /// simulator computes in (a yaw of 1e300 would render NaN rotations); `field` names it in
    /// errors.
    pub fn from_proto(pose: Option<&v1::Pose2D>, field: &str) -> Result<Self, SimError> {
        let pose = pose.ok_or_else(|| SimError::InvalidPose {
            field: field.into(),
            reason: "is missing".into(),
        })?;
        match (
            finite_f32(pose.x),
            finite_f32(pose.y),
            finite_f32(pose.yaw_rad),
        ) {
            (Some(x), Some(y), Some(yaw_rad)) => Ok(Self::new(x, y, yaw_rad)),
            _ => Err(SimError::InvalidPose {
                field: field.into(),
                reason: "is not finite as the f32 it is computed in".into(),
            }),
        }
    }
}

/// `x,y,yaw_rad` (metres, radians), as `grapheqa sim render --pose` takes it.
impl std::str::FromStr for BasePose {
    type Err = SimError;

    fn from_str(text: &str) -> Result<Self, SimError> {
        let parts: Result<Vec<f32>, _> = text.split(',').map(|p| p.trim().parse()).collect();
        match parts.as_deref() {
            Ok(&[x, y, yaw_rad]) if [x, y, yaw_rad].iter().all(|v| v.is_finite()) => {
                Ok(Self::new(x, y, yaw_rad))
            }
            _ => Err(SimError::InvalidPose {
                field: "pose".into(),
                reason: format!("{text:?} is not three finite numbers x,y,yaw_rad"),
            }),
        }
    }
}

impl From<BasePose> for v1::Pose2D {
    fn from(p: BasePose) -> Self {
        Self {
            x: f64::from(p.x),
            y: f64::from(p.y),
            yaw_rad: f64::from(p.yaw_rad),
        }
    }
}

/// The camera and its mount. Defaults are the paper's Habitat setup.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct CameraConfig {
    /// Image size, `[width, height]` pixels.
    pub resolution: [u32; 2],
    /// Horizontal field of view, radians (120 degrees).
    pub hfov_rad: f32,
    /// Camera height above the floor, metres.
    pub height_m: f32,
    /// Pitch of the optical axis, radians; negative looks down (-30 degrees).
    pub tilt_rad: f32,
    /// Depth beyond this reads 0 (no measurement), metres.
    pub max_depth_m: f32,
}

impl Default for CameraConfig {
    fn default() -> Self {
        Self {
            resolution: [640, 480],
            hfov_rad: 120_f32.to_radians(),
            height_m: 1.5,
            tilt_rad: (-30_f32).to_radians(),
            max_depth_m: 10.0,
        }
    }
}

impl CameraConfig {
    /// Checks sizes and angles, naming the field.
    pub fn validate(&self) -> Result<(), SimError> {
        let bad = |field: &str, reason: &str| {
            Err(SimError::Config {
                field: field.into(),
                reason: reason.into(),
            })
        };
        if self.resolution.iter().any(|&n| n == 0 || n > 4096) {
            return bad("camera.resolution", "must be 1..=4096 pixels each");
        }
        if self.hfov_rad.is_nan() || self.hfov_rad <= 0.0 || self.hfov_rad >= std::f32::consts::PI {
            return bad("camera.hfov_rad", "must be in (0, pi)");
        }
        if self.tilt_rad.is_nan() || self.tilt_rad.abs() >= std::f32::consts::FRAC_PI_2 {
            return bad("camera.tilt_rad", "must be in (-pi/2, pi/2)");
        }
        if self.height_m.is_nan()
            || self.max_depth_m.is_nan()
            || self.height_m <= 0.0
            || self.max_depth_m <= 0.0
        {
            return bad("camera.height_m/max_depth_m", "must be positive");
        }
        Ok(())
    }

    /// Square pixels, principal point at the image centre.
    pub fn intrinsics(&self) -> Intrinsics {
        let [width, height] = self.resolution;
        let fx = width as f32 / 2.0 / (self.hfov_rad / 2.0).tan();
        Intrinsics {
            width: width as usize,
            height: height as usize,
            fx,
            fy: fx,
            cx: width as f32 / 2.0,
            cy: height as f32 / 2.0,
        }
    }

    /// `world_from_camera` for a base pose: the camera `height_m` above the base, looking along
    /// the yaw, pitched by `tilt_rad`.
    pub fn world_from_camera(&self, pose: BasePose) -> Affine3A {
        world_from_mounted_camera(pose.position(), self.height_m, pose.yaw_rad, self.tilt_rad)
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

    use super::*;

    #[test]
    fn base_poses_parse_from_three_finite_numbers() {
        let p: BasePose = "1.5, -2,0.5".parse().unwrap();
        assert_eq!((p.x, p.y, p.yaw_rad), (1.5, -2.0, 0.5));
        for bad in ["1,2", "1,2,3,4", "1,nan,2", "1,inf,2", "a,b,c", ""] {
            let error = bad.parse::<BasePose>().unwrap_err().to_string();
            assert!(error.contains("x,y,yaw_rad"), "{bad}: {error}");
        }
    }
}
