//! Stage 3: frontiers, the reachable edges of explored space, with ids that persist.
//!
//! A frontier cell is a navigable cell with at least `min_unexplored_neighbours` unexplored
//! 8-neighbours. Unlike the reference (farthest-point sampling of 10 over all frontier cells,
//! which can merge pieces on both sides of a wall), cells are first split into connected
//! pieces, each piece is covered by farthest-point seeds until every cell is within
//! `cluster_radius_m` of one, and each cluster sits on one of its own cells, so a frontier is
//! always reachable. The reference's filters follow: drop within `merge_distance_m` of a larger
//! kept frontier, keep those within `agent_distance_range_m` of the agent, at most `max_count`.

use std::collections::VecDeque;

use glam::{IVec2, Vec2};
use grapheqa_core::StableIds;
pub(crate) use grapheqa_core::{Frontier, FrontierId};

use crate::FrontierConfig;
use crate::occupancy::{CellState, NEIGHBOURS_8, OccupancyGrid, disc};

/// What one update changed.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct FrontierChanges {
    pub added: Vec<FrontierId>,
    pub removed: Vec<FrontierId>,
    pub kept: Vec<FrontierId>,
}

/// The frontiers of one map.
#[derive(Debug, Clone)]
pub struct FrontierLayer {
    frontiers: Vec<Frontier>,
    ids: StableIds,
}

impl Default for FrontierLayer {
    /// No frontiers yet; the first one will be `frontier_1`.
    fn default() -> Self {
        Self {
            frontiers: Vec::new(),
            ids: StableIds::starting_at(1),
        }
    }
}

impl FrontierLayer {
    pub fn frontiers(&self) -> &[Frontier] {
        &self.frontiers
    }

    pub fn get(&self, id: FrontierId) -> Option<&Frontier> {
        self.frontiers.iter().find(|f| f.id == id)
    }

    /// Recomputes the frontiers of `grid` seen from `agent_m`; a new frontier within
    /// `merge_distance_m` of an old one takes its id (closest pairs first): kept frontiers are
    /// that far apart, so the distance that tells two of them apart also tells one that moved.
    pub fn update_frontiers(
        &mut self,
        grid: &OccupancyGrid,
        agent_m: Vec2,
        config: &FrontierConfig,
    ) -> FrontierChanges {
        let mut found = detect_frontiers(grid, agent_m, config);
        let mut pairs: Vec<(f32, usize, usize)> = Vec::new();
        for (new_index, new) in found.iter().enumerate() {
            for (old_index, old) in self.frontiers.iter().enumerate() {
                let distance = new.position_m.distance(old.position_m);
                if distance <= config.merge_distance_m {
                    pairs.push((distance, new_index, old_index));
                }
            }
        }
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let old_ids: Vec<FrontierId> = self.frontiers.iter().map(|f| f.id).collect();
        let candidates = pairs
            .into_iter()
            .map(|(_, new_index, old_index)| (new_index, old_ids[old_index].0));
        let assignment = self.ids.assign(found.len(), candidates);
        for (frontier, &id) in found.iter_mut().zip(&assignment.ids) {
            frontier.id = FrontierId(id);
        }
        let kept: Vec<FrontierId> = assignment.kept.iter().map(|&i| found[i].id).collect();
        let changes = FrontierChanges {
            added: found
                .iter()
                .map(|f| f.id)
                .filter(|id| !kept.contains(id))
                .collect(),
            removed: old_ids
                .into_iter()
                .filter(|id| !kept.contains(id))
                .collect(),
            kept,
        };
        self.frontiers = found;
        changes
    }
}

/// Frontier clusters of `grid` (ids unset), largest first.
fn detect_frontiers(grid: &OccupancyGrid, agent_m: Vec2, config: &FrontierConfig) -> Vec<Frontier> {
    let (width, height) = (grid.width() as i32, grid.height() as i32);
    let mut is_frontier = vec![false; grid.width() * grid.height()];
    for y in 0..height {
        for x in 0..width {
            let cell = IVec2::new(x, y);
            if !grid.is_navigable(cell) {
                continue;
            }
            let unexplored = NEIGHBOURS_8
                .iter()
                .filter(|step| grid.state(cell + **step) == CellState::Unexplored)
                .count();
            is_frontier[(y * width + x) as usize] =
                unexplored >= usize::from(config.min_unexplored_neighbours);
        }
    }

    let cell_size_m = grid.cell_size_m();
    let mut clusters: Vec<Frontier> = Vec::new();
    let mut seen = vec![false; is_frontier.len()];
    for start in 0..is_frontier.len() {
        if !is_frontier[start] || seen[start] {
            continue;
        }
        let mut piece = Vec::new();
        let mut queue = VecDeque::from([start]);
        seen[start] = true;
        while let Some(i) = queue.pop_front() {
            let cell = IVec2::new(i as i32 % width, i as i32 / width);
            piece.push(cell);
            for step in NEIGHBOURS_8 {
                let next = cell + step;
                if next.x < 0 || next.y < 0 || next.x >= width || next.y >= height {
                    continue;
                }
                let j = (next.y * width + next.x) as usize;
                if is_frontier[j] && !seen[j] {
                    seen[j] = true;
                    queue.push_back(j);
                }
            }
        }
        if piece.len() < config.min_cells {
            continue;
        }
        for cluster in split_piece(&piece, config.cluster_radius_m / cell_size_m) {
            let mean = cluster.iter().map(|c| c.as_vec2()).sum::<Vec2>() / cluster.len() as f32;
            let Some(centre) = cluster.iter().min_by(|a, b| {
                a.as_vec2()
                    .distance_squared(mean)
                    .total_cmp(&b.as_vec2().distance_squared(mean))
            }) else {
                continue;
            };
            clusters.push(Frontier {
                id: FrontierId(0),
                position_m: grid.cell_centre_m(*centre),
                cells: cluster.len(),
                unexplored_area_m2: 0.0,
            });
        }
    }

    clusters.retain(|f| {
        let distance = f.position_m.distance(agent_m);
        let [nearest_m, farthest_m] = config.agent_distance_range_m;
        distance >= nearest_m && distance <= farthest_m
    });
    clusters.sort_by(|a, b| {
        b.cells
            .cmp(&a.cells)
            .then(a.position_m.x.total_cmp(&b.position_m.x))
    });
    let mut kept: Vec<Frontier> = Vec::new();
    for frontier in clusters {
        if kept.len() == config.max_count {
            break;
        }
        if kept
            .iter()
            .all(|k| k.position_m.distance(frontier.position_m) >= config.merge_distance_m)
        {
            kept.push(frontier);
        }
    }
    let area_disc = disc(config.area_radius_m, cell_size_m);
    let cell_area_m2 = cell_size_m * cell_size_m;
    for frontier in &mut kept {
        let centre = grid.grid_coordinates(frontier.position_m);
        let unexplored = area_disc
            .iter()
            .filter(|offset| grid.state(centre + **offset) == CellState::Unexplored)
            .count();
        frontier.unexplored_area_m2 = unexplored as f32 * cell_area_m2;
    }
    kept
}

/// Splits a connected piece into clusters by farthest-point seeds, until every cell is within
/// `radius_cells` of its seed; cells join their nearest seed.
fn split_piece(piece: &[IVec2], radius_cells: f32) -> Vec<Vec<IVec2>> {
    let points: Vec<Vec2> = piece.iter().map(|c| c.as_vec2()).collect();
    let mut seeds = vec![0usize];
    let mut nearest: Vec<f32> = points.iter().map(|p| p.distance(points[0])).collect();
    while let Some((farthest, &distance)) =
        nearest.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1))
    {
        if distance <= radius_cells {
            break;
        }
        seeds.push(farthest);
        for (n, p) in nearest.iter_mut().zip(&points) {
            *n = n.min(p.distance(points[farthest]));
        }
    }
    let mut clusters = vec![Vec::new(); seeds.len()];
    for (cell, point) in piece.iter().zip(&points) {
        let owner = seeds
            .iter()
            .enumerate()
            .min_by(|a, b| {
                point
                    .distance(points[*a.1])
                    .total_cmp(&point.distance(points[*b.1]))
            })
            .map_or(0, |(index, _)| index);
        clusters[owner].push(*cell);
    }
    clusters
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MappingConfig;
    use crate::session::MapSession;
    use crate::test_scene::{spin, two_rooms};

    #[test]
    fn a_frontier_appears_at_the_doorway_and_vanishes_once_the_room_is_seen() {
        let scene = two_rooms();
        let mut session = MapSession::new("s", &MappingConfig::default()).unwrap();
        let next = spin(&mut session, &scene, 1.5, 2.0, 8, 0);
        let beyond_door: Vec<&Frontier> = session
            .frontiers()
            .frontiers()
            .iter()
            .filter(|f| f.position_m.x > 4.8)
            .collect();
        assert!(
            !beyond_door.is_empty(),
            "no frontier past the doorway: {:?}",
            session.frontiers().frontiers()
        );
        assert!(beyond_door.iter().all(|f| f.unexplored_area_m2 > 1.0));
        // Turning again on the spot sees nothing new: the same frontiers keep their ids.
        let ids: Vec<FrontierId> = session
            .frontiers()
            .frontiers()
            .iter()
            .map(|f| f.id)
            .collect();
        let next = spin(&mut session, &scene, 1.5, 2.0, 8, next);
        let again: Vec<FrontierId> = session
            .frontiers()
            .frontiers()
            .iter()
            .map(|f| f.id)
            .collect();
        assert_eq!(ids, again);
        // Standing in the second room explores it: no frontier is left in the closed house.
        spin(&mut session, &scene, 7.5, 2.0, 8, next);
        let left: Vec<&Frontier> = session
            .frontiers()
            .frontiers()
            .iter()
            .filter(|f| f.position_m.x > 4.8)
            .collect();
        assert!(
            left.is_empty(),
            "frontiers left in the explored room: {left:?}"
        );
    }

    #[test]
    fn frontier_ids_parse_and_print() {
        assert_eq!(FrontierId(3).to_string(), "frontier_3");
        assert_eq!(FrontierId::parse("frontier_3"), Some(FrontierId(3)));
        assert_eq!(FrontierId::parse("object_3"), None);
    }
}
