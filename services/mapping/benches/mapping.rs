//! Mapping speed on simulator frames of a 10-room house (640x480, HFOV 120 degrees, the
//! paper's camera): TSDF integration per frame, the occupancy + frontier update per frame, and
//! `GetSceneGraph` as the orchestrator calls it (once after integrating a frame).
//!
//! `cargo bench -p grapheqa-mapping --bench mapping`. The goals (2 cores) are <= 10 ms for
//! the first two. Frames come from the coverage route, every 4th pose, validated before timing.

#![allow(clippy::expect_used, reason = "benchmark setup fails loudly")]

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use grapheqa_mapping::{
    BlockBand, DepthView, Frame, FrontierLayer, MapSession, MappingConfig, OccupancyGrid, TsdfLayer,
};
use grapheqa_scene_graph::prompt_form;
use grapheqa_sim::{CameraConfig, House, HouseConfig, Renderer, route_frames};

/// Seed of the benchmark house.
const SEED: u64 = 3;

fn simulator_frames() -> Vec<Frame> {
    let house = House::generate_with(SEED, &HouseConfig::with_rooms(10));
    let renderer = Renderer::new(&house, CameraConfig::default()).expect("renderer");
    let poses = house.coverage_route().into_iter().step_by(4).take(120);
    route_frames(&renderer, poses, 0)
        .map(|proto| {
            Frame::from_proto(Some(&proto), &grapheqa_core::WorldExtent::default())
                .expect("simulator frames are valid")
        })
        .collect()
}

fn view(frame: &Frame) -> DepthView<'_> {
    DepthView {
        world_from_camera: frame.world_from_camera,
        intrinsics: frame.intrinsics,
        depth_m: &frame.depth_m,
        rgb: frame.rgb.as_deref(),
        labels: None,
    }
}

fn bench_mapping(c: &mut Criterion) {
    let config = MappingConfig::default();
    let frames = simulator_frames();
    let mut group = c.benchmark_group("mapping_10_room_house");
    group.sample_size(30);

    // TSDF integration into the growing map of the whole route (band search included).
    let mut tsdf = TsdfLayer::new(config.tsdf.voxel_size_m, config.tsdf.truncation_m);
    let mut next = 0;
    group.bench_function("tsdf_integrate_640x480", |b| {
        b.iter(|| {
            let frame = &frames[next % frames.len()];
            next += 1;
            let view = view(frame);
            let band = tsdf.block_band(&view, config.depth_range_m);
            tsdf.integrate_frame(&view, &band, &config.tsdf, config.depth_range_m)
        });
    });

    // Occupancy + frontiers over the complete map, for each frame's blocks and agent pose.
    let mut session = MapSession::new("bench", &config).expect("bench config is valid");
    for frame in &frames {
        session.integrate_frame(frame, &config).expect("integrates");
    }
    let bands: Vec<BlockBand> = frames
        .iter()
        .map(|frame| {
            session
                .tsdf()
                .block_band(&view(frame), config.depth_range_m)
        })
        .collect();
    let mut grid: OccupancyGrid = session.occupancy().clone();
    let mut frontiers = FrontierLayer::default();
    let mut next = 0;
    group.bench_function("occupancy_and_frontiers_update", |b| {
        b.iter(|| {
            let index = next % frames.len();
            next += 1;
            let agent_m = frames[index].agent_pose.position_m;
            let occupancy = grid.update_occupancy(
                session.tsdf(),
                &bands[index].blocks,
                agent_m,
                session.floor().z_m,
                &config.occupancy,
            );
            let changes = frontiers.update_frontiers(&grid, agent_m, &config.frontiers);
            (occupancy, changes)
        });
    });

    // GetSceneGraph's work (snapshot plus the prompt form) right after each frame of the route
    // is integrated into a map being built, as in an episode; the integration is not timed.
    let mut session = MapSession::new("bench", &config).expect("bench config is valid");
    let mut next = 0;
    group.bench_function("get_scene_graph_after_a_frame", |b| {
        b.iter_custom(|iterations| {
            let mut total = Duration::ZERO;
            for _ in 0..iterations {
                if next == frames.len() {
                    session = MapSession::new("bench", &config).expect("bench config is valid");
                    next = 0;
                }
                session
                    .integrate_frame(&frames[next], &config)
                    .expect("integrates");
                next += 1;
                let started = Instant::now();
                let graph = session.scene_graph().expect("scene graph");
                black_box(prompt_form::to_json(&graph));
                total += started.elapsed();
            }
            total
        });
    });
    group.finish();
}

criterion_group!(benches, bench_mapping);
criterion_main!(benches);
