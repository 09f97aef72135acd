//! Stage 0b: the floor a session maps. Its height is given by the request that creates the
//! session (the environment knows the start floor), or estimated from that first frame's floor
//! points; every height band of the later stages is relative to it, so a session maps the
//! storey it starts on, wherever that storey is in the world.

use glam::Vec3;
use grapheqa_proto::v1;

use crate::MappingConfig;
use crate::error::MapError;
use crate::frame::Frame;

/// Where a session's floor height came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FloorSource {
    /// `IntegrateRequest.floor_z_m` of the session's first frame.
    Request,
    /// Estimated from the first frame's floor points.
    Estimated,
    /// Too few floor points to estimate: world z = 0.
    Default,
}

/// The floor a session maps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Floor {
    /// World z, metres.
    pub z_m: f32,
    pub source: FloorSource,
}

impl Default for Floor {
    /// The floor at world z = 0, as given (what a caller that knows its world starts at 0 has).
    fn default() -> Self {
        Self {
            z_m: 0.0,
            source: FloorSource::Request,
        }
    }
}

impl Floor {
    pub(crate) fn to_proto(self) -> v1::MapFloor {
        v1::MapFloor {
            z_m: f64::from(self.z_m),
            source: match self.source {
                FloorSource::Request => v1::FloorSource::Request,
                FloorSource::Estimated => v1::FloorSource::Estimated,
                FloorSource::Default => v1::FloorSource::Default,
            } as i32,
        }
    }
}

/// Pixels sampled per row and column when estimating (every 4th: ~19k points of a 640x480 frame).
const SAMPLE_STRIDE: usize = 4;
/// Floor points lie at least this far below the camera, metres (a robot's camera is 0.8-1.5 m up).
const MIN_DROP_BELOW_CAMERA_M: f32 = 0.3;
/// Height histogram bin, metres.
const BIN_M: f32 = 0.05;
/// Fewest points the floor's bin needs, and its least share of the candidate points.
const MIN_FLOOR_POINTS: usize = 100;
const MIN_FLOOR_SHARE: f32 = 0.1;

/// The validated `floor_z_m` of a request: finite and inside the world extent.
pub(crate) fn requested_floor(
    floor_z_m: Option<f64>,
    config: &MappingConfig,
) -> Result<Option<f32>, MapError> {
    let Some(z) = floor_z_m else {
        return Ok(None);
    };
    let limit = f64::from(config.world.half_extent_m);
    if !z.is_finite() || z.abs() > limit {
        return Err(MapError::InvalidRequest {
            field: "floor_z_m".into(),
            reason: format!("{z} is not a finite height within ±{limit} m (world.half_extent_m)"),
        });
    }
    Ok(Some(z as f32))
}

/// The floor of a new session: the requested height, else an estimate from `frame`, else 0.
pub(crate) fn resolve_floor(
    requested: Option<f32>,
    frame: &Frame,
    config: &MappingConfig,
) -> Floor {
    if let Some(z_m) = requested {
        return Floor {
            z_m,
            source: FloorSource::Request,
        };
    }
    match estimate_floor_z(frame, config.depth_range_m[1]) {
        Some(z_m) => Floor {
            z_m,
            source: FloorSource::Estimated,
        },
        None => Floor {
            z_m: 0.0,
            source: FloorSource::Default,
        },
    }
}

/// The floor's height in one frame: the densest height bin of the points well below the camera
/// (pixels the segmentation labels `floor`, when it labels enough of them), refined to the mean
/// of the points in and beside that bin. `None` when the frame sees too little floor.
pub(crate) fn estimate_floor_z(frame: &Frame, max_depth_m: f32) -> Option<f32> {
    let k = frame.intrinsics;
    let camera_z = frame.world_from_camera.translation.z;
    let floor_ids: Vec<u32> = frame
        .segmentation
        .as_ref()
        .map(|s| {
            s.labels
                .iter()
                .filter(|(_, label)| label.as_str() == "floor")
                .map(|(id, _)| *id)
                .collect()
        })
        .unwrap_or_default();
    let mut labelled = Vec::new();
    let mut below = Vec::new();
    for v in (0..k.height).step_by(SAMPLE_STRIDE) {
        for u in (0..k.width).step_by(SAMPLE_STRIDE) {
            let i = v * k.width + u;
            let depth = frame.depth_m[i];
            if !(depth > 0.0 && depth <= max_depth_m) {
                continue;
            }
            let in_camera = Vec3::new(
                (u as f32 + 0.5 - k.cx) / k.fx * depth,
                (v as f32 + 0.5 - k.cy) / k.fy * depth,
                depth,
            );
            let z = frame.world_from_camera.transform_point3(in_camera).z;
            if z > camera_z - MIN_DROP_BELOW_CAMERA_M {
                continue;
            }
            below.push(z);
            if let Some(s) = &frame.segmentation
                && floor_ids.contains(&s.instance_ids[i])
            {
                labelled.push(z);
            }
        }
    }
    let points = if labelled.len() >= MIN_FLOOR_POINTS {
        labelled
    } else {
        below
    };
    densest_level(&points)
}

/// The mean height of the densest `BIN_M` level of `heights` and its neighbours, if it holds
/// enough of them.
fn densest_level(heights: &[f32]) -> Option<f32> {
    let lowest = heights.iter().copied().fold(f32::INFINITY, f32::min);
    if !lowest.is_finite() {
        return None;
    }
    let bin = |z: f32| ((z - lowest) / BIN_M) as usize;
    let mut counts = vec![0usize; heights.iter().map(|&z| bin(z)).max().unwrap_or(0) + 1];
    for &z in heights {
        counts[bin(z)] += 1;
    }
    let (peak, &count) = counts
        .iter()
        .enumerate()
        .max_by_key(|(i, c)| (**c, usize::MAX - i))?;
    if count < MIN_FLOOR_POINTS || (count as f32) < MIN_FLOOR_SHARE * heights.len() as f32 {
        return None;
    }
    let near: Vec<f32> = heights
        .iter()
        .copied()
        .filter(|&z| bin(z).abs_diff(peak) <= 1)
        .collect();
    Some(near.iter().sum::<f32>() / near.len() as f32)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

    use grapheqa_core::WorldExtent;

    use super::*;
    use crate::test_scene::Scene;

    fn frame_at(floor_z_m: f32) -> Frame {
        let scene = Scene::room(4.0, 3.0, None).raised(floor_z_m);
        let wire = scene.render(0, scene.robot_camera(1.0, 1.5, 0.0));
        Frame::from_proto(Some(&wire), &WorldExtent::default()).unwrap()
    }

    #[test]
    fn the_floor_is_estimated_from_the_first_frame_at_any_height() {
        for floor in [0.0, 1.3, -0.6, 2.9] {
            let estimate = estimate_floor_z(&frame_at(floor), 6.0).unwrap();
            assert!((estimate - floor).abs() < 0.03, "{floor}: {estimate}");
        }
    }

    #[test]
    fn a_requested_floor_wins_and_a_bad_one_names_the_field() {
        let config = MappingConfig::default();
        let floor = resolve_floor(Some(1.3), &frame_at(0.0), &config);
        assert_eq!((floor.z_m, floor.source), (1.3, FloorSource::Request));
        let estimated = resolve_floor(None, &frame_at(1.3), &config);
        assert_eq!(estimated.source, FloorSource::Estimated);
        for bad in [f64::NAN, f64::INFINITY, 1e6] {
            let error = requested_floor(Some(bad), &config).unwrap_err();
            assert!(error.to_string().starts_with("floor_z_m: "), "{error}");
        }
        assert_eq!(requested_floor(None, &config).unwrap(), None);
    }

    #[test]
    fn a_frame_without_floor_points_falls_back_to_zero() {
        let mut frame = frame_at(1.3);
        frame.depth_m.iter_mut().for_each(|d| *d = 0.0);
        let floor = resolve_floor(None, &frame, &MappingConfig::default());
        assert_eq!((floor.z_m, floor.source), (0.0, FloorSource::Default));
    }
}
