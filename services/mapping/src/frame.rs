//! Validation of incoming `SensorFrame`s: the edge where bad input stops. A [`Frame`] is a frame
//! every later stage can trust (sizes agree, depth is finite metres, labels resolve).

use std::collections::HashMap;

use glam::{Affine3A, Vec2, Vec3};
use grapheqa_proto::geometry::{GeometryError, affine_from_proto};
use grapheqa_proto::v1::{self, DepthEncoding};

/// Pinhole intrinsics of a validated frame, shared with the scene graph; pixel `(u, v)` spans
/// `[u, u + 1) x [v, v + 1)` (centre at `+0.5`), as the simulator renders.
pub use grapheqa_scene_graph::Intrinsics;

/// The robot base on the floor: position (metres) and heading (radians about +z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose2 {
    pub position_m: Vec2,
    pub yaw_rad: f32,
}

/// A validated RGB-D-semantic frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub index: u64,
    pub world_from_camera: Affine3A,
    pub intrinsics: Intrinsics,
    /// Depth along the optical axis, metres, row-major; 0 means no measurement.
    pub depth_m: Vec<f32>,
    /// RGB8, row-major, if the frame had colour.
    pub rgb: Option<Vec<u8>>,
    /// Per-pixel instance id (0 = unlabelled), if the frame had segmentation.
    pub instance_ids: Option<Vec<u32>>,
    /// Instance id -> category label, for every non-zero id in `instance_ids`.
    pub instance_labels: HashMap<u32, String>,
    pub agent_pose: Pose2,
}

/// Why a frame was refused; every message starts with the offending field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrameError {
    #[error("{field} is missing")]
    Missing { field: &'static str },
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    #[error("{field}: {reason}")]
    Invalid { field: &'static str, reason: String },
}

fn invalid(field: &'static str, reason: impl Into<String>) -> FrameError {
    FrameError::Invalid {
        field,
        reason: reason.into(),
    }
}

impl Frame {
    /// Validates `frame`; `field` prefixes are relative to the `IntegrateRequest`.
    pub fn from_proto(frame: Option<&v1::SensorFrame>) -> Result<Self, FrameError> {
        let frame = frame.ok_or(FrameError::Missing { field: "frame" })?;
        let world_from_camera =
            affine_from_proto(frame.world_from_camera.as_ref(), "frame.world_from_camera")?;
        let intrinsics = intrinsics_from_proto(frame.intrinsics.as_ref())?;
        let (width, height) = (intrinsics.width, intrinsics.height);
        let pixels = width * height;

        let depth = frame.depth.as_ref().ok_or(FrameError::Missing {
            field: "frame.depth",
        })?;
        check_size("frame.depth", depth.width, depth.height, &intrinsics)?;
        let depth_m = decode_depth(depth, pixels)?;

        let rgb = match &frame.rgb {
            None => None,
            Some(rgb) => {
                check_size("frame.rgb", rgb.width, rgb.height, &intrinsics)?;
                if rgb.data.len() != pixels * 3 {
                    return Err(invalid(
                        "frame.rgb.data",
                        format!(
                            "{} bytes, expected {} (width*height*3)",
                            rgb.data.len(),
                            pixels * 3
                        ),
                    ));
                }
                Some(rgb.data.to_vec())
            }
        };

        let (instance_ids, instance_labels) = match &frame.segmentation {
            None => (None, HashMap::new()),
            Some(segmentation) => {
                let (ids, labels) = decode_segmentation(segmentation, &intrinsics)?;
                (Some(ids), labels)
            }
        };

        let agent_pose = match &frame.agent_pose {
            Some(pose) => {
                if ![pose.x, pose.y, pose.yaw_rad].iter().all(|c| c.is_finite()) {
                    return Err(invalid("frame.agent_pose", "not finite"));
                }
                Pose2 {
                    position_m: Vec2::new(pose.x as f32, pose.y as f32),
                    yaw_rad: pose.yaw_rad as f32,
                }
            }
            None => agent_pose_below(&world_from_camera),
        };

        Ok(Self {
            index: frame.index,
            world_from_camera,
            intrinsics,
            depth_m,
            rgb,
            instance_ids,
            instance_labels,
            agent_pose,
        })
    }
}

/// The base pose under a camera: its position on the floor and the heading of its optical axis.
fn agent_pose_below(world_from_camera: &Affine3A) -> Pose2 {
    let forward = world_from_camera.transform_vector3(Vec3::Z);
    let position = world_from_camera.translation;
    Pose2 {
        position_m: Vec2::new(position.x, position.y),
        yaw_rad: forward.y.atan2(forward.x),
    }
}

fn intrinsics_from_proto(
    intrinsics: Option<&v1::CameraIntrinsics>,
) -> Result<Intrinsics, FrameError> {
    let k = intrinsics.ok_or(FrameError::Missing {
        field: "frame.intrinsics",
    })?;
    if k.width == 0 || k.height == 0 {
        return Err(invalid("frame.intrinsics", "width and height must be > 0"));
    }
    if u64::from(k.width) * u64::from(k.height) > 16_000_000 {
        return Err(invalid("frame.intrinsics", "more than 16 megapixels"));
    }
    let focal = [k.fx, k.fy];
    if !focal.iter().all(|f| f.is_finite() && *f > 0.0) {
        return Err(invalid(
            "frame.intrinsics",
            "fx and fy must be finite and > 0",
        ));
    }
    if !(k.cx.is_finite() && k.cy.is_finite()) {
        return Err(invalid("frame.intrinsics", "cx and cy must be finite"));
    }
    Ok(Intrinsics {
        width: k.width as usize,
        height: k.height as usize,
        fx: k.fx as f32,
        fy: k.fy as f32,
        cx: k.cx as f32,
        cy: k.cy as f32,
    })
}

fn check_size(
    field: &'static str,
    width: u32,
    height: u32,
    intrinsics: &Intrinsics,
) -> Result<(), FrameError> {
    if width as usize != intrinsics.width || height as usize != intrinsics.height {
        return Err(invalid(
            field,
            format!(
                "{width}x{height} does not match frame.intrinsics {}x{}",
                intrinsics.width, intrinsics.height
            ),
        ));
    }
    Ok(())
}

fn decode_depth(depth: &v1::DepthImage, pixels: usize) -> Result<Vec<f32>, FrameError> {
    let encoding = DepthEncoding::try_from(depth.encoding).unwrap_or(DepthEncoding::Unspecified);
    let bytes_per_pixel = match encoding {
        DepthEncoding::U16Mm => 2,
        DepthEncoding::F32M => 4,
        DepthEncoding::Unspecified => {
            return Err(invalid(
                "frame.depth.encoding",
                format!("{} is not U16_MM or F32_M", depth.encoding),
            ));
        }
    };
    if depth.data.len() != pixels * bytes_per_pixel {
        return Err(invalid(
            "frame.depth.data",
            format!(
                "{} bytes, expected {} (width*height*{bytes_per_pixel})",
                depth.data.len(),
                pixels * bytes_per_pixel
            ),
        ));
    }
    if bytes_per_pixel == 2 {
        return Ok(depth
            .data
            .chunks_exact(2)
            .map(|b| f32::from(u16::from_le_bytes([b[0], b[1]])) * 1e-3)
            .collect());
    }
    let mut depth_m = Vec::with_capacity(pixels);
    for (pixel, b) in depth.data.chunks_exact(4).enumerate() {
        let d = f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
        if !d.is_finite() || d < 0.0 {
            return Err(invalid(
                "frame.depth.data",
                format!("pixel {pixel} is {d}; depth must be finite and >= 0 (0 = no measurement)"),
            ));
        }
        depth_m.push(d);
    }
    Ok(depth_m)
}

fn decode_segmentation(
    segmentation: &v1::SegmentationImage,
    intrinsics: &Intrinsics,
) -> Result<(Vec<u32>, HashMap<u32, String>), FrameError> {
    check_size(
        "frame.segmentation",
        segmentation.width,
        segmentation.height,
        intrinsics,
    )?;
    let pixels = intrinsics.width * intrinsics.height;
    if segmentation.data.len() != pixels * 4 {
        return Err(invalid(
            "frame.segmentation.data",
            format!(
                "{} bytes, expected {} (width*height*4)",
                segmentation.data.len(),
                pixels * 4
            ),
        ));
    }
    let labels: HashMap<u32, String> = segmentation
        .labels
        .iter()
        .map(|l| (l.instance_id, l.label.clone()))
        .collect();
    let ids: Vec<u32> = segmentation
        .data
        .chunks_exact(4)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    let mut previous = 0;
    for (pixel, &id) in ids.iter().enumerate() {
        if id != 0 && id != previous && !labels.contains_key(&id) {
            return Err(invalid(
                "frame.segmentation.labels",
                format!("instance id {id} (pixel {pixel}) has no label"),
            ));
        }
        previous = id;
    }
    Ok((ids, labels))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_scene::{Scene, robot_camera};

    fn good() -> v1::SensorFrame {
        Scene::room(4.0, 3.0, None).render(0, robot_camera(1.0, 1.5, 0.0))
    }

    fn error_of(frame: &v1::SensorFrame) -> String {
        Frame::from_proto(Some(frame)).unwrap_err().to_string()
    }

    #[test]
    fn a_rendered_frame_is_valid() {
        let frame = Frame::from_proto(Some(&good())).unwrap();
        assert_eq!(frame.depth_m.len(), 640 * 480);
        assert!(frame.agent_pose.position_m.distance(Vec2::new(1.0, 1.5)) < 1e-5);
    }

    #[test]
    fn bad_frames_name_the_field() {
        let mut frame = good();
        frame.rgb.as_mut().unwrap().width = 320;
        assert!(error_of(&frame).starts_with("frame.rgb: 320x480 does not match"));

        let mut frame = good();
        let depth = frame.depth.as_mut().unwrap();
        let mut data = depth.data.to_vec();
        data[400..404].copy_from_slice(&f32::NAN.to_le_bytes());
        depth.data = data.into();
        assert!(error_of(&frame).starts_with("frame.depth.data: pixel 100 is NaN"));

        let mut frame = good();
        let depth = frame.depth.as_mut().unwrap();
        let mut data = depth.data.to_vec();
        data[0..4].copy_from_slice(&(-1.0f32).to_le_bytes());
        depth.data = data.into();
        assert!(error_of(&frame).starts_with("frame.depth.data: pixel 0 is -1"));

        let mut frame = good();
        frame
            .world_from_camera
            .as_mut()
            .unwrap()
            .rotation
            .as_mut()
            .unwrap()
            .w *= 2.0;
        assert!(
            error_of(&frame)
                .starts_with("frame.world_from_camera.rotation is not a unit quaternion")
        );

        let mut frame = good();
        frame.segmentation.as_mut().unwrap().labels.clear();
        assert!(error_of(&frame).starts_with("frame.segmentation.labels: instance id 1"));

        let mut frame = good();
        frame.depth.as_mut().unwrap().encoding = 0;
        assert!(error_of(&frame).starts_with("frame.depth.encoding"));

        assert_eq!(
            Frame::from_proto(None).unwrap_err().to_string(),
            "frame is missing"
        );
    }
}
