//! Enrichment stage: links each frontier to the objects near it (the planner reads "what is
//! beyond this frontier" from them), and the offline default room label from a room's objects
//! (used until the planner's room labelling sets one).

use glam::Vec2;
use grapheqa_proto::v1::SceneGraph;

/// The ids of the objects within `distance_m` (floor distance) of `frontier_m`, nearest first,
/// at most `count` of them; `count == 0` means all within the distance (the reference code's
/// behaviour).
pub fn nearest_objects(
    frontier_m: Vec2,
    objects: &[(u32, Vec2)],
    count: u32,
    distance_m: f32,
) -> Vec<u32> {
    let mut near: Vec<(f32, u32)> = objects
        .iter()
        .map(|&(id, p)| (p.distance(frontier_m), id))
        .filter(|&(d, _)| d <= distance_m)
        .collect();
    near.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    if count > 0 {
        near.truncate(count as usize);
    }
    near.into_iter().map(|(_, id)| id).collect()
}

/// `graph` without its frontier→object links (the NoEnrich ablation). Every form is made
/// from the graph message ([`crate::prompt_form`], [`crate::spark_dsg`]), so none of the forms
/// made from this one has such an edge either; nothing else changes.
pub fn without_frontier_object_edges(graph: &SceneGraph) -> SceneGraph {
    let mut graph = graph.clone();
    for frontier in &mut graph.frontiers {
        frontier.object_ids.clear();
    }
    graph
}

/// Object categories that say what a room is, with the weight of their vote.
const ROOM_EVIDENCE: &[(&str, &str, u32)] = &[
    ("bed", "bedroom", 3),
    ("nightstand", "bedroom", 2),
    ("wardrobe", "bedroom", 1),
    ("dresser", "bedroom", 1),
    ("toilet", "bathroom", 3),
    ("bathtub", "bathroom", 3),
    ("shower", "bathroom", 3),
    ("towel", "bathroom", 1),
    ("refrigerator", "kitchen", 3),
    ("stove", "kitchen", 3),
    ("oven", "kitchen", 2),
    ("microwave", "kitchen", 2),
    ("kettle", "kitchen", 1),
    ("pan", "kitchen", 1),
    ("counter", "kitchen", 1),
    ("couch", "living room", 3),
    ("tv", "living room", 2),
    ("tv stand", "living room", 2),
    ("coffee table", "living room", 2),
    ("table", "dining room", 2),
    ("desk", "office", 3),
    ("office chair", "office", 2),
    ("monitor", "office", 1),
    ("laptop", "office", 1),
    ("washing machine", "laundry room", 3),
    ("clothes dryer", "laundry room", 3),
    ("laundry basket", "laundry room", 1),
    ("shoe rack", "hallway", 2),
    ("coat rack", "hallway", 2),
];

/// The room type most of the room's objects point to, or `None` without evidence. A baseline
/// for offline runs: the planner's LLM room labelling replaces it.
pub fn room_label_from_objects<'a>(
    labels: impl IntoIterator<Item = &'a str>,
) -> Option<&'static str> {
    let mut votes: Vec<(&'static str, u32)> = Vec::new();
    for label in labels {
        for &(object, room, weight) in ROOM_EVIDENCE {
            if object == label {
                match votes.iter_mut().find(|(r, _)| *r == room) {
                    Some((_, v)) => *v += weight,
                    None => votes.push((room, weight)),
                }
            }
        }
    }
    votes
        .into_iter()
        .max_by(|a, b| a.1.cmp(&b.1).then(b.0.cmp(a.0)))
        .map(|(room, _)| room)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn top_j_nearest_within_distance() {
        let objects = [
            (1, Vec2::new(1.5, 0.0)),
            (2, Vec2::new(0.5, 0.0)),
            (3, Vec2::new(0.0, 1.0)),
            (4, Vec2::new(0.0, -1.2)),
            (5, Vec2::new(3.0, 0.0)),
        ];
        assert_eq!(nearest_objects(Vec2::ZERO, &objects, 3, 2.0), vec![2, 3, 4]);
        assert_eq!(
            nearest_objects(Vec2::ZERO, &objects, 0, 2.0),
            vec![2, 3, 4, 1]
        );
        assert_eq!(
            nearest_objects(Vec2::ZERO, &objects, 3, 0.2),
            Vec::<u32>::new()
        );
    }

    #[test]
    fn rooms_are_labelled_by_their_strongest_evidence() {
        assert_eq!(
            room_label_from_objects(["chair", "bed", "lamp", "nightstand"]),
            Some("bedroom")
        );
        assert_eq!(
            room_label_from_objects(["table", "refrigerator", "chair"]),
            Some("kitchen")
        );
        assert_eq!(room_label_from_objects(["chair", "lamp"]), None);
    }
}
