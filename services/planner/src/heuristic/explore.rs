//! Explore stage: where to go next, room first — the nearest evidence object not yet seen
//! from close by; else a frontier, those opening onto the question's room first, then those
//! whose linked objects relate most to the question; else the most related unvisited object.

use grapheqa_core::vocabulary::{normalise, room_types_of};
use grapheqa_proto::v1::{FrontierNode, ObjectNode, SceneGraph};
use serde_json::{Value, json};

use super::{Heuristic, scope::Scope};
use crate::schema::ActionSpace;

/// How related an object label is to what the question is about, in [0, 1].
fn relatedness(label: &str, targets: &[String], question_room: Option<&str>) -> f64 {
    if targets.iter().any(|t| t == label) {
        return 1.0;
    }
    let shares_room = targets
        .iter()
        .any(|t| room_types_of(t).any(|room| room_types_of(label).any(|r| r == room)));
    if shares_room {
        return 0.6;
    }
    if question_room.is_some_and(|room| room_types_of(label).any(|r| r == room)) {
        return 0.5;
    }
    0.0
}

impl Heuristic {
    /// The next step, or `None` when nothing is left to go to.
    pub(super) fn next_step(
        &self,
        graph: &SceneGraph,
        space: &ActionSpace,
        scope: &Scope<'_>,
        evidence: &[&ObjectNode],
    ) -> Option<Value> {
        let targets = &scope.targets;
        let question_room = scope.room.as_deref();
        let visited = &scope.visited;
        let agent = graph
            .agent
            .as_ref()
            .and_then(|a| a.position)
            .unwrap_or_default();
        let distance = |p: Option<grapheqa_proto::v1::Vec3>| {
            let p = p.unwrap_or_default();
            ((p.x - agent.x).powi(2) + (p.y - agent.y).powi(2)).sqrt()
        };
        let object_step = |object: &ObjectNode, why: &str| {
            let room = space.room_of(&object.id)?;
            let room_name = graph
                .rooms
                .iter()
                .find(|r| r.id == room)
                .map(|r| r.label.as_str())
                .unwrap_or("");
            Some(json!({
                "explanation_room": format!("{room} ({}) holds {} ({}).", if room_name.is_empty() { "unlabelled" } else { room_name }, object.id, object.label),
                "room_id": room,
                "explanation_object": format!("{} ({}) {why}.", object.id, object.label),
                "object_id": object.id,
            }))
        };

        // 1. Verify the evidence from close by, nearest first; an object already walked to is
        //    as close as the agent gets, so it is not chosen again.
        let mut unverified: Vec<&&ObjectNode> = evidence
            .iter()
            .filter(|o| {
                !self.verified(o)
                    && !visited.contains(o.id.as_str())
                    && space.room_of(&o.id).is_some()
            })
            .collect();
        unverified.sort_by(|a, b| distance(a.centroid).total_cmp(&distance(b.centroid)));
        if let Some(object) = unverified.first() {
            return object_step(
                object,
                "is what the answer rests on and has not been seen from close by",
            );
        }

        // 2. A frontier: unvisited first, then those opening onto the question's room, then
        //    those whose linked objects relate most to the question, then the larger and nearer.
        let label_of = |id: &str| {
            graph
                .objects
                .iter()
                .find(|o| o.id == id)
                .map(|o| normalise(&o.label))
        };
        let score = |f: &FrontierNode| {
            f.object_ids
                .iter()
                .filter_map(|id| label_of(id))
                .map(|l| relatedness(&l, targets, question_room))
                .fold(0.0, f64::max)
        };
        let mut frontiers: Vec<_> = graph.frontiers.iter().collect();
        frontiers.sort_by(|a, b| {
            (visited.contains(a.id.as_str()))
                .cmp(&visited.contains(b.id.as_str()))
                .then(
                    scope
                        .borders_room(graph, b)
                        .cmp(&scope.borders_room(graph, a)),
                )
                .then(score(b).total_cmp(&score(a)))
                .then(b.unexplored_area_m2.total_cmp(&a.unexplored_area_m2))
                .then(distance(a.position).total_cmp(&distance(b.position)))
        });
        if let Some(frontier) = frontiers.first() {
            let linked: Vec<String> = frontier
                .object_ids
                .iter()
                .map(|id| format!("{id} ({})", label_of(id).unwrap_or_default()))
                .collect();
            return Some(json!({
                "explanation_frontier": format!(
                    "{} {}links to {} (relatedness {:.1}) and borders {:.1} m2 unexplored.",
                    frontier.id,
                    if scope.borders_room(graph, frontier) { "opens onto the question's room, " } else { "" },
                    if linked.is_empty() { "no objects".to_owned() } else { linked.join(", ") },
                    score(frontier),
                    frontier.unexplored_area_m2,
                ),
                "frontier_id": frontier.id,
            }));
        }

        // 3. Nothing left to explore: the most related object not visited yet.
        let mut objects: Vec<&ObjectNode> = graph
            .objects
            .iter()
            .filter(|o| space.room_of(&o.id).is_some())
            .collect();
        objects.sort_by(|a, b| {
            visited
                .contains(a.id.as_str())
                .cmp(&visited.contains(b.id.as_str()))
                .then(
                    relatedness(&normalise(&b.label), targets, question_room)
                        .total_cmp(&relatedness(&normalise(&a.label), targets, question_room)),
                )
                .then(distance(a.centroid).total_cmp(&distance(b.centroid)))
        });
        objects
            .first()
            .and_then(|o| object_step(o, "is the most question-related object not visited yet"))
    }
}
