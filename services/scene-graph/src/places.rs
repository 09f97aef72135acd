//! Places stage: sparse regions over explored, navigable free space. The clearance field is a
//! Euclidean distance transform of the free cells; regions are picked greedily, widest first,
//! on its ridge (the free-space skeleton, a grid stand-in for Hydra's GVD), at least
//! `region_spacing_m` apart. Every navigable cell then goes to its geodesically nearest region,
//! and two regions are neighbours (a traversability edge) when their cells touch.

use std::collections::{BTreeSet, HashMap};

use glam::Vec2;
use grapheqa_core::{FreeSpaceGrid, StableIds};

use crate::SceneGraphConfig;
use crate::grid::{NONE, labelled, spread_labels};

/// One region (place) in free space.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Region {
    /// The number in `region_<id>`; kept while a region stays within half a spacing of where it was.
    pub id: u32,
    pub position_m: Vec2,
    pub clearance_m: f32,
    pub cell: usize,
}

/// The regions of one free-space grid.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Places {
    pub regions: Vec<Region>,
    /// Traversability edges as (smaller id, larger id), sorted.
    pub edges: Vec<(u32, u32)>,
    /// The region id of every cell: navigable cells by geodesic distance, the rest by spreading
    /// on from them (so an object standing on occupied cells finds its region). [`NONE`] if none.
    pub region_of_cell: Vec<u32>,
}

/// Remembers region positions so ids survive re-extraction.
#[derive(Debug, Clone)]
pub(crate) struct PlaceTracker {
    previous: Vec<(u32, Vec2)>,
    ids: StableIds,
}

impl Default for PlaceTracker {
    fn default() -> Self {
        Self {
            previous: Vec::new(),
            ids: StableIds::starting_at(0),
        }
    }
}

/// Distance from each cell to the nearest cell that is not free, metres (infinite if the grid
/// has no such cell). Felzenszwalb–Huttenlocher exact squared EDT, two 1D passes.
pub(crate) fn clearance_m(grid: &FreeSpaceGrid) -> Vec<f32> {
    let (w, h) = (grid.width, grid.height);
    let far = ((w * w + h * h) as f32) * 4.0 + 1.0;
    let mut squared: Vec<f32> = (0..w * h)
        .map(|c| if grid.is_free(c) { far } else { 0.0 })
        .collect();
    let mut line = Vec::new();
    let mut out = Vec::new();
    for x in 0..w {
        line.clear();
        line.extend((0..h).map(|y| squared[y * w + x]));
        edt_1d(&line, &mut out);
        for y in 0..h {
            squared[y * w + x] = out[y];
        }
    }
    for y in 0..h {
        line.clear();
        line.extend_from_slice(&squared[y * w..(y + 1) * w]);
        edt_1d(&line, &mut out);
        squared[y * w..(y + 1) * w].copy_from_slice(&out);
    }
    squared
        .into_iter()
        .map(|d| {
            if d >= far {
                f32::INFINITY
            } else {
                d.sqrt() * grid.cell_size_m
            }
        })
        .collect()
}

/// The lower envelope of parabolas: `out[q] = min_p (q - p)^2 + f[p]`.
fn edt_1d(f: &[f32], out: &mut Vec<f32>) {
    let n = f.len();
    out.clear();
    out.resize(n, 0.0);
    if n == 0 {
        return;
    }
    let mut v = vec![0usize; n];
    let mut z = vec![0f32; n + 1];
    let mut k = 0;
    z[0] = f32::NEG_INFINITY;
    z[1] = f32::INFINITY;
    for q in 1..n {
        loop {
            let p = v[k];
            let s = ((f[q] + (q * q) as f32) - (f[p] + (p * p) as f32)) / (2.0 * (q - p) as f32);
            if s <= z[k] && k > 0 {
                k -= 1;
                continue;
            }
            if s <= z[k] {
                // k == 0: the new parabola replaces the first.
                v[0] = q;
                z[1] = f32::INFINITY;
            } else {
                k += 1;
                v[k] = q;
                z[k] = s;
                z[k + 1] = f32::INFINITY;
            }
            break;
        }
    }
    let mut k = 0;
    for (q, slot) in out.iter_mut().enumerate() {
        while z[k + 1] < q as f32 {
            k += 1;
        }
        let p = v[k];
        let d = q as f32 - p as f32;
        *slot = d * d + f[p];
    }
}

impl PlaceTracker {
    /// Extracts the regions of `grid` and gives them stable ids.
    pub(crate) fn update(
        &mut self,
        grid: &FreeSpaceGrid,
        clearance_m: &[f32],
        config: &SceneGraphConfig,
    ) -> Places {
        let in_domain = |c: usize| grid.is_free(c) && grid.navigable[c];
        let spacing_m = config.region_spacing_m;
        let mut ridge: Vec<usize> = (0..grid.cells.len())
            .filter(|&c| {
                in_domain(c)
                    && clearance_m[c] >= config.region_min_clearance_m
                    && is_ridge(grid, clearance_m, c)
            })
            .collect();
        sort_widest_first(&mut ridge, clearance_m);

        let mut picked: Vec<usize> = Vec::new();
        let bucket_of = |p: Vec2| {
            (
                (p.x / spacing_m).floor() as i32,
                (p.y / spacing_m).floor() as i32,
            )
        };
        let mut buckets: HashMap<(i32, i32), Vec<Vec2>> = HashMap::new();
        for cell in ridge {
            let p = grid.center_of(cell);
            let (bx, by) = bucket_of(p);
            let crowded = (-1..=1).any(|dy| {
                (-1..=1).any(|dx| {
                    buckets
                        .get(&(bx + dx, by + dy))
                        .is_some_and(|ps| ps.iter().any(|q| q.distance(p) < spacing_m))
                })
            });
            if !crowded {
                buckets.entry((bx, by)).or_default().push(p);
                picked.push(cell);
            }
        }

        // Geodesic assignment; a navigable component the ridge missed gets its widest cell.
        let mut labels = vec![NONE; grid.cells.len()];
        for (i, &cell) in picked.iter().enumerate() {
            labels[cell] = i as u32;
        }
        spread_labels(grid, &mut labels, picked.clone(), in_domain);
        let mut rest: Vec<usize> = (0..grid.cells.len())
            .filter(|&c| in_domain(c) && labels[c] == NONE)
            .collect();
        sort_widest_first(&mut rest, clearance_m);
        for cell in rest {
            if labels[cell] == NONE {
                labels[cell] = picked.len() as u32;
                picked.push(cell);
                spread_labels(grid, &mut labels, [cell], in_domain);
            }
        }

        // Stable ids: a region near where one was keeps its id.
        let ids = self.assign_ids(grid, &picked, spacing_m * 0.5);
        let regions: Vec<Region> = picked
            .iter()
            .zip(&ids)
            .map(|(&cell, &id)| Region {
                id,
                position_m: grid.center_of(cell),
                clearance_m: clearance_m[cell],
                cell,
            })
            .collect();
        for label in labels.iter_mut().filter(|l| **l != NONE) {
            *label = ids[*label as usize];
        }

        let mut edges = BTreeSet::new();
        for cell in (0..grid.cells.len()).filter(|&c| labels[c] != NONE) {
            for n in grid.neighbours4(cell) {
                let (a, b) = (labels[cell], labels[n]);
                if b != NONE && a != b {
                    edges.insert((a.min(b), a.max(b)));
                }
            }
        }
        let seeds = labelled(&labels);
        spread_labels(grid, &mut labels, seeds, |_| true);
        Places {
            regions,
            edges: edges.into_iter().collect(),
            region_of_cell: labels,
        }
    }

    /// Each new region, in order, takes the id of the nearest untaken previous region within
    /// `reuse_within_m`; the rest get new ids.
    fn assign_ids(
        &mut self,
        grid: &FreeSpaceGrid,
        cells: &[usize],
        reuse_within_m: f32,
    ) -> Vec<u32> {
        let mut candidates = Vec::new();
        for (index, &cell) in cells.iter().enumerate() {
            let p = grid.center_of(cell);
            let mut near: Vec<(f32, u32)> = self
                .previous
                .iter()
                .filter(|(_, q)| q.distance(p) <= reuse_within_m)
                .map(|&(id, q)| (q.distance(p), id))
                .collect();
            near.sort_by(|a, b| a.0.total_cmp(&b.0));
            candidates.extend(near.into_iter().map(|(_, id)| (index, id)));
        }
        let ids = self.ids.assign(cells.len(), candidates).ids;
        self.previous = cells
            .iter()
            .zip(&ids)
            .map(|(&cell, &id)| (id, grid.center_of(cell)))
            .collect();
        ids
    }
}

/// Widest first; cell index breaks ties so the result is deterministic.
fn sort_widest_first(cells: &mut [usize], clearance_m: &[f32]) {
    cells.sort_by(|&a, &b| clearance_m[b].total_cmp(&clearance_m[a]).then(a.cmp(&b)));
}

/// A cell at least as far from obstacles as both neighbours along some line through it.
fn is_ridge(grid: &FreeSpaceGrid, clearance_m: &[f32], cell: usize) -> bool {
    let (x, y) = ((cell % grid.width) as isize, (cell / grid.width) as isize);
    let at = |dx: isize, dy: isize| -> f32 {
        let (nx, ny) = (x + dx, y + dy);
        if nx < 0 || ny < 0 || nx >= grid.width as isize || ny >= grid.height as isize {
            return 0.0;
        }
        clearance_m[ny as usize * grid.width + nx as usize]
    };
    let here = clearance_m[cell];
    [(1, 0), (0, 1), (1, 1), (1, -1)]
        .iter()
        .any(|&(dx, dy)| here >= at(dx, dy) && here >= at(-dx, -dy))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthetic::floor_plan;
    use grapheqa_core::CellState;

    /// Two rooms in an L, joined by a 1 m doorway at x = 4.0..4.2.
    pub(crate) fn two_rooms() -> FreeSpaceGrid {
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

    #[test]
    fn clearance_is_the_exact_distance_to_the_nearest_non_free_cell() {
        let mut grid = two_rooms();
        // Scatter a few obstacles so the field is irregular.
        for c in [812, 1500, 2222, 3001, 4100] {
            grid.cells[c] = CellState::Occupied;
        }
        let field = clearance_m(&grid);
        let blocked: Vec<usize> = (0..grid.cells.len())
            .filter(|&c| !grid.is_free(c))
            .collect();
        for cell in (0..grid.cells.len()).step_by(37) {
            let p = grid.center_of(cell);
            let brute = blocked
                .iter()
                .map(|&b| grid.center_of(b).distance(p))
                .fold(f32::INFINITY, f32::min);
            assert!(
                (field[cell] - brute).abs() < 1e-3,
                "cell {cell}: {} vs {brute}",
                field[cell]
            );
        }
    }

    #[test]
    fn regions_cover_free_space_sparsely_and_connect_through_the_doorway() {
        let grid = two_rooms();
        let config = SceneGraphConfig::default();
        let places = PlaceTracker::default().update(&grid, &clearance_m(&grid), &config);
        assert!(places.regions.len() >= 4, "{}", places.regions.len());
        for (i, a) in places.regions.iter().enumerate() {
            assert!(a.clearance_m > 0.0);
            for b in &places.regions[i + 1..] {
                assert!(a.position_m.distance(b.position_m) >= config.region_spacing_m * 0.99);
            }
        }
        for cell in (0..grid.cells.len()).filter(|&c| grid.is_free(c)) {
            assert_ne!(
                places.region_of_cell[cell], NONE,
                "free cell {cell} has no region"
            );
        }
        // The traversability graph is connected and crosses the doorway.
        let mut reached = vec![places.regions[0].id];
        while let Some(&(a, b)) = places
            .edges
            .iter()
            .find(|(a, b)| reached.contains(a) != reached.contains(b))
        {
            reached.push(if reached.contains(&a) { b } else { a });
        }
        assert_eq!(reached.len(), places.regions.len());
        let side = |id: u32| {
            places
                .regions
                .iter()
                .find(|r| r.id == id)
                .is_some_and(|r| r.position_m.x < 4.1)
        };
        assert!(places.edges.iter().any(|&(a, b)| side(a) != side(b)));
    }

    #[test]
    fn region_ids_survive_recomputation() {
        let grid = two_rooms();
        let config = SceneGraphConfig::default();
        let clearance = clearance_m(&grid);
        let mut tracker = PlaceTracker::default();
        let first = tracker.update(&grid, &clearance, &config);
        let second = tracker.update(&grid, &clearance, &config);
        assert_eq!(first, second);
    }
}
