//! The heuristic baseline: a transparent rule-based planner over the same inputs a VLM gets, with
//! no network and no model. It is a baseline, not a VLM; its replies say so and go through the
//! same schema validation as a model's. It reads the scene graph only, never a simulator's truth.
//!
//! * Scope: the question's target (the labels it mentions, or its object phrase before the graph
//!   holds that label) and the room type it names. Rooms are typed from their objects under a
//!   small co-occurrence prior ([`ROOM_PRIORS`], which knows more room types than the label
//!   vocabulary), else by their label; only objects in rooms of the named type count.
//! * Answer: the question is classified (counting, existence, location, colour, state,
//!   identification) and answered from the graph's labels, counts, mean colours, support
//!   geometry ("what is on …") and room types.
//! * Confidence rises only once the objects the answer rests on were seen from close by
//!   (`closest_view_m <= close_view_m`) or walked to; counting and "it is not there" also need
//!   the named room found with no frontier opening onto it (the whole house when no room is
//!   named). State (on/off, open/closed) is not in the scene graph, so state questions stay
//!   unconfident: the baseline walks to the object but cannot read its state.
//! * Action, room first: the nearest evidence object not yet verified; else an unvisited
//!   frontier, those opening onto the named room first, then those whose linked objects relate
//!   most to the question; else the most related unvisited object.

use std::collections::{BTreeMap, BTreeSet};

use grapheqa_core::vocabulary::{
    PALETTE, ROOM_PRIORS, colour_rgb, is_colour_word, normal_words, normalise, number_value,
    room_types_of,
};
use grapheqa_proto::v1::{FrontierNode, ObjectNode, PlanRequest, SceneGraph, planner_step::Step};
use serde_json::{Value, json};

use crate::{config::HeuristicConfig, schema::ActionSpace};

/// Whether the word sequence of `phrase` occurs in `text`.
fn mentions(text: &[String], phrase: &str) -> bool {
    let phrase: Vec<&str> = phrase.split(' ').filter(|w| !w.is_empty()).collect();
    !phrase.is_empty()
        && text
            .windows(phrase.len())
            .any(|window| window.iter().zip(&phrase).all(|(a, b)| a == b))
}

/// Where `phrase` first occurs in `text`, in words.
fn first_mention(text: &[String], phrase: &str) -> usize {
    let phrase: Vec<&str> = phrase.split(' ').collect();
    text.windows(phrase.len())
        .position(|window| window.iter().zip(&phrase).all(|(a, b)| a == b))
        .unwrap_or(usize::MAX)
}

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

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Counting,
    Existence,
    Location,
    Colour,
    State,
    Identification,
}

fn classify(question: &str, choices: &[String]) -> Kind {
    let q = question.to_lowercase();
    let yes_no = !choices.is_empty()
        && choices.iter().all(|c| {
            let c = c.trim().to_lowercase();
            c.starts_with("yes") || c.starts_with("no") || c.contains("do not choose")
        });
    if q.contains("how many") {
        Kind::Counting
    } else if q.contains("what color") || q.contains("what colour") || q.contains("which color") {
        Kind::Colour
    } else if q.starts_with("where")
        || q.contains("which room")
        || q.contains("what room")
        || places(choices)
    {
        Kind::Location
    } else if [
        "is there",
        "are there",
        "do you see",
        "does the house have",
        "can you find",
    ]
    .iter()
    .any(|p| q.contains(p))
    {
        Kind::Existence
    } else if yes_no
        || [
            " on?",
            " off?",
            " open?",
            " closed?",
            "turned on",
            "switched on",
        ]
        .iter()
        .any(|p| q.contains(p))
    {
        Kind::State
    } else {
        Kind::Identification
    }
}

/// A choice that is a real option (HM-EQA pads with "(Do not choose this option)").
fn usable(choice: &str) -> bool {
    !choice.to_lowercase().contains("do not choose")
}

fn number_of(choice: &str) -> Option<usize> {
    choice.split(|c: char| !c.is_alphanumeric()).find_map(|w| {
        w.parse()
            .ok()
            .or_else(|| number_value(w))
            .or_else(|| w.eq_ignore_ascii_case("none").then_some(0))
    })
}

/// Whether the options are places ("In the bathroom", "Next to the TV"), as in HM-EQA's
/// "Where did I leave …" and "Did you see the … anywhere?".
fn places(choices: &[String]) -> bool {
    const PREPOSITIONS: [&str; 8] = [
        "in the", "on the", "by the", "next to", "above", "under", "between", "it is",
    ];
    let usable: Vec<String> = choices
        .iter()
        .filter(|c| usable(c))
        .map(|c| c.trim().to_lowercase())
        .collect();
    usable.len() >= 2
        && usable
            .iter()
            .all(|c| PREPOSITIONS.iter().any(|p| c.starts_with(p)))
}

/// What the baseline concluded: the chosen choice, why, and the objects it rests on.
struct Conclusion<'g> {
    choice: Option<usize>,
    explanation: String,
    evidence: Vec<&'g ObjectNode>,
    /// Whether the answer needs the question's scope (its room, else the house) fully explored:
    /// counts and absence.
    needs_scope_explored: bool,
    /// Whether the answer can be read from the graph at all.
    observable: bool,
}

/// The usable option naming the object nearest to `target` (within 3 m), with that object and
/// its distance.
fn nearest_named<'g>(
    choices: &[String],
    graph: &'g SceneGraph,
    target: &ObjectNode,
) -> Option<(usize, &'g ObjectNode, f64)> {
    const LANDMARK_RANGE_M: f64 = 3.0;
    let at = target.centroid.unwrap_or_default();
    choices
        .iter()
        .enumerate()
        .filter(|(_, c)| usable(c))
        .flat_map(|(i, c)| {
            let text = normal_words(c);
            graph
                .objects
                .iter()
                .filter(move |o| o.id != target.id && mentions(&text, &normalise(&o.label)))
                .map(move |o| {
                    let p = o.centroid.unwrap_or_default();
                    (
                        i,
                        o,
                        ((p.x - at.x).powi(2) + (p.y - at.y).powi(2) + (p.z - at.z).powi(2)).sqrt(),
                    )
                })
        })
        .filter(|(_, _, d)| *d <= LANDMARK_RANGE_M)
        .min_by(|a, b| a.2.total_cmp(&b.2))
}

/// The objects resting on `support`: their bottom within a hand's breadth of its top and their
/// centre over its footprint.
fn resting_on<'g>(graph: &'g SceneGraph, support: &ObjectNode) -> Vec<&'g ObjectNode> {
    const MARGIN_M: f64 = 0.1;
    let Some(base) = support.bounding_box.as_ref() else {
        return Vec::new();
    };
    let (Some(lo), Some(hi)) = (base.min, base.max) else {
        return Vec::new();
    };
    graph
        .objects
        .iter()
        .filter(|o| o.id != support.id)
        .filter(|o| {
            let (Some(c), Some(bottom)) = (o.centroid, o.bounding_box.and_then(|b| b.min)) else {
                return false;
            };
            c.x >= lo.x - MARGIN_M
                && c.x <= hi.x + MARGIN_M
                && c.y >= lo.y - MARGIN_M
                && c.y <= hi.y + MARGIN_M
                && c.z > hi.z - MARGIN_M
                && (bottom.z - hi.z).abs() <= 2.0 * MARGIN_M
        })
        .collect()
}

/// The question's object phrase, without colour words: the words after the first determiner up
/// to a preposition or verb ("Is there a tv stand in the living room?" → "tv stand", "Where is
/// the white towel?" → "towel"). It names the target even before the graph holds the label.
fn object_phrase(question: &[String]) -> Option<String> {
    const DETERMINERS: [&str; 5] = ["a", "an", "the", "many", "any"];
    const ENDS: [&str; 20] = [
        "in", "on", "at", "of", "by", "near", "next", "between", "are", "is", "there", "turned",
        "switched", "open", "closed", "located", "with", "under", "above", "inside",
    ];
    let start = question
        .iter()
        .position(|w| DETERMINERS.contains(&w.as_str()))?
        + 1;
    let phrase: Vec<&str> = question[start..]
        .iter()
        .map(String::as_str)
        .take_while(|w| !ENDS.contains(w))
        .filter(|w| !is_colour_word(w))
        .collect();
    (!phrase.is_empty()).then(|| phrase.join(" "))
}

/// The colour a question qualifies its object with ("the white towel"), longest name first.
fn question_colour(question: &[String]) -> Option<&'static str> {
    PALETTE
        .iter()
        .map(|(name, _)| *name)
        .filter(|name| mentions(question, name))
        .max_by_key(|name| name.len())
}

/// The usable option naming the colour nearest to `rgb`, when options name colours.
fn nearest_colour_option(choices: &[String], rgb: [u32; 3]) -> Option<usize> {
    let distance = |p: [u8; 3]| -> u32 {
        (0..3)
            .map(|c| rgb[c].abs_diff(u32::from(p[c])).pow(2))
            .sum()
    };
    choices
        .iter()
        .enumerate()
        .filter(|(_, c)| usable(c))
        .filter_map(|(i, c)| colour_rgb(&normalise(c)).map(|p| (i, distance(p))))
        .min_by_key(|(_, d)| *d)
        .map(|(i, _)| i)
}

/// The best room type for a room holding `labels` among `candidates`, with its prior score.
fn best_room_type<'c>(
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

/// The answers an open-vocabulary question of `kind` can get from the graph, as options for
/// the multiple-choice rules; empty where the graph cannot answer (object states).
fn open_candidates(kind: Kind, graph: &SceneGraph, scope: &Scope<'_>) -> Vec<String> {
    let distinct = |labels: &mut dyn Iterator<Item = String>| -> Vec<String> {
        let set: BTreeSet<String> = labels.filter(|l| !l.is_empty()).collect();
        set.into_iter().collect()
    };
    match kind {
        Kind::Counting => (0..=MAX_OPEN_COUNT).map(|n| n.to_string()).collect(),
        Kind::Existence => vec!["yes".into(), "no".into()],
        Kind::Location => distinct(
            &mut graph
                .rooms
                .iter()
                .map(|r| scope.room_type(&r.id).to_owned()),
        ),
        Kind::Colour => distinct(&mut graph.objects.iter().map(|o| normalise(&o.color_name))),
        Kind::Identification => distinct(&mut graph.objects.iter().map(|o| normalise(&o.label))),
        Kind::State => Vec::new(),
    }
}

/// The largest count offered as an open-vocabulary answer.
const MAX_OPEN_COUNT: usize = 30;

/// What the question is about, read from its words and the graph.
struct Scope<'g> {
    /// The labels the question mentions, what it asks about first.
    targets: Vec<String>,
    /// The room type the question names, if any.
    room: Option<String>,
    /// Room id → type: from the room's objects under [`ROOM_PRIORS`] (which knows more room
    /// types than the label vocabulary), else its label.
    room_types: BTreeMap<&'g str, String>,
    /// Rooms of the question's type.
    rooms: BTreeSet<&'g str>,
    /// Ids the history already went to.
    visited: BTreeSet<&'g str>,
}

impl<'g> Scope<'g> {
    fn new(request: &'g PlanRequest, graph: &'g SceneGraph) -> Self {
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
    fn holds(&self, object: &ObjectNode) -> bool {
        self.room.is_none() || self.rooms.contains(object.room_id.as_str())
    }

    fn room_type(&self, room_id: &str) -> &str {
        self.room_types.get(room_id).map_or("", String::as_str)
    }

    /// Whether `frontier` opens onto the question's room: in one of its rooms, or near one of
    /// their regions.
    fn borders_room(&self, graph: &SceneGraph, frontier: &FrontierNode) -> bool {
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
    fn explored(&self, graph: &SceneGraph) -> bool {
        match self.room {
            None => graph.frontiers.is_empty(),
            Some(_) => {
                !self.rooms.is_empty()
                    && !graph.frontiers.iter().any(|f| self.borders_room(graph, f))
            }
        }
    }
}

/// The rule-based planner.
#[derive(Debug, Clone)]
pub struct Heuristic {
    config: HeuristicConfig,
}

impl Heuristic {
    pub fn new(config: HeuristicConfig) -> Self {
        Self { config }
    }

    /// Seen from close by, or walked to already (as close as the agent gets).
    fn verified(&self, object: &ObjectNode, scope: &Scope<'_>) -> bool {
        (object.closest_view_m > 0.0 && object.closest_view_m <= self.config.close_view_m)
            || scope.visited.contains(object.id.as_str())
    }

    /// The reply, as the JSON a model would send; the caller validates it like any reply.
    pub fn plan(&self, request: &PlanRequest, graph: &SceneGraph, space: &ActionSpace) -> String {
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
        let conclusion = self.conclude(kind, choices, graph, &matching, &scope);

        // Without a graph nothing counts as explored.
        let explored = request.scene_graph.is_some() && scope.explored(graph);
        let all_verified = !conclusion.evidence.is_empty()
            && conclusion.evidence.iter().all(|o| self.verified(o, &scope));
        let (confidence, reason) = if !conclusion.observable || conclusion.choice.is_none() {
            (
                self.config.unseen_confidence,
                "the scene graph does not hold this answer",
            )
        } else if conclusion.evidence.is_empty() {
            if explored {
                (
                    self.config.verified_confidence,
                    "the question's room (or house) is explored and the target was never seen",
                )
            } else {
                (
                    self.config.unseen_confidence,
                    "the target is not in the graph yet and the question's room (or house) is not explored",
                )
            }
        } else if all_verified && (!conclusion.needs_scope_explored || explored) {
            (
                self.config.verified_confidence,
                "every object the answer rests on was seen from close by",
            )
        } else if all_verified {
            (
                self.config.distant_confidence,
                "more instances may lie in unexplored space",
            )
        } else {
            (
                self.config.distant_confidence,
                "the objects the answer rests on were only seen from afar",
            )
        };
        let is_confident = confidence >= self.config.verified_confidence;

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

    fn conclude<'g>(
        &self,
        kind: Kind,
        choices: &[String],
        graph: &'g SceneGraph,
        matching: &[&'g ObjectNode],
        scope: &Scope<'_>,
    ) -> Conclusion<'g> {
        let find = |pred: &dyn Fn(&str) -> bool| choices.iter().position(|c| usable(c) && pred(c));
        let mut conclusion = Conclusion {
            choice: None,
            explanation: String::new(),
            evidence: matching.to_vec(),
            needs_scope_explored: false,
            observable: true,
        };
        match kind {
            Kind::Counting => {
                let n = matching.len();
                conclusion.needs_scope_explored = true;
                conclusion.choice = find(&|c| number_of(c) == Some(n)).or_else(|| {
                    choices
                        .iter()
                        .enumerate()
                        .filter(|(_, c)| usable(c))
                        .filter_map(|(i, c)| number_of(c).map(|k| (i, k.abs_diff(n))))
                        .min_by_key(|(_, d)| *d)
                        .map(|(i, _)| i)
                });
                conclusion.explanation = format!("the graph holds {n} matching object(s)");
            }
            Kind::Existence => {
                let found = !matching.is_empty();
                conclusion.needs_scope_explored = !found;
                let yes = |c: &str| c.trim().to_lowercase().starts_with("yes");
                conclusion.choice = if found {
                    find(&yes)
                } else {
                    find(&|c| !yes(c))
                };
                conclusion.explanation = if found {
                    format!("{} is in the graph", matching[0].id)
                } else {
                    "no matching object is in the graph".into()
                };
            }
            Kind::Location => {
                if let Some(object) = matching.first() {
                    // The room's type from its objects, else its label.
                    let label = graph
                        .rooms
                        .iter()
                        .find(|r| r.id == object.room_id)
                        .map(|r| normalise(&r.label))
                        .unwrap_or_default();
                    let room = scope.room_type(&object.room_id).to_owned();
                    conclusion.choice = [&room, &label]
                        .into_iter()
                        .filter(|r| !r.is_empty())
                        .find_map(|r| {
                            find(&|c| mentions(&normal_words(c), r) || normalise(c) == *r)
                        });
                    conclusion.evidence = vec![object];
                    // "Next to the TV": the option naming the object nearest the target.
                    if conclusion.choice.is_none()
                        && let Some((i, landmark, d)) = nearest_named(choices, graph, object)
                    {
                        conclusion.choice = Some(i);
                        conclusion.evidence.push(landmark);
                        conclusion.explanation = format!(
                            "{} is {d:.1} m from {} ({})",
                            object.id, landmark.id, landmark.label
                        );
                        return conclusion;
                    }
                    conclusion.explanation = format!(
                        "{} is in {} ({})",
                        object.id,
                        object.room_id,
                        if room.is_empty() { "untyped" } else { &room }
                    );
                } else {
                    conclusion.explanation = "the object is not in the graph yet".into();
                }
            }
            Kind::Colour => {
                // The most observed instance: its mean colour is the steadiest.
                if let Some(object) = matching
                    .iter()
                    .filter(|o| !o.color_name.is_empty())
                    .max_by_key(|o| o.observation_count)
                {
                    let colour = normalise(&object.color_name);
                    conclusion.choice = find(&|c| normalise(c) == colour).or_else(|| {
                        nearest_colour_option(
                            choices,
                            [object.color_r, object.color_g, object.color_b],
                        )
                    });
                    conclusion.evidence = vec![object];
                    conclusion.explanation = format!("{} looks {colour}", object.id);
                } else {
                    conclusion.explanation =
                        "no matching object with a colour is in the graph".into();
                }
            }
            Kind::State => {
                conclusion.observable = false;
                conclusion.explanation =
                    "object states are not in the scene graph; the baseline cannot read them"
                        .into();
            }
            Kind::Identification => {
                // "What is on the table?": the option naming what rests on the target.
                if let Some(support) = matching.first() {
                    let on = resting_on(graph, support);
                    let named = choices
                        .iter()
                        .enumerate()
                        .filter(|(_, c)| usable(c))
                        .find_map(|(i, c)| {
                            let text = normal_words(c);
                            let items: Vec<&'g ObjectNode> = on
                                .iter()
                                .copied()
                                .filter(|o| mentions(&text, &normalise(&o.label)))
                                .collect();
                            (!items.is_empty()).then_some((i, items))
                        });
                    if let Some((i, items)) = named {
                        conclusion.choice = Some(i);
                        conclusion.explanation = format!(
                            "{} ({}) rests on {} ({})",
                            items[0].id, items[0].label, support.id, support.label
                        );
                        conclusion.evidence = std::iter::once(*support).chain(items).collect();
                        return conclusion;
                    }
                }
                // The option whose label is present (in the question's room when it names one).
                let present: Vec<(usize, &'g ObjectNode)> = choices
                    .iter()
                    .enumerate()
                    .filter(|(_, c)| usable(c))
                    .filter_map(|(i, c)| {
                        let label = normalise(c);
                        graph
                            .objects
                            .iter()
                            .filter(|o| scope.holds(o))
                            .find(|o| {
                                let l = normalise(&o.label);
                                !l.is_empty() && (l == label || mentions(&normal_words(c), &l))
                            })
                            .map(|o| (i, o))
                    })
                    .collect();
                if let [(i, object)] = present[..] {
                    conclusion.choice = Some(i);
                    conclusion.evidence = vec![object];
                    conclusion.explanation = format!(
                        "{} ({}) is the only option present",
                        object.id, object.label
                    );
                } else if let Some((i, object)) = present.first() {
                    conclusion.choice = Some(*i);
                    conclusion.evidence = vec![*object];
                    conclusion.observable = false;
                    conclusion.explanation =
                        format!("{} options are present; the first is taken", present.len());
                } else {
                    conclusion.explanation = "none of the options is in the graph yet".into();
                }
            }
        }
        conclusion
    }

    fn next_step(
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
        //    as close as the agent gets.
        let mut unverified: Vec<&&ObjectNode> = evidence
            .iter()
            .filter(|o| !self.verified(o, scope) && space.room_of(&o.id).is_some())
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

    /// The label of a room from its objects under [`ROOM_PRIORS`], as the JSON a model would
    /// send; `None` when no object is evidence for any allowed label.
    pub fn label_room(&self, object_labels: &[String], vocabulary: &[String]) -> Option<String> {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phrases_are_matched_as_whole_normalised_words() {
        assert!(mentions(
            &normal_words("How many chairs are at the dining table?"),
            "dining table"
        ));
        assert!(!mentions(&normal_words("a tablet"), "table"));
    }

    #[test]
    fn questions_are_classified() {
        let yn = vec!["Yes".to_string(), "No".to_string()];
        assert_eq!(classify("How many chairs are there?", &[]), Kind::Counting);
        assert_eq!(classify("Is there a piano?", &yn), Kind::Existence);
        assert_eq!(classify("Where is the kettle?", &[]), Kind::Location);
        assert_eq!(classify("What color is the couch?", &[]), Kind::Colour);
        assert_eq!(classify("Is the tv on?", &yn), Kind::State);
        assert_eq!(
            classify("What is next to the bed?", &[]),
            Kind::Identification
        );
    }

    #[test]
    fn numbers_are_read_from_digits_and_words() {
        assert_eq!(number_of("3"), Some(3));
        assert_eq!(number_of("Two chairs"), Some(2));
        assert_eq!(number_of("None"), Some(0));
        assert_eq!(number_of("many"), None);
    }

    #[test]
    fn rooms_are_labelled_by_their_most_specific_objects() {
        let h = Heuristic::new(HeuristicConfig::default());
        let vocabulary: Vec<String> = crate::config::REFERENCE_ROOM_LABELS
            .map(String::from)
            .to_vec();
        let label = |objects: &[&str]| {
            let objects: Vec<String> = objects.iter().map(|s| (*s).to_owned()).collect();
            h.label_room(&objects, &vocabulary)
                .map(|reply| crate::validate::validate_label(&reply, &vocabulary).unwrap())
        };
        assert_eq!(
            label(&["sink", "toilet", "towel"]).as_deref(),
            Some("bathroom")
        );
        assert_eq!(
            label(&["sink", "stove", "Refrigerator"]).as_deref(),
            Some("kitchen")
        );
        assert_eq!(label(&["bed", "lamp"]).as_deref(), Some("bedroom"));
        assert_eq!(label(&["Sofa", "tv"]).as_deref(), Some("living room"));
        assert_eq!(label(&["spaceship"]), None);
    }

    use grapheqa_proto::v1::{
        Box3, FrontierNode, GotoObjectStep, PlannerStep, RegionNode, RoomNode, Vec3,
    };

    fn v(x: f64, y: f64, z: f64) -> Vec3 {
        Vec3 { x, y, z }
    }

    /// An object of `size_m` centred at (x, y, z), seen from 3 m away.
    fn object(id: &str, label: &str, room: &str, at: [f64; 3], size_m: f64) -> ObjectNode {
        let h = size_m / 2.0;
        ObjectNode {
            id: id.into(),
            label: label.into(),
            centroid: Some(v(at[0], at[1], at[2])),
            bounding_box: Some(Box3 {
                min: Some(v(at[0] - h, at[1] - h, at[2] - h)),
                max: Some(v(at[0] + h, at[1] + h, at[2] + h)),
            }),
            color_name: "gray".into(),
            color_r: 128,
            color_g: 128,
            color_b: 130,
            observation_count: 5,
            closest_view_m: 3.0,
            room_id: room.into(),
            ..Default::default()
        }
    }

    fn room(id: &str, label: &str, x: f64) -> RoomNode {
        RoomNode {
            id: id.into(),
            label: label.into(),
            centroid: Some(v(x, 0.0, 0.0)),
            ..Default::default()
        }
    }

    fn region(id: &str, room: &str, x: f64) -> RegionNode {
        RegionNode {
            id: id.into(),
            position: Some(v(x, 0.0, 0.0)),
            room_id: room.into(),
            ..Default::default()
        }
    }

    fn frontier(id: &str, x: f64) -> FrontierNode {
        FrontierNode {
            id: id.into(),
            position: Some(v(x, 0.0, 0.0)),
            unexplored_area_m2: 4.0,
            ..Default::default()
        }
    }

    /// A living room at x = 0 (couch, tv) and, at x = 6, a room the label vocabulary called
    /// a bathroom that holds a washing machine and a dryer (a laundry room) with a towel.
    fn house() -> SceneGraph {
        SceneGraph {
            version: 1,
            rooms: vec![
                room("room_0", "living room", 0.0),
                room("room_1", "bathroom", 6.0),
            ],
            regions: vec![
                region("region_0", "room_0", 0.0),
                region("region_1", "room_1", 6.0),
            ],
            objects: vec![
                object("object_0", "couch", "room_0", [0.0, 1.0, 0.4], 0.8),
                object("object_1", "tv", "room_0", [0.5, -1.0, 0.9], 0.5),
                object(
                    "object_2",
                    "washing machine",
                    "room_1",
                    [6.0, 1.0, 0.4],
                    0.8,
                ),
                object("object_3", "clothes dryer", "room_1", [6.8, 1.0, 0.4], 0.8),
                object("object_4", "towel", "room_1", [6.0, -1.0, 0.9], 0.3),
            ],
            frontiers: vec![frontier("frontier_0", 12.0)],
            agent: Some(grapheqa_proto::v1::AgentNode {
                position: Some(v(0.0, 0.0, 0.0)),
                ..Default::default()
            }),
            ..Default::default()
        }
    }

    /// The baseline's answer letter, confidence and first step for `question`.
    fn ask(
        graph: &SceneGraph,
        question: &str,
        choices: &[&str],
        history: Vec<HistoryEntry>,
    ) -> (String, f64, Value) {
        let choices: Vec<String> = choices.iter().map(|c| (*c).to_owned()).collect();
        let request = PlanRequest {
            question: question.into(),
            choices: choices.clone(),
            scene_graph: Some(graph.clone()),
            history,
            ..Default::default()
        };
        let space = ActionSpace::new(graph, &choices).unwrap();
        let reply: Value = serde_json::from_str(
            &Heuristic::new(HeuristicConfig::default()).plan(&request, graph, &space),
        )
        .unwrap();
        (
            reply["answer"]["answer"].as_str().unwrap().to_owned(),
            reply["answer"]["confidence_level"].as_f64().unwrap(),
            reply["steps"][0].clone(),
        )
    }

    use grapheqa_proto::v1::HistoryEntry;

    #[test]
    fn open_vocabulary_questions_get_answers_in_words() {
        let graph = house();
        let answer = |question: &str| ask(&graph, question, &[], vec![]).0;
        assert_eq!(
            answer("How many towels are there in the laundry room?"),
            "1"
        );
        assert_eq!(answer("How many chairs are there?"), "0");
        assert_eq!(answer("Is there a tv in the living room?"), "yes");
        assert_eq!(answer("Is there a tv in the bathroom?"), "no");
        assert_eq!(answer("Where is the towel?"), "laundry room");
        assert_eq!(
            answer("What color is the couch?"),
            normalise(&graph.objects[0].color_name)
        );
        // Object states are not in the graph: no answer is invented.
        assert_eq!(answer("Is the tv on?"), "unknown");
    }

    #[test]
    fn object_phrases_name_the_target_without_colours() {
        let phrase = |q: &str| object_phrase(&normal_words(q));
        assert_eq!(
            phrase("Is there a tv stand in the living room?").as_deref(),
            Some("tv stand")
        );
        assert_eq!(
            phrase("How many towels are there in the bathroom?").as_deref(),
            Some("towel")
        );
        assert_eq!(
            phrase("Where is the white towel?").as_deref(),
            Some("towel")
        );
        assert_eq!(
            phrase("Is the lamp in the dining room turned on?").as_deref(),
            Some("lamp")
        );
        assert_eq!(
            question_colour(&normal_words("Where is the dark blue pillow?")),
            Some("dark blue")
        );
    }

    #[test]
    fn only_the_named_room_counts_and_rooms_are_typed_by_their_objects() {
        let graph = house();
        let yes_no = ["Yes", "No", "(Do not choose this option)"];
        // The tv is in the living room, not the bathroom: no, but the house is not explored.
        let (answer, confidence, _) =
            ask(&graph, "Is there a tv in the bathroom?", &yes_no, vec![]);
        assert_eq!(answer, "B");
        assert!(confidence < 0.9, "{confidence}");
        // room_1 is typed a laundry room from its machines, whatever its label says.
        let (answer, _, _) = ask(
            &graph,
            "Where is the towel?",
            &["In the bathroom", "In the laundry room", "In the kitchen"],
            vec![],
        );
        assert_eq!(answer, "B");
        let (answer, _, _) = ask(
            &graph,
            "How many towels are there in the laundry room?",
            &["None", "One", "Two"],
            vec![],
        );
        assert_eq!(answer, "B");
        // The tv stand is not in the graph's labels yet: its phrase still names it, so the tv
        // does not stand in for it.
        let (answer, _, _) = ask(
            &graph,
            "Is there a tv stand in the living room?",
            &yes_no,
            vec![],
        );
        assert_eq!(answer, "B");
    }

    #[test]
    fn absence_is_confident_once_the_named_room_has_no_frontier() {
        let mut graph = house();
        let yes_no = ["Yes", "No"];
        // The frontier opens onto the living room: keep exploring, towards it.
        graph.frontiers = vec![frontier("frontier_0", 1.0), frontier("frontier_1", 12.0)];
        let (answer, confidence, step) = ask(
            &graph,
            "Is there a bed in the living room?",
            &yes_no,
            vec![],
        );
        assert_eq!((answer.as_str(), confidence < 0.9), ("B", true));
        assert_eq!(step["frontier_id"], "frontier_0", "{step}");
        // Only a frontier far from it: the living room is explored, and has no bed.
        graph.frontiers = vec![frontier("frontier_1", 12.0)];
        let (answer, confidence, _) = ask(
            &graph,
            "Is there a bed in the living room?",
            &yes_no,
            vec![],
        );
        assert_eq!(answer, "B");
        assert!(confidence >= 0.9, "{confidence}");
        // A room the graph has not found yet is never explored.
        let (_, confidence, _) = ask(&graph, "Is there a bed in the bedroom?", &yes_no, vec![]);
        assert!(confidence < 0.9, "{confidence}");
    }

    #[test]
    fn an_object_walked_to_counts_as_seen_and_is_not_chosen_again() {
        let graph = house();
        let question = "Is there a tv in the living room?";
        let (answer, confidence, step) = ask(&graph, question, &["Yes", "No"], vec![]);
        assert_eq!((answer.as_str(), confidence < 0.9), ("A", true));
        assert_eq!(step["object_id"], "object_1");
        let walked = HistoryEntry {
            action: Some(PlannerStep {
                step: Some(Step::GotoObject(GotoObjectStep {
                    room_id: "room_0".into(),
                    object_id: "object_1".into(),
                    ..Default::default()
                })),
            }),
            ..Default::default()
        };
        let (answer, confidence, step) = ask(&graph, question, &["Yes", "No"], vec![walked]);
        assert_eq!(answer, "A");
        assert!(confidence >= 0.9, "{confidence}");
        assert_ne!(step["object_id"], "object_1", "{step}");
    }

    #[test]
    fn what_rests_on_a_support_and_colours_by_mean_rgb() {
        let mut graph = house();
        let mut table = object("object_5", "coffee table", "room_0", [1.0, 0.0, 0.2], 0.4);
        table.closest_view_m = 1.0;
        let mut cup = object("object_6", "cup", "room_0", [1.0, 0.0, 0.45], 0.1);
        cup.closest_view_m = 1.0;
        graph.objects.extend([table, cup]);
        let (answer, _, _) = ask(
            &graph,
            "What is on the coffee table?",
            &["A book", "A cup", "A vase", "A couch"],
            vec![],
        );
        // "A couch" is present in the room too; the cup is the one resting on the table.
        assert_eq!(answer, "B");
        // A dim red couch whose colour name came out "dark brown": the nearest option is red.
        let couch = &mut graph.objects[0];
        couch.color_name = "dark brown".into();
        (couch.color_r, couch.color_g, couch.color_b) = (120, 40, 36);
        let (answer, _, _) = ask(
            &graph,
            "What color is the couch?",
            &["Blue", "Red", "Green", "White"],
            vec![],
        );
        assert_eq!(answer, "B");
    }
}
