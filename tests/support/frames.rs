//! Sensor frames for the tests: rendered by the simulator, or synthetic views along a corridor
//! whose content the test controls.

use grapheqa_proto::v1::{
    InstanceLabel, Pose, Quaternion, RgbImage, SegmentationImage, SensorFrame, Vec3,
};
use grapheqa_sim::{CameraConfig, House, Renderer, route_frames};

/// Width of [`flat`] frames, pixels.
pub const FLAT_WIDTH: u32 = 64;
/// Height of [`flat`] frames, pixels.
pub const FLAT_HEIGHT: u32 = 48;

/// The camera of tests that check what a service does with frames rather than how well it
/// maps them: the paper's camera (its field of view, height and tilt) at 160×120, a
/// sixteenth of the pixels of 640×480 to render, send and integrate.
pub fn small_camera() -> CameraConfig {
    CameraConfig {
        width: 160,
        height: 120,
        ..CameraConfig::default()
    }
}

/// The first `count` frames of the simulator's coverage route through house `seed` at the
/// [`small_camera`], 0.1 s apart ([`grapheqa_sim::route_frames`]).
pub fn simulated(seed: u64, count: usize) -> Vec<SensorFrame> {
    simulated_with(seed, count, small_camera())
}

/// [`simulated`] through `camera`.
#[allow(clippy::expect_used, reason = "a valid camera always renders")]
pub fn simulated_with(seed: u64, count: usize, camera: CameraConfig) -> Vec<SensorFrame> {
    let house = House::generate(seed);
    let renderer = Renderer::new(&house, camera).expect("renderer");
    let poses = house.coverage_route().into_iter().take(count);
    route_frames(&renderer, poses, 0).collect()
}

/// A frame `x_m` metres along a corridor, 1.5 m up with the identity rotation, showing `rgb`
/// and nothing else.
pub fn along_corridor(index: u64, x_m: f64, rgb: RgbImage) -> SensorFrame {
    SensorFrame {
        index,
        world_from_camera: Some(Pose {
            translation: Some(Vec3 {
                x: x_m,
                y: 0.0,
                z: 1.5,
            }),
            rotation: Some(Quaternion {
                w: 1.0,
                x: 0.0,
                y: 0.0,
                z: 0.0,
            }),
        }),
        rgb: Some(rgb),
        ..Default::default()
    }
}

/// A [`FLAT_WIDTH`] × [`FLAT_HEIGHT`] frame along the corridor filled with one object (instance
/// 5, `label`) of one flat colour.
pub fn flat(index: u64, x_m: f64, label: &str, colour: [u8; 3]) -> SensorFrame {
    let pixels = (FLAT_WIDTH * FLAT_HEIGHT) as usize;
    let rgb = RgbImage {
        width: FLAT_WIDTH,
        height: FLAT_HEIGHT,
        data: colour.repeat(pixels).into(),
    };
    SensorFrame {
        segmentation: Some(SegmentationImage {
            width: FLAT_WIDTH,
            height: FLAT_HEIGHT,
            data: 5u32.to_le_bytes().repeat(pixels).into(),
            labels: vec![InstanceLabel {
                instance_id: 5,
                label: label.into(),
                score: 0.0,
            }],
        }),
        ..along_corridor(index, x_m, rgb)
    }
}
