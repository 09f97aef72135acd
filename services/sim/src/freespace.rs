//! Ground-truth free space: a 0.1 m grid of where the agent's base fits, shortest paths on it,
//! and the coverage route that looks into every room.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use glam::Vec2;

use crate::camera::BasePose;
use crate::house::{AGENT_RADIUS_M, House};

/// Grid resolution, metres.
pub(crate) const CELL_M: f32 = 0.1;
/// Spacing of poses along coverage-route paths, metres (the paper samples every 0.2 m; a
/// little more keeps the route short).
pub(crate) const ROUTE_STEP_M: f32 = 0.25;
/// In-place turns at each room's viewpoint on the coverage route.
pub(crate) const ROUTE_TURNS: usize = 6;

/// Where the agent's base fits, on a grid over the house.
#[derive(Debug, Clone)]
pub struct FreeSpace {
    origin: Vec2,
    nx: usize,
    ny: usize,
    free: Vec<bool>,
    /// Room id of each cell's centre, if any.
    room: Vec<Option<u32>>,
    rooms: usize,
}

impl FreeSpace {
    /// Rasterises `house` for a base of radius `radius_m`. A cell is free exactly when
    /// [`House::clearance_m`] at its centre exceeds the radius.
    pub fn new(house: &House, radius_m: f32) -> Self {
        let (lo, hi) = house.bounds_xy();
        let origin = lo;
        let nx = ((hi.x - lo.x) / CELL_M).ceil() as usize + 1;
        let ny = ((hi.y - lo.y) / CELL_M).ceil() as usize + 1;
        let mut free = vec![false; nx * ny];
        let mut room = vec![None; nx * ny];
        let centre = |i: usize, j: usize| origin + (Vec2::new(i as f32, j as f32) + 0.5) * CELL_M;
        for j in 0..ny {
            for i in 0..nx {
                let c = centre(i, j);
                room[j * nx + i] = house.room_at(c).map(|r| r.id);
                free[j * nx + i] = house.is_inside(c);
            }
        }
        for b in house.obstacles() {
            let (bmin, bmax) = (b.min.truncate(), b.max.truncate());
            let i0 = (((bmin.x - radius_m - origin.x) / CELL_M).floor().max(0.0)) as usize;
            let j0 = (((bmin.y - radius_m - origin.y) / CELL_M).floor().max(0.0)) as usize;
            let i1 = ((((bmax.x + radius_m - origin.x) / CELL_M).ceil()) as usize).min(nx - 1);
            let j1 = ((((bmax.y + radius_m - origin.y) / CELL_M).ceil()) as usize).min(ny - 1);
            for j in j0..=j1 {
                for i in i0..=i1 {
                    if b.distance_xy(centre(i, j)) <= radius_m {
                        free[j * nx + i] = false;
                    }
                }
            }
        }
        Self {
            origin,
            nx,
            ny,
            free,
            room,
            rooms: house.rooms.len(),
        }
    }

    fn cell(&self, p: Vec2) -> Option<usize> {
        let q = (p - self.origin) / CELL_M;
        if q.x < 0.0 || q.y < 0.0 {
            return None;
        }
        let (i, j) = (q.x as usize, q.y as usize);
        (i < self.nx && j < self.ny).then_some(j * self.nx + i)
    }

    fn centre(&self, cell: usize) -> Vec2 {
        let (i, j) = (cell % self.nx, cell / self.nx);
        self.origin + (Vec2::new(i as f32, j as f32) + 0.5) * CELL_M
    }

    /// Whether the cell containing `p` is free.
    pub fn is_free(&self, p: Vec2) -> bool {
        self.cell(p).is_some_and(|c| self.free[c])
    }

    fn neighbours(&self, cell: usize) -> impl Iterator<Item = (usize, u32)> + '_ {
        let (i, j) = ((cell % self.nx) as i64, (cell / self.nx) as i64);
        let free = move |a: i64, b: i64| {
            a >= 0
                && b >= 0
                && (a as usize) < self.nx
                && (b as usize) < self.ny
                && self.free[b as usize * self.nx + a as usize]
        };
        [
            (1, 0),
            (-1, 0),
            (0, 1),
            (0, -1),
            (1, 1),
            (1, -1),
            (-1, 1),
            (-1, -1),
        ]
        .into_iter()
        .filter(move |&(di, dj)| {
            free(i + di, j + dj) && (di == 0 || dj == 0 || (free(i + di, j) && free(i, j + dj)))
        })
        .map(move |(di, dj)| {
            let cost = if di == 0 || dj == 0 { 10 } else { 14 };
            (((j + dj) as usize) * self.nx + (i + di) as usize, cost)
        })
    }

    /// Dijkstra from `start` over free cells: cost to every cell (`u32::MAX` if unreachable)
    /// and each cell's predecessor.
    fn search(&self, start: usize) -> (Vec<u32>, Vec<usize>) {
        let mut cost = vec![u32::MAX; self.free.len()];
        let mut previous = vec![usize::MAX; self.free.len()];
        let mut heap = BinaryHeap::new();
        cost[start] = 0;
        heap.push(Reverse((0u32, start)));
        while let Some(Reverse((c, cell))) = heap.pop() {
            if c > cost[cell] {
                continue;
            }
            for (next, step) in self.neighbours(cell) {
                if c + step < cost[next] {
                    cost[next] = c + step;
                    previous[next] = cell;
                    heap.push(Reverse((c + step, next)));
                }
            }
        }
        (cost, previous)
    }

    /// The free cell of `room` nearest its centre among those reachable per `cost`.
    fn viewpoint_cell(&self, house: &House, room: u32, cost: &[u32]) -> Option<usize> {
        let centre = house.room(room)?.centre();
        (0..self.free.len())
            .filter(|&c| self.room[c] == Some(room) && cost[c] != u32::MAX)
            .min_by(|&a, &b| {
                let da = self.centre(a).distance_squared(centre);
                let db = self.centre(b).distance_squared(centre);
                da.total_cmp(&db).then(a.cmp(&b))
            })
    }

    /// The first free cell of the lowest-numbered room that has one.
    fn start_cell(&self) -> Option<usize> {
        (0..self.rooms as u32)
            .find_map(|r| (0..self.free.len()).find(|&c| self.free[c] && self.room[c] == Some(r)))
    }

    /// Whether one connected free region touches every room.
    pub fn all_rooms_reachable(&self) -> bool {
        let Some(start) = self.start_cell() else {
            return false;
        };
        let (cost, _) = self.search(start);
        let mut seen = vec![false; self.rooms];
        for (c, room) in cost.iter().zip(&self.room) {
            if *c != u32::MAX
                && let Some(r) = *room
            {
                seen[r as usize] = true;
            }
        }
        seen.iter().all(|&s| s)
    }

    /// The shortest free path from `from` to `to` as cell centres (both ends included as
    /// given), or `None` when either end is blocked or they are not connected.
    pub fn path(&self, from: Vec2, to: Vec2) -> Option<Vec<Vec2>> {
        let (a, b) = (self.cell(from)?, self.cell(to)?);
        if !self.free[a] || !self.free[b] {
            return None;
        }
        let (cost, previous) = self.search(a);
        if cost[b] == u32::MAX {
            return None;
        }
        let mut cells = vec![b];
        while let Some(&last) = cells.last()
            && last != a
        {
            cells.push(previous[last]);
        }
        cells.reverse();
        let mut points: Vec<Vec2> = cells.iter().map(|&c| self.centre(c)).collect();
        if let Some(first) = points.first_mut() {
            *first = from;
        }
        if let Some(last) = points.last_mut() {
            *last = to;
        }
        Some(points)
    }

    /// Per room, the reachable free point nearest its centre (`None` for a room cut off).
    pub fn viewpoints(&self, house: &House) -> Vec<Option<Vec2>> {
        let Some(start) = self.start_cell() else {
            return vec![None; self.rooms];
        };
        let (cost, _) = self.search(start);
        (0..self.rooms as u32)
            .map(|r| self.viewpoint_cell(house, r, &cost).map(|c| self.centre(c)))
            .collect()
    }
}

/// Poses every `step_m` along a polyline, each facing along its travel direction; the first
/// point is not repeated.
pub(crate) fn resample(points: &[Vec2], step_m: f32) -> Vec<BasePose> {
    let mut out = Vec::new();
    let mut carried = 0.0;
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        let length = a.distance(b);
        if length <= f32::EPSILON {
            continue;
        }
        let dir = (b - a) / length;
        let yaw = dir.y.atan2(dir.x);
        let mut s = step_m - carried;
        while s <= length {
            let p = a + dir * s;
            out.push(BasePose::new(p.x, p.y, yaw));
            s += step_m;
        }
        carried = length - (s - step_m);
    }
    if let (Some(&end), Some(last)) = (points.last(), out.last().copied())
        && last.position().distance(end) > 1e-3
    {
        out.push(BasePose::new(end.x, end.y, last.yaw_rad));
    }
    out
}

/// `turns` poses turning in place through a full circle, starting after `pose`'s yaw.
pub(crate) fn look_around(pose: BasePose, turns: usize) -> Vec<BasePose> {
    let step = std::f32::consts::TAU / turns.max(1) as f32;
    (1..=turns)
        .map(|k| BasePose::new(pose.x, pose.y, wrap_angle(pose.yaw_rad + step * k as f32)))
        .collect()
}

/// An angle in `(-pi, pi]`.
pub(crate) fn wrap_angle(a: f32) -> f32 {
    let t = std::f32::consts::TAU;
    let w = a - t * (a / t).round();
    if w <= -std::f32::consts::PI { w + t } else { w }
}

impl House {
    /// Collision-free poses that visit every reachable room (in door-graph depth-first order)
    /// and turn in place at each room's viewpoint, so every room is seen. Consecutive poses are
    /// at most [`ROUTE_STEP_M`] apart.
    pub fn coverage_route(&self) -> Vec<BasePose> {
        let space = FreeSpace::new(self, AGENT_RADIUS_M);
        let viewpoints = space.viewpoints(self);
        let mut order = Vec::new();
        let mut seen = vec![false; self.rooms.len()];
        let mut stack: Vec<u32> = (0..self.rooms.len() as u32)
            .filter(|&r| viewpoints[r as usize].is_some())
            .take(1)
            .collect();
        while let Some(r) = stack.pop() {
            if std::mem::replace(&mut seen[r as usize], true) {
                continue;
            }
            order.push(r);
            let mut next: Vec<u32> = self
                .openings
                .iter()
                .filter_map(|o| match o.rooms {
                    [a, b] if a == r => Some(b),
                    [a, b] if b == r => Some(a),
                    _ => None,
                })
                .filter(|&n| !seen[n as usize] && viewpoints[n as usize].is_some())
                .collect();
            next.sort_unstable_by(|a, b| b.cmp(a));
            stack.extend(next);
        }
        // Rooms joined only through a third room still get a visit.
        order.extend(
            (0..self.rooms.len() as u32)
                .filter(|&r| !seen[r as usize] && viewpoints[r as usize].is_some()),
        );
        let mut route: Vec<BasePose> = Vec::new();
        for r in order {
            let Some(goal) = viewpoints[r as usize] else {
                continue;
            };
            match route.last().copied() {
                None => route.push(BasePose::new(goal.x, goal.y, 0.0)),
                Some(at) => {
                    if let Some(points) = space.path(at.position(), goal) {
                        route.extend(resample(&points, ROUTE_STEP_M));
                    }
                }
            }
            if let Some(&at) = route.last() {
                route.extend(look_around(at, ROUTE_TURNS));
            }
        }
        route
    }
}
