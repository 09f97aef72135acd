//! Rooms stage, Hydra's method on the 2D free space: threshold the clearance field at each
//! value of a sweep (0.5–1.2 m), count the connected components big enough to be a room, take
//! the lowest threshold of the longest plateau of that curve, seed one room per component and
//! grow the rooms geodesically over the remaining free cells. One addition: a room too narrow
//! to survive up to the plateau (furniture leaves small rooms little clearance) is seeded from
//! the highest lower threshold at which it is a component of its own. Rooms keep their ids across
//! updates by cell overlap with the previous segmentation.

use std::collections::{BTreeSet, HashMap};

use glam::Vec2;
use grapheqa_core::{CellState, FreeSpaceGrid, StableIds};

use crate::SceneGraphConfig;
use crate::grid::{NONE, labelled, spread_labels};

/// One room.
#[derive(Debug, Clone, PartialEq)]
pub struct Room {
    /// The number in `room_<id>`.
    pub id: u32,
    /// Its free cells.
    pub cells: Vec<usize>,
    /// Mean of its cell centres, floor metres.
    pub centroid_m: Vec2,
    /// Outline of its floor (its free cells and the walls and furniture nearest them),
    /// counter-clockwise, floor metres; follows the cells, so an L-shaped room is an L.
    pub polygon_m: Vec<Vec2>,
    /// Rooms whose free cells touch this one's (through a doorway).
    pub neighbour_ids: Vec<u32>,
}

/// The rooms of one free-space grid.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Rooms {
    pub rooms: Vec<Room>,
    /// The room id of every cell: free cells by geodesic growth, the rest by spreading on
    /// from them (objects stand on occupied cells). [`NONE`] if none.
    pub room_of_cell: Vec<u32>,
    /// The threshold the seeds came from, metres (`None`: no thresholded component was big
    /// enough, so each free-space component seeded a room, a fallback for tiny maps).
    pub threshold_m: Option<f32>,
    /// The sweep: (threshold m, components big enough to be rooms).
    pub component_counts: Vec<(f32, usize)>,
}

/// Remembers which world cells belonged to which room, for stable ids.
#[derive(Debug, Clone)]
pub(crate) struct RoomTracker {
    previous: HashMap<(i32, i32), u32>,
    ids: StableIds,
}

impl Default for RoomTracker {
    fn default() -> Self {
        Self {
            previous: HashMap::new(),
            ids: StableIds::starting_at(0),
        }
    }
}

impl RoomTracker {
    /// Segments `grid` into rooms.
    pub(crate) fn update(
        &mut self,
        grid: &FreeSpaceGrid,
        clearance_m: &[f32],
        config: &SceneGraphConfig,
    ) -> Rooms {
        let cell_area_m2 = grid.cell_size_m * grid.cell_size_m;
        let min_cells = (config.room_min_seed_area_m2 / cell_area_m2).ceil() as usize;
        let mut sweep = Vec::new();
        for threshold_m in config.room_thresholds_m() {
            let components = components(grid, |c| grid.is_free(c) && clearance_m[c] >= threshold_m);
            let count = components
                .iter()
                .filter(|c| c.len() >= min_cells.max(1))
                .count();
            sweep.push((threshold_m, count, components));
        }
        let counts: Vec<(f32, usize)> = sweep.iter().map(|(t, n, _)| (*t, *n)).collect();
        let chosen = longest_plateau_start(&counts);
        let big_enough = |c: &Vec<usize>| c.len() >= min_cells.max(1);
        let (threshold_m, seeds) = match chosen {
            Some(i) => {
                let mut seeds: Vec<Vec<usize>> = sweep[i]
                    .2
                    .iter()
                    .filter(|c| big_enough(c))
                    .cloned()
                    .collect();
                // Small rooms vanish before the plateau; a component at a lower threshold that
                // holds no seed is such a room.
                let mut seeded = vec![false; grid.cells.len()];
                for &c in seeds.iter().flatten() {
                    seeded[c] = true;
                }
                for (_, _, components) in sweep[..i].iter().rev() {
                    for component in components.iter().filter(|c| big_enough(c)) {
                        if !component.iter().any(|&c| seeded[c]) {
                            for &c in component {
                                seeded[c] = true;
                            }
                            seeds.push(component.clone());
                        }
                    }
                }
                (Some(sweep[i].0), seeds)
            }
            None => (None, components(grid, |c| grid.is_free(c))),
        };

        let mut labels = vec![NONE; grid.cells.len()];
        for (i, seed) in seeds.iter().enumerate() {
            for &c in seed {
                labels[c] = i as u32;
            }
        }
        let seed_cells = labelled(&labels);
        spread_labels(grid, &mut labels, seed_cells, |c| grid.is_free(c));
        let mut cells_of: Vec<Vec<usize>> = vec![Vec::new(); seeds.len()];
        for (cell, &label) in labels.iter().enumerate() {
            if label != NONE {
                cells_of[label as usize].push(cell);
            }
        }

        let ids = self.assign_ids(grid, &cells_of);
        for label in labels.iter_mut().filter(|l| **l != NONE) {
            *label = ids[*label as usize];
        }
        let mut neighbours: HashMap<u32, BTreeSet<u32>> = HashMap::new();
        for cell in (0..labels.len()).filter(|&c| labels[c] != NONE) {
            for n in grid.neighbours4(cell) {
                let (a, b) = (labels[cell], labels[n]);
                if b != NONE && a != b {
                    neighbours.entry(a).or_default().insert(b);
                }
            }
        }
        // A room's floor: its free cells plus the known cells (walls, furniture) they reach
        // first; walls between two rooms split down the middle.
        let mut floor = labels.clone();
        let seeds = labelled(&floor);
        spread_labels(grid, &mut floor, seeds, |c| {
            grid.cells[c] != CellState::Unexplored
        });
        let mut rooms: Vec<Room> = cells_of
            .into_iter()
            .zip(&ids)
            .filter(|(cells, _)| !cells.is_empty())
            .map(|(cells, &id)| {
                let centroid_m =
                    cells.iter().map(|&c| grid.center_of(c)).sum::<Vec2>() / cells.len() as f32;
                Room {
                    id,
                    polygon_m: outline_of_cells(grid, |c| floor[c] == id),
                    centroid_m,
                    neighbour_ids: neighbours
                        .remove(&id)
                        .map(|s| s.into_iter().collect())
                        .unwrap_or_default(),
                    cells,
                }
            })
            .collect();
        rooms.sort_by_key(|r| r.id);
        let seeds = labelled(&labels);
        spread_labels(grid, &mut labels, seeds, |_| true);
        Rooms {
            rooms,
            room_of_cell: labels,
            threshold_m,
            component_counts: counts,
        }
    }

    /// Each new room takes the id of the previous room it overlaps most (largest overlaps
    /// first, each id once); the rest get new ids.
    fn assign_ids(&mut self, grid: &FreeSpaceGrid, cells_of: &[Vec<usize>]) -> Vec<u32> {
        let mut overlaps: Vec<(usize, usize, u32)> = Vec::new();
        for (room, cells) in cells_of.iter().enumerate() {
            let mut counts: HashMap<u32, usize> = HashMap::new();
            for &c in cells {
                if let Some(&id) = self.previous.get(&grid.world_key(c)) {
                    *counts.entry(id).or_default() += 1;
                }
            }
            overlaps.extend(counts.into_iter().map(|(id, n)| (n, room, id)));
        }
        overlaps.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
        let candidates = overlaps.into_iter().map(|(_, room, id)| (room, id));
        let ids = self.ids.assign(cells_of.len(), candidates).ids;
        self.previous = cells_of
            .iter()
            .zip(&ids)
            .flat_map(|(cells, &id)| cells.iter().map(move |&c| (grid.world_key(c), id)))
            .collect();
        ids
    }
}

/// The index of the first threshold of the longest run of equal, non-zero component counts.
fn longest_plateau_start(counts: &[(f32, usize)]) -> Option<usize> {
    let mut best: Option<(usize, usize)> = None;
    let mut start = 0;
    for i in 0..=counts.len() {
        if i == counts.len() || counts[i].1 != counts[start].1 {
            let length = i - start;
            if counts.get(start).is_some_and(|c| c.1 > 0) && best.is_none_or(|(_, l)| length > l) {
                best = Some((start, length));
            }
            start = i;
        }
    }
    best.map(|(start, _)| start)
}

/// 8-connected components of the cells `inside` admits.
fn components(grid: &FreeSpaceGrid, inside: impl Fn(usize) -> bool) -> Vec<Vec<usize>> {
    let mut seen = vec![false; grid.cells.len()];
    let mut out = Vec::new();
    for start in 0..grid.cells.len() {
        if seen[start] || !inside(start) {
            continue;
        }
        seen[start] = true;
        let mut component = vec![start];
        let mut next = 0;
        while next < component.len() {
            let cell = component[next];
            next += 1;
            for n in grid.neighbours8(cell) {
                if !seen[n] && inside(n) {
                    seen[n] = true;
                    component.push(n);
                }
            }
        }
        out.push(component);
    }
    out
}

/// The outer boundary of the cells where `inside` holds, counter-clockwise, floor metres:
/// cell edges with the inside on their left chained into loops, the loop enclosing the largest
/// area kept (holes and stray pieces dropped), straight runs merged and the staircases of
/// diagonal boundaries simplified to within one cell, the grid's resolution (Douglas–Peucker).
fn outline_of_cells(grid: &FreeSpaceGrid, inside: impl Fn(usize) -> bool) -> Vec<Vec2> {
    let (w, h) = (grid.width as i32, grid.height as i32);
    let is_in = |x: i32, y: i32| x >= 0 && y >= 0 && x < w && y < h && inside((y * w + x) as usize);
    // Directed boundary edges between cell corners, keyed by their start corner.
    let mut edges: HashMap<(i32, i32), Vec<(i32, i32)>> = HashMap::new();
    for y in 0..h {
        for x in 0..w {
            if !is_in(x, y) {
                continue;
            }
            let sides = [
                (!is_in(x, y - 1), (x, y), (x + 1, y)),
                (!is_in(x + 1, y), (x + 1, y), (x + 1, y + 1)),
                (!is_in(x, y + 1), (x + 1, y + 1), (x, y + 1)),
                (!is_in(x - 1, y), (x, y + 1), (x, y)),
            ];
            for (open, a, b) in sides {
                if open {
                    edges.entry(a).or_default().push(b);
                }
            }
        }
    }
    let mut starts: Vec<(i32, i32)> = edges.keys().copied().collect();
    starts.sort_unstable();
    let mut best: (i64, Vec<(i32, i32)>) = (0, Vec::new());
    for start in starts {
        while let Some(first) = edges.get_mut(&start).and_then(Vec::pop) {
            let mut ring = vec![start];
            let (mut from, mut at) = (start, first);
            while at != start {
                ring.push(at);
                let Some(out) = edges.get_mut(&at).filter(|o| !o.is_empty()) else {
                    break;
                };
                // Where two pieces touch at a corner, turn left: each piece closes on its own.
                let heading = (at.0 - from.0, at.1 - from.1);
                let turn = |to: &(i32, i32)| {
                    let d = (to.0 - at.0, to.1 - at.1);
                    heading.0 * d.1 - heading.1 * d.0
                };
                let pick = (0..out.len()).max_by_key(|&i| turn(&out[i])).unwrap_or(0);
                let next = out.swap_remove(pick);
                (from, at) = (at, next);
            }
            let area2: i64 = (0..ring.len())
                .map(|i| {
                    let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                    i64::from(a.0) * i64::from(b.1) - i64::from(b.0) * i64::from(a.1)
                })
                .sum();
            if area2 > best.0 {
                best = (area2, ring);
            }
        }
    }
    let corners: Vec<Vec2> = best
        .1
        .iter()
        .map(|&(x, y)| grid.origin_m + Vec2::new(x as f32, y as f32) * grid.cell_size_m)
        .collect();
    simplify_ring(&corners, grid.cell_size_m)
}

/// Douglas–Peucker on a closed ring: split at the vertex farthest from the first, simplify both
/// chains to within `tolerance_m`.
fn simplify_ring(ring: &[Vec2], tolerance_m: f32) -> Vec<Vec2> {
    if ring.len() <= 4 {
        return ring.to_vec();
    }
    let far = (1..ring.len())
        .max_by(|&a, &b| {
            ring[a]
                .distance_squared(ring[0])
                .total_cmp(&ring[b].distance_squared(ring[0]))
        })
        .unwrap_or(ring.len() / 2);
    let mut keep = vec![false; ring.len()];
    keep[0] = true;
    keep[far] = true;
    let closed: Vec<Vec2> = ring.iter().copied().chain([ring[0]]).collect();
    let mut stack = vec![(0, far), (far, ring.len())];
    while let Some((a, b)) = stack.pop() {
        let (p, q) = (closed[a], closed[b]);
        let distance = |v: Vec2| {
            let d = q - p;
            if d.length_squared() == 0.0 {
                v.distance(p)
            } else {
                (v - p).perp_dot(d).abs() / d.length()
            }
        };
        let worst = (a + 1..b).max_by(|&i, &j| distance(closed[i]).total_cmp(&distance(closed[j])));
        if let Some(i) = worst
            && distance(closed[i]) > tolerance_m
        {
            keep[i] = true;
            stack.push((a, i));
            stack.push((i, b));
        }
    }
    ring.iter()
        .zip(keep)
        .filter_map(|(&p, k)| k.then_some(p))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::places::clearance_m;
    use crate::synthetic::floor_plan;
    use grapheqa_core::CellState;

    fn two_rooms() -> FreeSpaceGrid {
        floor_plan(
            0.1,
            Vec2::new(7.4, 7.4),
            &[
                (Vec2::new(0.2, 0.2), Vec2::new(4.0, 4.0)),
                (Vec2::new(4.2, 0.2), Vec2::new(7.0, 7.0)),
                (Vec2::new(4.0, 1.5), Vec2::new(4.2, 2.5)),
            ],
        )
    }

    fn iou(grid: &FreeSpaceGrid, cells: &[usize], lo: Vec2, hi: Vec2) -> f32 {
        let inside = |c: usize| {
            let p = grid.center_of(c);
            p.cmpge(lo).all() && p.cmple(hi).all()
        };
        let truth: Vec<usize> = (0..grid.cells.len())
            .filter(|&c| grid.is_free(c) && inside(c))
            .collect();
        let inter = cells.iter().filter(|&&c| inside(c)).count();
        inter as f32 / (cells.len() + truth.len() - inter) as f32
    }

    #[test]
    fn an_l_shaped_pair_of_rooms_with_a_doorway_is_two_rooms() {
        let grid = two_rooms();
        let rooms =
            RoomTracker::default().update(&grid, &clearance_m(&grid), &SceneGraphConfig::default());
        assert_eq!(rooms.rooms.len(), 2, "{:?}", rooms.component_counts);
        let threshold = rooms.threshold_m.unwrap_or_default();
        assert!(
            threshold > 0.5,
            "the doorway joins the rooms at 0.5 m: {threshold}"
        );
        let (a, b) = (&rooms.rooms[0], &rooms.rooms[1]);
        let (a, b) = if a.centroid_m.x < b.centroid_m.x {
            (a, b)
        } else {
            (b, a)
        };
        assert!(iou(&grid, &a.cells, Vec2::new(0.2, 0.2), Vec2::new(4.0, 4.0)) > 0.9);
        assert!(iou(&grid, &b.cells, Vec2::new(4.2, 0.2), Vec2::new(7.0, 7.0)) > 0.9);
        assert_eq!(a.neighbour_ids, vec![b.id]);
        assert_eq!(b.neighbour_ids, vec![a.id]);
        // Every free cell is in a room; outlines are counter-clockwise.
        for c in (0..grid.cells.len()).filter(|&c| grid.is_free(c)) {
            assert_ne!(rooms.room_of_cell[c], NONE);
        }
        for room in &rooms.rooms {
            let p = &room.polygon_m;
            let area2: f32 = (0..p.len())
                .map(|i| p[i].perp_dot(p[(i + 1) % p.len()]))
                .sum();
            assert!(area2 > 0.0);
        }
    }

    /// Twice the signed area of a ring (positive: counter-clockwise).
    fn area2(p: &[Vec2]) -> f32 {
        (0..p.len())
            .map(|i| p[i].perp_dot(p[(i + 1) % p.len()]))
            .sum()
    }

    #[test]
    fn an_l_shaped_room_has_an_l_shaped_outline() {
        // 0.25 m cells: a 2 m square missing its top-right 1 m quadrant, and a stray cell
        // touching it at a corner only, which is not part of the outline.
        let n = 9;
        let mut cells = vec![CellState::Unexplored; n * n];
        for y in 0..8 {
            for x in 0..8 {
                if x < 4 || y < 4 {
                    cells[y * n + x] = CellState::Free;
                }
            }
        }
        cells[8 * n + 8] = CellState::Free;
        let grid = FreeSpaceGrid::new(0.25, Vec2::new(10.0, 20.0), n, n, cells, vec![true; n * n])
            .unwrap();
        let outline = outline_of_cells(&grid, |c| grid.is_free(c));
        let v = |x: f32, y: f32| Vec2::new(10.0 + x, 20.0 + y);
        let l = [
            v(0., 0.),
            v(2., 0.),
            v(2., 1.),
            v(1., 1.),
            v(1., 2.),
            v(0., 2.),
        ];
        let start = l
            .iter()
            .position(|p| *p == outline[0])
            .expect("starts on a corner");
        let expected: Vec<Vec2> = l.iter().cycle().skip(start).take(6).copied().collect();
        assert_eq!(outline, expected);
        assert!((area2(&outline) / 2.0 - 3.0).abs() < 1e-4);
    }

    #[test]
    fn a_diagonal_boundary_is_simplified_to_a_few_vertices() {
        // A right triangle of cells under the diagonal y = x of a 20 x 20 grid.
        let n = 20;
        let cells = (0..n * n)
            .map(|c| {
                if c % n <= c / n {
                    CellState::Free
                } else {
                    CellState::Unexplored
                }
            })
            .collect();
        let grid = FreeSpaceGrid::new(0.1, Vec2::ZERO, n, n, cells, vec![true; n * n]).unwrap();
        let outline = outline_of_cells(&grid, |c| grid.is_free(c));
        assert!(outline.len() <= 5, "{outline:?}");
        let area = area2(&outline) / 2.0;
        assert!((area - 2.1).abs() < 0.15, "area {area}");
    }

    #[test]
    fn the_plateau_is_the_longest_run_of_equal_non_zero_counts() {
        let counts = |v: &[usize]| -> Vec<(f32, usize)> {
            v.iter()
                .enumerate()
                .map(|(i, &n)| (0.5 + 0.1 * i as f32, n))
                .collect()
        };
        assert_eq!(
            longest_plateau_start(&counts(&[1, 2, 2, 2, 3, 3, 1, 0])),
            Some(1)
        );
        assert_eq!(longest_plateau_start(&counts(&[0, 0, 0, 1])), Some(3));
        assert_eq!(longest_plateau_start(&counts(&[0, 0])), None);
    }

    #[test]
    fn room_ids_are_stable_while_the_map_grows() {
        let full = two_rooms();
        // First only the left room is explored.
        let mut partial = full.clone();
        for c in 0..partial.cells.len() {
            if partial.center_of(c).x > 4.1 {
                partial.cells[c] = CellState::Unexplored;
                partial.navigable[c] = false;
            }
        }
        let config = SceneGraphConfig::default();
        let mut tracker = RoomTracker::default();
        let first = tracker.update(&partial, &clearance_m(&partial), &config);
        assert_eq!(first.rooms.len(), 1);
        let left_id = first.rooms[0].id;
        let second = tracker.update(&full, &clearance_m(&full), &config);
        assert_eq!(second.rooms.len(), 2);
        let left = second.rooms.iter().find(|r| r.centroid_m.x < 4.0);
        assert_eq!(left.map(|r| r.id), Some(left_id));
        let again = tracker.update(&full, &clearance_m(&full), &config);
        assert_eq!(again.rooms, second.rooms);
    }
}
