//! The pinhole camera and the optical-frame convention, written once: camera poses are
//! `world_from_camera` with x right, y down, z forward; the world is z-up, metres. The
//! simulator renders with it, mapping and the scene graph unproject with it.

use glam::{Affine3A, Mat3, Vec2, Vec3};
use grapheqa_proto::v1;

use crate::grid::BasePose;

/// Pinhole intrinsics, pixels; pixel `(u, v)` spans `[u, u + 1) x [v, v + 1)` (its centre at
/// `+0.5`), as the simulator renders.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Intrinsics {
    pub width: usize,
    pub height: usize,
    pub fx: f32,
    pub fy: f32,
    pub cx: f32,
    pub cy: f32,
}

impl Intrinsics {
    /// Pixels per image.
    pub fn pixels(&self) -> usize {
        self.width * self.height
    }

    /// The camera-frame point of pixel `(u, v)` at depth `depth_m` along the optical axis.
    pub fn unproject(&self, u: usize, v: usize, depth_m: f32) -> Vec3 {
        Vec3::new(
            (u as f32 + 0.5 - self.cx) / self.fx * depth_m,
            (v as f32 + 0.5 - self.cy) / self.fy * depth_m,
            depth_m,
        )
    }
}

/// The wire form a camera sends with each frame.
impl From<Intrinsics> for v1::CameraIntrinsics {
    fn from(k: Intrinsics) -> Self {
        Self {
            width: u32::try_from(k.width).unwrap_or(u32::MAX),
            height: u32::try_from(k.height).unwrap_or(u32::MAX),
            fx: f64::from(k.fx),
            fy: f64::from(k.fy),
            cx: f64::from(k.cx),
            cy: f64::from(k.cy),
        }
    }
}

/// `world_from_camera` of a camera `height_m` above the floor point `position_m`, looking along
/// `yaw_rad` (about +z, 0 faces +x) and pitched by `tilt_rad` (negative looks down): the one
/// mount-to-optical conversion.
pub fn world_from_mounted_camera(
    position_m: Vec2,
    height_m: f32,
    yaw_rad: f32,
    tilt_rad: f32,
) -> Affine3A {
    let (sy, cy) = yaw_rad.sin_cos();
    let (st, ct) = tilt_rad.sin_cos();
    let forward = Vec3::new(cy * ct, sy * ct, st);
    let right = Vec3::new(sy, -cy, 0.0);
    let down = forward.cross(right);
    Affine3A::from_mat3_translation(
        Mat3::from_cols(right, down, forward),
        position_m.extend(height_m),
    )
}

/// The base pose under a camera: its floor position and the heading of its optical axis.
pub fn base_pose_below(world_from_camera: &Affine3A) -> BasePose {
    let forward = world_from_camera.transform_vector3(Vec3::Z);
    let position = world_from_camera.translation;
    BasePose {
        position_m: Vec2::new(position.x, position.y),
        yaw_rad: forward.y.atan2(forward.x),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper_camera() -> Intrinsics {
        let fx = 320.0 / 60f32.to_radians().tan();
        Intrinsics {
            width: 640,
            height: 480,
            fx,
            fy: fx,
            cx: 320.0,
            cy: 240.0,
        }
    }

    #[test]
    fn the_optical_axes_are_right_down_forward_in_a_z_up_world() {
        // Facing +y and level, the right hand points to +x and down is -z.
        let pose =
            world_from_mounted_camera(Vec2::new(1.0, 2.0), 1.5, std::f32::consts::FRAC_PI_2, 0.0);
        let right = pose.transform_vector3(Vec3::X);
        let down = pose.transform_vector3(Vec3::Y);
        let forward = pose.transform_vector3(Vec3::Z);
        assert!(right.distance(Vec3::X) < 1e-6, "{right}");
        assert!(down.distance(-Vec3::Z) < 1e-6, "{down}");
        assert!(forward.distance(Vec3::Y) < 1e-6, "{forward}");
        assert_eq!(Vec3::from(pose.translation), Vec3::new(1.0, 2.0, 1.5));
    }

    #[test]
    fn a_tilted_camera_looks_down_and_its_base_pose_keeps_the_heading() {
        let yaw = 0.7;
        let pose = world_from_mounted_camera(Vec2::new(-3.0, 0.5), 1.5, yaw, -30f32.to_radians());
        let forward = pose.transform_vector3(Vec3::Z);
        assert!(
            (forward.z - (-0.5)).abs() < 1e-6,
            "30 degrees down: {forward}"
        );
        let base = base_pose_below(&pose);
        assert!(base.position_m.distance(Vec2::new(-3.0, 0.5)) < 1e-6);
        assert!((base.yaw_rad - yaw).abs() < 1e-6);
    }

    #[test]
    fn unproject_goes_through_the_pixel_centre_at_the_given_depth() {
        let k = paper_camera();
        let p = k.unproject(100, 400, 2.5);
        assert_eq!(p.z, 2.5);
        // Projecting back lands on the centre of pixel (100, 400).
        let u = k.fx * p.x / p.z + k.cx;
        let v = k.fy * p.y / p.z + k.cy;
        assert!(
            (u - 100.5).abs() < 1e-3 && (v - 400.5).abs() < 1e-3,
            "{u} {v}"
        );
        // The principal point's pixel is within a pixel of the optical axis.
        let centre = k.unproject(320, 240, 1.0);
        assert!(centre.truncate().length() < 1.0 / k.fx, "{centre}");
    }
}
