//! Scene-graph update cost on a 10-room synthetic house (5 x 2 rooms of 4 x 4 m, 0.1 m cells,
//! 30 objects, 640 x 480 frames): the objects stage per frame, the layout stages (places and
//! rooms), snapshot assembly with enrichment, and all three together — the per-frame worst
//! case, budget 50 ms on 2 cores. `cargo bench -p grapheqa-scene-graph --bench update`.

// A bench is a test: a broken fixture should stop it loudly.
#![allow(clippy::expect_used)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use grapheqa_scene_graph::SceneGraphConfig;
use grapheqa_scene_graph::synthetic::{GridHouse, intrinsics};

fn update(c: &mut Criterion) {
    let house = GridHouse::new(5, 2, 4.0, 0.1);
    let k = intrinsics(640, 480);
    let mut builder = house
        .build(SceneGraphConfig::default(), intrinsics(160, 120))
        .expect("the default config is valid");
    let frame = house.render_view(0, k);
    // Two versions of the grid and of the frontiers, alternated so that every iteration hands
    // over a change (equal inputs are no-ops that keep the cached snapshot).
    let grids = {
        let mut other = house.grid.clone();
        other.cells[0] = grapheqa_core::CellState::Unexplored;
        [house.grid.clone(), other]
    };
    let frontier_lists = {
        let mut other = house.frontiers();
        other[0].unexplored_area_m2 += 1.0;
        [house.frontiers(), other]
    };
    let mut turn = 0usize;
    let graph = builder.snapshot();
    assert_eq!(
        graph.rooms.len(),
        10,
        "the bench house segments into its 10 rooms"
    );

    let mut group = c.benchmark_group("scene_graph_10_rooms");
    group.sample_size(20);
    group.bench_function("objects_stage_640x480_frame", |b| {
        b.iter(|| builder.integrate_frame(black_box(&frame.view())));
    });
    group.bench_function("layout_places_and_rooms", |b| {
        b.iter(|| {
            turn += 1;
            builder.set_free_space(grids[turn % 2].clone());
            builder.update_layout();
        });
    });
    group.bench_function("snapshot_with_enrichment", |b| {
        b.iter(|| {
            turn += 1;
            builder.set_frontiers(&frontier_lists[turn % 2]);
            black_box(builder.snapshot())
        });
    });
    group.bench_function("full_update", |b| {
        b.iter(|| {
            builder
                .integrate_frame(&frame.view())
                .expect("the frame is valid");
            turn += 1;
            builder.set_free_space(grids[turn % 2].clone());
            builder.update_layout();
            builder.set_frontiers(&frontier_lists[turn % 2]);
            black_box(builder.snapshot())
        });
    });
    group.finish();
}

criterion_group!(benches, update);
criterion_main!(benches);
