//! The paper's baselines and ablations end to end: every service on its own loopback port, a
//! simulator house with small renders, and a scripted OpenAI-compatible VLM on a real HTTP
//! server that records every request, so each test asserts what the planner was actually sent
//! under each `LoopOverrides.variant`.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::{collections::BTreeSet, path::Path};

use grapheqa_orchestrator::{LoopConfig, OrchestratorConfig};
use grapheqa_proto::v1::{
    EnvironmentTarget, LoopOverrides, MapCounts, RunEpisodeRequest, RunEpisodeResponse, SceneSpec,
    Variant, run_episode_response::Event, scene_spec,
};
use grapheqa_stack::StackConfig;
use grapheqa_tests::{MockVlm, Stack};
use serde_json::Value;

/// The house every test explores.
const SEED: u64 = 1;

/// One `Plan` call as the VLM received it.
#[derive(Debug, Clone)]
struct PlanCall {
    system: String,
    user: String,
    images: usize,
    schema: Value,
}

impl PlanCall {
    fn from_body(body: &Value) -> Self {
        let messages = body["messages"].as_array().cloned().unwrap_or_default();
        let text = |message: &Value| match &message["content"] {
            Value::String(text) => text.clone(),
            Value::Array(parts) => parts
                .iter()
                .filter_map(|p| p["text"].as_str())
                .collect::<Vec<_>>()
                .join("\n"),
            _ => String::new(),
        };
        let images = messages
            .get(1)
            .and_then(|m| m["content"].as_array())
            .map_or(0, |parts| {
                parts.iter().filter(|p| p["type"] == "image_url").count()
            });
        Self {
            system: messages.first().map(text).unwrap_or_default(),
            user: messages.get(1).map(text).unwrap_or_default(),
            images,
            schema: body["response_format"]["json_schema"]["schema"].clone(),
        }
    }

    /// The distinct object ids in the scene graph section of the user message.
    fn object_ids(&self) -> BTreeSet<String> {
        let Some(start) = self.user.find("SCENE GRAPH:") else {
            return BTreeSet::new();
        };
        let graph = &self.user[start..self.user.find("CURRENT STATE:").unwrap_or(self.user.len())];
        graph
            .match_indices("object_")
            .filter_map(|(at, prefix)| {
                let digits: String = graph[at + prefix.len()..]
                    .chars()
                    .take_while(char::is_ascii_digit)
                    .collect();
                (!digits.is_empty()).then(|| format!("object_{digits}"))
            })
            .collect()
    }
}

impl Setup {
    /// Every request the scripted VLM received, in order.
    fn bodies(&self) -> Vec<Value> {
        self.vlm.requests().into_iter().map(|r| r.body).collect()
    }

    /// The `Plan` calls (room labelling calls have a `label` property instead).
    fn plans(&self) -> Vec<PlanCall> {
        self.bodies()
            .iter()
            .filter(|b| {
                b["response_format"]["json_schema"]["schema"]["properties"]
                    .get("label")
                    .is_none()
            })
            .map(PlanCall::from_body)
            .collect()
    }

    fn label_calls(&self) -> usize {
        self.bodies().len() - self.plans().len()
    }
}

/// Every service on its own port, the planner on the scripted VLM, small renders.
struct Setup {
    stack: Stack,
    vlm: MockVlm,
}

async fn start_stack(record_dir: &Path, episode: LoopConfig) -> Setup {
    let vlm = MockVlm::walking().await;
    let mut config = StackConfig {
        planner: vlm.planner_config(),
        ..StackConfig::default()
    };
    config.sim.camera.resolution = [160, 120];
    config.orchestrator.episode = episode;
    config.orchestrator.record_dir = record_dir.to_owned();
    // The records are read for the planner's steps, not the frames.
    config.orchestrator.record_frames.every_n = 0;
    Setup {
        stack: Stack::start(config, None).await,
        vlm,
    }
}

/// What one episode did.
struct Run {
    events: Vec<RunEpisodeResponse>,
    plans: Vec<PlanCall>,
    label_calls: usize,
    record: std::path::PathBuf,
}

impl Run {
    fn finished(&self) -> grapheqa_proto::v1::EpisodeResult {
        match self.events.last().and_then(|e| e.event.clone()) {
            Some(Event::Finished(finished)) => finished.result.unwrap(),
            other => panic!("the episode did not finish: {other:?}"),
        }
    }

    fn walked_targets(&self) -> Vec<String> {
        self.events
            .iter()
            .filter_map(|e| match &e.event {
                Some(Event::TrajectoryExecuted(t)) => Some(t.target_id.clone()),
                _ => None,
            })
            .collect()
    }

    fn first_counts(&self) -> MapCounts {
        self.events
            .iter()
            .find_map(|e| match &e.event {
                Some(Event::MapUpdated(m)) => m.counts,
                _ => None,
            })
            .unwrap()
    }
}

fn request(variant: Variant, max_steps: u32) -> RunEpisodeRequest {
    RunEpisodeRequest {
        question: "Is there a bed in the house?".into(),
        choices: vec!["Yes".into(), "No".into()],
        environment: Some(EnvironmentTarget {
            scene: Some(SceneSpec {
                scene: Some(scene_spec::Scene::HouseSeed(SEED)),
                floor: 0,
            }),
            ..Default::default()
        }),
        overrides: Some(LoopOverrides {
            max_steps: Some(max_steps),
            variant: Some(variant.into()),
            ..Default::default()
        }),
        answer_key: "A".into(),
        episode_id: String::new(),
    }
}

impl Setup {
    /// Runs one episode to its end; the VLM calls it made are those after the previous run's.
    async fn run(&self, records: &Path, variant: Variant, max_steps: u32) -> Run {
        let (plans_before, labels_before) = (self.plans().len(), self.label_calls());
        let mut stream = self
            .stack
            .client()
            .await
            .run_episode(request(variant, max_steps))
            .await
            .unwrap()
            .into_inner();
        let mut events = Vec::new();
        while let Some(event) = stream.message().await.unwrap() {
            events.push(event);
        }
        let record = records.join(&events[0].episode_id);
        // The record is renamed into place after the final event is queued.
        for _ in 0..100 {
            if record.join("result.json").is_file() {
                break;
            }
            tokio::time::sleep(std::time::Duration::from_millis(20)).await;
        }
        Run {
            events,
            plans: self.plans()[plans_before..].to_vec(),
            label_calls: self.label_calls() - labels_before,
            record,
        }
    }
}

fn result_json(run: &Run) -> Value {
    serde_json::from_slice(&std::fs::read(run.record.join("result.json")).unwrap()).unwrap()
}

fn small_loop() -> LoopConfig {
    OrchestratorConfig::default().episode
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_unknown_variant_is_invalid_argument_naming_the_field() {
    let records = tempfile::tempdir().unwrap();
    let stack = start_stack(records.path(), small_loop()).await;
    let mut bad = request(Variant::Full, 1);
    bad.overrides.as_mut().unwrap().variant = Some(99);
    let status = stack
        .stack
        .client()
        .await
        .run_episode(bad)
        .await
        .unwrap_err();
    assert_eq!(status.code(), tonic::Code::InvalidArgument);
    assert!(
        status.message().starts_with("overrides.variant"),
        "{status:?}"
    );
    assert!(stack.bodies().is_empty());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn scene_graph_only_sends_the_graph_and_no_images() {
    let records = tempfile::tempdir().unwrap();
    let stack = start_stack(records.path(), small_loop()).await;
    let run = stack.run(records.path(), Variant::SceneGraphOnly, 2).await;
    assert_eq!(run.finished().planning_steps, 2);
    assert_eq!(run.plans.len(), 2);
    for plan in &run.plans {
        assert_eq!(plan.images, 0, "GraphEQA-SG sends no image");
        assert!(plan.user.contains("SCENE GRAPH:\n"), "{}", plan.user);
        assert!(plan.schema["properties"].get("steps").is_some());
        assert!(!plan.system.contains("ABOUT THE IMAGES"));
    }
    assert!(!run.plans[0].object_ids().is_empty());
    assert!(run.label_calls > 0, "rooms are labelled for the graph");
    let steps: Vec<_> = std::fs::read_dir(run.record.join("steps/00"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(!steps.iter().any(|n| n.starts_with("image_")), "{steps:?}");
    assert_eq!(result_json(&run)["variant"], "VARIANT_SCENE_GRAPH_ONLY");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn vision_only_sends_images_and_no_graph_and_walks_to_random_frontiers() {
    let records = tempfile::tempdir().unwrap();
    let stack = start_stack(records.path(), small_loop()).await;
    let run = stack.run(records.path(), Variant::VisionOnly, 3).await;
    let result = run.finished();
    assert_eq!(
        run.plans.len(),
        3,
        "answered at every step, never confident"
    );
    for plan in &run.plans {
        assert!(plan.images >= 1, "images are the only evidence");
        assert!(!plan.user.contains("SCENE GRAPH:"), "{}", plan.user);
        assert!(!plan.user.contains("CURRENT STATE:"), "{}", plan.user);
        assert!(!plan.user.contains("\"rooms\""), "{}", plan.user);
        assert!(plan.object_ids().is_empty());
        assert!(!plan.system.contains("HOW TO READ THE SCENE GRAPH"));
        assert!(plan.system.contains("NO SCENE GRAPH IN THIS RUN"));
        // Answer and confidence only: no ids to choose, no graph to describe.
        let properties = plan.schema["properties"].as_object().unwrap();
        assert_eq!(
            properties.keys().collect::<BTreeSet<_>>(),
            BTreeSet::from([&"answer".to_owned(), &"image_description".to_owned()])
        );
    }
    assert_eq!(run.label_calls, 0, "no graph shown, no rooms labelled");
    // The loop, not the planner, explores: every walk goes to a frontier.
    let walked = run.walked_targets();
    assert!(!walked.is_empty());
    assert!(
        walked.iter().all(|t| t.starts_with("frontier_")),
        "{walked:?}"
    );
    assert!(result.trajectory_length_m > 0.0);
    // The history names the random frontiers, so the planner sees where the agent went.
    let history: Value =
        serde_json::from_slice(&std::fs::read(run.record.join("history.json")).unwrap()).unwrap();
    assert_eq!(
        history[0]["action"]["gotoFrontier"]["frontierId"].as_str(),
        Some(walked[0].as_str())
    );
    assert!(
        history[0]["agentState"]
            .as_str()
            .unwrap()
            .starts_with("The agent is currently at position")
    );
    assert_eq!(result_json(&run)["variant"], "VARIANT_VISION_ONLY");
    // The random walk is seeded from the request: the same request walks the same way.
    let again = stack.run(records.path(), Variant::VisionOnly, 3).await;
    assert_eq!(again.walked_targets(), walked);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn current_view_sends_one_image_where_the_full_method_sends_top_k_too() {
    let records = tempfile::tempdir().unwrap();
    let stack = start_stack(records.path(), small_loop()).await;
    let full = stack.run(records.path(), Variant::Full, 1).await;
    assert_eq!(full.plans.len(), 1);
    // K = 2 task-relevant frames of the look-around, then the current view.
    assert_eq!(full.plans[0].images, 3);
    assert!(full.plans[0].user.contains("SCENE GRAPH:\n"));
    assert_eq!(result_json(&full)["variant"], "VARIANT_FULL");

    let current = stack.run(records.path(), Variant::CurrentView, 2).await;
    assert_eq!(current.plans.len(), 2);
    for plan in &current.plans {
        assert_eq!(plan.images, 1, "the current view only");
        assert!(plan.user.contains("SCENE GRAPH:\n"));
    }
    assert_eq!(result_json(&current)["variant"], "VARIANT_CURRENT_VIEW");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn no_enrichment_leaves_frontier_object_edges_out_of_the_prompt() {
    let records = tempfile::tempdir().unwrap();
    let stack = start_stack(records.path(), small_loop()).await;
    // The prompt form lists a frontier's linked objects under "near".
    let full = stack.run(records.path(), Variant::Full, 2).await;
    assert!(
        full.plans.iter().any(|p| p.user.contains("\"near\"")),
        "the full method's graph links frontiers to objects"
    );
    let bare = stack.run(records.path(), Variant::NoEnrichment, 2).await;
    assert_eq!(bare.plans.len(), 2);
    for plan in &bare.plans {
        assert!(plan.user.contains("SCENE GRAPH:\n"));
        assert!(!plan.user.contains("\"near\""), "{}", plan.user);
        assert!(plan.images >= 1);
    }
    // Frontiers are still there to choose; only their links are gone.
    assert!(bare.first_counts().frontiers > 0);
    let recorded =
        std::fs::read_to_string(bare.record.join("steps/00/scene_graph.prompt.json")).unwrap();
    assert!(!recorded.contains("\"near\""));
    assert_eq!(result_json(&bare)["variant"], "VARIANT_NO_ENRICHMENT");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn map_first_plans_its_first_step_on_an_explored_house() {
    let records = tempfile::tempdir().unwrap();
    // A short mapping walk keeps the test quick; it still covers several rooms.
    let episode = LoopConfig {
        map_first_max_trips: 6,
        ..small_loop()
    };
    let stack = start_stack(records.path(), episode).await;
    let full = stack.run(records.path(), Variant::Full, 1).await;
    let mapped = stack.run(records.path(), Variant::MapFirst, 1).await;
    let result = mapped.finished();
    assert_eq!(mapped.plans.len(), 1);

    // The first plan already sees far more of the house than the full method's first plan.
    let (full_counts, mapped_counts) = (full.first_counts(), mapped.first_counts());
    assert!(
        mapped_counts.objects > full_counts.objects,
        "{mapped_counts:?} vs {full_counts:?}"
    );
    assert!(mapped_counts.rooms >= full_counts.rooms);
    assert!(mapped.plans[0].object_ids().len() > full.plans[0].object_ids().len());

    // The walk happened before step 0's planning and counts in the trajectory length.
    let walk: Value =
        serde_json::from_slice(&std::fs::read(mapped.record.join("map_first.json")).unwrap())
            .unwrap();
    let trips = walk["trips"].as_array().unwrap();
    assert!(!trips.is_empty() && trips.len() <= 6, "{walk}");
    let walk_m = walk["length_m"].as_f64().unwrap();
    assert!(walk_m > 0.0);
    let walked_after: f64 = mapped
        .events
        .iter()
        .filter_map(|e| match &e.event {
            Some(Event::TrajectoryExecuted(t)) => Some(t.length_m),
            _ => None,
        })
        .sum();
    assert!(
        (result.trajectory_length_m - (walk_m + walked_after)).abs() < 1e-6,
        "{result:?} {walk}"
    );
    let latencies: BTreeSet<_> = result.latencies.iter().map(|l| l.stage.as_str()).collect();
    assert!(latencies.contains("map_first"), "{latencies:?}");
    assert_eq!(result_json(&mapped)["variant"], "VARIANT_MAP_FIRST");
}
