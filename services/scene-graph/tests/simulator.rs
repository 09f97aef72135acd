//! The scene graph on simulator houses against their ground truth: objects from rendered
//! frames along each house's coverage route (with and without the simulator's instance-id
//! reshuffling and label noise), rooms from the house's true free space. Prints the figures in
//! a fixed form: `cargo test -p grapheqa-scene-graph --test simulator -- --nocapture`.

#![allow(
    clippy::expect_used,
    clippy::print_stdout,
    reason = "a test reporting its figures"
)]

use std::collections::HashMap;

use glam::Vec2;
use grapheqa_core::{BasePose, CellState, FreeSpaceGrid};
use grapheqa_scene_graph::accuracy::{TruthObject, TruthRoom, score_objects, score_rooms};
use grapheqa_scene_graph::{FrameView, SceneGraphBuilder, SceneGraphConfig};
use grapheqa_sim::{CameraConfig, House, Renderer, SensorNoiseConfig};

const CELL_M: f32 = 0.1;

/// The house's free space as the mapping service would see it fully explored: free where the
/// floor is clear of walls and furniture, navigable where the robot's base fits.
fn true_free_space(house: &House) -> FreeSpaceGrid {
    let (lo, hi) = house.bounds_xy();
    let origin = lo - Vec2::splat(0.5);
    let size = hi - lo + 1.0;
    let (w, h) = (
        (size.x / CELL_M).ceil() as usize,
        (size.y / CELL_M).ceil() as usize,
    );
    let mut cells = Vec::with_capacity(w * h);
    let mut navigable = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            let p = origin + (Vec2::new(x as f32, y as f32) + 0.5) * CELL_M;
            let cell = if !house.is_inside(p) {
                CellState::Unexplored
            } else if house.clearance_m(p) > CELL_M / 2.0 {
                CellState::Free
            } else {
                CellState::Occupied
            };
            cells.push(cell);
            navigable.push(cell == CellState::Free && house.is_free(p.x, p.y));
        }
    }
    FreeSpaceGrid::new(CELL_M, origin, w, h, cells, navigable).expect("sizes agree")
}

struct Figures {
    precision: f64,
    recall: f64,
    rooms_found: usize,
    rooms_true: usize,
    rooms_matched: f64,
}

fn run(seed: u64, width: u32, noise: &SensorNoiseConfig) -> Figures {
    let house = House::generate(seed);
    let camera = CameraConfig {
        resolution: [width, width * 3 / 4],
        ..CameraConfig::default()
    };
    let renderer = Renderer::new(&house, camera).expect("renderer");
    // Every pixel of a 320 x 240 image is what every second pixel (the default stride) is at
    // the paper's 640 x 480.
    let config = SceneGraphConfig {
        object_pixel_stride: 1,
        ..SceneGraphConfig::default()
    };
    let mut builder =
        SceneGraphBuilder::new(config, 0.0, grapheqa_scene_graph::DEPTH_RANGE_M).expect("config");
    builder.set_free_space(true_free_space(&house));
    for (index, pose) in house.coverage_route().into_iter().enumerate() {
        let mut frame = renderer.render(pose);
        noise.apply(&mut frame, index as u64);
        let labels: HashMap<u32, String> = frame.labels.clone().into_iter().collect();
        let view = FrameView {
            world_from_camera: frame.world_from_camera,
            intrinsics: frame.intrinsics,
            depth_m: &frame.depth_m,
            instance_ids: &frame.instance_ids,
            instance_labels: &labels,
            rgb: Some(&frame.rgb),
        };
        builder
            .integrate_frame(&view)
            .expect("simulator frames are valid");
        builder.set_agent(BasePose {
            position_m: pose.position(),
            yaw_rad: pose.yaw_rad,
        });
    }
    let graph = builder.snapshot();
    let truth: Vec<TruthObject> = house
        .objects
        .iter()
        .map(|o| {
            let b = o.bounds();
            TruthObject {
                label: o.category.label().to_string(),
                center_m: b.centre(),
                size_m: b.size(),
            }
        })
        .collect();
    let objects = score_objects(&graph, &truth, 0.2, 0.5);
    let rooms_true: Vec<TruthRoom> = house
        .rooms
        .iter()
        .map(|r| TruthRoom {
            min_m: r.min,
            max_m: r.max,
        })
        .collect();
    let (grid, room_of_cell) = builder.room_cells().expect("the layout ran");
    let rooms = score_rooms(grid, room_of_cell, &rooms_true);
    Figures {
        precision: objects.precision,
        recall: objects.recall,
        rooms_found: rooms.predicted,
        rooms_true: rooms.truth,
        rooms_matched: rooms.matched_fraction(0.5),
    }
}

fn report(name: &str, seeds: &[u64], width: u32, noise: &SensorNoiseConfig) -> Figures {
    let runs: Vec<Figures> = seeds.iter().map(|&s| run(s, width, noise)).collect();
    for (seed, f) in seeds.iter().zip(&runs) {
        println!(
            "{name} seed {seed}: object precision {:.2} recall {:.2}; rooms {} of {}, matched iou>=0.5 {:.2}",
            f.precision, f.recall, f.rooms_found, f.rooms_true, f.rooms_matched
        );
    }
    let n = runs.len() as f64;
    let mean = |f: fn(&Figures) -> f64| runs.iter().map(f).sum::<f64>() / n;
    let figures = Figures {
        precision: mean(|f| f.precision),
        recall: mean(|f| f.recall),
        rooms_found: runs.iter().map(|f| f.rooms_found).sum(),
        rooms_true: runs.iter().map(|f| f.rooms_true).sum(),
        rooms_matched: mean(|f| f.rooms_matched),
    };
    println!(
        "{name}: object precision {:.2}\n{name}: object recall {:.2}\n{name}: rooms matched {:.2}",
        figures.precision, figures.recall, figures.rooms_matched
    );
    figures
}

/// `SEEDS=0,1,2` picks the houses (default 0) and `SIM_WIDTH=320` the image width (default
/// 160, which keeps the debug-build test quick; the goals are stated at 320).
#[test]
fn objects_and_rooms_match_the_simulator_ground_truth() {
    let seeds: Vec<u64> = std::env::var("SEEDS")
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or(vec![0]);
    let width: u32 = std::env::var("SIM_WIDTH")
        .ok()
        .and_then(|w| w.parse().ok())
        .unwrap_or(160);
    let clean = report("clean", &seeds, width, &SensorNoiseConfig::default());
    let noisy = report(
        "noisy",
        &seeds,
        width,
        &SensorNoiseConfig {
            reshuffle_ids: true,
            label_flip: 0.05,
            seed: 7,
            ..SensorNoiseConfig::default()
        },
    );
    // At 160 x 120 small objects (books, kettles) have too few pixels: recall is lower there.
    let recall_goal = if width >= 320 { 0.9 } else { 0.75 };
    assert!(clean.precision >= 0.9, "clean object precision");
    assert!(clean.recall >= recall_goal, "clean object recall");
    assert!(clean.rooms_matched >= 0.9, "clean rooms");
    // The goal is within 0.05 of clean, measured through the service by `grapheqa map
    // eval --noise` (figures in the crate README); at this test's small default images a looser
    // bound guards against regressions.
    assert!(noisy.precision >= clean.precision - 0.2, "noisy precision");
    assert!(noisy.recall >= clean.recall - 0.15, "noisy recall");
}
