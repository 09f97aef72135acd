//! The per-frame input of the objects stage: depth, instance ids with their labels, colour, and
//! the camera pose. [`FrameView`] borrows, so a caller that has already decoded a frame (the
//! mapping service) hands its buffers over without copying; [`DecodedFrame::from_proto`]
//! decodes and validates a wire `SensorFrame` for callers that have not.

use std::collections::HashMap;

use glam::{Affine3A, Vec3};
use grapheqa_proto::geometry::affine_from_proto;
use grapheqa_proto::v1::{self, DepthEncoding};

use crate::SceneGraphError;

/// Pinhole intrinsics, pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Intrinsics {
    pub width: usize,
    pub height: usize,
    pub fx: f32,
    pub fy: f32,
    pub cx: f32,
    pub cy: f32,
}

impl Intrinsics {
    /// The camera-frame point (optical: x right, y down, z forward) of pixel (u, v) at depth z.
    pub fn unproject(&self, u: usize, v: usize, depth_m: f32) -> Vec3 {
        Vec3::new(
            (u as f32 + 0.5 - self.cx) / self.fx * depth_m,
            (v as f32 + 0.5 - self.cy) / self.fy * depth_m,
            depth_m,
        )
    }
}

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

/// A wire frame decoded into the buffers a [`FrameView`] borrows.
#[derive(Debug, Clone, PartialEq)]
pub struct DecodedFrame {
    pub world_from_camera: Affine3A,
    pub intrinsics: Intrinsics,
    pub depth_m: Vec<f32>,
    pub instance_ids: Vec<u32>,
    pub instance_labels: HashMap<u32, String>,
    pub rgb: Option<Vec<u8>>,
}

impl DecodedFrame {
    /// Decodes and validates `frame`; a frame without segmentation has no objects but is valid.
    pub fn from_proto(frame: &v1::SensorFrame) -> Result<Self, SceneGraphError> {
        let world_from_camera =
            affine_from_proto(frame.world_from_camera.as_ref(), "frame.world_from_camera")?;
        let intrinsics = intrinsics_from_proto(frame.intrinsics.as_ref())?;
        let (width, height) = (intrinsics.width, intrinsics.height);
        let pixels = width * height;
        let size_matches = |w: u32, h: u32| w as usize == width && h as usize == height;

        let depth = frame.depth.as_ref().ok_or(SceneGraphError::Missing {
            field: "frame.depth",
        })?;
        if !size_matches(depth.width, depth.height) {
            return Err(SceneGraphError::invalid(
                "frame.depth",
                format!(
                    "{}x{} but intrinsics are {width}x{height}",
                    depth.width, depth.height
                ),
            ));
        }
        let depth_m = decode_depth(depth, pixels)?;

        let (instance_ids, instance_labels) = match &frame.segmentation {
            None => (vec![0; pixels], HashMap::new()),
            Some(seg) => {
                if !size_matches(seg.width, seg.height) || seg.data.len() != pixels * 4 {
                    return Err(SceneGraphError::invalid(
                        "frame.segmentation",
                        format!(
                            "{}x{} with {} bytes but intrinsics are {width}x{height}",
                            seg.width,
                            seg.height,
                            seg.data.len()
                        ),
                    ));
                }
                let ids: Vec<u32> = seg
                    .data
                    .chunks_exact(4)
                    .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                    .collect();
                let labels: HashMap<u32, String> = seg
                    .labels
                    .iter()
                    .map(|l| (l.instance_id, l.label.clone()))
                    .collect();
                if let Some(id) = ids.iter().find(|&&id| id != 0 && !labels.contains_key(&id)) {
                    return Err(SceneGraphError::invalid(
                        "frame.segmentation.labels",
                        format!("instance id {id} has no label"),
                    ));
                }
                (ids, labels)
            }
        };

        let rgb = match &frame.rgb {
            None => None,
            Some(rgb) => {
                if !size_matches(rgb.width, rgb.height) || rgb.data.len() != pixels * 3 {
                    return Err(SceneGraphError::invalid(
                        "frame.rgb",
                        format!(
                            "{}x{} with {} bytes but intrinsics are {width}x{height}",
                            rgb.width,
                            rgb.height,
                            rgb.data.len()
                        ),
                    ));
                }
                Some(rgb.data.to_vec())
            }
        };

        Ok(Self {
            world_from_camera,
            intrinsics,
            depth_m,
            instance_ids,
            instance_labels,
            rgb,
        })
    }

    /// Borrows the buffers.
    pub fn view(&self) -> FrameView<'_> {
        FrameView {
            world_from_camera: self.world_from_camera,
            intrinsics: self.intrinsics,
            depth_m: &self.depth_m,
            instance_ids: &self.instance_ids,
            instance_labels: &self.instance_labels,
            rgb: self.rgb.as_deref(),
        }
    }
}

fn intrinsics_from_proto(k: Option<&v1::CameraIntrinsics>) -> Result<Intrinsics, SceneGraphError> {
    let k = k.ok_or(SceneGraphError::Missing {
        field: "frame.intrinsics",
    })?;
    if k.width == 0 || k.height == 0 {
        return Err(SceneGraphError::invalid(
            "frame.intrinsics",
            format!("image size {}x{} is empty", k.width, k.height),
        ));
    }
    if ![k.fx, k.fy, k.cx, k.cy].iter().all(|v| v.is_finite()) || k.fx <= 0.0 || k.fy <= 0.0 {
        return Err(SceneGraphError::invalid(
            "frame.intrinsics",
            "fx and fy must be positive and every value finite",
        ));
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

fn decode_depth(depth: &v1::DepthImage, pixels: usize) -> Result<Vec<f32>, SceneGraphError> {
    let encoding = DepthEncoding::try_from(depth.encoding).unwrap_or(DepthEncoding::Unspecified);
    match encoding {
        DepthEncoding::U16Mm if depth.data.len() == pixels * 2 => Ok(depth
            .data
            .chunks_exact(2)
            .map(|b| f32::from(u16::from_le_bytes([b[0], b[1]])) / 1000.0)
            .collect()),
        DepthEncoding::F32M if depth.data.len() == pixels * 4 => {
            let values: Vec<f32> = depth
                .data
                .chunks_exact(4)
                .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                .collect();
            if values.iter().any(|d| !d.is_finite() || *d < 0.0) {
                return Err(SceneGraphError::invalid(
                    "frame.depth.data",
                    "NaN, infinite or negative depth",
                ));
            }
            Ok(values)
        }
        DepthEncoding::Unspecified => Err(SceneGraphError::invalid(
            "frame.depth.encoding",
            "unspecified",
        )),
        _ => Err(SceneGraphError::invalid(
            "frame.depth.data",
            format!("{} bytes do not fit {pixels} pixels", depth.data.len()),
        )),
    }
}
