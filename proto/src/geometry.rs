//! The one boundary between the wire's geometry messages (f64) and glam (f32), where every
//! service converts and validates incoming poses.
//!
//! `Pose` is `parent_from_child`: `p_parent = rotation * p_child + translation`. A camera pose
//! is `world_from_camera` with the optical convention (x right, y down, z forward) in the z-up
//! world.

use glam::{Affine3A, Quat, Vec3};

use crate::v1;

/// How far a quaternion's norm may stray from 1 before it is refused.
pub const UNIT_QUATERNION_TOLERANCE: f64 = 1e-3;

/// A geometry message that cannot be used, naming the field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    #[error("{field} is missing")]
    Missing { field: String },
    #[error("{field} is not finite as the f32 it is computed in")]
    NotFinite { field: String },
    #[error("{field} is not a unit quaternion (norm {norm})")]
    NonUnitQuaternion { field: String, norm: f64 },
}

impl GeometryError {
    /// The field that failed, as named on the wire.
    pub fn field(&self) -> &str {
        match self {
            Self::Missing { field }
            | Self::NotFinite { field }
            | Self::NonUnitQuaternion { field, .. } => field,
        }
    }
}

/// `value` as the f32 every service computes in, if it is finite there too: a finite f64
/// beyond f32's range (1e300) becomes infinite, and is refused like NaN.
pub fn finite_f32(value: f64) -> Option<f32> {
    let narrowed = value as f32;
    narrowed.is_finite().then_some(narrowed)
}

/// Reads a point, refusing NaN and values that are not finite as f32.
pub fn vec3_from_proto(v: Option<&v1::Vec3>, field: &str) -> Result<Vec3, GeometryError> {
    let v = v.ok_or_else(|| GeometryError::Missing {
        field: field.into(),
    })?;
    match (finite_f32(v.x), finite_f32(v.y), finite_f32(v.z)) {
        (Some(x), Some(y), Some(z)) => Ok(Vec3::new(x, y, z)),
        _ => Err(GeometryError::NotFinite {
            field: field.into(),
        }),
    }
}

/// Reads a rotation, refusing quaternions that are not unit length within
/// [`UNIT_QUATERNION_TOLERANCE`] (then renormalised, so rounding never accumulates).
pub fn quat_from_proto(q: Option<&v1::Quaternion>, field: &str) -> Result<Quat, GeometryError> {
    let q = q.ok_or_else(|| GeometryError::Missing {
        field: field.into(),
    })?;
    let components = [q.w, q.x, q.y, q.z];
    if !components.iter().all(|c| c.is_finite()) {
        return Err(GeometryError::NotFinite {
            field: field.into(),
        });
    }
    let norm = components.iter().map(|c| c * c).sum::<f64>().sqrt();
    if (norm - 1.0).abs() > UNIT_QUATERNION_TOLERANCE {
        return Err(GeometryError::NonUnitQuaternion {
            field: field.into(),
            norm,
        });
    }
    Ok(Quat::from_xyzw(q.x as f32, q.y as f32, q.z as f32, q.w as f32).normalize())
}

/// Reads a `parent_from_child` pose; `field` names it in errors (`frame.world_from_camera`).
pub fn affine_from_proto(pose: Option<&v1::Pose>, field: &str) -> Result<Affine3A, GeometryError> {
    let pose = pose.ok_or_else(|| GeometryError::Missing {
        field: field.into(),
    })?;
    let translation = vec3_from_proto(pose.translation.as_ref(), &format!("{field}.translation"))?;
    let rotation = quat_from_proto(pose.rotation.as_ref(), &format!("{field}.rotation"))?;
    Ok(Affine3A::from_rotation_translation(rotation, translation))
}

impl From<Vec3> for v1::Vec3 {
    fn from(v: Vec3) -> Self {
        Self {
            x: f64::from(v.x),
            y: f64::from(v.y),
            z: f64::from(v.z),
        }
    }
}

impl From<Quat> for v1::Quaternion {
    fn from(q: Quat) -> Self {
        Self {
            w: f64::from(q.w),
            x: f64::from(q.x),
            y: f64::from(q.y),
            z: f64::from(q.z),
        }
    }
}

impl From<Affine3A> for v1::Pose {
    fn from(transform: Affine3A) -> Self {
        let (_, rotation, translation) = transform.to_scale_rotation_translation();
        Self {
            translation: Some(translation.into()),
            rotation: Some(rotation.into()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pose_round_trips() {
        let transform = Affine3A::from_rotation_translation(
            Quat::from_rotation_z(0.7) * Quat::from_rotation_x(-2.1),
            Vec3::new(1.0, -2.5, 1.5),
        );
        let back = affine_from_proto(Some(&transform.into()), "pose").unwrap();
        let point = Vec3::new(0.3, 0.2, 2.0);
        assert!(
            back.transform_point3(point)
                .distance(transform.transform_point3(point))
                < 1e-5
        );
    }

    #[test]
    fn parent_from_child_maps_child_points_into_the_parent() {
        // A camera 1.5 m up looking along +x (optical z = world x, optical y = world -z).
        let world_from_camera = v1::Pose {
            translation: Some(v1::Vec3 {
                x: 0.0,
                y: 0.0,
                z: 1.5,
            }),
            rotation: Some(
                Quat::from_mat3(&glam::Mat3::from_cols(
                    Vec3::new(0.0, -1.0, 0.0),
                    Vec3::new(0.0, 0.0, -1.0),
                    Vec3::new(1.0, 0.0, 0.0),
                ))
                .into(),
            ),
        };
        let transform = affine_from_proto(Some(&world_from_camera), "pose").unwrap();
        let ahead = transform.transform_point3(Vec3::new(0.0, 0.0, 2.0));
        assert!(ahead.distance(Vec3::new(2.0, 0.0, 1.5)) < 1e-6, "{ahead}");
        let below = transform.transform_point3(Vec3::new(0.0, 1.0, 0.0));
        assert!(below.distance(Vec3::new(0.0, 0.0, 0.5)) < 1e-6, "{below}");
    }

    #[test]
    fn bad_rotations_and_points_name_the_field() {
        let pose = v1::Pose {
            translation: Some(v1::Vec3::default()),
            rotation: Some(v1::Quaternion {
                w: 0.5,
                x: 0.0,
                y: 0.0,
                z: 0.0,
            }),
        };
        let error = affine_from_proto(Some(&pose), "frame.world_from_camera").unwrap_err();
        assert_eq!(
            error.to_string(),
            "frame.world_from_camera.rotation is not a unit quaternion (norm 0.5)"
        );
        let pose = v1::Pose {
            translation: Some(v1::Vec3 {
                x: f64::NAN,
                y: 0.0,
                z: 0.0,
            }),
            rotation: Some(Quat::IDENTITY.into()),
        };
        let error = affine_from_proto(Some(&pose), "pose").unwrap_err();
        assert_eq!(
            error.to_string(),
            "pose.translation is not finite as the f32 it is computed in"
        );
        // Finite as f64, infinite as f32: refused the same way (issue 17).
        let pose = v1::Pose {
            translation: Some(v1::Vec3 {
                x: 1e300,
                y: 0.0,
                z: 0.0,
            }),
            rotation: Some(Quat::IDENTITY.into()),
        };
        let error = affine_from_proto(Some(&pose), "pose").unwrap_err();
        assert_eq!(error.field(), "pose.translation");
        let error = affine_from_proto(None, "frame.world_from_camera").unwrap_err();
        assert_eq!(error.to_string(), "frame.world_from_camera is missing");
    }
}
