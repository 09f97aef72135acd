//! Prompt assembly: the text files of `prompts/` plus the request rendered as the user message
//! (question, lettered options, scene graph JSON, the agent-state line `X_t` and the history
//! `H_t` of paper Section 3.4). A request without a scene graph (the GraphEQA-Vis baseline) gets
//! the answer-only instructions and no graph or graph-derived state.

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
    /// Replaces `scene_graph` and `instructions` when no scene graph is sent.
    pub answer_only: String,
    /// Replaces `images` for a model without vision (`vision = false`).
    pub text_only: String,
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
            answer_only: include_str!("../../../prompts/answer_only.txt").into(),
            text_only: include_str!("../../../prompts/text_only.txt").into(),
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
            answer_only: read("answer_only.txt")?,
            text_only: read("text_only.txt")?,
            room_labelling: read("room_labelling.txt")?,
        })
    }

    /// The system prompt of `Plan`; the image note only when images are sent (the text-only
    /// note instead for a model without vision), the graph's description and the action
    /// instructions only when a scene graph is.
    pub fn plan_system(&self, images: ImageNote, with_scene_graph: bool) -> String {
        let mut parts = vec![self.agent_role.trim()];
        if with_scene_graph {
            parts.push(self.scene_graph.trim());
        }
        parts.push(self.agent_state.trim());
        match images {
            ImageNote::Images => parts.push(self.images.trim()),
            ImageNote::TextOnly => parts.push(self.text_only.trim()),
            ImageNote::None => {}
        }
        parts.push(match with_scene_graph {
            true => self.instructions.trim(),
            false => self.answer_only.trim(),
        });
        parts.join("\n\n")
    }
}

/// What the system prompt says about images.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageNote {
    /// Images are sent: what they are.
    Images,
    /// No image is sent, so nothing is said.
    None,
    /// The model reads no images (`vision = false`): it is told so.
    TextOnly,
}

/// Rounds to the map's 0.1 m resolution: finer digits cost tokens and carry no information.
fn round_dm(value: f64) -> f64 {
    (value * 10.0).round() / 10.0
}

fn position(v: Option<&Vec3>) -> Value {
    let v = v.copied().unwrap_or_default();
    json!([round_dm(v.x), round_dm(v.y), round_dm(v.z)])
}

/// One JSON object with its keys in the given order, empty strings and lists left out.
fn node(fields: &[(&str, Value)]) -> String {
    let body: Vec<String> = fields
        .iter()
        .filter(|(_, value)| !matches!(value, Value::String(s) if s.is_empty()))
        .filter(|(_, value)| !matches!(value, Value::Array(a) if a.is_empty()))
        .map(|(key, value)| format!("\"{key}\":{value}"))
        .collect();
    format!("{{{}}}", body.join(","))
}

fn list(nodes: impl Iterator<Item = String>) -> String {
    format!("[{}]", nodes.collect::<Vec<_>>().join(",\n"))
}

/// The graph's prompt form when the request carries none: compact JSON grouped by layer, one
/// node per line, ids as DESIGN.md names them and first in each node, hierarchy as parent ids,
/// positions rounded to 0.1 m, empty fields left out.
pub fn render_scene_graph(graph: &SceneGraph) -> String {
    let rooms = list(graph.rooms.iter().map(|room| {
        node(&[
            ("id", json!(room.id)),
            ("name", json!(room.label)),
            ("pos", position(room.centroid.as_ref())),
            ("connects", json!(room.neighbour_ids)),
        ])
    }));
    let regions = list(graph.regions.iter().map(|region| {
        node(&[
            ("id", json!(region.id)),
            ("room", json!(region.room_id)),
            ("pos", position(region.position.as_ref())),
            ("connects", json!(region.neighbour_ids)),
        ])
    }));
    let frontiers = list(graph.frontiers.iter().map(|frontier| {
        node(&[
            ("id", json!(frontier.id)),
            ("room", json!(frontier.room_id)),
            ("pos", position(frontier.position.as_ref())),
            ("objects", json!(frontier.object_ids)),
        ])
    }));
    let objects = list(graph.objects.iter().map(|object| {
        node(&[
            ("id", json!(object.id)),
            ("name", json!(object.label)),
            ("color", json!(object.color_name)),
            ("room", json!(object.room_id)),
            ("region", json!(object.region_id)),
            ("pos", position(object.centroid.as_ref())),
        ])
    }));
    let mut layers = Vec::new();
    if let Some(building) = &graph.building {
        layers.push(format!(
            "\"building\":{}",
            node(&[("id", json!(building.id))])
        ));
    }
    layers.push(format!("\"rooms\":{rooms}"));
    layers.push(format!("\"regions\":{regions}"));
    layers.push(format!("\"frontiers\":{frontiers}"));
    layers.push(format!("\"objects\":{objects}"));
    if let Some(agent) = &graph.agent {
        let agent = node(&[
            ("id", json!("agent")),
            ("room", json!(agent.room_id)),
            ("region", json!(agent.region_id)),
            ("pos", position(agent.position.as_ref())),
        ]);
        layers.push(format!("\"agent\":{agent}"));
    }
    format!("{{{}}}", layers.join(",\n"))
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

/// The user message of `Plan`. Without a scene graph in the request there is no `SCENE GRAPH`
/// and no `CURRENT STATE` (it is read from the graph); the history still says where the agent
/// has been.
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
    if request.scene_graph.is_some() {
        let scene = if request.scene_graph_prompt.is_empty() {
            render_scene_graph(graph)
        } else {
            request.scene_graph_prompt.clone()
        };
        let _ = write!(
            out,
            "SCENE GRAPH:\n{scene}\nCURRENT STATE: {}\n",
            agent_state_line(graph)
        );
    }
    let _ = write!(
        out,
        "HISTORY:\n{}\nPLANNING STEP: {}\n",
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
    fn snapshot_of_the_small_house_user_message() {
        let graph = crate::fixture::small_house();
        let request = PlanRequest {
            question: "How many chairs are at the dining table?".into(),
            choices: vec!["3".into(), "4".into()],
            scene_graph: Some(graph.clone()),
            step: 1,
            ..Default::default()
        };
        insta::assert_snapshot!(plan_user(&request, &graph));
    }

    #[test]
    fn the_rendered_graph_is_json() {
        let text = render_scene_graph(&crate::fixture::large_house());
        let value: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(value["objects"].as_array().unwrap().len(), 120);
        assert_eq!(
            value["frontiers"][0]["objects"].as_array().unwrap().len(),
            3
        );
    }

    #[test]
    fn without_a_scene_graph_the_prompt_has_no_graph_and_no_actions() {
        let prompts = Prompts::built_in();
        let full = prompts.plan_system(ImageNote::Images, true);
        let answer_only = prompts.plan_system(ImageNote::Images, false);
        assert!(full.contains(prompts.scene_graph.trim()));
        assert!(full.contains(prompts.instructions.trim()));
        assert!(!answer_only.contains(prompts.scene_graph.trim()));
        assert!(!answer_only.contains(prompts.instructions.trim()));
        assert!(answer_only.contains(prompts.answer_only.trim()));
        assert!(answer_only.contains(prompts.images.trim()));
        let no_images = prompts.plan_system(ImageNote::None, true);
        assert!(!no_images.contains("ABOUT THE IMAGES"));
        let text_only = prompts.plan_system(ImageNote::TextOnly, true);
        assert!(!text_only.contains(prompts.images.trim()));
        assert!(text_only.contains(prompts.text_only.trim()));

        let request = PlanRequest {
            question: "Is the stove on?".into(),
            choices: vec!["yes".into(), "no".into()],
            images: vec![Default::default()],
            step: 3,
            ..Default::default()
        };
        let text = plan_user(&request, &SceneGraph::default());
        assert!(!text.contains("SCENE GRAPH"), "{text}");
        assert!(!text.contains("CURRENT STATE"), "{text}");
        assert!(text.contains("A) yes\nB) no\n"), "{text}");
        assert!(text.contains("HISTORY:\nnone yet"), "{text}");
        assert!(text.ends_with("PLANNING STEP: 3\n"), "{text}");
        // With a graph, even an empty one, both sections are there.
        let with_graph = PlanRequest {
            scene_graph: Some(SceneGraph::default()),
            ..request
        };
        let text = plan_user(&with_graph, &SceneGraph::default());
        assert!(text.contains("SCENE GRAPH:\n"), "{text}");
        assert!(text.contains("CURRENT STATE: The agent's position is not known yet."));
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
