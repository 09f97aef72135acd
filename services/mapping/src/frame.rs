//! Stage 1: the frames mapping integrates. Decoding is [`grapheqa_core::Frame`]'s (the one
//! decoder every service shares); this stage adds what mapping needs beyond a valid frame: the
//! camera intrinsics and a depth image.

use glam::Affine3A;
use grapheqa_proto::v1;

pub(crate) use grapheqa_core::{BasePose, FrameError, Intrinsics, Segmentation, WorldExtent};

/// A frame mapping can integrate: decoded, with a camera and depth.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub index: u64,
    pub world_from_camera: Affine3A,
    pub intrinsics: Intrinsics,
    /// Depth along the optical axis, metres, row-major; 0 means no measurement.
    pub depth_m: Vec<f32>,
    /// RGB8, row-major, if the frame had colour.
    pub rgb: Option<Vec<u8>>,
    /// Per-pixel instance ids and their labels, if the frame had segmentation.
    pub segmentation: Option<Segmentation>,
    pub agent_pose: BasePose,
}

impl Frame {
    /// Decodes `frame` (its camera and agent inside `world`) and requires its intrinsics and
    /// depth; `field` prefixes are relative to the `IntegrateRequest`.
    pub fn from_proto(
        frame: Option<&v1::SensorFrame>,
        world: &WorldExtent,
    ) -> Result<Self, FrameError> {
        let frame = grapheqa_core::Frame::from_proto(
            frame.ok_or(FrameError::Missing { field: "frame" })?,
            world,
        )?;
        let intrinsics = frame.intrinsics.ok_or(FrameError::Missing {
            field: "frame.intrinsics",
        })?;
        let depth_m = frame.depth_m.ok_or(FrameError::Missing {
            field: "frame.depth",
        })?;
        Ok(Self {
            index: frame.index,
            world_from_camera: frame.world_from_camera,
            intrinsics,
            depth_m,
            rgb: frame.rgb,
            segmentation: frame.segmentation,
            agent_pose: frame.agent_pose,
        })
    }
}

#[cfg(test)]
mod tests {
    use glam::Vec2;

    use super::*;
    use crate::test_scene::{Scene, robot_camera};

    fn good() -> v1::SensorFrame {
        Scene::room(4.0, 3.0, None).render(0, robot_camera(1.0, 1.5, 0.0))
    }

    fn error_of(frame: &v1::SensorFrame) -> String {
        Frame::from_proto(Some(frame), &WorldExtent::default())
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn a_rendered_frame_is_valid() {
        let frame = Frame::from_proto(Some(&good()), &WorldExtent::default()).unwrap();
        assert_eq!(frame.depth_m.len(), 640 * 480);
        assert!(frame.agent_pose.position_m.distance(Vec2::new(1.0, 1.5)) < 1e-5);
    }

    #[test]
    fn bad_frames_name_the_field() {
        let mut frame = good();
        frame.rgb.as_mut().unwrap().width = 320;
        assert!(error_of(&frame).starts_with("frame.rgb: 320x480 does not match"));

        let mut frame = good();
        frame.depth = None;
        assert_eq!(error_of(&frame), "frame.depth is missing");

        let mut frame = good();
        frame.intrinsics = None;
        assert_eq!(error_of(&frame), "frame.intrinsics is missing");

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
            Frame::from_proto(None, &WorldExtent::default())
                .unwrap_err()
                .to_string(),
            "frame is missing"
        );
    }
}
