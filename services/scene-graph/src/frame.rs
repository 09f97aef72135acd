//! The per-frame input of the objects stage: depth, instance ids with their labels, colour, and
//! the camera pose. [`FrameView`] borrows, so a caller that has already decoded a frame (with
//! [`grapheqa_core::Frame`], as the mapping service does) hands its buffers over without
//! copying.

use std::collections::HashMap;

use glam::Affine3A;
use grapheqa_core::Intrinsics;

use crate::SceneGraphError;

/// One segmented RGB-D frame, borrowed. Every slice is row-major with `width * height` pixels
/// (`rgb` three bytes each).
#[derive(Debug, Clone, Copy)]
pub struct FrameView<'a> {
    pub world_from_camera: Affine3A,
    pub intrinsics: Intrinsics,
    /// Depth along the optical axis, metres; 0 means no measurement.
    pub depth_m: &'a [f32],
    /// Per-pixel instance id; 0 means unlabelled. Ids need not be stable across frames.
    pub instance_ids: &'a [u32],
    /// The label of every non-zero instance id in `instance_ids`.
    pub instance_labels: &'a HashMap<u32, String>,
    /// RGB8, if the frame has colour.
    pub rgb: Option<&'a [u8]>,
}

impl FrameView<'_> {
    /// Checks that the buffers agree with the intrinsics.
    pub fn validate(&self) -> Result<(), SceneGraphError> {
        let pixels = self.intrinsics.width * self.intrinsics.height;
        if self.depth_m.len() != pixels {
            return Err(SceneGraphError::invalid(
                "frame.depth",
                format!("{} values for {pixels} pixels", self.depth_m.len()),
            ));
        }
        if self.instance_ids.len() != pixels {
            return Err(SceneGraphError::invalid(
                "frame.segmentation",
                format!("{} ids for {pixels} pixels", self.instance_ids.len()),
            ));
        }
        if let Some(rgb) = self.rgb
            && rgb.len() != pixels * 3
        {
            return Err(SceneGraphError::invalid(
                "frame.rgb",
                format!("{} bytes for {pixels} pixels", rgb.len()),
            ));
        }
        Ok(())
    }
}
