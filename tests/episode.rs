//! The GraphEQA loop end to end: every service as its own server on a loopback port, a
//! simulator house, the heuristic planner (a rule-based baseline), and the failure paths —
//! planner down mid-episode and an environment refusing a path — each ending the episode
//! cleanly with its sessions freed. The loop's own cases (termination, cancellation, typed pose
//! refusals, variants) are unit tests on fakes in the orchestrator crate.
//!
//! The simulator renders at the tests' small camera and the records keep no frames, except in
//! the test of the record itself: these tests check what the loop does, not how well it maps.
//! How often the baseline answers right is a benchmark (`grapheqa eval`), not a test; that it
//! answers the easy questions right at the paper's camera is `grapheqa bench episodes`.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::path::Path;

use grapheqa_orchestrator::FrameRecordConfig;
use grapheqa_planner::PlannerConfig;
use grapheqa_proto::v1::{
    ExecuteRequest, LoopOverrides, Pose2D, RunEpisodeRequest, RunEpisodeResponse,
    orchestrator_service_client::OrchestratorServiceClient, run_episode_response::Event,
};
use grapheqa_runtime::ServiceSet;
use grapheqa_sim::{Census, House, HouseConfig, QuestionConfig, generate_questions};
use grapheqa_stack::StackConfig;
use grapheqa_tests::{
    MockVlm, Stack, TestServer,
    environment::{HookFuture, SimProxy},
    frames, requests,
    vlm::Canned,
};
use tonic::{Status, transport::Channel};

/// Every service of the tests: the small camera, `planner`, records under `record_dir`
/// without frames.
fn stack_config(record_dir: &Path, planner: PlannerConfig) -> StackConfig {
    let mut config = StackConfig {
        planner,
        ..StackConfig::default()
    };
    config.sim.camera = frames::small_camera();
    config.orchestrator.record_dir = record_dir.to_owned();
    config.orchestrator.record_frames.every_n = 0;
    config
}

/// Every service on its own port, the heuristic planner; the orchestrator records under
/// `record_dir`.
async fn start_stack(record_dir: &Path, environment: Option<String>) -> Stack {
    Stack::start(
        stack_config(record_dir, PlannerConfig::default()),
        environment,
    )
    .await
}

fn episode(question: &str, choices: &[String], seed: u64, answer: &str) -> RunEpisodeRequest {
    RunEpisodeRequest {
        overrides: Some(LoopOverrides {
            max_steps: Some(8),
            ..Default::default()
        }),
        answer_key: answer.into(),
        ..requests::episode_in_house(question, choices.to_vec(), seed)
    }
}

async fn collect(
    client: &mut OrchestratorServiceClient<Channel>,
    request: RunEpisodeRequest,
) -> Vec<RunEpisodeResponse> {
    let mut stream = client.run_episode(request).await.unwrap().into_inner();
    let mut events = Vec::new();
    while let Some(event) = stream.message().await.unwrap() {
        events.push(event);
    }
    events
}

/// Steps start in order, each step's events follow its start, and exactly one final event ends
/// the stream.
fn assert_ordered(events: &[RunEpisodeResponse]) {
    let mut current = None;
    for (i, event) in events.iter().enumerate() {
        let step = match event.event.as_ref().unwrap() {
            Event::StepStarted(s) => {
                assert_eq!(
                    s.step,
                    current.map_or(0, |c: u32| c + 1),
                    "steps start in order"
                );
                current = Some(s.step);
                continue;
            }
            Event::MapUpdated(e) => e.step,
            Event::PlannerDecided(e) => e.step,
            Event::TrajectoryExecuted(e) => e.step,
            Event::Finished(_) | Event::Failed(_) => {
                assert_eq!(i, events.len() - 1, "the final event is last");
                continue;
            }
        };
        assert_eq!(Some(step), current, "event {i} belongs to the running step");
    }
    assert!(matches!(
        events.last().and_then(|e| e.event.as_ref()),
        Some(Event::Finished(_) | Event::Failed(_))
    ));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn heuristic_episodes_finish_in_order_and_leave_a_complete_record() {
    let records = tempfile::tempdir().unwrap();
    let mut config = stack_config(records.path(), PlannerConfig::default());
    config.orchestrator.record_frames = FrameRecordConfig::default();
    let stack = Stack::start(config, None).await;
    let mut client = stack.client().await;
    let seed = 3;
    let house = House::generate(seed);
    let census = Census::of(&HouseConfig::default(), &QuestionConfig::default());
    let generated = generate_questions(&house, &census, &QuestionConfig::default());
    let question = generated
        .questions
        .iter()
        .find(|q| q.label == "existence")
        .expect("house 3 has an existence question");
    let events = collect(
        &mut client,
        episode(
            &question.question,
            &question.choices,
            seed,
            &question.answer,
        ),
    )
    .await;
    assert_ordered(&events);
    let Some(Event::Finished(finished)) = events.last().unwrap().event.clone() else {
        panic!("episode failed: {:?}", events.last());
    };
    let result = finished.result.unwrap();
    // Whether the baseline gets it right is measured by `grapheqa eval`, not asserted here;
    // that the answer is scored against the key is.
    assert!(result.success.is_some(), "{result:?}");
    assert!(result.planning_steps >= 1);
    assert!(
        result.trajectory_length_m > 0.0 || result.confident,
        "{result:?}"
    );
    let decided = events
        .iter()
        .filter(|e| matches!(e.event, Some(Event::PlannerDecided(_))))
        .count();
    assert_eq!(decided as u32, result.planning_steps);
    let dir = records.path().join(&events[0].episode_id);
    for file in [
        "request.json",
        "result.json",
        "history.json",
        "topdown.png",
        "steps/00/prompt.txt",
        "steps/00/decision.json",
        "steps/00/images.json",
        "steps/00/scene_graph.prompt.json",
        "steps/00/scene_graph.spark_dsg.json",
    ] {
        assert!(dir.join(file).is_file(), "record lacks {file}");
    }
    assert!(
        std::fs::read_dir(dir.join("steps/00")).unwrap().any(|e| e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .starts_with("image_")),
        "the planner's images are recorded"
    );
    let history: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("history.json")).unwrap()).unwrap();
    assert_eq!(
        history.as_array().unwrap().len() as u32,
        result.planning_steps
    );
    // Every frame the simulator delivered is kept, at half its 160x120 resolution, with the
    // intrinsics halved; every planning step has its occupancy map.
    let read_json = |path: &Path| -> serde_json::Value {
        serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
    };
    let frames = read_json(&dir.join("frames.json"));
    let kept = frames["kept"].as_array().unwrap();
    assert!(!kept.is_empty());
    assert_eq!(frames["delivered"], kept.len());
    for entry in kept {
        let frame_dir = dir.join(entry["dir"].as_str().unwrap());
        let meta = read_json(&frame_dir.join("frame.json"));
        assert_eq!(meta["intrinsics"]["width"], 80);
        assert_eq!(meta["intrinsics"]["cx"], 40.0);
        for image in ["rgb.png", "depth.png", "segmentation.png"] {
            let decoded = image::open(frame_dir.join(image)).unwrap();
            assert_eq!((decoded.width(), decoded.height()), (80, 60), "{image}");
        }
    }
    for step in 0..result.planning_steps {
        let occupancy = dir.join(format!("steps/{step:02}/occupancy.png"));
        assert!(image::open(&occupancy).is_ok(), "{}", occupancy.display());
    }
    stack.assert_sessions_freed().await;
}

/// A generated question the heuristic baseline answers right and confidently within a few
/// steps on the small camera: (house seed, index among the house's generated questions, what
/// it asks). The question is regenerated and its own answer key checked, so a change to the
/// generator shows up as a mismatch of the named question. How often the baseline answers the
/// generated questions right is measured by `grapheqa eval`, not here, and this question with
/// two others at 640×480 by `grapheqa bench episodes`.
const EASY_QUESTION: (u64, usize, &str) = (1, 7, "Is there a table in the kitchen?");

/// End to end, a generated question is answered right: the simulator's frames through
/// mapping and memory to the graph the heuristic reads its answer from, scored against the
/// key by the orchestrator.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_heuristic_baseline_answers_an_easy_generated_question_right() {
    let records = tempfile::tempdir().unwrap();
    let stack = start_stack(records.path(), None).await;
    let mut client = stack.client().await;
    let (seed, index, asked) = EASY_QUESTION;
    let house = House::generate(seed);
    let generated = generate_questions(
        &house,
        &Census::of(&HouseConfig::default(), &QuestionConfig::default()),
        &QuestionConfig::default(),
    );
    let question = &generated.questions[index];
    assert_eq!(question.question, asked, "house {seed} question {index}");
    let start = generated.start.base_pose();
    let mut request = episode(
        &question.question,
        &question.choices,
        seed,
        &question.answer,
    );
    // Where the generated question starts the agent, as `grapheqa eval` does.
    request.environment.as_mut().unwrap().start_pose = Some(Pose2D {
        x: f64::from(start.x),
        y: f64::from(start.y),
        yaw_rad: f64::from(start.yaw_rad),
    });
    let events = collect(&mut client, request).await;
    assert_ordered(&events);
    let Some(Event::Finished(finished)) = events.last().unwrap().event.clone() else {
        panic!("house {seed}: {asked} failed: {:?}", events.last());
    };
    let result = finished.result.unwrap();
    assert_eq!(
        result.success,
        Some(true),
        "house {seed}: {asked} answered {:?}, the key is {} ({:?})",
        result.answer,
        question.answer,
        question.answer_text()
    );
    assert!(result.confident, "house {seed}: {asked}: {result:?}");
    stack.assert_sessions_freed().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn planner_down_mid_episode_fails_the_episode_and_frees_its_sessions() {
    let records = tempfile::tempdir().unwrap();
    let mut stack = start_stack(records.path(), None).await;
    let mut client = stack.client().await;
    let mut stream = client
        .run_episode(episode(
            "Is there a unicorn in the house?",
            &["Yes".into(), "No".into()],
            5,
            "B",
        ))
        .await
        .unwrap()
        .into_inner();
    let mut last = None;
    while let Some(event) = stream.message().await.unwrap() {
        if matches!(event.event, Some(Event::PlannerDecided(_))) && stack.planner.is_some() {
            stack.planner.take().unwrap().stop().await.unwrap();
        }
        last = event.event;
    }
    let Some(Event::Failed(failed)) = last else {
        panic!("expected a failure, got {last:?}");
    };
    assert_eq!(failed.stage, "planner", "{failed:?}");
    // The planner's code as a value: a stopped server is unreachable, and there is no detail.
    let error = failed.error.clone().unwrap();
    assert_eq!(error.code, tonic::Code::Unavailable as i32, "{failed:?}");
    assert!(error.reason.is_empty(), "{failed:?}");
    let partial = failed.partial.unwrap();
    assert!(partial.planning_steps >= 1);
    // A crashed episode is no success, whatever it last answered.
    assert_eq!(partial.success, Some(false), "{partial:?}");
    stack.assert_sessions_freed().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_environment_refusing_a_path_fails_the_episode_cleanly() {
    let sim = TestServer::start(ServiceSet::new().add_service(grapheqa_sim::SimGrpc::server(
        &grapheqa_sim::SimConfig {
            camera: frames::small_camera(),
            ..Default::default()
        },
    )))
    .await;
    // The simulator, except that every walk is refused with an untyped error, as a robot's
    // own environment might refuse one.
    let refusing = SimProxy::start(sim.channel().await, |_: &ExecuteRequest| -> HookFuture {
        Box::pin(async {
            Err(Status::invalid_argument(
                "poses[0] collides with the robot's bumper",
            ))
        })
    })
    .await;
    let records = tempfile::tempdir().unwrap();
    let stack = start_stack(records.path(), Some(refusing.url())).await;
    let mut client = stack.client().await;
    let events = collect(
        &mut client,
        episode("Is there a unicorn?", &["Yes".into(), "No".into()], 4, "B"),
    )
    .await;
    assert_ordered(&events);
    let Some(Event::Failed(failed)) = events.last().unwrap().event.clone() else {
        panic!("expected a failure: {:?}", events.last());
    };
    assert_eq!(failed.stage, "environment");
    assert!(failed.message.contains("bumper"), "{failed:?}");
    // The environment's code and message as it sent them; its untyped text is not read as a
    // refusal, so there is no POSE_REFUSED detail.
    let error = failed.error.clone().unwrap();
    assert_eq!(
        error.code,
        tonic::Code::InvalidArgument as i32,
        "{failed:?}"
    );
    assert_eq!(error.message, "poses[0] collides with the robot's bumper");
    assert!(
        error.reason.is_empty() && error.metadata.is_empty(),
        "{failed:?}"
    );
    stack.assert_sessions_freed().await;
    drop(stack.sim);
}

/// A VLM API that walks to a frontier, then to an object, then answers confidently, choosing
/// the ids from each request's schema (and the object's room from the scene graph it is sent).
async fn scripted_vlm() -> (MockVlm, std::sync::Arc<std::sync::atomic::AtomicU32>) {
    use serde_json::{Value, json};
    use std::sync::atomic::{AtomicU32, Ordering};

    let plans = std::sync::Arc::new(AtomicU32::new(0));
    let counter = std::sync::Arc::clone(&plans);
    let vlm = MockVlm::scripted(move |request| {
        let body = &request.body;
        let schema = &body["response_format"]["json_schema"]["schema"]["properties"];
        let enum_of = |v: &Value| v["enum"].as_array().cloned().unwrap_or_default();
        let reply = if schema.get("label").is_some() {
            json!({"reasoning": "its objects", "label": enum_of(&schema["label"])[0]})
        } else {
            let messages = body["messages"].as_array().cloned().unwrap_or_default();
            // A retry carries our previous reply and the planner's validation error.
            let feedback =
                (messages.len() > 2).then(|| messages.last().unwrap()["content"].to_string());
            let call = if feedback.is_some() {
                counter.load(Ordering::SeqCst) - 1
            } else {
                counter.fetch_add(1, Ordering::SeqCst)
            };
            let items = &schema["steps"]["items"];
            let actions: Vec<Value> = items["anyOf"]
                .as_array()
                .cloned()
                .unwrap_or_else(|| vec![items.clone()]);
            let frontier = actions
                .iter()
                .find_map(|a| enum_of(&a["properties"]["frontier_id"]).first().cloned());
            let object = actions
                .iter()
                .find_map(|a| enum_of(&a["properties"]["object_id"]).first().cloned());
            let step = match (call, frontier, object) {
                (0, Some(frontier), _) => json!({
                    "explanation_frontier": "unexplored", "frontier_id": frontier}),
                (_, _, Some(object)) => {
                    // The first room offered; if the planner says the object lies in
                    // another, the retry takes that one (its validation feedback path).
                    let rooms = actions
                        .iter()
                        .find_map(|a| a["properties"]["room_id"]["enum"].as_array().cloned())
                        .unwrap_or_default();
                    let corrected = feedback.as_deref().and_then(|text| {
                        let at = text.find(" is in ")? + " is in ".len();
                        let rest = &text[at..];
                        Some(rest[..rest.find(',')?].to_owned())
                    });
                    let room = corrected
                        .map(Value::from)
                        .unwrap_or_else(|| rooms.first().cloned().unwrap_or_default());
                    json!({"explanation_room": "there", "room_id": room,
                           "explanation_object": "look", "object_id": object})
                }
                _ => json!({"explanation_frontier": "?", "frontier_id": "frontier_0"}),
            };
            let confident = call >= 2;
            json!({
                "image_description": "a room",
                "scene_graph_description": "rooms and objects",
                "answer": {"explanation_answer": "seen", "answer": "A",
                           "explanation_confidence": "close view",
                           "confidence_level": if confident { 0.95 } else { 0.3 },
                           "is_confident": confident},
                "steps": [step],
            })
        };
        Canned::json(&json!({
            "choices": [{"message": {"role": "assistant", "content": reply.to_string()},
                         "finish_reason": "stop"}],
            "usage": {"prompt_tokens": 1000, "completion_tokens": 100},
            "model": "scripted",
        }))
    })
    .await;
    (vlm, plans)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_vlm_walks_to_a_frontier_then_an_object_then_answers_confidently() {
    let (vlm, plans) = scripted_vlm().await;
    let records = tempfile::tempdir().unwrap();
    let stack = Stack::start(stack_config(records.path(), vlm.planner_config()), None).await;
    let mut client = stack.client().await;
    let events = collect(
        &mut client,
        episode("Is there a bed?", &["Yes".into(), "No".into()], 1, "A"),
    )
    .await;
    assert_ordered(&events);
    let Some(Event::Finished(finished)) = events.last().unwrap().event.clone() else {
        panic!("episode failed: {:?}", events.last());
    };
    let result = finished.result.unwrap();
    // Termination: confident at the third plan, not before and not after.
    assert_eq!(result.planning_steps, 3);
    assert!(result.confident);
    assert_eq!(plans.load(std::sync::atomic::Ordering::SeqCst), 3);
    assert_eq!(result.success, Some(true));
    assert_eq!(result.prompt_tokens % 1000, 0);
    assert!(result.prompt_tokens >= 3000);
    // Two trajectories, first to the frontier, then to the object; the total is their sum.
    let walked: Vec<_> = events
        .iter()
        .filter_map(|e| match &e.event {
            Some(Event::TrajectoryExecuted(t)) => Some(t.clone()),
            _ => None,
        })
        .collect();
    assert_eq!(walked.len(), 2, "{walked:?}");
    assert!(walked[0].target_id.starts_with("frontier_"));
    assert!(walked[1].target_id.starts_with("object_"));
    let walked_m: f64 = walked.iter().map(|t| t.length_m).sum();
    assert!((result.trajectory_length_m - walked_m).abs() < 1e-6);
    // The history the planner saw at each step: one entry per step, the action it chose.
    let dir = records.path().join(&events[0].episode_id);
    let history: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("history.json")).unwrap()).unwrap();
    let history = history.as_array().unwrap();
    assert_eq!(history.len(), 3);
    assert!(
        history[0]["action"]["gotoFrontier"]["frontierId"]
            .as_str()
            .unwrap()
            .starts_with("frontier_")
    );
    assert_eq!(
        history[1]["action"]["gotoObject"]["objectId"].as_str(),
        Some(walked[1].target_id.as_str())
    );
    assert_eq!(history[2]["isConfident"], serde_json::json!(true));
    stack.assert_sessions_freed().await;
}
