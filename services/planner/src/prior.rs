//! The blind prior: the floor a method must beat. It answers from the question's words and
//! its options alone, never sees the scene graph or the images and never explores: its first
//! reply is final (confident, no steps). It uses only the common-sense tables of
//! `grapheqa-core` ([`ROOM_PRIORS`], the colour palette, number words), as any planner could:
//!
//! * existence: yes when the object is typical of the named room, else no;
//! * counting: the option nearest to a small count (one, then two);
//! * location: the room type the object is most typical of;
//! * "what is on": the object that shares most room types with the support;
//! * colour: the most common colour names first (white, black, gray, brown, …);
//! * state: doors are open, appliances and lights are off.
//!
//! Its confidence is its chance of being right with nothing seen: one over the real options.

use grapheqa_core::vocabulary::{ROOM_PRIORS, normal_words, normalise};
use grapheqa_proto::v1::PlanRequest;
use serde_json::json;

use crate::heuristic::question::{Kind, classify, mentions, number_of, object_phrase, usable};
use crate::schema::ActionSpace;

/// Colour names in the order the prior prefers them: the usual colours of furniture and
/// appliances first.
const COLOUR_ORDER: [&str; 17] = [
    "white",
    "black",
    "gray",
    "brown",
    "beige",
    "silver",
    "dark brown",
    "blue",
    "red",
    "green",
    "dark blue",
    "yellow",
    "light blue",
    "dark green",
    "orange",
    "pink",
    "purple",
];

/// The question-only planner.
#[derive(Debug, Clone, Default)]
pub(crate) struct Prior;

impl Prior {
    /// The reply, as the JSON a model would send; the caller validates it like any reply.
    pub(crate) fn plan(&self, request: &PlanRequest, space: &ActionSpace) -> String {
        let kind = classify(&request.question, &request.choices);
        let (choice, rule) = choose(kind, &request.question, &request.choices);
        let real = request.choices.iter().filter(|c| usable(c)).count().max(1);
        let answer = match choice {
            Some(i) => ActionSpace::letter(i).map_or_else(|| "A".into(), String::from),
            None if space.answer_letters.is_empty() => "unknown".into(),
            None => "A".into(),
        };
        let mut reply = json!({
            "image_description": "The blind prior does not look at images.",
            "scene_graph_description": "The blind prior does not look at the scene graph.",
            "answer": {
                "explanation_answer": format!("Blind prior ({kind:?} question): {rule}."),
                "answer": answer,
                "explanation_confidence": "The chance of a guess from the question alone.",
                "confidence_level": 1.0 / real as f64,
                "is_confident": true,
            },
        });
        if space.offers_objects() || space.offers_frontiers() {
            reply["steps"] = json!([]);
        }
        reply.to_string()
    }
}

/// The index of the usable option with the highest `score` (the first on a tie).
fn best(choices: &[String], score: impl Fn(&str) -> i64) -> Option<usize> {
    choices
        .iter()
        .enumerate()
        .filter(|(_, c)| usable(c))
        .map(|(i, c)| (i, score(c)))
        .fold(None, |acc: Option<(usize, i64)>, (i, s)| match acc {
            Some((_, t)) if t >= s => acc,
            _ => Some((i, s)),
        })
        .map(|(i, _)| i)
}

/// How typical `object` is of `room` under [`ROOM_PRIORS`]: 0 when not listed, else one more
/// than its weight.
fn typicality(room: &str, object: &str) -> i64 {
    ROOM_PRIORS
        .iter()
        .filter(|(r, _)| *r == room)
        .flat_map(|(_, objects)| objects.iter())
        .find(|(o, _)| *o == object)
        .map_or(0, |(_, w)| 1 + i64::from(*w))
}

/// The room types of [`ROOM_PRIORS`] that `text` names.
fn rooms_named(text: &[String]) -> Vec<&'static str> {
    ROOM_PRIORS
        .iter()
        .map(|(room, _)| *room)
        .filter(|room| mentions(text, room))
        .collect()
}

/// The option the prior picks for a question of `kind`, and the rule it used.
fn choose(kind: Kind, question: &str, choices: &[String]) -> (Option<usize>, &'static str) {
    let words = normal_words(question);
    let object = object_phrase(&words)
        .map(|o| normalise(&o))
        .unwrap_or_default();
    let yes = |c: &str| c.trim().to_lowercase().starts_with("yes");
    match kind {
        Kind::Existence => {
            let rooms = rooms_named(&words);
            let typical = rooms.is_empty() || rooms.iter().any(|r| typicality(r, &object) > 0);
            (
                best(choices, |c| i64::from(yes(c) == typical)),
                "yes when the object is typical of the room",
            )
        }
        Kind::Counting => (
            best(choices, |c| {
                number_of(c).map_or(i64::MIN, |n| -(4 * n as i64 - 5).abs())
            }),
            "the option nearest to a small count",
        ),
        Kind::Location => (
            best(choices, |c| {
                rooms_named(&normal_words(c))
                    .iter()
                    .map(|r| typicality(r, &object))
                    .max()
                    .unwrap_or(0)
            }),
            "the room type the object is most typical of",
        ),
        Kind::Colour => (
            best(choices, |c| {
                let c = normalise(c);
                COLOUR_ORDER
                    .iter()
                    .position(|name| *name == c)
                    .map_or(i64::MIN, |p| -(p as i64))
            }),
            "the most common colour name offered",
        ),
        Kind::State => {
            let open = words.iter().any(|w| w == "open");
            let door = mentions(&words, "door");
            (
                best(choices, |c| i64::from(yes(c) == (open && door))),
                "doors are open, appliances and lights are off",
            )
        }
        Kind::Identification => {
            let support_rooms: Vec<&str> = ROOM_PRIORS
                .iter()
                .filter(|(room, _)| typicality(room, &object) > 0)
                .map(|(room, _)| *room)
                .collect();
            (
                best(choices, |c| {
                    let words: Vec<String> = normal_words(c)
                        .into_iter()
                        .filter(|w| !["a", "an", "the"].contains(&w.as_str()))
                        .collect();
                    let item = normalise(&words.join(" "));
                    support_rooms
                        .iter()
                        .map(|r| typicality(r, &item))
                        .sum::<i64>()
                }),
                "the object sharing most room types with the support",
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pick(question: &str, choices: &[&str]) -> Option<usize> {
        let choices: Vec<String> = choices.iter().map(|c| (*c).to_owned()).collect();
        choose(classify(question, &choices), question, &choices).0
    }

    #[test]
    fn each_kind_of_question_gets_its_text_only_rule() {
        let pad = "(Do not choose this option)";
        assert_eq!(
            pick("Is there a stove in the kitchen?", &[pad, "No", "Yes", pad]),
            Some(2)
        );
        assert_eq!(
            pick(
                "Is there a bathtub in the kitchen?",
                &["Yes", pad, pad, "No"]
            ),
            Some(3)
        );
        assert_eq!(
            pick(
                "How many chairs are there in the office?",
                &["Three", "None", "Two", "One"]
            ),
            Some(3)
        );
        assert_eq!(
            pick(
                "Where is the toilet?",
                &["In the kitchen", "In the bathroom", "In the office", pad]
            ),
            Some(1)
        );
        assert_eq!(
            pick(
                "What color is the couch?",
                &["Pink", "Gray", "Purple", "White"]
            ),
            Some(3)
        );
        assert_eq!(
            pick(
                "Is the door between the hallway and the kitchen open?",
                &["No", "Yes", pad, pad]
            ),
            Some(1)
        );
        assert_eq!(
            pick("Is the lamp turned on?", &["Yes", pad, "No", pad]),
            Some(2)
        );
        assert_eq!(
            pick(
                "What is on the stove?",
                &["A book", "A pan", "A pillow", pad]
            ),
            Some(1)
        );
    }

    #[test]
    fn the_first_reply_is_final_and_passes_validation() {
        use grapheqa_proto::v1::SceneGraph;
        let request = PlanRequest {
            question: "How many cups are there in the kitchen?".into(),
            choices: vec!["Two".into(), "Four".into(), "One".into(), "None".into()],
            ..PlanRequest::default()
        };
        let graph = SceneGraph::default();
        let space = ActionSpace::new(&graph, &request.choices).unwrap();
        let raw = Prior.plan(&request, &space);
        let decision = crate::validate::validate_plan(&raw, &space).unwrap();
        assert_eq!(decision.answer, "C");
        assert!(decision.is_confident);
        assert!((decision.confidence_level - 0.25).abs() < 1e-9);
        assert!(decision.steps.is_empty());
    }
}
