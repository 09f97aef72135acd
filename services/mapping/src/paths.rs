//! Stage 4: paths on the navigable grid, as base poses every `pose_spacing_m` facing the target.
//!
//! A* (the `pathfinding` crate) over 8-connected navigable cells without corner cutting, then
//! string-pulled along lines of navigable cells and resampled. Every segment of the result
//! stays on navigable cells, so no path crosses an occupied cell or its clearance band.

use glam::{IVec2, Vec2};
use pathfinding::prelude::astar;

use crate::PathConfig;
use crate::occupancy::{CellState, NEIGHBOURS_8, OccupancyGrid, line_cells};
use grapheqa_core::BasePose;

/// Where a path must end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Goal {
    /// At this point (a frontier, a navigable point).
    Reach(Vec2),
    /// Within `view_distance_m` of the target's footprint (a disc of `clear_radius_m` around
    /// `target_m`) with a line of sight to it; occupied cells in the footprint are the target
    /// itself and do not block the view.
    View { target_m: Vec2, clear_radius_m: f32 },
}

/// A found path.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedPath {
    /// From the agent's position to the goal, each facing the target.
    pub poses: Vec<BasePose>,
    pub length_m: f32,
}

/// Result of planning.
#[derive(Debug, Clone, PartialEq)]
pub enum PathOutcome {
    Found(PlannedPath),
    /// A point target that is not navigable (occupied, unknown): the path ends where it is in
    /// view, so the caller knows it did not get there.
    InView(PlannedPath),
    /// The target is known but no navigable path reaches it.
    Unreachable,
}

/// Cost of a straight and a diagonal step, in tenths of a cell.
const STRAIGHT: u32 = 10;
const DIAGONAL: u32 = 14;

/// Plans from `start_m` to `goal` on `grid`'s navigable cells.
pub(crate) fn plan_path(
    grid: &OccupancyGrid,
    start_m: Vec2,
    goal: &Goal,
    config: &PathConfig,
) -> PathOutcome {
    let Some(start) = grid.cell_at(start_m).filter(|c| grid.is_navigable(*c)) else {
        return PathOutcome::Unreachable;
    };
    let cell_size_m = grid.cell_size_m();
    let (target_m, reach_cells) = match *goal {
        Goal::Reach(point) => (point, 0.0),
        Goal::View {
            target_m,
            clear_radius_m,
        } => (
            target_m,
            (config.view_distance_m + clear_radius_m) / cell_size_m,
        ),
    };
    let target_cell = grid.grid_coordinates(target_m);
    if let Goal::Reach(_) = goal
        && !grid.is_navigable(target_cell)
    {
        return PathOutcome::Unreachable;
    }
    let target = target_cell.as_vec2();
    let success = |cell: &IVec2| match *goal {
        Goal::Reach(_) => *cell == target_cell,
        Goal::View { clear_radius_m, .. } => {
            cell.as_vec2().distance(target) <= reach_cells
                && has_line_of_sight(grid, *cell, target_cell, clear_radius_m / cell_size_m)
        }
    };
    let heuristic = |cell: &IVec2| {
        let remaining = (cell.as_vec2().distance(target) - reach_cells).max(0.0);
        (remaining * STRAIGHT as f32).floor() as u32
    };
    let successors = |cell: &IVec2| {
        let cell = *cell;
        NEIGHBOURS_8
            .iter()
            .filter(move |step| {
                let next = cell + **step;
                grid.is_navigable(next)
                    && grid.is_navigable(IVec2::new(next.x, cell.y))
                    && grid.is_navigable(IVec2::new(cell.x, next.y))
            })
            .map(move |step| {
                let cost = if step.x != 0 && step.y != 0 {
                    DIAGONAL
                } else {
                    STRAIGHT
                };
                (cell + *step, cost)
            })
            .collect::<Vec<_>>()
    };
    let Some((cells, _)) = astar(&start, successors, heuristic, success) else {
        return PathOutcome::Unreachable;
    };
    let corners = string_pull(grid, &cells);
    let mut points: Vec<Vec2> = corners.iter().map(|c| grid.cell_centre_m(*c)).collect();
    points[0] = start_m;
    if let Goal::Reach(point) = goal
        && let Some(last) = points.last_mut()
    {
        *last = *point;
    }
    PathOutcome::Found(resample(&points, target_m, config.pose_spacing_m))
}

/// Whether the segment between two cells crosses only cells that are not occupied, except
/// within `clear_radius_cells` of `to` (the target's own footprint).
pub(crate) fn has_line_of_sight(
    grid: &OccupancyGrid,
    from: IVec2,
    to: IVec2,
    clear_radius_cells: f32,
) -> bool {
    line_cells(from, to).all(|cell| {
        grid.state(cell) != CellState::Occupied
            || cell.as_vec2().distance(to.as_vec2()) <= clear_radius_cells.max(0.75)
    })
}

/// Keeps only the cells where the path must turn: from each corner, the farthest later cell
/// reachable along a straight line of navigable cells.
fn string_pull(grid: &OccupancyGrid, cells: &[IVec2]) -> Vec<IVec2> {
    let clear = |a: IVec2, b: IVec2| line_cells(a, b).all(|c| grid.is_navigable(c));
    let mut corners = vec![cells[0]];
    let mut from = 0;
    while from + 1 < cells.len() {
        let mut to = from + 1;
        for candidate in (from + 2..cells.len()).rev() {
            if clear(cells[from], cells[candidate]) {
                to = candidate;
                break;
            }
        }
        corners.push(cells[to]);
        from = to;
    }
    corners
}

/// Poses every `spacing_m` along the polyline (plus its end), each facing `target_m`; a pose
/// on the target keeps the heading of travel.
fn resample(points: &[Vec2], target_m: Vec2, spacing_m: f32) -> PlannedPath {
    let mut positions = vec![points[0]];
    let mut length_m = 0.0;
    let mut carried = 0.0;
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let segment = a.distance(b);
        let mut along = spacing_m - carried;
        while along < segment {
            positions.push(a + (b - a) * (along / segment));
            along += spacing_m;
        }
        carried = segment - (along - spacing_m);
        length_m += segment;
    }
    let end = points[points.len() - 1];
    if positions.last().is_none_or(|p| p.distance(end) > 1e-4) {
        positions.push(end);
    }
    let mut heading = 0.0;
    let poses = positions
        .windows(2)
        .map(|w| (w[0], Some(w[1])))
        .chain(std::iter::once((end, None)))
        .map(|(position_m, next)| {
            let to_target = target_m - position_m;
            if to_target.length() > 1e-3 {
                heading = to_target.y.atan2(to_target.x);
            } else if let Some(next) = next {
                heading = (next - position_m).y.atan2((next - position_m).x);
            }
            BasePose {
                position_m,
                yaw_rad: heading,
            }
        })
        .collect();
    PlannedPath { poses, length_m }
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::*;
    use crate::MappingConfig;
    use crate::session::{MapSession, PathTarget};
    use crate::test_scene::{spin, two_rooms};

    /// A map of the first room seen from beside the cabinet, agent at (4.0, 0.8).
    fn session_east_of_cabinet() -> MapSession {
        let scene = two_rooms();
        let mut session = MapSession::new("s", &MappingConfig::default()).unwrap();
        let next = spin(&mut session, &scene, 1.5, 2.0, 8, 0);
        spin(&mut session, &scene, 4.0, 0.8, 8, next);
        session
    }

    fn found(outcome: PathOutcome) -> PlannedPath {
        match outcome {
            PathOutcome::Found(path) => path,
            other => panic!("no path to the target: {other:?}"),
        }
    }

    /// Every pose on a navigable cell, segments through no occupied cell, spacing <= 0.2 m.
    fn assert_collision_free(session: &MapSession, path: &PlannedPath) {
        let grid = session.occupancy();
        for pose in &path.poses {
            let cell = grid.grid_coordinates(pose.position_m);
            assert!(
                grid.is_navigable(cell),
                "pose {:?} is not navigable",
                pose.position_m
            );
        }
        for pair in path.poses.windows(2) {
            let (a, b) = (pair[0].position_m, pair[1].position_m);
            assert!(
                a.distance(b) <= 0.2 + 1e-4,
                "poses {a} and {b} too far apart"
            );
            for s in 0..=20 {
                let p = a + (b - a) * (s as f32 / 20.0);
                assert_ne!(
                    grid.state(grid.grid_coordinates(p)),
                    CellState::Occupied,
                    "{p} is occupied"
                );
            }
        }
    }

    fn assert_faces(path: &PlannedPath, target: Vec2) {
        for pose in &path.poses {
            let to_target = target - pose.position_m;
            if to_target.length() < 0.05 {
                continue;
            }
            let facing = Vec2::from_angle(pose.yaw_rad);
            assert!(
                facing.dot(to_target.normalize()) > 0.999,
                "pose {pose:?} does not face {target}"
            );
        }
    }

    #[test]
    fn a_path_goes_around_the_cabinet_and_faces_the_target() {
        let mut session = session_east_of_cabinet();
        let config = MappingConfig::default();
        let target = Vec2::new(2.0, 0.8);
        let path = found(
            session
                .plan_path(&PathTarget::Point(target.extend(0.0)), &config)
                .unwrap(),
        );
        assert_collision_free(&session, &path);
        assert_faces(&path, target);
        let start = path.poses[0].position_m;
        assert!(start.distance(Vec2::new(4.0, 0.8)) < 1e-4);
        let end = path.poses.last().unwrap().position_m;
        assert!(end.distance(target) < 1e-4, "ends at {end}");
        // The straight line runs through the cabinet; the detour is longer, but not absurdly.
        assert!(
            path.length_m > 2.2 && path.length_m < 4.5,
            "length {}",
            path.length_m
        );
    }

    #[test]
    fn an_occupied_point_is_approached_to_a_viewing_distance_and_reported_as_such() {
        let mut session = session_east_of_cabinet();
        let config = MappingConfig::default();
        let cabinet = Vec3::new(2.9, 0.8, 0.45);
        let outcome = session
            .plan_path(&PathTarget::Point(cabinet), &config)
            .unwrap();
        let PathOutcome::InView(path) = outcome else {
            panic!("a point inside the cabinet is reported as {outcome:?}");
        };
        assert_collision_free(&session, &path);
        assert_faces(&path, cabinet.truncate());
        let end = path.poses.last().unwrap().position_m;
        let distance = end.distance(cabinet.truncate());
        let reach = config.paths.view_distance_m + config.paths.point_target_radius_m;
        assert!(distance <= reach + 0.1, "stops {distance} m away");
        let grid = session.occupancy();
        let (from, to) = (
            grid.grid_coordinates(end),
            grid.grid_coordinates(cabinet.truncate()),
        );
        let radius_cells = config.paths.point_target_radius_m / grid.cell_size_m();
        assert!(has_line_of_sight(grid, from, to, radius_cells));
        // Without the footprint allowance the cabinet's own faces would hide it.
        assert!(!has_line_of_sight(grid, from, to, 0.0));
    }

    #[test]
    fn a_frontier_is_reached_and_unknown_targets_are_refused() {
        let mut session = session_east_of_cabinet();
        let config = MappingConfig::default();
        let frontier = session.frontiers().frontiers()[0].clone();
        let path = found(
            session
                .plan_path(&PathTarget::Node(frontier.id.to_string()), &config)
                .unwrap(),
        );
        assert_collision_free(&session, &path);
        assert!(
            path.poses
                .last()
                .unwrap()
                .position_m
                .distance(frontier.position_m)
                < 1e-4
        );

        let outside = session
            .plan_path(&PathTarget::Point(Vec3::new(12.0, 2.0, 0.0)), &config)
            .unwrap();
        assert_eq!(outside, PathOutcome::Unreachable);
        for unknown in ["frontier_999", "object_1", "nonsense"] {
            let error = session
                .plan_path(&PathTarget::Node(unknown.into()), &config)
                .unwrap_err();
            assert_eq!(error, crate::MapError::NodeNotFound(unknown.into()));
        }
    }
}
