//! The planner against a real model server: llama.cpp's OpenAI-compatible server (PyPI's
//! prebuilt `xllamacpp`) with SmolLM2-135M-Instruct, started by `scripts/local-llm.sh start`, whose planner config is named
//! by `GRAPHEQA_LOCAL_LLM_CONFIG`. Ignored by default (it needs the server); `.ci/run` runs it:
//!
//!     GRAPHEQA_LOCAL_LLM_CONFIG="$(scripts/local-llm.sh start)" \
//!       cargo nextest run -p grapheqa-planner --test local_llm --run-ignored only
//!
//! It asserts on what the server returned: with constrained decoding every reply is valid on
//! the first attempt, ids and answer letters come from the offered enums, LabelRooms and
//! JudgeAnswer go through the same server, and tokens and latency are reported.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::path::PathBuf;

use grapheqa_planner::{
    BackendKind, Planner, PlannerConfig, fixture,
    schema::{ActionSpace, MAX_STEPS},
};
use grapheqa_proto::v1::{
    FrontierNode, JudgeAnswerRequest, LabelRoomsRequest, PlanRequest, RoomObjects, SceneGraph,
    Usage, planner_step::Step,
};

fn config() -> PlannerConfig {
    let path = std::env::var_os("GRAPHEQA_LOCAL_LLM_CONFIG")
        .map(PathBuf::from)
        .expect("GRAPHEQA_LOCAL_LLM_CONFIG names the config `scripts/local-llm.sh start` writes");
    let config: PlannerConfig = grapheqa_runtime::config::load(Some(&path)).unwrap();
    assert_eq!(config.backend, BackendKind::Openai);
    config
}

fn graph() -> SceneGraph {
    let mut graph = fixture::small_house();
    graph.frontiers = ["room_1", "room_3"]
        .iter()
        .enumerate()
        .map(|(i, room)| FrontierNode {
            id: format!("frontier_{i}"),
            room_id: (*room).into(),
            object_ids: vec![graph.objects[i].id.clone()],
            ..Default::default()
        })
        .collect();
    graph
}

/// One line of the figures table, and the checks every reply's usage must pass.
fn report(call: &str, usage: &Usage, calls: u32) {
    eprintln!(
        "{call:<28} model {:<24} attempts {} prompt tokens {:>5} completion tokens {:>4} latency {:>7.0} ms",
        usage.model, usage.attempts, usage.prompt_tokens, usage.completion_tokens, usage.latency_ms
    );
    // One HTTP request per call: valid on the first attempt, no retry of any kind.
    assert_eq!(usage.attempts, calls, "{call}: {usage:?}");
    assert!(
        usage.prompt_tokens > 0 && usage.completion_tokens > 0,
        "{call}: {usage:?}"
    );
    assert!(usage.latency_ms > 0.0, "{call}: {usage:?}");
    assert!(!usage.model.is_empty(), "{call}: {usage:?}");
}

#[tokio::test]
#[ignore = "needs the server of scripts/local-llm.sh start; .ci/run runs it"]
async fn plans_labels_and_judgements_come_from_the_real_server() {
    // The planner's warnings (a rejected reply, a retried call) show in the test's output.
    let _ = tracing_subscriber::fmt().with_test_writer().try_init();
    let planner = Planner::new(&config()).unwrap();
    let graph = graph();
    // One planning call: it is a minute or more on a CI machine's CPU (a 3,500-token prompt at
    // ~80 tokens/s); answer enums of other sizes are the mock-server tests' cases.
    let question = "How many chairs are in the dining room?";
    let choices: Vec<String> = ["2", "3", "4", "5"].map(String::from).to_vec();
    let request = PlanRequest {
        question: question.into(),
        choices: choices.clone(),
        scene_graph: Some(graph.clone()),
        ..Default::default()
    };
    let response = planner.plan(&request).await.unwrap();
    report(
        &format!("Plan {question}"),
        response.usage.as_ref().unwrap(),
        1,
    );
    // What the server chose, checked apart from the planner's validation: every id and letter
    // is one the schema offered, and each object lies in the room chosen with it.
    let space = ActionSpace::new(&graph, &choices).unwrap();
    let decision = response.decision.unwrap();
    eprintln!("  reply: {}", response.raw_response.replace('\n', " "));
    assert!(
        space.answer_letters.contains(&decision.answer),
        "{decision:?}"
    );
    assert!(
        (0.0..=1.0).contains(&decision.confidence_level),
        "{decision:?}"
    );
    assert!(
        (1..=MAX_STEPS).contains(&decision.steps.len()),
        "{decision:?}"
    );
    for step in &decision.steps {
        match step.step.as_ref().unwrap() {
            Step::GotoFrontier(s) => assert!(space.frontier_ids.contains(&s.frontier_id)),
            Step::GotoObject(s) => {
                assert_eq!(space.room_of(&s.object_id), Some(s.room_id.as_str()));
            }
        }
    }

    let rooms = LabelRoomsRequest {
        rooms: vec![
            RoomObjects {
                room_id: "room_0".into(),
                object_labels: vec!["stove".into(), "refrigerator".into(), "sink".into()],
            },
            RoomObjects {
                room_id: "room_1".into(),
                object_labels: vec!["bed".into(), "wardrobe".into()],
            },
        ],
        vocabulary: Vec::new(),
    };
    let labelled = planner.label_rooms(&rooms).await.unwrap();
    report("LabelRooms (2 rooms)", labelled.usage.as_ref().unwrap(), 2);
    assert_eq!(labelled.labels.len(), 2, "{labelled:?}");
    let vocabulary = PlannerConfig::default().room_labels;
    for label in &labelled.labels {
        assert!(vocabulary.contains(&label.label), "{label:?}");
    }

    let judged = planner
        .judge_answer(&JudgeAnswerRequest {
            question: "What is on the stove?".into(),
            reference_answer: "a red kettle".into(),
            candidate_answer: "a kettle".into(),
            ..Default::default()
        })
        .await
        .unwrap();
    report("JudgeAnswer", judged.usage.as_ref().unwrap(), 1);
    assert!((1..=5).contains(&judged.score), "{judged:?}");
}
