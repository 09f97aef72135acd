//! The mapping pipeline against the simulator's ground truth: occupancy of a room versus the
//! floor plan, and frontiers at the doorways of unexplored rooms that vanish once those rooms
//! are seen.

#![allow(clippy::expect_used, reason = "tests fail loudly")]

use glam::{IVec2, Vec2};
use grapheqa_mapping::{CellState, Frame, MapSession, MappingConfig};
use grapheqa_sim::{BasePose, CameraConfig, House, Renderer, route_frames};

fn integrate(session: &mut MapSession, renderer: &Renderer, poses: &[BasePose], first_index: u64) {
    let config = MappingConfig::default();
    for proto in route_frames(renderer, poses.iter().copied(), first_index) {
        let frame = Frame::from_proto(Some(&proto), &grapheqa_core::WorldExtent::default())
            .expect("simulator frames are valid");
        session
            .integrate_frame(&frame, &config)
            .expect("integrates");
    }
}

/// The route's opening turn on the spot in its first room.
fn first_turn(route: &[BasePose]) -> usize {
    route
        .iter()
        .take_while(|p| p.position().distance(route[0].position()) < 1e-3)
        .count()
}

/// A smaller image than the paper's keeps the debug-build test quick; the geometry is the same.
fn small_camera() -> CameraConfig {
    CameraConfig {
        resolution: [320, 240],
        ..CameraConfig::default()
    }
}

#[test]
fn occupancy_of_a_simulator_room_agrees_with_the_floor_plan() {
    let house = House::generate(5);
    let renderer = Renderer::new(&house, small_camera()).expect("renderer");
    let route = house.coverage_route();
    let turn = first_turn(&route);
    assert!(
        turn >= 4,
        "the route starts with a turn on the spot ({turn} poses)"
    );
    let mut session = MapSession::new("room", &MappingConfig::default()).unwrap();
    integrate(&mut session, &renderer, &route[..turn], 0);

    let room = house
        .room_at(route[0].position())
        .expect("the route starts in a room");
    let grid = session.occupancy();
    let half_cell_m = grid.cell_size_m() / 2.0;
    let (mut observed, mut agree) = (0usize, 0usize);
    for y in 0..grid.height() as i32 {
        for x in 0..grid.width() as i32 {
            let cell = IVec2::new(x, y);
            let state = grid.state(cell);
            let centre = grid.cell_centre_m(cell);
            if state == CellState::Unexplored || !room.contains(centre) {
                continue;
            }
            let occupied = house
                .obstacles()
                .any(|b| b.distance_xy(centre) <= half_cell_m);
            observed += 1;
            agree += usize::from(occupied == (state == CellState::Occupied));
        }
    }
    let area_cells = (room.area_m2() / (grid.cell_size_m() * grid.cell_size_m())) as usize;
    assert!(
        observed * 2 > area_cells,
        "{observed} of ~{area_cells} room cells observed"
    );
    let agreement = agree as f64 / observed as f64;
    assert!(
        agreement >= 0.95,
        "agreement {agreement:.3} over {observed} cells"
    );
}

#[test]
fn frontiers_appear_at_doorways_of_unseen_rooms_and_vanish_once_they_are_seen() {
    let house = House::generate(5);
    let renderer = Renderer::new(&house, small_camera()).expect("renderer");
    let route = house.coverage_route();
    let turn = first_turn(&route);
    let mut session = MapSession::new("doorways", &MappingConfig::default()).unwrap();
    integrate(&mut session, &renderer, &route[..turn], 0);

    let first_room = house.room_at(route[0].position()).expect("a room").id;
    let doorways: Vec<Vec2> = house
        .openings
        .iter()
        .filter(|o| o.rooms.contains(&first_room))
        .map(|o| (o.min + o.max) / 2.0)
        .collect();
    assert!(!doorways.is_empty());
    let near_a_doorway =
        |p: Vec2, within_m: f32| doorways.iter().any(|d| d.distance(p) <= within_m);
    let frontiers = session.frontiers().frontiers().to_vec();
    // Each frontier beyond the first room lies in the unseen room behind a doorway.
    let beyond: Vec<_> = frontiers
        .iter()
        .filter(|f| {
            house
                .room_at(f.position_m)
                .is_none_or(|r| r.id != first_room)
        })
        .collect();
    assert!(
        !beyond.is_empty(),
        "no frontier past a doorway: {frontiers:?}"
    );
    assert!(
        frontiers.iter().any(|f| near_a_doorway(f.position_m, 3.0)),
        "no frontier within 3 m of a doorway {doorways:?}: {frontiers:?}"
    );

    // The whole route sees every room: the doorway frontiers are gone.
    let step = 2;
    let rest: Vec<BasePose> = route[turn..].iter().step_by(step).copied().collect();
    integrate(&mut session, &renderer, &rest, turn as u64);
    let left: Vec<_> = session
        .frontiers()
        .frontiers()
        .iter()
        .filter(|f| frontiers.iter().any(|old| old.id == f.id))
        .collect();
    assert!(left.is_empty(), "first-room frontiers still open: {left:?}");
    assert!(
        session.frontiers().frontiers().len() < frontiers.len(),
        "frontiers after the route: {:?}",
        session.frontiers().frontiers()
    );
}
