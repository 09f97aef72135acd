//! The heuristic baseline on the hand-built, fully mapped small house: questions of each
//! category generated from the house's own objects, answers derived independently here; and the
//! baseline's exploration behaviour (close-view confidence, frontier choice, no repeats).

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::collections::BTreeMap;

use grapheqa_planner::{Planner, PlannerConfig, fixture};
use grapheqa_proto::v1::{
    FrontierNode, GotoFrontierStep, HistoryEntry, PlanRequest, PlannerDecision, PlannerStep,
    SceneGraph, planner_step::Step,
};

struct Question {
    text: String,
    choices: Vec<String>,
    answer: char,
}

fn plural(label: &str) -> String {
    if ["ch", "sh", "s", "x"].iter().any(|s| label.ends_with(s)) {
        format!("{label}es")
    } else {
        format!("{label}s")
    }
}

/// Puts `correct` among `others` at a position that varies with `seed`, and returns the letter.
fn lettered(correct: String, others: Vec<String>, seed: usize) -> (Vec<String>, char) {
    let mut choices = others;
    let at = seed % (choices.len() + 1);
    choices.insert(at, correct);
    (choices, char::from(b'A' + at as u8))
}

fn question(text: String, correct: String, others: Vec<String>, seed: usize) -> Question {
    let (choices, answer) = lettered(correct, others, seed);
    Question {
        text,
        choices,
        answer,
    }
}

/// Questions in five categories from the house's ground truth (computed here, not by the
/// planner): counts per label and per room, existence of present and absent labels, the room of
/// each unique label, the colour of each unique label, and which option is in a given room.
fn generate(graph: &SceneGraph) -> Vec<Question> {
    let room_label = |id: &str| {
        graph
            .rooms
            .iter()
            .find(|r| r.id == id)
            .unwrap()
            .label
            .clone()
    };
    let mut by_label: BTreeMap<&str, Vec<_>> = BTreeMap::new();
    for object in &graph.objects {
        by_label
            .entry(object.label.as_str())
            .or_default()
            .push(object);
    }
    let mut questions = Vec::new();
    for (seed, (label, objects)) in by_label.iter().enumerate() {
        let n = objects.len();
        let others: Vec<String> = [n + 1, n + 2, n + 3]
            .iter()
            .map(|k| k.to_string())
            .collect();
        questions.push(question(
            format!("How many {} are there?", plural(label)),
            n.to_string(),
            others,
            seed,
        ));
        questions.push(question(
            format!("Is there a {label} in the house?"),
            "Yes".into(),
            vec!["No".into()],
            seed,
        ));
        if let [object] = objects[..] {
            let room = room_label(&object.room_id);
            let others: Vec<String> = graph
                .rooms
                .iter()
                .map(|r| r.label.clone())
                .filter(|l| *l != room)
                .take(3)
                .collect();
            questions.push(question(
                format!("Where is the {label}?"),
                room,
                others,
                seed,
            ));
            let others: Vec<String> = ["red", "blue", "green", "white", "black", "yellow"]
                .iter()
                .filter(|c| **c != object.color_name)
                .take(3)
                .map(|c| (*c).to_owned())
                .collect();
            questions.push(question(
                format!("What color is the {label}?"),
                object.color_name.clone(),
                others,
                seed,
            ));
        }
    }
    for (seed, room) in graph.rooms.iter().enumerate() {
        let in_room: Vec<&str> = graph
            .objects
            .iter()
            .filter(|o| o.room_id == room.id)
            .map(|o| o.label.as_str())
            .collect();
        let unique = in_room.iter().find(|l| by_label[*l].len() == 1).unwrap();
        let others: Vec<String> = by_label
            .keys()
            .filter(|l| !in_room.contains(l))
            .take(2)
            .map(|l| (*l).to_owned())
            .chain(["(Do not choose this option)".to_owned()])
            .collect();
        questions.push(question(
            format!("What is in the {}?", room.label),
            (*unique).to_owned(),
            others,
            seed,
        ));
        let chairs = in_room.iter().filter(|l| **l == "chair").count();
        questions.push(question(
            format!("How many chairs are in the {}?", room.label),
            chairs.to_string(),
            [chairs + 1, chairs + 2]
                .iter()
                .map(|k| k.to_string())
                .collect(),
            seed,
        ));
    }
    for (seed, absent) in ["piano", "bicycle", "printer", "washing machine"]
        .iter()
        .enumerate()
    {
        questions.push(question(
            format!("Is there a {absent} in the house?"),
            "No".into(),
            vec!["Yes".into()],
            seed,
        ));
    }
    questions
}

fn planner() -> Planner {
    Planner::new(&PlannerConfig::default()).unwrap()
}

async fn decide(
    planner: &Planner,
    graph: &SceneGraph,
    text: &str,
    choices: &[String],
    history: Vec<HistoryEntry>,
) -> PlannerDecision {
    let request = PlanRequest {
        question: text.into(),
        choices: choices.to_vec(),
        scene_graph: Some(graph.clone()),
        history,
        step: 1,
        ..Default::default()
    };
    let response = planner.plan(&request).await.unwrap();
    let usage = response.usage.unwrap();
    assert_eq!(usage.model, "heuristic-baseline");
    assert_eq!(usage.attempts, 1);
    response.decision.unwrap()
}

#[tokio::test]
async fn answers_generated_questions_on_a_fully_mapped_house() {
    let planner = planner();
    let graph = fixture::small_house();
    let questions = generate(&graph);
    assert!(questions.len() >= 60, "{}", questions.len());
    let mut wrong = Vec::new();
    for q in &questions {
        let decision = decide(&planner, &graph, &q.text, &q.choices, Vec::new()).await;
        if decision.answer != q.answer.to_string() || !decision.is_confident {
            wrong.push(format!(
                "{} {:?}: expected {}, got {} (confident {}: {})",
                q.text,
                q.choices,
                q.answer,
                decision.answer,
                decision.is_confident,
                decision.explanation_answer
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {} wrong:\n{}",
        wrong.len(),
        questions.len(),
        wrong.join("\n")
    );
}

#[tokio::test]
async fn confidence_rises_only_after_a_close_view() {
    let planner = planner();
    let choices = vec!["red".to_string(), "blue".into(), "green".into()];
    let far = fixture::small_house_seen_from(4.0);
    let decision = decide(
        &planner,
        &far,
        "What color is the couch?",
        &choices,
        Vec::new(),
    )
    .await;
    assert_eq!(decision.answer, "B");
    assert!(
        !decision.is_confident && decision.confidence_level < 0.9,
        "{decision:?}"
    );
    // The next step goes to the couch, room first.
    let couch = far.objects.iter().find(|o| o.label == "couch").unwrap();
    match &decision.steps[0].step {
        Some(Step::GotoObject(step)) => {
            assert_eq!(step.object_id, couch.id);
            assert_eq!(step.room_id, couch.room_id);
        }
        other => panic!("expected an object step, got {other:?}"),
    }
    let near = fixture::small_house();
    let decision = decide(
        &planner,
        &near,
        "What color is the couch?",
        &choices,
        Vec::new(),
    )
    .await;
    assert!(
        decision.is_confident && decision.confidence_level > 0.9,
        "{decision:?}"
    );
}

/// The kitchen (and its stove) are not mapped yet; two frontiers, one beside the bed and one
/// beside the refrigerator.
fn house_without_stove() -> SceneGraph {
    let mut graph = fixture::small_house();
    graph.objects.retain(|o| o.label != "stove");
    let id_of = |label: &str| {
        graph
            .objects
            .iter()
            .find(|o| o.label == label)
            .unwrap()
            .id
            .clone()
    };
    graph.frontiers = vec![
        FrontierNode {
            id: "frontier_0".into(),
            object_ids: vec![id_of("bed")],
            unexplored_area_m2: 9.0,
            ..Default::default()
        },
        FrontierNode {
            id: "frontier_1".into(),
            object_ids: vec![id_of("refrigerator")],
            unexplored_area_m2: 3.0,
            ..Default::default()
        },
    ];
    graph
}

#[tokio::test]
async fn explores_the_frontier_whose_objects_relate_to_the_question() {
    let planner = planner();
    let graph = house_without_stove();
    let choices = vec!["Yes".to_string(), "No".into()];
    let decision = decide(
        &planner,
        &graph,
        "Is there a stove in the house?",
        &choices,
        Vec::new(),
    )
    .await;
    // Not seen, space left: "No" for now, unconfident, and off to the fridge's frontier even
    // though the bed's borders more unexplored area.
    assert_eq!(decision.answer, "B");
    assert!(!decision.is_confident);
    match &decision.steps[0].step {
        Some(Step::GotoFrontier(step)) => {
            assert_eq!(step.frontier_id, "frontier_1");
            assert!(
                step.explanation_frontier.contains("refrigerator"),
                "{}",
                step.explanation_frontier
            );
        }
        other => panic!("expected a frontier step, got {other:?}"),
    }
}

#[tokio::test]
async fn does_not_repeat_an_action_from_the_history() {
    let planner = planner();
    let graph = house_without_stove();
    let history = vec![HistoryEntry {
        step: 1,
        action: Some(PlannerStep {
            step: Some(Step::GotoFrontier(GotoFrontierStep {
                frontier_id: "frontier_1".into(),
                explanation_frontier: String::new(),
            })),
        }),
        ..Default::default()
    }];
    let choices = vec!["Yes".to_string(), "No".into()];
    let decision = decide(
        &planner,
        &graph,
        "Is there a stove in the house?",
        &choices,
        history,
    )
    .await;
    assert!(
        matches!(&decision.steps[0].step, Some(Step::GotoFrontier(s)) if s.frontier_id == "frontier_0"),
        "{:?}",
        decision.steps
    );
}

#[tokio::test]
async fn locates_by_the_nearest_named_object_when_no_option_names_a_room() {
    let planner = planner();
    let graph = fixture::small_house();
    let kettle = graph
        .objects
        .iter()
        .find(|o| o.label == "kettle")
        .unwrap()
        .centroid
        .unwrap();
    let distance = |label: &str| {
        let p = graph
            .objects
            .iter()
            .find(|o| o.label == label)
            .unwrap()
            .centroid
            .unwrap();
        ((p.x - kettle.x).powi(2) + (p.y - kettle.y).powi(2)).sqrt()
    };
    // Ground truth from the fixture: which of the stove and the refrigerator is nearer.
    let nearer = if distance("stove") < distance("refrigerator") {
        "B"
    } else {
        "C"
    };
    let choices = [
        "Next to the bed",
        "Next to the stove",
        "Next to the refrigerator",
        "(Do not choose this option)",
    ]
    .map(String::from)
    .to_vec();
    let decision = decide(
        &planner,
        &graph,
        "Where did I leave the kettle?",
        &choices,
        Vec::new(),
    )
    .await;
    assert_eq!(decision.answer, nearer, "{}", decision.explanation_answer);
    assert!(decision.is_confident);
}

/// Whatever the graph holds, the baseline's reply passes the same validation as a model's:
/// empty graphs, objects outside any room, frontiers only, open-vocabulary questions, options
/// that are all padding.
#[tokio::test]
async fn every_reply_is_valid_on_degenerate_inputs() {
    let planner = planner();
    let full = fixture::small_house();
    let mut outside = full.clone();
    outside
        .objects
        .iter_mut()
        .for_each(|o| o.room_id = "room_99".into());
    let frontiers_only = SceneGraph {
        frontiers: vec![FrontierNode {
            id: "frontier_7".into(),
            ..Default::default()
        }],
        ..Default::default()
    };
    let graphs = [
        SceneGraph::default(),
        outside,
        frontiers_only,
        fixture::large_house(),
        full,
    ];
    let questions = [
        ("How many chairs are there?", vec!["1", "2"]),
        ("Is the tv on?", vec!["Yes", "No"]),
        ("What is this?", vec![]),
        (
            "Where is the kettle?",
            vec!["(Do not choose this option)", "(Do not choose this option)"],
        ),
        (
            "Where is the unicorn?",
            vec!["In the kitchen", "In the garage"],
        ),
    ];
    for graph in &graphs {
        for (text, choices) in &questions {
            let choices: Vec<String> = choices.iter().map(|c| (*c).to_owned()).collect();
            let decision = decide(&planner, graph, text, &choices, Vec::new()).await;
            assert!((0.0..=1.0).contains(&decision.confidence_level));
            let offers =
                !graph.frontiers.is_empty() || graph.objects.iter().any(|o| o.room_id != "room_99");
            assert_eq!(
                decision.steps.is_empty(),
                !offers,
                "{text}: {:?}",
                decision.steps
            );
        }
    }
}
