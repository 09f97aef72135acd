//! The baseline's whole reply over a small two-room graph: answers, confidence and steps.

use grapheqa_core::vocabulary::normalise;
use grapheqa_proto::v1::{
    Box3, FrontierNode, GotoObjectStep, HistoryEntry, ObjectNode, PlanRequest, PlannerStep,
    RegionNode, RoomNode, SceneGraph, Vec3, planner_step::Step,
};
use serde_json::Value;

use super::Heuristic;
use crate::{config::HeuristicConfig, schema::ActionSpace};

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
fn only_the_named_room_counts_and_rooms_are_typed_by_their_objects() {
    let graph = house();
    let yes_no = ["Yes", "No", "(Do not choose this option)"];
    // The tv is in the living room, not the bathroom: no, but the house is not explored.
    let (answer, confidence, _) = ask(&graph, "Is there a tv in the bathroom?", &yes_no, vec![]);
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
fn walking_to_an_object_does_not_verify_it_only_a_close_view_does() {
    let mut graph = house();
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
    // Chosen and walked to, but never seen from close by (no path, or the walk was cut).
    let (answer, confidence, step) = ask(&graph, question, &["Yes", "No"], vec![walked.clone()]);
    assert_eq!(answer, "A");
    assert!(confidence < 0.9, "{confidence}");
    assert_ne!(step["object_id"], "object_1", "{step}");
    let tv = graph
        .objects
        .iter_mut()
        .find(|o| o.id == "object_1")
        .unwrap();
    tv.closest_view_m = 1.2;
    let (_, confidence, _) = ask(&graph, question, &["Yes", "No"], vec![walked]);
    assert!(confidence >= 0.9, "{confidence}");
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
