//! The Anthropic backend against a mock messages API on a loopback port: the schema is the
//! input schema of a forced tool, images are base64 blocks, a rejected tool call is answered
//! with an error `tool_result`, and `max_tokens` stops are failures.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use base64::Engine as _;
use grapheqa_planner::mock_vlm::{Canned, MockVlm};
use grapheqa_planner::{
    BackendKind, HeaderSetting, PlanError, Planner, PlannerConfig, ReplyError,
    schema::{ActionSpace, plan_schema},
};
use grapheqa_proto::v1::{EncodedImage, PlanRequest, SceneGraph};
use serde_json::{Value, json};

const KEY: &str = "sk-ant-test-never-log-me";

fn config(mock: &MockVlm) -> PlannerConfig {
    let mut config = PlannerConfig {
        backend: BackendKind::Anthropic,
        ..PlannerConfig::default()
    };
    config.anthropic.base_url = mock.base_url();
    config.anthropic.api_key_env = "MOCK_ANTHROPIC_KEY".into();
    config.http.backoff_range_ms[0] = 10;
    config
}

fn planner(mock: &MockVlm) -> Planner {
    with_config(&config(mock))
}

fn with_config(config: &PlannerConfig) -> Planner {
    Planner::with_env(config, &|name| {
        (name == "MOCK_ANTHROPIC_KEY").then(|| KEY.to_owned())
    })
    .unwrap()
}

fn graph() -> SceneGraph {
    grapheqa_planner::fixture::small_house()
}

fn request() -> PlanRequest {
    PlanRequest {
        question: "Where is the kettle?".into(),
        choices: vec!["kitchen".into(), "bedroom".into()],
        scene_graph: Some(graph()),
        images: vec![EncodedImage {
            mime_type: "image/jpeg".into(),
            data: vec![0xff, 0xd8, 0xff, 9].into(),
            width: 1,
            height: 1,
        }],
        ..Default::default()
    }
}

fn kettle() -> (String, String) {
    let kettle = graph()
        .objects
        .into_iter()
        .find(|o| o.label == "kettle")
        .unwrap();
    (kettle.room_id, kettle.id)
}

fn tool_reply(object: &str, stop_reason: &str) -> Value {
    let (room, _) = kettle();
    json!({
        "id": "msg_1", "type": "message", "role": "assistant", "model": "claude-mock",
        "content": [
            {"type": "text", "text": "Submitting."},
            {"type": "tool_use", "id": format!("toolu_{object}"), "name": "plan", "input": {
                "image_description": "a counter", "scene_graph_description": "a kitchen",
                "answer": {"explanation_answer": "kettles live in kitchens", "answer": "A",
                           "explanation_confidence": "seen", "confidence_level": 0.95, "is_confident": true},
                "steps": [{"explanation_room": "kitchen", "room_id": room,
                           "explanation_object": "the kettle", "object_id": object}],
            }},
        ],
        "stop_reason": stop_reason,
        "usage": {"input_tokens": 900, "output_tokens": 120},
    })
}

#[tokio::test]
async fn the_schema_is_a_forced_tool_and_images_are_base64_blocks() {
    let (_, object) = kettle();
    let mock = MockVlm::start(vec![Canned::json(&tool_reply(&object, "tool_use"))]).await;
    let response = planner(&mock).plan(&request()).await.unwrap();

    let [sent] = &mock.requests()[..] else {
        panic!("one request expected")
    };
    assert_eq!(sent.path, "/v1/messages");
    assert_eq!(sent.headers["x-api-key"], KEY);
    assert_eq!(sent.headers["anthropic-version"], "2023-06-01");
    let body = &sent.body;
    let space = ActionSpace::new(&graph(), &request().choices).unwrap();
    assert_eq!(
        body["tools"][0]["input_schema"],
        serde_json::to_value(plan_schema(&space, 1000)).unwrap()
    );
    assert_eq!(body["tools"][0]["name"], "plan");
    assert_eq!(body["tool_choice"], json!({"type": "tool", "name": "plan"}));
    assert!(
        body["system"]
            .as_str()
            .unwrap()
            .contains("HOW TO READ THE SCENE GRAPH")
    );
    let image = &body["messages"][0]["content"][1];
    assert_eq!(image["type"], "image");
    assert_eq!(image["source"]["media_type"], "image/jpeg");
    assert_eq!(
        image["source"]["data"],
        base64::engine::general_purpose::STANDARD.encode([0xff, 0xd8, 0xff, 9])
    );

    let decision = response.decision.unwrap();
    assert_eq!(
        (decision.answer.as_str(), decision.is_confident),
        ("A", true)
    );
    let usage = response.usage.unwrap();
    assert_eq!(
        (usage.prompt_tokens, usage.completion_tokens, usage.attempts),
        (900, 120, 1)
    );
    assert_eq!(usage.model, "claude-mock");
}

/// `anthropic-version` is 2023-06-01 unless `[planner.http] headers` names another, in any
/// case.
#[tokio::test]
async fn an_anthropic_version_header_replaces_the_default() {
    let (_, object) = kettle();
    let mock = MockVlm::start(vec![Canned::json(&tool_reply(&object, "tool_use"))]).await;
    let mut config = config(&mock);
    config.http.headers.insert(
        "Anthropic-Version".into(),
        HeaderSetting::Text("2099-01-01".into()),
    );
    with_config(&config).plan(&request()).await.unwrap();
    let [sent] = &mock.requests()[..] else {
        panic!("one request expected")
    };
    assert_eq!(sent.headers["anthropic-version"], "2099-01-01");
}

#[tokio::test]
async fn a_rejected_tool_call_gets_an_error_tool_result() {
    let (_, object) = kettle();
    let mock = MockVlm::start(vec![
        Canned::json(&tool_reply("object_404", "tool_use")),
        Canned::json(&tool_reply(&object, "tool_use")),
    ])
    .await;
    let response = planner(&mock).plan(&request()).await.unwrap();
    assert_eq!(response.usage.unwrap().attempts, 2);
    let messages = mock.requests()[1].body["messages"].clone();
    assert_eq!(messages[1]["role"], "assistant");
    assert_eq!(messages[1]["content"][0]["type"], "tool_use");
    assert_eq!(messages[1]["content"][0]["id"], "toolu_object_404");
    let result = &messages[2]["content"][0];
    assert_eq!(
        (&result["type"], &result["tool_use_id"], &result["is_error"]),
        (
            &json!("tool_result"),
            &json!("toolu_object_404"),
            &json!(true)
        )
    );
    assert!(
        result["content"]
            .as_str()
            .unwrap()
            .contains("unknown object \"object_404\"")
    );
}

#[tokio::test]
async fn max_tokens_stops_and_missing_tool_calls_are_failures() {
    let (_, object) = kettle();
    let text_only =
        json!({"content": [{"type": "text", "text": "I think A."}], "stop_reason": "end_turn"});
    let mock = MockVlm::start(vec![
        Canned::json(&tool_reply(&object, "max_tokens")),
        Canned::json(&text_only),
        Canned::json(&text_only),
    ])
    .await;
    let error = planner(&mock).plan(&request()).await.unwrap_err();
    match error {
        PlanError::NoValidReply {
            attempts: 3,
            last: ReplyError::Invalid(message),
        } => assert!(
            message.contains("does not call the `plan` tool"),
            "{message}"
        ),
        other => panic!("unexpected {other:?}"),
    }
    // The truncated first reply was fed back as a failure.
    let feedback = mock.requests()[1].body["messages"][2]["content"][0]["content"]
        .as_str()
        .unwrap()
        .to_owned();
    assert!(feedback.contains("cut off"), "{feedback}");
}
