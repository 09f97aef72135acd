//! Accuracy against ground truth, as the issue defines it: object precision and recall
//! (matched one-to-one by label within a 3D distance, objects larger than a minimum size), and
//! per-room IoU of the segmented rooms' free cells with the true rooms'.

use glam::{Vec2, Vec3};
use grapheqa_core::FreeSpaceGrid;
use grapheqa_proto::v1::SceneGraph;

use crate::grid::NONE;

/// A true object.
#[derive(Debug, Clone, PartialEq)]
pub struct TruthObject {
    pub label: String,
    pub center_m: Vec3,
    pub size_m: Vec3,
}

/// A true room: an axis-aligned rectangle of floor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TruthRoom {
    pub min_m: Vec2,
    pub max_m: Vec2,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectScores {
    pub precision: f64,
    pub recall: f64,
    pub predicted: usize,
    pub truth: usize,
    pub matched: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct RoomScores {
    pub predicted: usize,
    pub truth: usize,
    /// Best one-to-one IoU of each true room (0 when unmatched), in truth order.
    pub iou: Vec<f64>,
}

impl RoomScores {
    /// The fraction of true rooms matched with IoU at least `threshold`.
    pub fn matched_fraction(&self, threshold: f64) -> f64 {
        if self.iou.is_empty() {
            return 0.0;
        }
        self.iou.iter().filter(|&&i| i >= threshold).count() as f64 / self.iou.len() as f64
    }
}

/// Scores the graph's objects. Only objects (true and predicted) whose largest box side is at
/// least `min_size_m` count; pairs match nearest first, same label, centres within
/// `max_distance_m`.
pub fn score_objects(
    graph: &SceneGraph,
    truth: &[TruthObject],
    min_size_m: f32,
    max_distance_m: f32,
) -> ObjectScores {
    let predicted: Vec<(&str, Vec3)> = graph
        .objects
        .iter()
        .filter_map(|o| {
            let b = o.bounding_box?;
            let (min, max) = (b.min?, b.max?);
            let size = Vec3::new(
                (max.x - min.x) as f32,
                (max.y - min.y) as f32,
                (max.z - min.z) as f32,
            );
            let c = o.centroid?;
            (size.max_element() >= min_size_m).then(|| {
                (
                    o.label.as_str(),
                    Vec3::new(c.x as f32, c.y as f32, c.z as f32),
                )
            })
        })
        .collect();
    let truth: Vec<&TruthObject> = truth
        .iter()
        .filter(|t| t.size_m.max_element() >= min_size_m)
        .collect();
    let mut pairs: Vec<(f32, usize, usize)> = Vec::new();
    for (i, (label, p)) in predicted.iter().enumerate() {
        for (j, t) in truth.iter().enumerate() {
            let d = p.distance(t.center_m);
            if *label == t.label && d <= max_distance_m {
                pairs.push((d, i, j));
            }
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (mut used_p, mut used_t) = (vec![false; predicted.len()], vec![false; truth.len()]);
    let mut matched = 0;
    for (_, i, j) in pairs {
        if !used_p[i] && !used_t[j] {
            used_p[i] = true;
            used_t[j] = true;
            matched += 1;
        }
    }
    let ratio = |n: usize, d: usize| if d == 0 { 0.0 } else { n as f64 / d as f64 };
    ObjectScores {
        precision: ratio(matched, predicted.len()),
        recall: ratio(matched, truth.len()),
        predicted: predicted.len(),
        truth: truth.len(),
        matched,
    }
}

/// The room of each grid cell as the graph's room polygons say (the first room whose polygon
/// holds the cell's centre; [`NONE`] outside every room): how a client that only has the
/// wire graph and the occupancy grid segments the grid, to score it with [`score_rooms`].
pub fn room_of_cell_from_polygons(grid: &FreeSpaceGrid, graph: &SceneGraph) -> Vec<u32> {
    let rooms: Vec<(u32, Vec<Vec2>)> = graph
        .rooms
        .iter()
        .filter_map(|r| {
            let id = crate::ids::number(&r.id, "room_")?;
            let polygon = r
                .polygon
                .iter()
                .map(|p| Vec2::new(p.x as f32, p.y as f32))
                .collect();
            Some((id, polygon))
        })
        .collect();
    (0..grid.cells.len())
        .map(|c| {
            let p = grid.center_of(c);
            rooms
                .iter()
                .find(|(_, polygon)| polygon_contains(polygon, p))
                .map_or(NONE, |(id, _)| *id)
        })
        .collect()
}

/// Even-odd rule: whether `p` is inside the closed polygon.
fn polygon_contains(polygon: &[Vec2], p: Vec2) -> bool {
    let mut inside = false;
    let mut j = polygon.len().wrapping_sub(1);
    for (i, &a) in polygon.iter().enumerate() {
        let b = polygon[j];
        if (a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x {
            inside = !inside;
        }
        j = i;
    }
    inside
}

/// Scores rooms over the grid's free cells: `room_of_cell` is the segmentation
/// ([`crate::SceneGraphBuilder::room_cells`]); matching is one-to-one, best IoU first.
pub fn score_rooms(grid: &FreeSpaceGrid, room_of_cell: &[u32], truth: &[TruthRoom]) -> RoomScores {
    let free: Vec<usize> = (0..grid.cells.len()).filter(|&c| grid.is_free(c)).collect();
    let mut ids: Vec<u32> = free
        .iter()
        .map(|&c| room_of_cell[c])
        .filter(|&r| r != NONE)
        .collect();
    ids.sort_unstable();
    ids.dedup();
    let inside = |t: &TruthRoom, c: usize| {
        let p = grid.center_of(c);
        p.cmpge(t.min_m).all() && p.cmple(t.max_m).all()
    };
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for (j, t) in truth.iter().enumerate() {
        for (i, &id) in ids.iter().enumerate() {
            let (mut inter, mut union) = (0usize, 0usize);
            for &c in &free {
                let (a, b) = (room_of_cell[c] == id, inside(t, c));
                inter += usize::from(a && b);
                union += usize::from(a || b);
            }
            if inter > 0 {
                pairs.push((inter as f64 / union as f64, i, j));
            }
        }
    }
    pairs.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut iou = vec![0.0; truth.len()];
    let mut used = vec![false; ids.len()];
    let mut done = vec![false; truth.len()];
    for (v, i, j) in pairs {
        if !used[i] && !done[j] {
            used[i] = true;
            done[j] = true;
            iou[j] = v;
        }
    }
    RoomScores {
        predicted: ids.len(),
        truth: truth.len(),
        iou,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use grapheqa_core::CellState;

    #[test]
    fn cells_take_the_room_of_the_polygon_holding_their_centre() {
        // 4 x 2 cells of 1 m; an L-shaped room covering three of the four cells of row 0 and
        // the first cell of row 1, a square room on the last cell of row 1.
        let grid = FreeSpaceGrid::new(
            1.0,
            Vec2::ZERO,
            4,
            2,
            vec![CellState::Free; 8],
            vec![true; 8],
        )
        .unwrap();
        let v = |x: f64, y: f64| grapheqa_proto::v1::Vec2 { x, y };
        let graph = SceneGraph {
            rooms: vec![
                grapheqa_proto::v1::RoomNode {
                    id: "room_3".into(),
                    polygon: vec![
                        v(0., 0.),
                        v(3., 0.),
                        v(3., 1.),
                        v(1., 1.),
                        v(1., 2.),
                        v(0., 2.),
                    ],
                    ..Default::default()
                },
                grapheqa_proto::v1::RoomNode {
                    id: "room_5".into(),
                    polygon: vec![v(3., 1.), v(4., 1.), v(4., 2.), v(3., 2.)],
                    ..Default::default()
                },
            ],
            ..Default::default()
        };
        assert_eq!(
            room_of_cell_from_polygons(&grid, &graph),
            [3, 3, 3, NONE, 3, NONE, NONE, 5]
        );
    }
}
