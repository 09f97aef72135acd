//! Sensor frames for the tests: rendered by the simulator, or synthetic views along a corridor
//! whose content the test controls.

pub use grapheqa_core::testsuite::{FLAT_HEIGHT, FLAT_WIDTH, along_corridor, flat};
use grapheqa_proto::v1::SensorFrame;
use grapheqa_sim::{CameraConfig, House, Renderer, route_frames};

/// The camera of tests that check what a service does with frames rather than how well it
/// maps them: the paper's camera (its field of view, height and tilt) at 160×120, a
/// sixteenth of the pixels of 640×480 to render, send and integrate.
pub fn small_camera() -> CameraConfig {
    CameraConfig {
        resolution: [160, 120],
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
