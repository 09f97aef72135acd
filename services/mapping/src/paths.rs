//! Stage 4: paths on the navigable grid, as base poses every `pose_spacing_m` facing the target.
//!
//! A* (the `pathfinding` crate) over 8-connected navigable cells without corner cutting, then
//! string-pulled along lines of navigable cells and resampled. Every segment of the result
//! stays on navigable cells, so no path crosses an occupied cell or its clearance band.

use glam::{IVec2, Vec2};
use pathfinding::prelude::astar;

use crate::PathConfig;
use crate::frame::Pose2;
use crate::occupancy::{CellState, NEIGHBOURS_8, OccupancyGrid, line_cells};

/// Where a path must end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Goal {
    /// At this point (a frontier, a navigable point).
    Reach(Vec2),
    /// Within `view_distance_m` of `target_m` with a line of sight to it; occupied cells within
    /// `clear_radius_m` of the target are the target itself and do not block the view.
    View { target_m: Vec2, clear_radius_m: f32 },
}

/// A found path.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedPath {
    /// From the agent's position to the goal, each facing the target.
    pub poses: Vec<Pose2>,
    pub length_m: f32,
}

/// Result of planning.
#[derive(Debug, Clone, PartialEq)]
pub enum PathOutcome {
    Found(PlannedPath),
    /// The target is known but no navigable path reaches it.
    Unreachable,
}

/// Cost of a straight and a diagonal step, in tenths of a cell.
const STRAIGHT: u32 = 10;
const DIAGONAL: u32 = 14;

/// Plans from `start_m` to `goal` on `grid`'s navigable cells.
pub fn plan_path(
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
        Goal::View { target_m, .. } => (target_m, config.view_distance_m / cell_size_m),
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
pub fn has_line_of_sight(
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
            Pose2 {
                position_m,
                yaw_rad: heading,
            }
        })
        .collect();
    PlannedPath { poses, length_m }
}
