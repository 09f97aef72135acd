//! Enrichment stage: links each frontier to the objects near it (the planner reads "what is
//! beyond this frontier" from them), and the offline default room label from a room's objects
//! (used until the planner's room labelling sets one).

use glam::Vec2;
use grapheqa_core::vocabulary::ROOM_PRIORS;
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

/// The room type most of the room's objects point to by the weights of [`ROOM_PRIORS`] (labels
/// as sent, matched exactly), or `None` without evidence. A baseline for offline runs: the
/// planner's LLM room labelling replaces it.
pub fn room_label_from_objects<'a>(
    labels: impl IntoIterator<Item = &'a str>,
) -> Option<&'static str> {
    let mut votes: Vec<(&'static str, u32)> = Vec::new();
    for label in labels {
        let evidence = ROOM_PRIORS.iter().flat_map(|(room, objects)| {
            objects
                .iter()
                .filter(|&&(object, weight)| object == label && weight > 0)
                .map(move |&(_, weight)| (*room, weight))
        });
        for (room, weight) in evidence {
            match votes.iter_mut().find(|(r, _)| *r == room) {
                Some((_, v)) => *v += weight,
                None => votes.push((room, weight)),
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
