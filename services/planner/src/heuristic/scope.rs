//! Scope: what the question is about in this graph — its target labels, the room type it
//! names and the rooms of that type (typed from their objects under the vocabulary's room
//! priors, else by label), and what the history already visited.

use std::collections::{BTreeMap, BTreeSet};

use grapheqa_core::vocabulary::{ROOM_PRIORS, normal_words, normalise, room_types_of};
use grapheqa_proto::v1::{FrontierNode, ObjectNode, PlanRequest, SceneGraph, planner_step::Step};

use super::question::{first_mention, mentions, object_phrase};

/// What the question is about, read from its words and the graph.
pub(super) struct Scope<'g> {
    /// The labels the question mentions, what it asks about first.
    pub(super) targets: Vec<String>,
    /// The room type the question names, if any.
    pub(super) room: Option<String>,
    /// Room id → type: from the room's objects under [`ROOM_PRIORS`] (which knows more room
    /// types than the label vocabulary), else its label.
    pub(super) room_types: BTreeMap<&'g str, String>,
    /// Rooms of the question's type.
    pub(super) rooms: BTreeSet<&'g str>,
    /// Ids the history already went to.
    pub(super) visited: BTreeSet<&'g str>,
}

impl<'g> Scope<'g> {
    pub(super) fn new(request: &'g PlanRequest, graph: &'g SceneGraph) -> Self {
        let question = normal_words(&request.question);
        let phrase = object_phrase(&question);
        let mut vocabulary: BTreeSet<String> =
            graph.objects.iter().map(|o| normalise(&o.label)).collect();
        vocabulary.extend(
            ROOM_PRIORS
                .iter()
                .flat_map(|(_, objects)| objects.iter().map(|(o, _)| (*o).to_owned())),
        );
        vocabulary.extend(phrase.clone());
        let room_names: BTreeSet<String> = graph
            .rooms
            .iter()
            .map(|r| normalise(&r.label))
            .filter(|l| !l.is_empty())
            .chain(ROOM_PRIORS.iter().map(|(room, _)| (*room).to_owned()))
            .collect();
        // The room the question names first ("the door between the kitchen and the hallway").
        let room = room_names
            .iter()
            .filter(|r| mentions(&question, r))
            .min_by_key(|r| first_mention(&question, r))
            .cloned();
        // The labels the question mentions, in the order it mentions them; a label inside a
        // longer one ("table" in "dining table") and the room's name are dropped. The first is
        // what the question asks about ("How many chairs are at the dining table?" counts
        // chairs).
        let mentioned: Vec<String> = vocabulary
            .into_iter()
            .filter(|l| mentions(&question, l))
            .filter(|l| {
                room.as_deref()
                    .is_none_or(|r| !mentions(&normal_words(r), l))
            })
            .collect();
        let mut targets: Vec<String> = mentioned
            .iter()
            .filter(|t| {
                !mentioned
                    .iter()
                    .any(|other| other != *t && mentions(&normal_words(other), t))
            })
            .cloned()
            .collect();
        targets.sort_by_key(|t| first_mention(&question, t));
        let room_types: BTreeMap<&str, String> = graph
            .rooms
            .iter()
            .map(|r| {
                let labels: Vec<String> = graph
                    .objects
                    .iter()
                    .filter(|o| o.room_id == r.id)
                    .map(|o| normalise(&o.label))
                    .collect();
                let inferred = best_room_type(&labels, ROOM_PRIORS.iter().map(|(t, _)| *t));
                (
                    r.id.as_str(),
                    inferred.map_or_else(|| normalise(&r.label), |(t, _)| t.to_owned()),
                )
            })
            .collect();
        let rooms = room_types
            .iter()
            .filter(|(_, t)| room.as_ref() == Some(*t))
            .map(|(id, _)| *id)
            .collect();
        let visited = request
            .history
            .iter()
            .filter_map(|h| h.action.as_ref()?.step.as_ref())
            .map(|step| match step {
                Step::GotoObject(s) => s.object_id.as_str(),
                Step::GotoFrontier(s) => s.frontier_id.as_str(),
            })
            .collect();
        Self {
            targets,
            room,
            room_types,
            rooms,
            visited,
        }
    }

    /// Whether `object` lies where the question asks (its room, or anywhere when it names none).
    pub(super) fn holds(&self, object: &ObjectNode) -> bool {
        self.room.is_none() || self.rooms.contains(object.room_id.as_str())
    }

    pub(super) fn room_type(&self, room_id: &str) -> &str {
        self.room_types.get(room_id).map_or("", String::as_str)
    }

    /// Whether `frontier` opens onto the question's room: in one of its rooms, or near one of
    /// their regions.
    pub(super) fn borders_room(&self, graph: &SceneGraph, frontier: &FrontierNode) -> bool {
        const NEAR_M: f64 = 2.0;
        if self.rooms.contains(frontier.room_id.as_str()) {
            return true;
        }
        let at = frontier.position.unwrap_or_default();
        graph
            .regions
            .iter()
            .filter(|r| self.rooms.contains(r.room_id.as_str()))
            .any(|r| {
                let p = r.position.unwrap_or_default();
                (p.x - at.x).hypot(p.y - at.y) <= NEAR_M
            })
    }

    /// Whether all of the question's scope is explored: its room found with no frontier opening
    /// onto it, or (no room named) no frontier left.
    pub(super) fn explored(&self, graph: &SceneGraph) -> bool {
        match self.room {
            None => graph.frontiers.is_empty(),
            Some(_) => {
                !self.rooms.is_empty()
                    && !graph.frontiers.iter().any(|f| self.borders_room(graph, f))
            }
        }
    }
}

/// The best room type for a room holding `labels` among `candidates`, with its prior score.
pub(super) fn best_room_type<'c>(
    labels: &[String],
    candidates: impl IntoIterator<Item = &'c str>,
) -> Option<(&'c str, f64)> {
    let types: Vec<Vec<&str>> = labels.iter().map(|l| room_types_of(l).collect()).collect();
    let mut best: Option<(&str, f64)> = None;
    for room in candidates {
        let room_norm = normalise(room);
        // An object typical of few room types is stronger evidence.
        let score: f64 = types
            .iter()
            .filter(|t| t.contains(&room_norm.as_str()))
            .map(|t| 1.0 / t.len() as f64)
            .sum();
        if score > 0.0 && best.is_none_or(|(_, s)| score > s) {
            best = Some((room, score));
        }
    }
    best
}
