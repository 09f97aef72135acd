//! Prompt assembly: the text files of `prompts/` plus the request rendered as the user message
//! (question, lettered options, scene graph JSON, the agent-state line `X_t` and the history
//! `H_t` of paper Section 3.4).

use std::{fmt::Write as _, path::Path};

use grapheqa_proto::v1::{
    AgentNode, HistoryEntry, PlanRequest, PlannerStep, SceneGraph, Vec3, planner_step::Step,
};
use serde_json::{Value, json};

use crate::{error::SetupError, schema::ActionSpace};

/// The prompt text files, loaded once when the planner is built.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Prompts {
    pub agent_role: String,
    pub scene_graph: String,
    pub agent_state: String,
    pub instructions: String,
    pub images: String,
    pub room_labelling: String,
}

impl Prompts {
    /// The copies of `prompts/` compiled into the binary.
    pub fn built_in() -> Self {
        Self {
            agent_role: include_str!("../../../prompts/agent_role.txt").into(),
            scene_graph: include_str!("../../../prompts/scene_graph.txt").into(),
            agent_state: include_str!("../../../prompts/agent_state.txt").into(),
            instructions: include_str!("../../../prompts/instructions.txt").into(),
            images: include_str!("../../../prompts/images.txt").into(),
            room_labelling: include_str!("../../../prompts/room_labelling.txt").into(),
        }
    }

    /// Reads every file from `dir`; a missing file is an error naming it.
    pub fn load(dir: &Path) -> Result<Self, SetupError> {
        let read = |name: &str| {
            let path = dir.join(name);
            std::fs::read_to_string(&path).map_err(|source| SetupError::Prompt {
                path: path.display().to_string(),
                source,
            })
        };
        Ok(Self {
            agent_role: read("agent_role.txt")?,
            scene_graph: read("scene_graph.txt")?,
            agent_state: read("agent_state.txt")?,
            instructions: read("instructions.txt")?,
            images: read("images.txt")?,
            room_labelling: read("room_labelling.txt")?,
        })
    }

    /// The system prompt of `Plan`; the image note only when images are sent.
    pub fn plan_system(&self, with_images: bool) -> String {
        let mut parts = vec![
            self.agent_role.trim(),
            self.scene_graph.trim(),
            self.agent_state.trim(),
        ];
        if with_images {
            parts.push(self.images.trim());
        }
        parts.push(self.instructions.trim());
        parts.join("\n\n")
    }
}

fn round2(value: f64) -> f64 {
    (value * 100.0).round() / 100.0
}

fn position(v: Option<&Vec3>) -> Value {
    let v = v.copied().unwrap_or_default();
    json!([round2(v.x), round2(v.y), round2(v.z)])
}

/// The graph's prompt form when the request carries none: compact JSON grouped by layer, ids as
/// DESIGN.md names them, hierarchy as parent ids, positions rounded to centimetres, empty
/// fields left out.
pub fn render_scene_graph(graph: &SceneGraph) -> String {
    fn put(node: &mut serde_json::Map<String, Value>, key: &str, value: &str) {
        if !value.is_empty() {
            node.insert(key.into(), value.into());
        }
    }
    let rooms: Vec<Value> = graph
        .rooms
        .iter()
        .map(|room| {
            let mut node = serde_json::Map::new();
            put(&mut node, "id", &room.id);
            put(&mut node, "name", &room.label);
            node.insert("pos".into(), position(room.centroid.as_ref()));
            if !room.neighbour_ids.is_empty() {
                node.insert("connects".into(), json!(room.neighbour_ids));
            }
            Value::Object(node)
        })
        .collect();
    let regions: Vec<Value> = graph
        .regions
        .iter()
        .map(|region| {
            let mut node = serde_json::Map::new();
            put(&mut node, "id", &region.id);
            put(&mut node, "room", &region.room_id);
            node.insert("pos".into(), position(region.position.as_ref()));
            if !region.neighbour_ids.is_empty() {
                node.insert("connects".into(), json!(region.neighbour_ids));
            }
            Value::Object(node)
        })
        .collect();
    let frontiers: Vec<Value> = graph
        .frontiers
        .iter()
        .map(|frontier| {
            let mut node = serde_json::Map::new();
            put(&mut node, "id", &frontier.id);
            put(&mut node, "room", &frontier.room_id);
            node.insert("pos".into(), position(frontier.position.as_ref()));
            node.insert("objects".into(), json!(frontier.object_ids));
            Value::Object(node)
        })
        .collect();
    let objects: Vec<Value> = graph
        .objects
        .iter()
        .map(|object| {
            let mut node = serde_json::Map::new();
            put(&mut node, "id", &object.id);
            put(&mut node, "name", &object.label);
            put(&mut node, "color", &object.color_name);
            put(&mut node, "room", &object.room_id);
            put(&mut node, "region", &object.region_id);
            node.insert("pos".into(), position(object.centroid.as_ref()));
            Value::Object(node)
        })
        .collect();
    let mut out = serde_json::Map::new();
    if let Some(building) = &graph.building {
        out.insert("building".into(), json!({"id": building.id}));
    }
    out.insert("rooms".into(), rooms.into());
    out.insert("regions".into(), regions.into());
    out.insert("frontiers".into(), frontiers.into());
    out.insert("objects".into(), objects.into());
    if let Some(agent) = &graph.agent {
        out.insert(
            "agent".into(),
            json!({"id": "agent", "room": agent.room_id, "region": agent.region_id,
                   "pos": position(agent.position.as_ref())}),
        );
    }
    Value::Object(out).to_string()
}

/// `X_t`: "The agent is currently at node agent at position (x, y, z) in room room_3 kitchen".
pub fn agent_state_line(graph: &SceneGraph) -> String {
    let Some(AgentNode {
        position, room_id, ..
    }) = &graph.agent
    else {
        return "The agent's position is not known yet.".into();
    };
    let p = position.unwrap_or_default();
    let room_name = graph
        .rooms
        .iter()
        .find(|r| &r.id == room_id)
        .map(|r| r.label.as_str())
        .filter(|l| !l.is_empty())
        .unwrap_or("(unlabelled)");
    let room = if room_id.is_empty() {
        "in no mapped room".to_owned()
    } else {
        format!("in room {room_id} {room_name}")
    };
    format!(
        "The agent is currently at node agent at position ({:.2}, {:.2}, {:.2}) {room}",
        p.x, p.y, p.z
    )
}

/// One step in the compact form used by the history and the logs.
pub fn describe_step(step: Option<&PlannerStep>) -> String {
    match step.and_then(|s| s.step.as_ref()) {
        Some(Step::GotoObject(s)) => format!("goto_object {} in {}", s.object_id, s.room_id),
        Some(Step::GotoFrontier(s)) => format!("goto_frontier {}", s.frontier_id),
        None => "none".into(),
    }
}

/// `H_t`: one line per past step, `X_t + a_t + c_t + p_t + u_t`, oldest first.
fn history_lines(history: &[HistoryEntry]) -> String {
    if history.is_empty() {
        return "none yet (this is the first step)".into();
    }
    let mut out = String::new();
    for entry in history {
        let _ = writeln!(
            out,
            "step {}: {} | answer {} | confident {} ({:.2}) | action {}",
            entry.step,
            entry.agent_state,
            if entry.answer.is_empty() {
                "-"
            } else {
                &entry.answer
            },
            if entry.is_confident { "yes" } else { "no" },
            entry.confidence_level,
            describe_step(entry.action.as_ref()),
        );
    }
    out.trim_end().to_owned()
}

/// The user message of `Plan`.
pub fn plan_user(request: &PlanRequest, graph: &SceneGraph) -> String {
    let mut out = format!("QUESTION: {}\n", request.question.trim());
    if request.choices.is_empty() {
        out.push_str("ANSWER OPTIONS: none; answer in a few words.\n");
    } else {
        out.push_str("ANSWER OPTIONS (answer with the letter):\n");
        for (i, choice) in request.choices.iter().enumerate() {
            let letter = ActionSpace::letter(i).unwrap_or('?');
            let _ = writeln!(out, "{letter}) {}", choice.trim());
        }
    }
    let scene = if request.scene_graph_prompt.is_empty() {
        render_scene_graph(graph)
    } else {
        request.scene_graph_prompt.clone()
    };
    let _ = write!(
        out,
        "SCENE GRAPH:\n{scene}\nCURRENT STATE: {}\nHISTORY:\n{}\nPLANNING STEP: {}\n",
        agent_state_line(graph),
        history_lines(&request.history),
        request.step,
    );
    out
}

/// The user message of `LabelRooms` for one room.
pub fn label_user(object_labels: &[String], vocabulary: &[String]) -> String {
    format!(
        "Which room are these objects most likely located in?\nOBJECTS: {}\nALLOWED ROOM NAMES: {}\n",
        object_labels.join(", "),
        vocabulary.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use grapheqa_proto::v1::{GotoFrontierStep, RoomNode};

    use super::*;

    #[test]
    fn built_in_prompts_match_the_prompts_directory() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../prompts");
        assert_eq!(Prompts::load(&dir).unwrap(), Prompts::built_in());
    }

    #[test]
    fn a_missing_prompt_file_is_named() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("agent_role.txt"), "role").unwrap();
        let error = Prompts::load(dir.path()).unwrap_err().to_string();
        assert!(error.contains("scene_graph.txt"), "{error}");
    }

    #[test]
    fn state_line_follows_the_paper() {
        let graph = SceneGraph {
            rooms: vec![RoomNode {
                id: "room_3".into(),
                label: "kitchen".into(),
                ..Default::default()
            }],
            agent: Some(AgentNode {
                position: Some(Vec3 {
                    x: 1.0,
                    y: 2.5,
                    z: 0.0,
                }),
                room_id: "room_3".into(),
                ..Default::default()
            }),
            ..Default::default()
        };
        assert_eq!(
            agent_state_line(&graph),
            "The agent is currently at node agent at position (1.00, 2.50, 0.00) in room room_3 kitchen"
        );
    }

    #[test]
    fn history_renders_state_answer_confidence_and_action() {
        let request = PlanRequest {
            question: "Where is the kettle?".into(),
            choices: vec!["kitchen".into(), "garage".into()],
            history: vec![HistoryEntry {
                step: 1,
                agent_state: "at (0, 0, 0)".into(),
                answer: "A".into(),
                is_confident: false,
                confidence_level: 0.25,
                action: Some(PlannerStep {
                    step: Some(Step::GotoFrontier(GotoFrontierStep {
                        frontier_id: "frontier_2".into(),
                        explanation_frontier: String::new(),
                    })),
                }),
            }],
            step: 2,
            ..Default::default()
        };
        let text = plan_user(&request, &SceneGraph::default());
        assert!(text.contains("A) kitchen\nB) garage\n"), "{text}");
        assert!(
            text.contains("step 1: at (0, 0, 0) | answer A | confident no (0.25) | action goto_frontier frontier_2"),
            "{text}"
        );
        assert!(text.contains("PLANNING STEP: 2"), "{text}");
    }
}
