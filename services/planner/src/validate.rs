//! Our own check of every reply, whatever the backend promised: the JSON parses into the schema's
//! shape, every id was offered, the object lies in the chosen room, the confidence is in [0, 1].
//! The error text is what the model reads on its next attempt, so it names the field.

use grapheqa_proto::v1::{
    GotoFrontierStep, GotoObjectStep, PlannerDecision, PlannerStep, planner_step::Step,
};
use serde::Deserialize;

use crate::schema::ActionSpace;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Reply {
    image_description: String,
    /// Absent from the schema of a request without a scene graph.
    #[serde(default)]
    scene_graph_description: String,
    answer: Answer,
    #[serde(default)]
    steps: Vec<RawStep>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Answer {
    explanation_answer: String,
    answer: String,
    explanation_confidence: String,
    confidence_level: f64,
    is_confident: bool,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum RawStep {
    Object(ObjectStep),
    Frontier(FrontierStep),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ObjectStep {
    explanation_room: String,
    room_id: String,
    explanation_object: String,
    object_id: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FrontierStep {
    explanation_frontier: String,
    frontier_id: String,
}

/// Strips a Markdown code fence some servers wrap JSON in, even in JSON mode.
fn unfence(text: &str) -> &str {
    let trimmed = text.trim();
    let Some(inner) = trimmed.strip_prefix("```") else {
        return trimmed;
    };
    let inner = inner.strip_prefix("json").unwrap_or(inner);
    inner.strip_suffix("```").unwrap_or(inner).trim()
}

/// The reply as strict JSON: unfenced, with raw control characters inside strings escaped.
/// llama-cpp-python's grammar lets a model write a raw newline inside a string, which JSON
/// forbids; the text is still what the model meant.
fn as_json(text: &str) -> std::borrow::Cow<'_, str> {
    let text = unfence(text);
    if !text.chars().any(char::is_control) {
        return text.into();
    }
    let (mut out, mut in_string, mut escaped) = (String::with_capacity(text.len()), false, false);
    for c in text.chars() {
        match c {
            _ if escaped => escaped = false,
            '\\' if in_string => escaped = true,
            '"' => in_string = !in_string,
            c if in_string && u32::from(c) < 0x20 => {
                out.push_str(&format!("\\u{:04x}", u32::from(c)));
                continue;
            }
            _ => {}
        }
        out.push(c);
    }
    out.into()
}

/// Parses and checks one planner reply against the ids offered in `space`.
pub(crate) fn validate_plan(text: &str, space: &ActionSpace) -> Result<PlannerDecision, String> {
    let reply: Reply = serde_json::from_str(&as_json(text))
        .map_err(|e| format!("invalid JSON for the schema: {e}"))?;
    let answer = reply.answer;
    if !space.answer_letters.is_empty() && !space.answer_letters.contains(&answer.answer) {
        return Err(format!(
            "answer.answer: {:?} is not one of the options {:?}",
            answer.answer, space.answer_letters
        ));
    }
    if answer.answer.trim().is_empty() {
        return Err("answer.answer: empty".into());
    }
    if !(0.0..=1.0).contains(&answer.confidence_level) {
        return Err(format!(
            "answer.confidence_level: {} is outside [0, 1]",
            answer.confidence_level
        ));
    }
    let offers_any = space.offers_objects() || space.offers_frontiers();
    if offers_any && reply.steps.is_empty() && !answer.is_confident {
        return Err("steps: at least one step is needed while is_confident is false".into());
    }
    let mut steps = Vec::with_capacity(reply.steps.len());
    for (i, step) in reply.steps.into_iter().enumerate() {
        steps.push(match step {
            RawStep::Object(s) => {
                if !space.offers_objects() {
                    return Err(format!("steps[{i}]: no object step is offered"));
                }
                if !space.objects_by_room.contains_key(&s.room_id) {
                    return Err(format!("steps[{i}].room_id: unknown room {:?}", s.room_id));
                }
                match space.room_of(&s.object_id) {
                    None => {
                        return Err(format!(
                            "steps[{i}].object_id: unknown object {:?}",
                            s.object_id
                        ));
                    }
                    Some(room) if room != s.room_id => {
                        return Err(format!(
                            "steps[{i}].object_id: {} is in {room}, not in the chosen room {}",
                            s.object_id, s.room_id
                        ));
                    }
                    Some(_) => {}
                }
                Step::GotoObject(GotoObjectStep {
                    room_id: s.room_id,
                    object_id: s.object_id,
                    explanation_room: s.explanation_room,
                    explanation_object: s.explanation_object,
                })
            }
            RawStep::Frontier(s) => {
                if !space.frontier_ids.contains(&s.frontier_id) {
                    return Err(format!(
                        "steps[{i}].frontier_id: unknown frontier {:?}",
                        s.frontier_id
                    ));
                }
                Step::GotoFrontier(GotoFrontierStep {
                    frontier_id: s.frontier_id,
                    explanation_frontier: s.explanation_frontier,
                })
            }
        });
    }
    Ok(PlannerDecision {
        answer: answer.answer,
        explanation_answer: answer.explanation_answer,
        confidence_level: answer.confidence_level,
        is_confident: answer.is_confident,
        explanation_confidence: answer.explanation_confidence,
        steps: steps
            .into_iter()
            .map(|step| PlannerStep { step: Some(step) })
            .collect(),
        image_description: reply.image_description,
        scene_graph_description: reply.scene_graph_description,
    })
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LabelReply {
    #[allow(
        dead_code,
        reason = "required by the schema, kept only in the raw reply"
    )]
    reasoning: String,
    label: String,
}

/// Parses and checks one room-labelling reply.
pub(crate) fn validate_label(text: &str, vocabulary: &[String]) -> Result<String, String> {
    let reply: LabelReply = serde_json::from_str(&as_json(text))
        .map_err(|e| format!("invalid JSON for the schema: {e}"))?;
    if vocabulary.contains(&reply.label) {
        Ok(reply.label)
    } else {
        Err(format!(
            "label: {:?} is not one of {vocabulary:?}",
            reply.label
        ))
    }
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use serde_json::json;

    use super::*;

    fn space() -> ActionSpace {
        ActionSpace {
            frontier_ids: vec!["frontier_0".into()],
            objects_by_room: BTreeMap::from([
                ("room_0".into(), vec!["object_0".into()]),
                ("room_1".into(), vec!["object_1".into()]),
            ]),
            answer_letters: vec!["A".into(), "B".into()],
        }
    }

    fn reply(steps: &serde_json::Value, answer: &str, confidence: f64) -> String {
        json!({
            "image_description": "a kitchen",
            "scene_graph_description": "two rooms",
            "answer": {
                "explanation_answer": "seen", "answer": answer,
                "explanation_confidence": "close", "confidence_level": confidence,
                "is_confident": false,
            },
            "steps": steps,
        })
        .to_string()
    }

    fn object_step(room: &str, object: &str) -> serde_json::Value {
        json!({"explanation_room": "r", "room_id": room, "explanation_object": "o", "object_id": object})
    }

    #[test]
    fn a_valid_reply_becomes_a_decision() {
        let text = reply(
            &json!([object_step("room_1", "object_1"), {"explanation_frontier": "f", "frontier_id": "frontier_0"}]),
            "B",
            0.4,
        );
        let decision = validate_plan(&format!("```json\n{text}\n```"), &space()).unwrap();
        assert_eq!(decision.answer, "B");
        assert_eq!(decision.steps.len(), 2);
        assert!(
            matches!(&decision.steps[0].step, Some(Step::GotoObject(s)) if s.object_id == "object_1")
        );
        assert!(
            matches!(&decision.steps[1].step, Some(Step::GotoFrontier(s)) if s.frontier_id == "frontier_0")
        );
    }

    #[test]
    fn each_violation_is_named() {
        let cases = [
            ("{\"answer\": ", "invalid JSON"),
            (
                &*reply(&json!([object_step("room_0", "object_1")]), "A", 0.5),
                "object_1 is in room_1, not in the chosen room room_0",
            ),
            (
                &*reply(&json!([object_step("room_0", "object_9")]), "A", 0.5),
                "steps[0].object_id: unknown object",
            ),
            (
                &*reply(&json!([object_step("room_7", "object_0")]), "A", 0.5),
                "steps[0].room_id: unknown room",
            ),
            (
                &*reply(
                    &json!([{"explanation_frontier": "f", "frontier_id": "frontier_4"}]),
                    "A",
                    0.5,
                ),
                "unknown frontier",
            ),
            (
                &*reply(&json!([object_step("room_0", "object_0")]), "C", 0.5),
                "answer.answer",
            ),
            (
                &*reply(&json!([object_step("room_0", "object_0")]), "A", 1.5),
                "answer.confidence_level",
            ),
            (&*reply(&json!([]), "A", 0.5), "at least one step"),
            (
                &*reply(&json!([{"frontier_id": "frontier_0"}]), "A", 0.5),
                "invalid JSON",
            ),
        ];
        for (text, expected) in cases {
            let error = validate_plan(text, &space()).unwrap_err();
            assert!(error.contains(expected), "{expected:?} not in {error:?}");
        }
    }

    #[test]
    fn raw_control_characters_inside_strings_are_read_as_escapes() {
        // Regression: SmolLM2 under llama-cpp-python's grammar wrote a raw newline inside
        // `image_description`, and the reply was rejected as invalid JSON.
        let text = reply(&json!([object_step("room_0", "object_0")]), "A", 0.5)
            .replace("a kitchen", "a kitchen\n\twith a \\\"stove\\\"");
        assert!(text.contains('\n'));
        let decision = validate_plan(&format!("{text}\n"), &space()).unwrap();
        assert_eq!(decision.image_description, "a kitchen\n\twith a \"stove\"");
        assert!(validate_plan("{\"answer\": \"\n", &space()).is_err());
    }

    #[test]
    fn labels_must_come_from_the_vocabulary() {
        let vocabulary = vec!["kitchen".to_string(), "garage".to_string()];
        let ok = json!({"reasoning": "stove", "label": "kitchen"}).to_string();
        assert_eq!(validate_label(&ok, &vocabulary).unwrap(), "kitchen");
        let bad = json!({"reasoning": "stove", "label": "attic"}).to_string();
        assert!(
            validate_label(&bad, &vocabulary)
                .unwrap_err()
                .contains("attic")
        );
    }
}
