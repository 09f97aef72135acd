//! The constrained-decoding mode of each server family, against the mock API on a loopback
//! port: where each `response_format` puts the schema (and that it is the only place), plain
//! string content without images, text-only models (`vision = false`), and the retry
//! classification of rejected formats (llama-cpp-python answers a body it cannot validate with
//! HTTP 500).

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use grapheqa_planner::mock_vlm::{Canned, MockVlm, chat};
use grapheqa_planner::{
    BackendError, PlanError, Planner, PlannerConfig, ResponseFormat, fixture,
    schema::{ActionSpace, MAX_EXPLANATION_CHARS, plan_schema},
};
use grapheqa_proto::v1::{EncodedImage, PlanRequest};
use grapheqa_runtime::ServiceConfig as _;
use serde_json::{Value, json};

fn image() -> EncodedImage {
    EncodedImage {
        mime_type: "image/png".into(),
        data: vec![0x89, b'P', b'N', b'G', 1].into(),
        width: 1,
        height: 1,
    }
}

fn request(images: Vec<EncodedImage>) -> PlanRequest {
    PlanRequest {
        question: "How many chairs are in the dining room?".into(),
        choices: fixture::count_choices(),
        scene_graph: Some(fixture::small_house_with_frontier()),
        images,
        ..Default::default()
    }
}

/// A valid reply: going to the frontier.
fn reply() -> String {
    json!({
        "image_description": "none",
        "scene_graph_description": "five rooms",
        "answer": {"explanation_answer": "unsure", "answer": "B",
                   "explanation_confidence": "not seen", "confidence_level": 0.25,
                   "is_confident": false},
        "steps": [{"explanation_frontier": "unexplored", "frontier_id": "frontier_0"}],
    })
    .to_string()
}

fn config(mock: &MockVlm, format: ResponseFormat) -> PlannerConfig {
    let mut config = mock.planner_config();
    config.openai.response_format = format;
    config.openai.max_tokens_field = "max_tokens".into();
    config.openai.max_output_tokens = 700;
    config.http.max_retries = 2;
    config.http.backoff_range_ms = [1, 2];
    config
}

/// The one request `format` sends for a planning step without images.
async fn sent(format: ResponseFormat) -> Value {
    let mock = MockVlm::start(vec![Canned::json(&chat(&reply(), "stop"))]).await;
    let config = config(&mock, format);
    let response = Planner::new(&config)
        .unwrap()
        .plan(&request(Vec::new()))
        .await
        .unwrap();
    assert_eq!(response.decision.unwrap().answer, "B");
    let [sent] = &mock.requests()[..] else {
        panic!("one request expected")
    };
    assert_eq!(sent.path, "/v1/chat/completions");
    sent.body.clone()
}

fn plan_schema_value() -> Value {
    let space = ActionSpace::new(
        &fixture::small_house_with_frontier(),
        &fixture::count_choices(),
    )
    .unwrap();
    serde_json::to_value(plan_schema(&space, 1000)).unwrap()
}

/// The constrained-decoding fields of a body, each holding at most one schema.
fn format_fields(body: &Value) -> Vec<&str> {
    [
        "response_format",
        "guided_json",
        "structured_outputs",
        "format",
    ]
    .into_iter()
    .filter(|field| body.get(field).is_some())
    .collect()
}

#[tokio::test]
async fn each_mode_puts_the_schema_where_its_server_reads_it() {
    let schema = plan_schema_value();
    let body = sent(ResponseFormat::JsonObjectSchema).await;
    assert_eq!(
        body["response_format"],
        json!({"type": "json_object", "schema": schema})
    );
    let body = sent(ResponseFormat::GuidedJson).await;
    assert_eq!(body["guided_json"], schema);
    assert_eq!(format_fields(&body), ["guided_json"]);
    let body = sent(ResponseFormat::StructuredOutputs).await;
    assert_eq!(body["structured_outputs"], json!({"json": schema}));
    assert_eq!(format_fields(&body), ["structured_outputs"]);
    // Grammar-based modes keep the length bounds, and the prompt carries no schema.
    assert!(body.to_string().contains("\"maxLength\""));
    assert!(
        !body["messages"][0]["content"]
            .as_str()
            .unwrap()
            .contains("JSON Schema")
    );

    // OpenAI's strict subset has no maxLength; `json_schema_nonstrict` keeps the bounds.
    let strict = sent(ResponseFormat::JsonSchema).await;
    let strict_schema = &strict["response_format"]["json_schema"]["schema"];
    assert!(!strict_schema.to_string().contains("maxLength"));
    assert_eq!(
        strict_schema["properties"]["steps"]["maxItems"],
        schema["properties"]["steps"]["maxItems"]
    );
    let loose = sent(ResponseFormat::JsonSchemaNonstrict).await;
    assert_eq!(loose["response_format"]["json_schema"]["schema"], schema);
    assert_eq!(loose["response_format"]["json_schema"]["strict"], false);

    // The fallback: JSON mode, the schema in the system prompt.
    let body = sent(ResponseFormat::JsonObject).await;
    assert_eq!(body["response_format"], json!({"type": "json_object"}));
    assert!(
        body["messages"][0]["content"]
            .as_str()
            .unwrap()
            .contains(&format!("\"maxLength\":{MAX_EXPLANATION_CHARS}"))
    );
    for body in [&strict, &loose, &body] {
        assert_eq!(format_fields(body), ["response_format"]);
        // Regression: llama-cpp-python's chat templates failed with "can only concatenate str
        // (not "list") to str" on content parts without any image.
        assert!(body["messages"][1]["content"].is_string(), "{body}");
        assert_eq!(body["max_tokens"], 700);
    }
}

#[tokio::test]
async fn ollamas_native_api_takes_format_options_and_images_per_message() {
    let native = json!({
        "model": "qwen2.5vl:7b", "created_at": "2025-01-01T00:00:00Z",
        "message": {"role": "assistant", "content": reply()},
        "done": true, "done_reason": "stop", "prompt_eval_count": 900, "eval_count": 80,
    });
    let mock = MockVlm::start(vec![Canned::json(&native)]).await;
    let mut config = config(&mock, ResponseFormat::OllamaFormat);
    config.openai.base_url = format!("http://{}/api", mock.addr);
    config.openai.temperature = Some(0.0);
    config.validate().unwrap();
    let response = Planner::new(&config)
        .unwrap()
        .plan(&request(vec![image()]))
        .await
        .unwrap();
    let usage = response.usage.unwrap();
    assert_eq!(
        (
            usage.prompt_tokens,
            usage.completion_tokens,
            usage.model.as_str()
        ),
        (900, 80, "qwen2.5vl:7b")
    );
    let [sent] = &mock.requests()[..] else {
        panic!("one request expected")
    };
    assert_eq!(sent.path, "/api/chat");
    let body = &sent.body;
    assert_eq!(body["format"], plan_schema_value());
    assert_eq!(format_fields(body), ["format"]);
    assert_eq!(body["stream"], false);
    assert_eq!(
        body["options"],
        json!({"num_predict": 700, "temperature": 0.0})
    );
    let user = &body["messages"][1];
    assert!(user["content"].as_str().unwrap().contains("QUESTION:"));
    assert_eq!(user["images"], json!(["iVBORwE="]));

    // A cut-off native reply is a reply error, retried with feedback.
    let cut = json!({"model": "m", "message": {"role": "assistant", "content": "{\"a\""},
                     "done": true, "done_reason": "length"});
    let mock = MockVlm::start(vec![Canned::json(&cut), Canned::json(&native)]).await;
    config.openai.base_url = format!("http://{}/api", mock.addr);
    let response = Planner::new(&config)
        .unwrap()
        .plan(&request(Vec::new()))
        .await
        .unwrap();
    assert_eq!(response.usage.unwrap().attempts, 2);
    let retry = &mock.requests()[1].body["messages"];
    assert!(retry[3]["content"].as_str().unwrap().contains("cut off"));

    // Ollama's native root and the other formats do not mix.
    config.openai.base_url = "http://localhost:11434/v1".into();
    let error = config.validate().unwrap_err().to_string();
    assert!(error.contains("planner.openai.base_url"), "{error}");
}

#[tokio::test]
async fn a_text_only_model_gets_no_images_and_a_prompt_that_says_so() {
    let mock = MockVlm::start(vec![Canned::json(&chat(&reply(), "stop"))]).await;
    let mut config = config(&mock, ResponseFormat::JsonObjectSchema);
    config.openai.vision = false;
    let planner = Planner::new(&config).unwrap();
    let response = planner
        .plan(&request(vec![image(), image()]))
        .await
        .unwrap();
    let body = &mock.requests()[0].body;
    let user = body["messages"][1]["content"].as_str().unwrap();
    assert!(!body.to_string().contains("data:image/png"));
    assert!(user.contains("QUESTION:"));
    let system = body["messages"][0]["content"].as_str().unwrap();
    assert!(system.contains("You read text only"), "{system}");
    assert!(!system.contains("most question-relevant views"), "{system}");
    assert_eq!(response.prompt, format!("{system}\n\n{user}"));

    // Images without a scene graph leave a text-only model nothing to read.
    let images_only = PlanRequest {
        scene_graph: None,
        ..request(vec![image()])
    };
    let error = planner.plan(&images_only).await.unwrap_err();
    assert!(
        matches!(&error, PlanError::InvalidArgument { field, message }
            if field == "scene_graph" && message.contains("vision = false")),
        "{error}"
    );
    assert_eq!(mock.requests().len(), 1);
}

/// llama-cpp-python 0.3.38's answer to `response_format: {type: "json_schema"}` (recorded from
/// the real server): FastAPI's validation error, wrapped in a 500 by its error handler.
const LLAMA_CPP_PYTHON_500: &str = r#"{"error":{"message":"1 validation error:\n  {'type': 'literal_error', 'loc': ('body', 'response_format', 'type'), 'msg': \"Input should be 'text' or 'json_object'\", 'input': 'json_schema', 'ctx': {'expected': \"'text' or 'json_object'\"}}\n\n  File \"/venv/lib/python3.11/site-packages/llama_cpp/server/app.py\", line 376, in create_chat_completion\n    POST /v1/chat/completions","type":"internal_server_error","param":null,"code":null}}"#;

#[tokio::test]
async fn a_rejected_format_fails_at_once_naming_the_setting() {
    let mock = MockVlm::start(vec![Canned::status(500, LLAMA_CPP_PYTHON_500)]).await;
    let error = Planner::new(&config(&mock, ResponseFormat::JsonSchema))
        .unwrap()
        .plan(&request(Vec::new()))
        .await
        .unwrap_err();
    // Regression: this 500 was retried max_retries times, then the episode failed.
    assert_eq!(mock.requests().len(), 1);
    match &error {
        PlanError::Backend(BackendError::FormatRejected { format, status, .. }) => {
            assert_eq!((*format, *status), ("json_schema", 500));
        }
        other => panic!("unexpected {other:?}"),
    }
    let text = error.to_string();
    assert!(
        text.contains("planner.openai.response_format = \"json_schema\"")
            && text.contains("json_object_schema (llama-cpp-python)"),
        "{text}"
    );

    // A 4xx about the format is named the same way.
    let mock = MockVlm::start(vec![Canned::status(
        400,
        r#"{"error": {"message": "Unrecognized request argument supplied: guided_json"}}"#,
    )])
    .await;
    let error = Planner::new(&config(&mock, ResponseFormat::GuidedJson))
        .unwrap()
        .plan(&request(Vec::new()))
        .await
        .unwrap_err();
    assert!(
        matches!(
            &error,
            PlanError::Backend(BackendError::FormatRejected {
                format: "guided_json",
                status: 400,
                ..
            })
        ),
        "{error:?}"
    );
}

#[tokio::test]
async fn a_validation_500_is_not_retried_and_other_500s_are() {
    let invalid_messages = r#"{"error": {"message": "[{'type': 'missing', 'loc': ('body', 'messages'), 'msg': 'Field required'}]", "type": "internal_server_error"}}"#;
    let mock = MockVlm::start(vec![Canned::status(500, invalid_messages)]).await;
    let error = Planner::new(&config(&mock, ResponseFormat::JsonObjectSchema))
        .unwrap()
        .plan(&request(Vec::new()))
        .await
        .unwrap_err();
    assert!(
        matches!(&error, PlanError::Backend(BackendError::Rejected { status: 500, message }) if message.contains("Field required")),
        "{error:?}"
    );
    assert_eq!(mock.requests().len(), 1);

    let mock = MockVlm::start(vec![
        Canned::status(500, r#"{"error": {"message": "CUDA out of memory"}}"#),
        Canned::json(&chat(&reply(), "stop")),
    ])
    .await;
    let response = Planner::new(&config(&mock, ResponseFormat::JsonObjectSchema))
        .unwrap()
        .plan(&request(Vec::new()))
        .await
        .unwrap();
    assert_eq!(response.usage.unwrap().attempts, 2);
}
