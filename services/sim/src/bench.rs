//! The renderer benchmark behind `grapheqa bench render`: frames per second along a house's
//! coverage route, on thread pools of different sizes so the table carries its own peer.

use std::time::Instant;

use crate::SimError;
use crate::camera::CameraConfig;
use crate::house::House;
use crate::render::Renderer;

/// One row of the benchmark table.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchRow {
    pub threads: usize,
    pub frames: usize,
    pub seconds: f64,
    pub frames_per_s: f64,
}

/// Renders `frames` frames of the coverage route (after two warm-up frames) once per entry of
/// `threads`, each on its own rayon pool of that size.
pub fn bench_renderer(
    house: &House,
    camera: &CameraConfig,
    frames: usize,
    threads: &[usize],
) -> Result<Vec<BenchRow>, SimError> {
    let renderer = Renderer::new(house, camera.clone())?;
    let route = house.coverage_route();
    if route.is_empty() {
        return Err(SimError::HouseJson(
            "the house has no free floor to render from".into(),
        ));
    }
    threads
        .iter()
        .map(|&n| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .thread_name(|i| format!("sim-bench-{i}"))
                .build()
                .map_err(|e| SimError::Config {
                    field: "threads".into(),
                    reason: e.to_string(),
                })?;
            pool.install(|| {
                for pose in route.iter().take(2) {
                    std::hint::black_box(renderer.render(*pose));
                }
                let start = Instant::now();
                for pose in route.iter().cycle().take(frames) {
                    std::hint::black_box(renderer.render(*pose));
                }
                let seconds = start.elapsed().as_secs_f64();
                Ok(BenchRow {
                    threads: n,
                    frames,
                    seconds,
                    frames_per_s: frames as f64 / seconds.max(1e-9),
                })
            })
        })
        .collect()
}
