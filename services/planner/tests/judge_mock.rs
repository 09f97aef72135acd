//! `JudgeAnswer` (OpenEQA's LLM-Match) against mock model APIs on a loopback port: the judge
//! prompt and schema are sent (OpenEQA's prompt in free text, called as OpenEQA calls it), the
//! mark is parsed, unusable marks are fed back and retried,
//! bad requests never reach the model; and over a real gRPC server through the gRPC client of
//! the `Planner` trait, the heuristic backend's string-match baseline and the InvalidArgument
//! mapping.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use grapheqa_planner::mock_vlm::{Canned, MockVlm, chat};
use grapheqa_planner::{
    BackendKind, JudgeBackend, PlanError, Planner, PlannerConfig, PlannerGrpc, ReplyError,
    SetupError, judge,
};
use grapheqa_proto::{
    ErrorCode,
    service::Planner as _,
    v1::{JudgeAnswerRequest, JudgeRubric},
};
use grapheqa_runtime::{
    LoopbackServer, ServiceConfig as _, ServiceSet,
    client::{Connection, PlannerClient},
    security::ClientSecurity,
};
use serde_json::{Value, json};

fn openai(mock: &MockVlm) -> Planner {
    let mut config = PlannerConfig {
        backend: BackendKind::Openai,
        ..PlannerConfig::default()
    };
    config.openai.base_url = mock.base_url();
    config.openai.api_key_env = String::new();
    config.http.backoff_range_ms[0] = 10;
    Planner::new(&config).unwrap()
}

fn request() -> JudgeAnswerRequest {
    JudgeAnswerRequest {
        question: "What is on the stove?".into(),
        reference_answer: "a red kettle".into(),
        extra_answers: vec!["kettle".into()],
        candidate_answer: "There is a kettle on it.".into(),
    }
}

#[tokio::test]
async fn the_judge_prompt_is_sent_and_the_mark_parsed() {
    let mock = MockVlm::start(vec![Canned::json(&chat("{\"score\": 4}", "stop"))]).await;
    let response = openai(&mock).judge_answer(&request()).await.unwrap();
    assert_eq!(response.score, 4);
    assert_eq!(response.raw_response, "{\"score\": 4}");
    assert_eq!(response.rubric(), JudgeRubric::OurPrompt);
    let usage = response.usage.clone().unwrap();
    assert_eq!(
        (usage.attempts, usage.prompt_tokens, usage.model.as_str()),
        (1, 1200, "mock-model-2025")
    );

    let [sent] = &mock.requests()[..] else {
        panic!("one request expected")
    };
    assert_eq!(sent.path, "/v1/chat/completions");
    let messages = sent.body["messages"].as_array().unwrap();
    let system = messages[0]["content"].as_str().unwrap();
    assert_eq!(system, judge::system_prompt(None).unwrap());
    assert!(system.contains("LLM-Match"), "{system}");
    // No image: the content is a plain string (text-only chat templates need one).
    let user = messages[1]["content"].as_str().unwrap();
    for part in [
        "QUESTION: What is on the stove?",
        "CORRECT ANSWER: a red kettle",
        "ALSO CORRECT: kettle",
        "CANDIDATE ANSWER: There is a kettle on it.",
    ] {
        assert!(user.contains(part), "{part} missing from {user}");
    }
    let format = &sent.body["response_format"];
    assert_eq!(format["json_schema"]["name"], "llm_match");
    assert_eq!(
        format["json_schema"]["schema"]["properties"]["score"]["enum"],
        json!([1, 2, 3, 4, 5])
    );
    // The response's prompt is what was sent: system, then user.
    assert_eq!(response.prompt, format!("{system}\n\n{user}"));
}

/// Prompt files in OpenEQA's template form (Python `str.format` fields), written here.
fn openeqa_prompts(dir: &std::path::Path) -> PlannerConfig {
    let single = dir.join("mmbench.txt");
    let extra = dir.join("mmbench-extra.txt");
    std::fs::write(
        &single,
        "\nGrade it {{1-5}}.\nQuestion: {question}\nAnswer: {answer}\nResponse: {prediction}\n",
    )
    .unwrap();
    std::fs::write(
        &extra,
        "Question: {question}\nAnswer: {answer}\nExtra Answers: {extra_answers}\nResponse: {prediction}",
    )
    .unwrap();
    let mut config = PlannerConfig::default();
    config.judge.openeqa_prompts_dir = Some(dir.to_owned());
    config
}

#[tokio::test]
async fn a_judge_model_apart_from_the_planner_reads_openeqas_prompt_files() {
    let dir = tempfile::tempdir().unwrap();
    // Free-text marks as OpenEQA's scorer reads them: the integer after `Your mark:` on its
    // line, a bare number, or a mark outside 1-5 (clipped).
    let mock = MockVlm::start(vec![
        Canned::json(&chat(
            "The answer names the kettle.\nYour mark: 3\nDone",
            "stop",
        )),
        Canned::json(&chat("5", "stop")),
        Canned::json(&chat("{\"score\": 4}", "stop")),
        Canned::json(&chat("Your mark: 7", "stop")),
    ])
    .await;
    // The planner plans with the heuristic; the judge is its own model.
    let mut config = openeqa_prompts(dir.path());
    config.judge.backend = JudgeBackend::Openai;
    config.judge.openai.base_url = mock.base_url();
    config.judge.openai.api_key_env = String::new();
    config.judge.openai.model = "judge-model".into();
    config.validate().unwrap();
    assert_eq!(config.judge_warning(), None);
    let planner = Planner::new(&config).unwrap();

    // What follows the last full stop is cut, as OpenEQA's scorer cuts it.
    let with_extra = JudgeAnswerRequest {
        candidate_answer: "A kettle. I looked in the kitchen first".into(),
        extra_answers: vec!["kettle".into(), "the chef's kettle".into()],
        ..request()
    };
    let response = planner.judge_answer(&with_extra).await.unwrap();
    assert_eq!(
        (response.score, response.rubric()),
        (3, JudgeRubric::OpenEqaPrompt)
    );
    let without_extra = JudgeAnswerRequest {
        extra_answers: Vec::new(),
        ..request()
    };
    let single = planner.judge_answer(&without_extra).await.unwrap();
    assert_eq!(single.score, 5);
    // A JSON mark is not OpenEQA's form: fed back, and the next reply's 7 is clipped to 5.
    let retried = planner.judge_answer(&without_extra).await.unwrap();
    assert_eq!(
        (retried.score, retried.usage.unwrap().attempts),
        (5, 2),
        "{}",
        retried.raw_response
    );

    let requests = mock.requests();
    assert_eq!(requests[0].body["model"], "judge-model");
    // Called as OpenEQA's scorer calls its model: free text, 32 tokens, temperature 0.2,
    // seed 1234; no schema anywhere in the request.
    let body = &requests[0].body;
    assert_eq!(
        (
            &body["max_completion_tokens"],
            &body["temperature"],
            &body["seed"],
            &body["response_format"]
        ),
        (&json!(32), &json!(0.2), &json!(1234), &Value::Null),
        "{body}"
    );
    let feedback = &requests[3].body["messages"][2]["content"];
    assert!(
        feedback.as_str().unwrap().contains("no `Your mark:`"),
        "{feedback}"
    );
    let messages = requests[0].body["messages"].as_array().unwrap();
    assert_eq!(
        messages.len(),
        1,
        "OpenEQA's prompt is the one user message: {messages:?}"
    );
    assert_eq!(messages[0]["role"], "user");
    assert_eq!(
        messages[0]["content"],
        "Question: What is on the stove?\nAnswer: a red kettle\n\
         Extra Answers: ['kettle', \"the chef's kettle\"]\nResponse: A kettle."
    );
    assert_eq!(response.prompt, messages[0]["content"].as_str().unwrap());
    // No extra answers: the single-answer file, stripped, braces unescaped.
    assert_eq!(
        requests[1].body["messages"][0]["content"],
        "Grade it {1-5}.\nQuestion: What is on the stove?\nAnswer: a red kettle\n\
         Response: There is a kettle on it."
    );
}

#[test]
fn a_judge_that_is_the_planners_model_is_warned_about() {
    let mut config = PlannerConfig {
        backend: BackendKind::Openai,
        ..PlannerConfig::default()
    };
    let warning = config.judge_warning().unwrap();
    assert!(warning.contains("openai/gpt-4o"), "{warning}");
    config.judge.backend = JudgeBackend::Openai;
    assert!(
        config.judge_warning().is_some(),
        "the same model in its own block"
    );
    config.judge.openai.model = "gpt-4-1106-preview".into();
    assert_eq!(config.judge_warning(), None);
    assert_eq!(
        config.judge_model().as_deref(),
        Some("openai/gpt-4-1106-preview")
    );
    let offline = PlannerConfig::default();
    assert_eq!(
        (offline.judge_model(), offline.judge_warning()),
        (None, None)
    );
}

#[test]
fn openeqa_prompt_files_are_checked_at_startup() {
    let dir = tempfile::tempdir().unwrap();
    let config = openeqa_prompts(dir.path());
    std::fs::write(
        dir.path().join("mmbench-extra.txt"),
        "Answer: {answer} {score}",
    )
    .unwrap();
    match Planner::new(&config).unwrap_err() {
        SetupError::JudgePrompt { path, message } => {
            assert!(
                path.ends_with("mmbench-extra.txt") && message.contains("{score}"),
                "{message}"
            );
        }
        other => panic!("unexpected {other:?}"),
    }
    std::fs::remove_file(dir.path().join("mmbench-extra.txt")).unwrap();
    assert!(matches!(
        Planner::new(&config),
        Err(SetupError::Prompt { .. })
    ));
}

#[tokio::test]
async fn unusable_marks_are_fed_back_and_retried() {
    let mock = MockVlm::start(vec![
        Canned::json(&chat("The answer looks good.", "stop")),
        Canned::json(&chat("{\"score\": 9}", "stop")),
        Canned::json(&chat("2", "stop")),
    ])
    .await;
    let response = openai(&mock).judge_answer(&request()).await.unwrap();
    assert_eq!(response.score, 2);
    assert_eq!(response.usage.unwrap().attempts, 3);
    let requests = mock.requests();
    assert_eq!(requests.len(), 3);
    let messages = requests[2].body["messages"].as_array().unwrap();
    assert_eq!(messages.len(), 6);
    assert_eq!(
        messages[2],
        json!({"role": "assistant", "content": "The answer looks good."})
    );
    let feedback = |i: usize| messages[i]["content"].as_str().unwrap().to_owned();
    assert!(feedback(3).contains("no integer mark"), "{}", feedback(3));
    assert!(feedback(5).contains("outside 1 to 5"), "{}", feedback(5));
}

#[tokio::test]
async fn garbage_to_the_last_attempt_is_a_typed_error() {
    let mock = MockVlm::start(vec![Canned::json(&chat("{\"score\": 0}", "stop")); 3]).await;
    let error = openai(&mock).judge_answer(&request()).await.unwrap_err();
    match &error {
        PlanError::NoValidReply {
            attempts: 3,
            last: ReplyError::Invalid(message),
        } => assert!(message.contains("outside 1 to 5"), "{message}"),
        other => panic!("unexpected {other:?}"),
    }
    assert_eq!(mock.requests().len(), 3);
}

#[tokio::test]
async fn bad_requests_never_reach_the_model() {
    let mock = MockVlm::start(Vec::new()).await;
    let planner = openai(&mock);
    let empty_reference = JudgeAnswerRequest {
        reference_answer: "  ".into(),
        ..request()
    };
    let error = planner.judge_answer(&empty_reference).await.unwrap_err();
    assert_eq!(error.to_string(), "reference_answer: empty");
    let empty_extra = JudgeAnswerRequest {
        extra_answers: vec![String::new()],
        ..request()
    };
    let error = planner.judge_answer(&empty_extra).await.unwrap_err();
    assert_eq!(error.to_string(), "extra_answers[0]: empty");
    assert!(mock.requests().is_empty());
}

/// An Anthropic tool call whose input is `input`.
fn tool_reply(input: &Value) -> Value {
    json!({
        "id": "msg_1", "type": "message", "role": "assistant", "model": "claude-mock",
        "content": [{"type": "tool_use", "id": "toolu_1", "name": "llm_match", "input": input}],
        "stop_reason": "tool_use",
        "usage": {"input_tokens": 300, "output_tokens": 12},
    })
}

#[tokio::test]
async fn anthropic_judges_through_a_forced_tool() {
    let mock = MockVlm::start(vec![
        Canned::json(&tool_reply(&json!({"score": "five"}))),
        Canned::json(&tool_reply(&json!({"score": 5}))),
    ])
    .await;
    let mut config = PlannerConfig {
        backend: BackendKind::Anthropic,
        ..PlannerConfig::default()
    };
    config.anthropic.base_url = mock.base_url();
    config.anthropic.api_key_env = String::new();
    let response = Planner::new(&config)
        .unwrap()
        .judge_answer(&request())
        .await
        .unwrap();
    assert_eq!(response.score, 5);
    let requests = mock.requests();
    assert_eq!(requests.len(), 2);
    let body = &requests[0].body;
    assert_eq!(body["tool_choice"]["name"], "llm_match");
    assert_eq!(body["system"], judge::system_prompt(None).unwrap());
    // The rejected call is answered with an error tool result.
    let turn = &requests[1].body["messages"][2]["content"][0];
    assert_eq!(turn["type"], "tool_result");
    assert_eq!(turn["is_error"], true);
}

#[tokio::test]
async fn anthropic_judges_with_openeqas_prompt_in_free_text_without_a_tool() {
    let dir = tempfile::tempdir().unwrap();
    let mock = MockVlm::start(vec![Canned::json(&json!({
        "id": "msg_2", "type": "message", "role": "assistant", "model": "claude-mock",
        "content": [{"type": "text", "text": "Your mark: 4"}],
        "stop_reason": "end_turn",
        "usage": {"input_tokens": 200, "output_tokens": 5},
    }))])
    .await;
    let mut config = openeqa_prompts(dir.path());
    config.backend = BackendKind::Anthropic;
    config.anthropic.base_url = mock.base_url();
    config.anthropic.api_key_env = String::new();
    let response = Planner::new(&config)
        .unwrap()
        .judge_answer(&request())
        .await
        .unwrap();
    assert_eq!(
        (response.score, response.rubric()),
        (4, JudgeRubric::OpenEqaPrompt)
    );
    let body = &mock.requests()[0].body;
    assert_eq!(
        (
            &body["tools"],
            &body["tool_choice"],
            &body["max_tokens"],
            &body["temperature"]
        ),
        (&Value::Null, &Value::Null, &json!(32), &json!(0.2)),
        "{body}"
    );
}

/// The heuristic planner's `JudgeAnswer` over a real gRPC server on loopback.
#[tokio::test]
async fn the_heuristic_backend_judges_by_string_match_over_grpc() {
    let server = LoopbackServer::spawn(
        ServiceSet::new().add_service(PlannerGrpc::server(&PlannerConfig::default()).unwrap()),
        std::future::pending(),
    )
    .await
    .unwrap();
    let connection = Connection::connect(&server.url(), &ClientSecurity::default())
        .await
        .unwrap();
    let client = PlannerClient::new(&connection, std::time::Duration::from_secs(10));

    let response = client.judge_answer(request()).await.unwrap();
    assert_eq!(
        response.score, 5,
        "the extra answer `kettle` is in the candidate"
    );
    assert_eq!(response.rubric(), JudgeRubric::StringMatch);
    let usage = response.usage.unwrap();
    assert_eq!(usage.model, judge::STRING_MATCH_MODEL);
    let raw: Value = serde_json::from_str(&response.raw_response).unwrap();
    assert_eq!(raw["reference"], "kettle");

    let wrong = JudgeAnswerRequest {
        candidate_answer: "unknown".into(),
        ..request()
    };
    let response = client.judge_answer(wrong).await.unwrap();
    assert_eq!(response.score, 1);
    // Judged as OpenEQA's scorer cuts the answer: the remark after the full stop is dropped.
    let remark = JudgeAnswerRequest {
        reference_answer: "toaster".into(),
        extra_answers: Vec::new(),
        candidate_answer: "A kettle. Or maybe a toaster".into(),
        ..request()
    };
    let response = client.judge_answer(remark).await.unwrap();
    assert_eq!(response.score, 1, "{}", response.raw_response);

    let error = client
        .judge_answer(JudgeAnswerRequest {
            candidate_answer: String::new(),
            ..request()
        })
        .await
        .unwrap_err();
    assert_eq!(error.code(), ErrorCode::InvalidArgument);
    assert_eq!(error.message(), "candidate_answer: empty");
}
