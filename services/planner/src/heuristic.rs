//! The heuristic baseline: a transparent rule-based planner over the same inputs a VLM gets, with
//! no network and no model. It is a baseline, not a VLM; its replies say so and go through the
//! same schema validation as a model's.
//!
//! * Answer: the question is classified (counting, existence, location, colour, state,
//!   identification) and answered from the graph's labels, counts, colour names and rooms.
//! * Confidence rises only once the objects the answer rests on were seen from close by
//!   (`closest_view_m <= close_view_m`); counting and "it is not there" also need every frontier
//!   explored. State (on/off, open/closed) is not in the scene graph, so state questions stay
//!   unconfident: the baseline walks to the object but cannot read its state.
//! * Action, room first: the nearest evidence object not yet seen from close by; else the
//!   frontier whose linked objects are most related to the question under a small room
//!   co-occurrence prior ([`ROOM_PRIORS`]); else the most related unvisited object. Actions already
//!   in the history are avoided while others remain.

use std::collections::BTreeSet;

use grapheqa_proto::v1::{HistoryEntry, ObjectNode, PlanRequest, SceneGraph, planner_step::Step};
use serde_json::{Value, json};

use crate::{config::HeuristicConfig, schema::ActionSpace};

/// Which objects each room type typically holds: the co-occurrence prior behind frontier choice
/// and room labelling. Labels are singular and lower case, as [`normalise`] makes them.
pub const ROOM_PRIORS: &[(&str, &[&str])] = &[
    (
        "kitchen",
        &[
            "stove",
            "oven",
            "refrigerator",
            "microwave",
            "sink",
            "kettle",
            "pan",
            "pot",
            "toaster",
            "dishwasher",
            "counter",
            "cabinet",
            "cup",
            "bottle",
            "plate",
            "bowl",
        ],
    ),
    (
        "bathroom",
        &[
            "toilet",
            "bathtub",
            "shower",
            "sink",
            "towel",
            "mirror",
            "toothbrush",
            "soap",
        ],
    ),
    (
        "bedroom",
        &[
            "bed",
            "pillow",
            "nightstand",
            "wardrobe",
            "dresser",
            "lamp",
            "blanket",
        ],
    ),
    (
        "living room",
        &[
            "couch",
            "armchair",
            "tv",
            "coffee table",
            "cushion",
            "rug",
            "fireplace",
            "plant",
            "lamp",
            "picture",
        ],
    ),
    (
        "dining room",
        &["dining table", "chair", "table", "plate", "vase", "bowl"],
    ),
    (
        "office",
        &[
            "desk",
            "laptop",
            "computer",
            "monitor",
            "keyboard",
            "office chair",
            "printer",
            "book",
            "shelf",
        ],
    ),
    (
        "study room",
        &["desk", "book", "bookshelf", "shelf", "lamp", "laptop"],
    ),
    ("garage", &["car", "bicycle", "tool", "toolbox", "box"]),
    ("workshop", &["workbench", "tool", "toolbox", "drill"]),
    ("closet", &["clothes", "shoe", "hanger", "box"]),
    ("lobby", &["bench", "coat rack", "door"]),
    ("staircase", &["stairs", "railing"]),
    ("patio", &["grill", "umbrella", "outdoor chair"]),
    ("porch", &["bench", "door"]),
    ("laboratory", &["microscope", "lab bench"]),
    ("laundry room", &["washing machine", "dryer", "basket"]),
];

/// The word pairs treated as one.
const SYNONYMS: &[(&str, &str)] = &[
    ("sofa", "couch"),
    ("fridge", "refrigerator"),
    ("television", "tv"),
    ("colour", "color"),
    ("wc", "toilet"),
];

const NUMBER_WORDS: [&str; 13] = [
    "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
    "eleven", "twelve",
];

/// Lower case, singular, synonyms merged: "Sofas" → "couch".
fn normalise_word(word: &str) -> String {
    let w = word.to_lowercase();
    let singular = if let Some(stem) = w.strip_suffix("ies").filter(|s| s.len() > 1) {
        format!("{stem}y")
    } else if ["ches", "shes", "xes", "sses"]
        .iter()
        .any(|s| w.ends_with(s))
    {
        w[..w.len() - 2].to_owned()
    } else if w.len() > 2 && w.ends_with('s') && !["ss", "us", "is"].iter().any(|s| w.ends_with(s))
    {
        w[..w.len() - 1].to_owned()
    } else {
        w
    };
    SYNONYMS
        .iter()
        .find(|(from, _)| *from == singular)
        .map_or(singular, |(_, to)| (*to).to_owned())
}

/// The normalised words of `text`.
fn words(text: &str) -> Vec<String> {
    text.split(|c: char| !c.is_alphanumeric())
        .filter(|w| !w.is_empty())
        .map(normalise_word)
        .collect()
}

/// A label in its normalised form: "Dining Tables" → "dining table".
pub fn normalise(label: &str) -> String {
    words(label).join(" ")
}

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

fn room_types_of(label: &str) -> impl Iterator<Item = &'static str> + '_ {
    ROOM_PRIORS
        .iter()
        .filter(move |(_, objects)| objects.contains(&label))
        .map(|(room, _)| *room)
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
            .or_else(|| NUMBER_WORDS.iter().position(|n| w.eq_ignore_ascii_case(n)))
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
    /// Whether the answer needs the whole house explored (counts, absence).
    needs_complete_map: bool,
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
            let text = words(c);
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

/// The rule-based planner.
#[derive(Debug, Clone)]
pub struct Heuristic {
    config: HeuristicConfig,
}

impl Heuristic {
    pub fn new(config: HeuristicConfig) -> Self {
        Self { config }
    }

    fn close(&self, object: &ObjectNode) -> bool {
        object.closest_view_m > 0.0 && object.closest_view_m <= self.config.close_view_m
    }

    /// The reply, as the JSON a model would send; the caller validates it like any reply.
    pub fn plan(&self, request: &PlanRequest, graph: &SceneGraph, space: &ActionSpace) -> String {
        let question = words(&request.question);
        let mut vocabulary: BTreeSet<String> =
            graph.objects.iter().map(|o| normalise(&o.label)).collect();
        vocabulary.extend(
            ROOM_PRIORS
                .iter()
                .flat_map(|(_, objects)| objects.iter().map(|o| (*o).to_owned())),
        );
        // The labels the question mentions, in the order it mentions them; a label inside a
        // longer one ("table" in "dining table") is dropped. The first is what the question asks
        // about ("How many chairs are at the dining table?" counts chairs).
        let mentioned: Vec<String> = vocabulary
            .into_iter()
            .filter(|l| mentions(&question, l))
            .collect();
        let mut targets: Vec<String> = mentioned
            .iter()
            .filter(|t| {
                !mentioned
                    .iter()
                    .any(|other| other != *t && mentions(&words(other), t))
            })
            .cloned()
            .collect();
        targets.sort_by_key(|t| first_mention(&question, t));
        let room_names: BTreeSet<String> = graph
            .rooms
            .iter()
            .map(|r| normalise(&r.label))
            .filter(|l| !l.is_empty())
            .chain(ROOM_PRIORS.iter().map(|(room, _)| (*room).to_owned()))
            .collect();
        let question_room = room_names.iter().find(|r| mentions(&question, r)).cloned();
        // Objects in the question's room when it names one whose label the graph carries.
        let rooms_named: BTreeSet<&str> = graph
            .rooms
            .iter()
            .filter(|r| question_room.as_deref() == Some(normalise(&r.label).as_str()))
            .map(|r| r.id.as_str())
            .collect();
        let in_scope =
            |o: &&ObjectNode| rooms_named.is_empty() || rooms_named.contains(o.room_id.as_str());
        let matching: Vec<&ObjectNode> = graph
            .objects
            .iter()
            .filter(|o| targets.first() == Some(&normalise(&o.label)))
            .filter(in_scope)
            .collect();

        let kind = classify(&request.question, &request.choices);
        let conclusion = self.conclude(kind, request, graph, &matching, in_scope);

        // No frontier left means the house is explored, unless no graph was sent at all.
        let no_frontiers = request.scene_graph.is_some() && graph.frontiers.is_empty();
        let all_close =
            !conclusion.evidence.is_empty() && conclusion.evidence.iter().all(|o| self.close(o));
        let (confidence, reason) = if !conclusion.observable || conclusion.choice.is_none() {
            (
                self.config.unseen_confidence,
                "the scene graph does not hold this answer",
            )
        } else if conclusion.evidence.is_empty() {
            if no_frontiers {
                (
                    self.config.verified_confidence,
                    "the whole house is explored and the target was never seen",
                )
            } else {
                (
                    self.config.unseen_confidence,
                    "the target is not in the graph yet and unexplored space remains",
                )
            }
        } else if all_close && (!conclusion.needs_complete_map || no_frontiers) {
            (
                self.config.verified_confidence,
                "every object the answer rests on was seen from close by",
            )
        } else if all_close {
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

        let answer = match conclusion.choice {
            Some(i) => ActionSpace::letter(i).map(String::from).unwrap_or_default(),
            None if space.answer_letters.is_empty() => "unknown".into(),
            // No rule applied: the first real option, with the unseen confidence.
            None => request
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
                if targets.is_empty() { "none recognised".to_owned() } else { targets.join(", ") },
                question_room.as_ref().map(|r| format!(" in the {r}")).unwrap_or_default(),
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
            let step = self.next_step(
                graph,
                space,
                &request.history,
                &conclusion.evidence,
                &targets,
                question_room.as_deref(),
            );
            reply["steps"] = json!(step.into_iter().collect::<Vec<_>>());
        }
        reply.to_string()
    }

    fn conclude<'g>(
        &self,
        kind: Kind,
        request: &PlanRequest,
        graph: &'g SceneGraph,
        matching: &[&'g ObjectNode],
        in_scope: impl Fn(&&ObjectNode) -> bool,
    ) -> Conclusion<'g> {
        let choices = &request.choices;
        let find = |pred: &dyn Fn(&str) -> bool| choices.iter().position(|c| usable(c) && pred(c));
        let room_label = |room_id: &str| {
            graph
                .rooms
                .iter()
                .find(|r| r.id == room_id)
                .map(|r| normalise(&r.label))
                .unwrap_or_default()
        };
        let mut conclusion = Conclusion {
            choice: None,
            explanation: String::new(),
            evidence: matching.to_vec(),
            needs_complete_map: false,
            observable: true,
        };
        match kind {
            Kind::Counting => {
                let n = matching.len();
                conclusion.needs_complete_map = true;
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
                conclusion.needs_complete_map = !found;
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
                    let room = room_label(&object.room_id);
                    let text = |c: &str| normalise(c);
                    conclusion.choice = (!room.is_empty())
                        .then(|| find(&|c| mentions(&words(c), &room) || text(c) == room))
                        .flatten();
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
                        if room.is_empty() { "unlabelled" } else { &room }
                    );
                } else {
                    conclusion.explanation = "the object is not in the graph yet".into();
                }
            }
            Kind::Colour => {
                if let Some(object) = matching.iter().find(|o| !o.color_name.is_empty()) {
                    let colour = normalise(&object.color_name);
                    conclusion.choice = find(&|c| mentions(&words(c), &colour));
                    conclusion.evidence = vec![object];
                    conclusion.explanation = format!("{} is {colour}", object.id);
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
                            .filter(|o| in_scope(o))
                            .find(|o| {
                                let l = normalise(&o.label);
                                !l.is_empty() && (l == label || mentions(&words(c), &l))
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
        history: &[HistoryEntry],
        evidence: &[&ObjectNode],
        targets: &[String],
        question_room: Option<&str>,
    ) -> Option<Value> {
        let visited: BTreeSet<&str> = history
            .iter()
            .filter_map(|h| h.action.as_ref()?.step.as_ref())
            .map(|step| match step {
                Step::GotoObject(s) => s.object_id.as_str(),
                Step::GotoFrontier(s) => s.frontier_id.as_str(),
            })
            .collect();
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

        // 1. Verify the evidence from close by, nearest first.
        let mut unverified: Vec<&&ObjectNode> = evidence
            .iter()
            .filter(|o| !self.close(o) && space.room_of(&o.id).is_some())
            .collect();
        unverified.sort_by(|a, b| distance(a.centroid).total_cmp(&distance(b.centroid)));
        let pick = unverified
            .iter()
            .find(|o| !visited.contains(o.id.as_str()))
            .or(unverified.first());
        if let Some(object) = pick {
            return object_step(
                object,
                "is what the answer rests on and has not been seen from close by",
            );
        }

        // 2. The frontier whose linked objects relate most to the question.
        let label_of = |id: &str| {
            graph
                .objects
                .iter()
                .find(|o| o.id == id)
                .map(|o| normalise(&o.label))
        };
        let score = |f: &grapheqa_proto::v1::FrontierNode| {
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
                    "{} links to {} (relatedness {:.1}) and borders {:.1} m2 unexplored.",
                    frontier.id,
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
        let mut best: Option<(&String, f64)> = None;
        for room in vocabulary {
            let room_norm = normalise(room);
            let mut score = 0.0;
            for label in &labels {
                let types: Vec<&str> = room_types_of(label).collect();
                if types.contains(&room_norm.as_str()) {
                    // An object typical of few room types is stronger evidence.
                    score += 1.0 / types.len() as f64;
                }
            }
            if score > 0.0 && best.is_none_or(|(_, s)| score > s) {
                best = Some((room, score));
            }
        }
        let (label, score) = best?;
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
    fn words_are_singular_lower_case_and_merged() {
        assert_eq!(normalise("Sofas"), "couch");
        assert_eq!(normalise("Dining Tables"), "dining table");
        assert_eq!(normalise("shelves"), "shelve");
        assert_eq!(normalise("glasses"), "glass");
        assert_eq!(normalise("bus"), "bus");
        assert_eq!(normalise("TVs"), "tv");
        assert!(mentions(
            &words("How many chairs are at the dining table?"),
            "dining table"
        ));
        assert!(!mentions(&words("a tablet"), "table"));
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
}
