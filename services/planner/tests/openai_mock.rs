//! The OpenAI-compatible backend against a mock API on a loopback port: what the request
//! carries (schema, images, key), and the documented path of every failure: malformed JSON,
//! unknown ids, an object outside its room, 429 with `Retry-After`, 5xx, slow responses, other
//! 4xx, truncation and refusals. Also: the API key never reaches logs or errors, and room labels
//! are cached by object set.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::{
    io::Write,
    sync::{Arc, Mutex},
    time::{Duration, Instant},
};

use base64::Engine as _;
use grapheqa_planner::mock_vlm::{Canned, MockVlm, chat};
use grapheqa_planner::{
    BackendError, BackendKind, EnvHeader, HeaderSetting, HttpConfig, PlanError, Planner,
    PlannerConfig, ReplyError, ResponseFormat, SetupError, fixture,
    schema::{ActionSpace, plan_schema},
};
use grapheqa_proto::v1::{
    EncodedImage, LabelRoomsRequest, PlanRequest, RoomObjects, planner_step::Step,
};
use serde_json::{Value, json};

const KEY: &str = "sk-test-never-log-me-0123456789";
const PNG: &[u8] = &[0x89, b'P', b'N', b'G', 1, 2, 3];
const JPEG: &[u8] = &[0xff, 0xd8, 0xff, 4, 5, 6];

fn config(mock: &MockVlm) -> PlannerConfig {
    let mut config = PlannerConfig {
        backend: BackendKind::Openai,
        http: HttpConfig {
            connect_timeout_s: 1.0,
            request_timeout_s: 2.0,
            max_retries: 2,
            backoff_range_ms: [10, 40],
            retry_after_max_s: 5.0,
            ..HttpConfig::default()
        },
        ..PlannerConfig::default()
    };
    config.openai.base_url = mock.base_url();
    config.openai.api_key_env = "MOCK_API_KEY".into();
    config
}

fn planner(config: &PlannerConfig) -> Planner {
    Planner::with_env(config, &|name| {
        (name == "MOCK_API_KEY").then(|| KEY.to_owned())
    })
    .unwrap()
}

fn request() -> PlanRequest {
    PlanRequest {
        question: "How many chairs are in the dining room?".into(),
        choices: fixture::count_choices(),
        scene_graph: Some(fixture::small_house_with_frontier()),
        images: vec![
            EncodedImage {
                mime_type: "image/png".into(),
                data: PNG.to_vec().into(),
                width: 1,
                height: 1,
            },
            EncodedImage {
                mime_type: "image/jpeg".into(),
                data: JPEG.to_vec().into(),
                width: 1,
                height: 1,
            },
        ],
        step: 3,
        ..Default::default()
    }
}

/// A reply going to `object` in `room`.
fn reply_to(room: &str, object: &str) -> String {
    json!({
        "image_description": "a table with chairs",
        "scene_graph_description": "five rooms",
        "answer": {"explanation_answer": "four chairs", "answer": "C",
                   "explanation_confidence": "seen", "confidence_level": 0.7, "is_confident": false},
        "steps": [{"explanation_room": "chairs are in the dining room", "room_id": room,
                   "explanation_object": "a chair", "object_id": object}],
    })
    .to_string()
}

fn chair() -> (String, String) {
    let chair = fixture::small_house_with_frontier()
        .objects
        .into_iter()
        .find(|o| o.label == "chair")
        .unwrap();
    (chair.room_id, chair.id)
}

fn valid() -> String {
    let (room, object) = chair();
    reply_to(&room, &object)
}

#[tokio::test]
async fn the_request_carries_schema_images_and_key() {
    let mock = MockVlm::start(vec![Canned::json(&chat(&valid(), "stop"))]).await;
    let response = planner(&config(&mock)).plan(&request()).await.unwrap();

    let [sent] = &mock.requests()[..] else {
        panic!("one request expected")
    };
    assert_eq!(sent.path, "/v1/chat/completions");
    assert_eq!(sent.headers["authorization"], format!("Bearer {KEY}"));
    let body = &sent.body;
    assert_eq!(body["model"], "gpt-4o");
    assert_eq!(body["max_completion_tokens"], 4096);
    let format = &body["response_format"];
    assert_eq!(format["type"], "json_schema");
    assert_eq!(format["json_schema"]["name"], "plan");
    assert_eq!(format["json_schema"]["strict"], true);
    let space = ActionSpace::new(
        &fixture::small_house_with_frontier(),
        &fixture::count_choices(),
    )
    .unwrap();
    // OpenAI's strict subset: the schema without `maxLength`.
    assert_eq!(
        format["json_schema"]["schema"],
        serde_json::to_value(plan_schema(&space, 1000).without("maxLength")).unwrap()
    );

    let system = body["messages"][0]["content"].as_str().unwrap();
    assert_eq!(body["messages"][0]["role"], "system");
    assert!(system.contains("HOW TO READ THE SCENE GRAPH") && system.contains("ABOUT THE IMAGES"));
    let user = &body["messages"][1]["content"];
    assert!(
        user[0]["text"]
            .as_str()
            .unwrap()
            .contains("QUESTION: How many chairs are in the dining room?")
    );
    let b64 = |data: &[u8]| base64::engine::general_purpose::STANDARD.encode(data);
    assert_eq!(user[1]["type"], "image_url");
    assert_eq!(
        user[1]["image_url"]["url"],
        format!("data:image/png;base64,{}", b64(PNG))
    );
    assert_eq!(
        user[2]["image_url"]["url"],
        format!("data:image/jpeg;base64,{}", b64(JPEG))
    );
    assert_eq!(user.as_array().unwrap().len(), 3);

    let decision = response.decision.unwrap();
    assert_eq!(decision.answer, "C");
    let (room, object) = chair();
    assert!(matches!(&decision.steps[0].step,
        Some(Step::GotoObject(s)) if s.room_id == room && s.object_id == object));
    let usage = response.usage.unwrap();
    assert_eq!(
        (usage.prompt_tokens, usage.completion_tokens, usage.attempts),
        (1200, 150, 1)
    );
    assert_eq!(usage.model, "mock-model-2025");
    assert!(usage.latency_ms > 0.0);
    assert_eq!(response.raw_response, valid());
}

#[tokio::test]
async fn malformed_json_is_fed_back_and_retried() {
    let mock = MockVlm::start(vec![
        Canned::json(&chat("{\"answer\": oops", "stop")),
        Canned::json(&chat(&valid(), "stop")),
    ])
    .await;
    let response = planner(&config(&mock)).plan(&request()).await.unwrap();
    let usage = response.usage.unwrap();
    assert_eq!((usage.attempts, usage.prompt_tokens), (2, 2400));
    let requests = mock.requests();
    let messages = requests[1].body["messages"].as_array().unwrap();
    assert_eq!(messages.len(), 4);
    assert_eq!(
        messages[2],
        json!({"role": "assistant", "content": "{\"answer\": oops"})
    );
    assert!(
        messages[3]["content"]
            .as_str()
            .unwrap()
            .contains("invalid JSON"),
        "{}",
        messages[3]
    );
}

#[tokio::test]
async fn unknown_ids_exhaust_the_attempts_with_a_typed_error() {
    let bad = reply_to("room_2", "object_999");
    let mock = MockVlm::start(vec![Canned::json(&chat(&bad, "stop")); 3]).await;
    let error = planner(&config(&mock)).plan(&request()).await.unwrap_err();
    match &error {
        PlanError::NoValidReply {
            attempts: 3,
            last: ReplyError::Invalid(message),
        } => {
            assert!(
                message.contains("unknown object \"object_999\""),
                "{message}"
            );
        }
        other => panic!("unexpected {other:?}"),
    }
    assert_eq!(mock.requests().len(), 3);
}

#[tokio::test]
async fn an_object_outside_its_room_is_rejected_then_corrected() {
    let (_, object) = chair();
    let mock = MockVlm::start(vec![
        Canned::json(&chat(&reply_to("room_0", &object), "stop")),
        Canned::json(&chat(&valid(), "stop")),
    ])
    .await;
    let response = planner(&config(&mock)).plan(&request()).await.unwrap();
    assert_eq!(response.usage.unwrap().attempts, 2);
    let feedback = mock.requests()[1].body["messages"][3]["content"]
        .as_str()
        .unwrap()
        .to_owned();
    assert!(
        feedback.contains("not in the chosen room room_0"),
        "{feedback}"
    );
}

#[tokio::test]
async fn rate_limits_honour_retry_after() {
    let mock = MockVlm::start(vec![
        Canned::status(429, "{\"error\": \"slow down\"}").header("retry-after", "1"),
        Canned::json(&chat(&valid(), "stop")),
    ])
    .await;
    let started = Instant::now();
    let response = planner(&config(&mock)).plan(&request()).await.unwrap();
    // The configured backoff is 10 ms; only the server's Retry-After explains a 1 s wait.
    assert!(
        started.elapsed() >= Duration::from_millis(950),
        "{:?}",
        started.elapsed()
    );
    assert_eq!(response.usage.unwrap().attempts, 2);
}

#[tokio::test]
async fn a_retry_after_beyond_the_cap_fails_at_once() {
    let mock = MockVlm::start(vec![Canned::status(429, "{}").header("retry-after", "120")]).await;
    let error = planner(&config(&mock)).plan(&request()).await.unwrap_err();
    assert_eq!(
        error,
        PlanError::Backend(BackendError::RateLimited { attempts: 1 })
    );
    assert_eq!(mock.requests().len(), 1);
}

#[tokio::test]
async fn server_errors_are_retried_then_reported() {
    let mock = MockVlm::start(vec![
        Canned::status(500, "boom"),
        Canned::status(503, "busy"),
        Canned::json(&chat(&valid(), "stop")),
    ])
    .await;
    let response = planner(&config(&mock)).plan(&request()).await.unwrap();
    assert_eq!(response.usage.unwrap().attempts, 3);

    // The mock answers 500 once its queue is empty: 1 request + 2 retries, then the error.
    let mock = MockVlm::start(Vec::new()).await;
    let error = planner(&config(&mock)).plan(&request()).await.unwrap_err();
    assert!(
        matches!(&error, PlanError::Backend(BackendError::Unavailable { attempts: 3, message }) if message.contains("500")),
        "{error:?}"
    );
    assert_eq!(mock.requests().len(), 3);
}

#[tokio::test]
async fn slow_responses_time_out_and_are_retried() {
    let slow = Canned::json(&chat(&valid(), "stop")).delayed(Duration::from_secs(3));
    let config_fast = |mock: &MockVlm| {
        let mut config = config(mock);
        config.http.request_timeout_s = 0.3;
        config.http.max_retries = 1;
        config
    };
    let mock = MockVlm::start(vec![slow.clone(), Canned::json(&chat(&valid(), "stop"))]).await;
    let response = planner(&config_fast(&mock)).plan(&request()).await.unwrap();
    assert_eq!(response.usage.unwrap().attempts, 2);

    let mock = MockVlm::start(vec![slow.clone(), slow]).await;
    let error = planner(&config_fast(&mock))
        .plan(&request())
        .await
        .unwrap_err();
    assert_eq!(
        error,
        PlanError::Backend(BackendError::Timeout { attempts: 2 })
    );
}

#[tokio::test]
async fn other_client_errors_are_not_retried() {
    let mock = MockVlm::start(vec![Canned::status(
        400,
        "{\"error\": {\"message\": \"bad schema\"}}",
    )])
    .await;
    let error = planner(&config(&mock)).plan(&request()).await.unwrap_err();
    assert!(
        matches!(&error, PlanError::Backend(BackendError::Rejected { status: 400, message }) if message.contains("bad schema")),
        "{error:?}"
    );
    assert_eq!(mock.requests().len(), 1);
}

#[tokio::test]
async fn truncated_and_refused_replies_are_failures() {
    let refusal = json!({"choices": [{"message": {"role": "assistant", "content": null,
        "refusal": "I cannot help with that."}, "finish_reason": "stop"}]});
    let mock = MockVlm::start(vec![
        Canned::json(&chat(&valid()[..40], "length")),
        Canned::json(&refusal),
        Canned::json(&chat(&valid(), "stop")),
    ])
    .await;
    let response = planner(&config(&mock)).plan(&request()).await.unwrap();
    assert_eq!(response.usage.unwrap().attempts, 3);
    let requests = mock.requests();
    let feedback = requests[1].body["messages"][3]["content"]
        .as_str()
        .unwrap()
        .to_owned();
    assert!(feedback.contains("cut off"), "{feedback}");

    let mock = MockVlm::start(vec![Canned::json(&chat(&valid(), "length")); 3]).await;
    let error = planner(&config(&mock)).plan(&request()).await.unwrap_err();
    assert_eq!(
        error,
        PlanError::NoValidReply {
            attempts: 3,
            last: ReplyError::Truncated
        }
    );
}

/// The log lines of the current thread, while a [`Capture`] is alive. A process-wide subscriber
/// (installed once, every level enabled) routes each line to its thread's capture, so no test's
/// capture depends on which callsites another test of the binary hit first: a thread-local
/// `set_default` subscriber does, through tracing's process-wide callsite interest cache.
struct Capture(Arc<Mutex<Vec<u8>>>);

thread_local! {
    static CAPTURE: std::cell::RefCell<Option<Arc<Mutex<Vec<u8>>>>> =
        const { std::cell::RefCell::new(None) };
}

/// Where a log line goes: its thread's capture, or nowhere.
struct ThreadSink;

impl Write for ThreadSink {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        CAPTURE.with_borrow(|sink| {
            if let Some(sink) = sink {
                sink.lock().unwrap().extend_from_slice(buf);
            }
        });
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl Capture {
    /// Starts capturing this thread's log lines (a `#[tokio::test]` runs on one thread).
    fn start() -> Self {
        static INSTALL: std::sync::Once = std::sync::Once::new();
        INSTALL.call_once(|| {
            tracing_subscriber::fmt()
                .with_max_level(tracing::Level::TRACE)
                .with_writer(|| ThreadSink)
                .init();
        });
        let sink = Arc::new(Mutex::new(Vec::new()));
        CAPTURE.with_borrow_mut(|capture| *capture = Some(sink.clone()));
        Self(sink)
    }

    /// What was logged so far.
    fn text(&self) -> String {
        String::from_utf8(self.0.lock().unwrap().clone()).unwrap()
    }
}

impl Drop for Capture {
    fn drop(&mut self) {
        CAPTURE.with_borrow_mut(|capture| *capture = None);
    }
}

#[tokio::test]
async fn the_api_key_is_never_logged() {
    // Regression: with a thread-local `set_default` subscriber this failed whenever the other
    // tests of this binary ran in the same process (plain `cargo test`), never alone.
    let capture = Capture::start();

    let mock = MockVlm::start(vec![
        Canned::status(500, "boom"),
        Canned::json(&chat("not json", "stop")),
        Canned::status(401, "{\"error\": \"invalid key\"}"),
    ])
    .await;
    let planner = planner(&config(&mock));
    let error = planner.plan(&request()).await.unwrap_err();
    assert!(
        matches!(
            error,
            PlanError::Backend(BackendError::Rejected { status: 401, .. })
        ),
        "{error:?}"
    );
    // The key did reach the server, so it was in play.
    assert_eq!(
        mock.requests()[0].headers["authorization"],
        format!("Bearer {KEY}")
    );

    let logs = capture.text();
    assert!(
        logs.contains("retrying model API call") && logs.contains("model reply rejected"),
        "{logs}"
    );
    for text in [
        logs,
        error.to_string(),
        format!("{error:?}"),
        format!("{planner:?}"),
    ] {
        assert!(
            !text.contains(KEY) && !text.contains("never-log-me"),
            "key leaked: {text}"
        );
    }
}

#[tokio::test]
async fn json_object_mode_and_keyless_servers() {
    let mock = MockVlm::start(vec![Canned::json(&chat(
        &format!("```json\n{}\n```", valid()),
        "stop",
    ))])
    .await;
    let mut config = config(&mock);
    config.openai.response_format = ResponseFormat::JsonObject;
    config.openai.api_key_env = String::new();
    config.openai.max_tokens_field = "max_tokens".into();
    config.openai.model = "llama3.2-vision".into();
    config.openai.temperature = Some(0.0);
    let response = Planner::with_env(&config, &|_| None)
        .unwrap()
        .plan(&request())
        .await
        .unwrap();
    assert_eq!(response.decision.unwrap().answer, "C");
    let body = &mock.requests()[0].body;
    assert!(!mock.requests()[0].headers.contains_key("authorization"));
    assert_eq!(body["response_format"], json!({"type": "json_object"}));
    assert_eq!(
        (&body["max_tokens"], &body["temperature"], &body["model"]),
        (&json!(4096), &json!(0.0), &json!("llama3.2-vision"))
    );
    assert!(body.get("max_completion_tokens").is_none());
    let system = body["messages"][0]["content"].as_str().unwrap();
    assert!(
        system.contains("validates against this JSON Schema") && system.contains("\"frontier_0\"")
    );
}

#[test]
fn a_missing_api_key_is_a_setup_error() {
    let mut config = PlannerConfig {
        backend: BackendKind::Openai,
        ..PlannerConfig::default()
    };
    config.openai.api_key_env = "NOT_SET_ANYWHERE".into();
    let error = Planner::with_env(&config, &|_| None).unwrap_err();
    assert!(
        matches!(&error, SetupError::MissingApiKey(name) if name == "NOT_SET_ANYWHERE"),
        "{error}"
    );
}

fn label_reply(label: &str) -> Value {
    chat(
        &json!({"reasoning": "objects", "label": label}).to_string(),
        "stop",
    )
}

#[tokio::test]
async fn room_labels_are_structured_and_cached_by_object_set() {
    let mock = MockVlm::start(vec![
        Canned::json(&chat(
            "{\"reasoning\": \"x\", \"label\": \"attic\"}",
            "stop",
        )),
        Canned::json(&label_reply("kitchen")),
        Canned::json(&label_reply("bathroom")),
    ])
    .await;
    let planner = planner(&config(&mock));
    let rooms = |labels: &[(&str, &[&str])]| LabelRoomsRequest {
        rooms: labels
            .iter()
            .map(|(id, objects)| RoomObjects {
                room_id: (*id).into(),
                object_labels: objects.iter().map(|o| (*o).to_owned()).collect(),
            })
            .collect(),
        vocabulary: Vec::new(),
    };
    let request = rooms(&[
        ("room_0", &["stove", "sink"]),
        ("room_1", &["Sink", "stove", "sink"]),
        ("room_2", &["toilet"]),
    ]);
    let response = planner.label_rooms(&request).await.unwrap();
    let labels: Vec<(&str, &str)> = response
        .labels
        .iter()
        .map(|l| (l.room_id.as_str(), l.label.as_str()))
        .collect();
    assert_eq!(
        labels,
        [
            ("room_0", "kitchen"),
            ("room_1", "kitchen"),
            ("room_2", "bathroom")
        ]
    );
    // "attic" was rejected and retried; room_1 has room_0's object set and cost no call.
    assert_eq!(mock.requests().len(), 3);
    let first = &mock.requests()[0].body;
    let schema = &first["response_format"]["json_schema"]["schema"];
    assert_eq!(
        schema["properties"]["label"]["enum"]
            .as_array()
            .unwrap()
            .len(),
        15
    );
    assert!(
        first["messages"][1]["content"]
            .as_str()
            .unwrap()
            .contains("OBJECTS: sink, stove")
    );

    let again = planner.label_rooms(&request).await.unwrap();
    assert_eq!(again.labels, response.labels);
    assert_eq!(again.usage.unwrap().attempts, 0);
    assert_eq!(mock.requests().len(), 3);
}

#[tokio::test]
async fn additional_properties_can_be_left_out_for_servers_that_reject_it() {
    let mock = MockVlm::start(vec![Canned::json(&chat(&valid(), "stop"))]).await;
    let mut config = config(&mock);
    config.openai.additional_properties = false;
    planner(&config).plan(&request()).await.unwrap();
    let schema = mock.requests()[0].body["response_format"]["json_schema"]["schema"].to_string();
    assert!(
        !schema.contains("additionalProperties") && schema.contains("object_id"),
        "{schema}"
    );
}

/// Issue 20: `[planner.http] headers`, written out or read from the environment, ride on every
/// request (Azure's `api-key`, an organisation header); a missing variable or a bad CA bundle
/// is a setup error naming what to fix.
#[tokio::test]
async fn extra_headers_reach_the_server_and_bad_settings_are_named() {
    let mock = MockVlm::start(vec![Canned::json(&chat(&valid(), "stop"))]).await;
    let mut config = config(&mock);
    config.http.headers.insert(
        "OpenAI-Organization".into(),
        HeaderSetting::Text("org-robots".into()),
    );
    config.http.headers.insert(
        "api-key".into(),
        HeaderSetting::Env(EnvHeader {
            env: "MOCK_API_KEY".into(),
        }),
    );
    planner(&config).plan(&request()).await.unwrap();
    let [sent] = &mock.requests()[..] else {
        panic!("one request expected")
    };
    assert_eq!(sent.headers["openai-organization"], "org-robots");
    assert_eq!(sent.headers["api-key"], KEY);

    config.http.headers.insert(
        "x-extra".into(),
        HeaderSetting::Env(EnvHeader {
            env: "UNSET_VAR".into(),
        }),
    );
    let error = Planner::with_env(&config, &|name| {
        (name == "MOCK_API_KEY").then(|| KEY.to_owned())
    })
    .unwrap_err();
    assert!(error.to_string().contains("UNSET_VAR"), "{error}");

    let dir = tempfile::tempdir().unwrap();
    let not_pem = dir.path().join("ca.pem");
    std::fs::write(&not_pem, "no certificate here\n").unwrap();
    let mut config = self::config(&mock);
    config.http.ca_path = Some(not_pem);
    let error = planner_error(&config);
    assert!(error.contains("http.ca_path"), "{error}");
    config.http.ca_path = Some(dir.path().join("missing.pem"));
    let error = planner_error(&config);
    assert!(
        error.contains("http.ca_path") && error.contains("missing.pem"),
        "{error}"
    );
}

fn planner_error(config: &PlannerConfig) -> String {
    Planner::with_env(config, &|name| {
        (name == "MOCK_API_KEY").then(|| KEY.to_owned())
    })
    .unwrap_err()
    .to_string()
}
