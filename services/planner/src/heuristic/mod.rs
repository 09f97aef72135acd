//! The heuristic baseline: a transparent rule-based planner over the same inputs a VLM gets, with
//! no network and no model. It is a baseline, not a VLM; its replies say so and go through the
//! same schema validation as a model's. It reads the scene graph only, never a simulator's truth.
//!
//! * Scope: the question's target (the labels it mentions, or its object phrase before the graph
//!   holds that label) and the room type it names. Rooms are typed from their objects under a
//!   small co-occurrence prior ([`ROOM_PRIORS`](grapheqa_core::vocabulary::ROOM_PRIORS), which knows more room types than the label
//!   vocabulary), else by their label; only objects in rooms of the named type count.
//! * Answer: the question is classified (counting, existence, location, colour, state,
//!   identification) and answered from the graph's labels, counts, mean colours, support
//!   geometry ("what is on …") and room types.
//! * Confidence rises only once the objects the answer rests on were seen from close by: the
//!   camera stood within `close_view_m` of them while they were in view (`closest_view_m`);
//!   having chosen or walked to one is not enough. Counting and "it is not there" also need
//!   the named room found with no frontier opening onto it (the whole house when no room is
//!   named). State (on/off, open/closed) is not in the scene graph, so state questions stay
//!   unconfident: the baseline walks to the object but cannot read its state.
//! * Action, room first: the nearest evidence object neither verified nor walked to; else an unvisited
//!   frontier, those opening onto the named room first, then those whose linked objects relate
//!   most to the question; else the most related unvisited object.
//!
//! Stages, one module each: [`question`] (what is asked), [`scope`] (what it is about in this
//! graph), [`answer`] (the conclusion and the objects it rests on), [`explore`] (where to go);
//! [`Heuristic::plan`] joins them into a reply.

mod answer;
mod explore;
pub(crate) mod question;
mod scope;
#[cfg(test)]
mod tests;

use grapheqa_core::vocabulary::{normal_words, normalise};
use grapheqa_proto::v1::{ObjectNode, PlanRequest, SceneGraph};
use serde_json::json;

use crate::{config::HeuristicConfig, schema::ActionSpace};
use answer::{Conclusion, conclude, open_candidates};
use question::{classify, question_colour, usable};
use scope::{Scope, best_room_type};

/// The rule-based planner.
#[derive(Debug, Clone)]
pub(crate) struct Heuristic {
    config: HeuristicConfig,
}

impl Heuristic {
    /// A planner with the thresholds of `config`.
    pub(crate) fn new(config: HeuristicConfig) -> Self {
        Self { config }
    }

    /// Seen with the camera standing within `close_view_m` of it (0 is a graph that does not
    /// say).
    fn verified(&self, object: &ObjectNode) -> bool {
        object.closest_view_m > 0.0 && object.closest_view_m <= self.config.close_view_m
    }

    /// The reply, as the JSON a model would send; the caller validates it like any reply.
    pub(crate) fn plan(
        &self,
        request: &PlanRequest,
        graph: &SceneGraph,
        space: &ActionSpace,
    ) -> String {
        let scope = Scope::new(request, graph);
        let colour = question_colour(&normal_words(&request.question));
        let mut matching: Vec<&ObjectNode> = graph
            .objects
            .iter()
            .filter(|o| scope.targets.first() == Some(&normalise(&o.label)))
            .filter(|o| scope.holds(o))
            .collect();
        // "The white towel": the matching objects of that colour, when the graph has any.
        if let Some(colour) = colour
            && matching.iter().any(|o| normalise(&o.color_name) == colour)
        {
            matching.retain(|o| normalise(&o.color_name) == colour);
        }

        let kind = classify(&request.question, &request.choices);
        // An open-vocabulary question is answered as multiple choice over what the graph can
        // say: numbers, yes/no, its rooms' types, its colours or its labels.
        let candidates = request
            .choices
            .is_empty()
            .then(|| open_candidates(kind, graph, &scope));
        let choices = candidates.as_deref().unwrap_or(&request.choices);
        let conclusion = conclude(kind, choices, graph, &matching, &scope);

        // Without a graph nothing counts as explored.
        let explored = request.scene_graph.is_some() && scope.explored(graph);
        let all_verified =
            !conclusion.evidence.is_empty() && conclusion.evidence.iter().all(|o| self.verified(o));
        let (confidence, reason) = self.confidence(&conclusion, explored, all_verified);
        let is_confident = confidence >= self.config.verified_confidence();

        let answer = match (conclusion.choice, &candidates) {
            (Some(i), Some(candidates)) => candidates[i].clone(),
            (Some(i), None) => ActionSpace::letter(i).map(String::from).unwrap_or_default(),
            (None, _) if space.answer_letters.is_empty() => "unknown".into(),
            // No rule applied: the first real option, with the unseen confidence.
            (None, _) => request
                .choices
                .iter()
                .position(|c| usable(c))
                .and_then(ActionSpace::letter)
                .map_or_else(|| "A".into(), String::from),
        };
        let mut reply = json!({
            "image_description": "The heuristic baseline does not look at images.",
            "scene_graph_description": format!(
                "{} rooms, {} objects, {} frontiers; question targets: {}{}.",
                graph.rooms.len(), graph.objects.len(), graph.frontiers.len(),
                if scope.targets.is_empty() { "none recognised".to_owned() } else { scope.targets.join(", ") },
                scope.room.as_ref().map(|r| format!(" in the {r} ({} found)", scope.rooms.len())).unwrap_or_default(),
            ),
            "answer": {
                "explanation_answer": format!("Heuristic baseline ({kind:?} question): {}", conclusion.explanation),
                "answer": answer,
                "explanation_confidence": format!("Confidence {confidence:.2}: {reason}."),
                "confidence_level": confidence,
                "is_confident": is_confident,
            },
        });
        if space.offers_objects() || space.offers_frontiers() {
            let step = self.next_step(graph, space, &scope, &conclusion.evidence);
            reply["steps"] = json!(step.into_iter().collect::<Vec<_>>());
        }
        reply.to_string()
    }

    /// The confidence in `conclusion` and why: high once its evidence is verified and, where
    /// it needs it, its scope explored.
    fn confidence(
        &self,
        conclusion: &Conclusion<'_>,
        explored: bool,
        all_verified: bool,
    ) -> (f64, &'static str) {
        if !conclusion.observable || conclusion.choice.is_none() {
            (
                self.config.unseen_confidence(),
                "the scene graph does not hold this answer",
            )
        } else if conclusion.evidence.is_empty() {
            if explored {
                (
                    self.config.verified_confidence(),
                    "the question's room (or house) is explored and the target was never seen",
                )
            } else {
                (
                    self.config.unseen_confidence(),
                    "the target is not in the graph yet and the question's room (or house) is not explored",
                )
            }
        } else if all_verified && (!conclusion.needs_scope_explored || explored) {
            (
                self.config.verified_confidence(),
                "every object the answer rests on was seen from close by",
            )
        } else if all_verified {
            (
                self.config.distant_confidence(),
                "more instances may lie in unexplored space",
            )
        } else {
            (
                self.config.distant_confidence(),
                "the objects the answer rests on were only seen from afar",
            )
        }
    }

    /// The label of a room from its objects under [`ROOM_PRIORS`](grapheqa_core::vocabulary::ROOM_PRIORS), as the JSON a model would
    /// send; `None` when no object is evidence for any allowed label.
    pub(crate) fn label_room(
        &self,
        object_labels: &[String],
        vocabulary: &[String],
    ) -> Option<String> {
        let labels: Vec<String> = object_labels.iter().map(|l| normalise(l)).collect();
        let (label, score) = best_room_type(&labels, vocabulary.iter().map(String::as_str))?;
        Some(
            json!({
                "reasoning": format!("Heuristic baseline: object prior score {score:.2} for {label}."),
                "label": label,
            })
            .to_string(),
        )
    }
}
