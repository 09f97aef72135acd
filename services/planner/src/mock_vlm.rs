//! A model API for tests: a real axum HTTP server on a loopback port that records every request
//! and answers each from a script: a queue of canned responses, or a function of the request.

use std::{
    collections::VecDeque,
    net::SocketAddr,
    sync::{Arc, Mutex, PoisonError},
    time::Duration,
};

use crate::{BackendKind, PlannerConfig};
use axum::{
    Router,
    body::Bytes,
    http::{HeaderMap, StatusCode, Uri},
    response::{IntoResponse, Response},
};
use serde_json::{Value, json};

/// One canned response.
#[derive(Debug, Clone)]
pub struct Canned {
    pub status: u16,
    pub headers: Vec<(&'static str, String)>,
    pub body: String,
    pub delay: Duration,
}

impl Canned {
    pub fn json(body: &Value) -> Self {
        Self::status(200, &body.to_string())
    }

    pub fn status(status: u16, body: &str) -> Self {
        Self {
            status,
            headers: Vec::new(),
            body: body.into(),
            delay: Duration::ZERO,
        }
    }

    pub fn header(mut self, name: &'static str, value: &str) -> Self {
        self.headers.push((name, value.into()));
        self
    }

    pub fn delayed(mut self, delay: Duration) -> Self {
        self.delay = delay;
        self
    }
}

/// A request the mock received.
#[derive(Debug, Clone)]
pub struct Recorded {
    pub path: String,
    pub headers: HeaderMap,
    pub body: Value,
}

type Script = Box<dyn FnMut(&Recorded) -> Canned + Send>;

struct State {
    script: Script,
    requests: Vec<Recorded>,
}

/// The mock server; it runs until the test's runtime ends.
pub struct MockVlm {
    pub addr: SocketAddr,
    state: Arc<Mutex<State>>,
}

impl std::fmt::Debug for MockVlm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MockVlm")
            .field("addr", &self.addr)
            .finish_non_exhaustive()
    }
}

impl MockVlm {
    /// Answers with `responses` in order, then with 500.
    pub async fn start(responses: Vec<Canned>) -> Self {
        let mut queue: VecDeque<Canned> = responses.into();
        Self::scripted(move |_| {
            queue
                .pop_front()
                .unwrap_or_else(|| Canned::status(500, "no canned response left"))
        })
        .await
    }

    /// Answers every request with `script(request)`.
    #[allow(clippy::expect_used, reason = "a test without its mock cannot go on")]
    pub async fn scripted(script: impl FnMut(&Recorded) -> Canned + Send + 'static) -> Self {
        let state = Arc::new(Mutex::new(State {
            script: Box::new(script),
            requests: Vec::new(),
        }));
        let shared = Arc::clone(&state);
        let app = Router::new().fallback(move |uri: Uri, headers: HeaderMap, body: Bytes| {
            let state = Arc::clone(&shared);
            async move { answer(&state, &uri, headers, &body).await }
        });
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
            .await
            .expect("bind a loopback port");
        let addr = listener.local_addr().expect("local address");
        tokio::spawn(async move { axum::serve(listener, app).await });
        Self { addr, state }
    }

    /// A model that labels rooms with the first label offered and, in a plan reply, walks to the
    /// first frontier (else the first object) the schema offers, never confident; it answers
    /// only when the schema offers no step. Cross-service tests use it to make episodes walk.
    pub async fn walking() -> Self {
        Self::scripted(|request| {
            let body = &request.body;
            let schema = &body["response_format"]["json_schema"]["schema"]["properties"];
            let first = |v: &Value| v["enum"].as_array().and_then(|e| e.first().cloned());
            let answer = json!({"explanation_answer": "not sure yet", "answer": "A",
                                "explanation_confidence": "little seen", "confidence_level": 0.2,
                                "is_confident": false});
            let reply = if schema.get("label").is_some() {
                json!({"reasoning": "its objects", "label": first(&schema["label"])})
            } else if schema.get("steps").is_none() {
                json!({"image_description": "a room", "answer": answer})
            } else {
                let items = &schema["steps"]["items"];
                let actions = items["anyOf"]
                    .as_array()
                    .cloned()
                    .unwrap_or_else(|| vec![items.clone()]);
                let frontier = actions
                    .iter()
                    .find_map(|a| first(&a["properties"]["frontier_id"]));
                let object = actions.iter().find_map(|a| {
                    Some((
                        first(&a["properties"]["room_id"])?,
                        first(&a["properties"]["object_id"])?,
                    ))
                });
                let step = match (frontier, object) {
                    (Some(frontier), _) => {
                        json!({"explanation_frontier": "unexplored", "frontier_id": frontier})
                    }
                    (None, Some((room, object))) => json!({
                        "explanation_room": "there", "room_id": room,
                        "explanation_object": "look", "object_id": object}),
                    (None, None) => Value::Null,
                };
                json!({
                    "image_description": "a room",
                    "scene_graph_description": "rooms and objects",
                    "answer": answer,
                    "steps": if step.is_null() { json!([]) } else { json!([step]) },
                })
            };
            Canned::json(&json!({
                "choices": [{"message": {"role": "assistant", "content": reply.to_string()},
                             "finish_reason": "stop"}],
                "usage": {"prompt_tokens": 100, "completion_tokens": 10},
                "model": "scripted",
            }))
        })
        .await
    }

    /// The base URL to configure (`http://127.0.0.1:<port>/v1`).
    pub fn base_url(&self) -> String {
        format!("http://{}/v1", self.addr)
    }

    /// Every request so far, in order.
    pub fn requests(&self) -> Vec<Recorded> {
        lock(&self.state).requests.clone()
    }

    /// A planner on the OpenAI-compatible backend pointed at this mock, with no API key.
    pub fn planner_config(&self) -> PlannerConfig {
        let mut config = PlannerConfig {
            backend: BackendKind::Openai,
            ..PlannerConfig::default()
        };
        config.openai.base_url = self.base_url();
        config.openai.api_key_env = String::new();
        config
    }
}

fn lock(state: &Mutex<State>) -> std::sync::MutexGuard<'_, State> {
    state.lock().unwrap_or_else(PoisonError::into_inner)
}

async fn answer(state: &Mutex<State>, uri: &Uri, headers: HeaderMap, body: &[u8]) -> Response {
    let canned = {
        let mut state = lock(state);
        let request = Recorded {
            path: uri.path().to_owned(),
            headers,
            body: serde_json::from_slice(body).unwrap_or(Value::Null),
        };
        let canned = (state.script)(&request);
        state.requests.push(request);
        canned
    };
    tokio::time::sleep(canned.delay).await;
    let status = StatusCode::from_u16(canned.status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
    let mut response = (status, canned.body).into_response();
    for (name, value) in canned.headers {
        if let Ok(value) = value.parse() {
            response.headers_mut().insert(name, value);
        }
    }
    response
}

/// A chat completions reply whose message content is `content`.
pub fn chat(content: &str, finish_reason: &str) -> Value {
    json!({
        "id": "chatcmpl-1",
        "object": "chat.completion",
        "model": "mock-model-2025",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content, "refusal": null},
                     "finish_reason": finish_reason}],
        "usage": {"prompt_tokens": 1200, "completion_tokens": 150, "total_tokens": 1350},
    })
}
