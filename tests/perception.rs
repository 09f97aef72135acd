//! Issue 22 end to end: a simulator whose frames carry no segmentation (a camera without a
//! semantic sensor), the perception service on the fixture YOLO-seg model
//! (services/perception/testdata) as its own server, and the orchestrator routing every frame
//! through it before mapping and memory; the fixture's objects reach the scene graph and the
//! stage is timed in the result. Without the route the same frames map no object.
//! Needs `ORT_DYLIB_PATH` (scripts/install-onnxruntime.sh).

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::{collections::BTreeMap, path::Path};

use grapheqa_perception::PerceptionConfig;
use grapheqa_proto::v1::{
    EpisodeResult, LoopOverrides, RunEpisodeRequest, run_episode_response::Event,
};
use grapheqa_stack::{StackConfig, wiring};
use grapheqa_tests::{Stack, TestServer, requests};

fn fixture() -> PerceptionConfig {
    PerceptionConfig {
        model_path: Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../services/perception/testdata/tiny-yoloseg.onnx"),
        classes: vec!["chair".into(), "dining table".into(), "potted plant".into()],
        label_map: BTreeMap::from([
            ("dining table".into(), "table".into()),
            ("potted plant".into(), "plant".into()),
        ]),
        ..PerceptionConfig::default()
    }
}

/// One short episode on frames without segmentation; `perception` routes them. Returns the
/// result, the objects of the last map update, and the first step's prompt-form graph; or
/// the failure's stage and message.
async fn episode(
    records: &Path,
    perception: Option<String>,
) -> Result<(EpisodeResult, u64, String), (String, String)> {
    let mut config = StackConfig::default();
    config.sim.segmentation = false;
    config.sim.camera.resolution = [160, 120];
    config.orchestrator.episode.look_around_frames = 8;
    config.orchestrator.record_dir = records.to_owned();
    config.orchestrator.record_frames.every_n = 0;
    config.orchestrator.services.perception = perception;
    let stack = Stack::start(config, None).await;
    let mut client = stack.client().await;
    let request = RunEpisodeRequest {
        overrides: Some(LoopOverrides {
            max_steps: Some(1),
            ..Default::default()
        }),
        ..requests::episode_in_house("Is there a chair in the house?", vec![], 0)
    };
    let mut stream = client.run_episode(request).await.unwrap().into_inner();
    let (mut objects, mut outcome, mut id) = (0, None, String::new());
    while let Some(event) = stream.message().await.unwrap() {
        id = event.episode_id.clone();
        match event.event.unwrap() {
            Event::MapUpdated(update) => objects = update.counts.unwrap().objects,
            Event::Finished(finished) => outcome = Some(Ok(finished.result.unwrap())),
            Event::Failed(failed) => outcome = Some(Err((failed.stage, failed.message))),
            _ => {}
        }
    }
    stack.assert_sessions_freed().await;
    let result = outcome.expect("a final event")?;
    let graph =
        std::fs::read_to_string(records.join(id).join("steps/00/scene_graph.prompt.json")).unwrap();
    Ok((result, objects, graph))
}

/// The names of every object in a prompt-form graph.
fn object_names(value: &serde_json::Value) -> Vec<String> {
    match value {
        serde_json::Value::Object(map) => map
            .iter()
            .flat_map(|(key, child)| match (key.as_str(), child) {
                ("objects", serde_json::Value::Object(objects)) => objects
                    .values()
                    .filter_map(|o| o["name"].as_str().map(str::to_owned))
                    .collect(),
                _ => object_names(child),
            })
            .collect(),
        _ => Vec::new(),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn frames_without_segmentation_are_segmented_by_perception_before_mapping() {
    let records = tempfile::tempdir().unwrap();
    let perception =
        TestServer::start(wiring::perception(&fixture()).expect("the fixture model")).await;

    let (result, objects, graph) = episode(&records.path().join("routed"), Some(perception.url()))
        .await
        .expect("the routed episode finishes");
    assert!(objects > 0, "no objects mapped from perception's masks");
    // Every object of the graph is one of the fixture's (named "<colour> <label>").
    let names = object_names(&serde_json::from_str(&graph).unwrap());
    assert!(!names.is_empty(), "{graph}");
    for name in &names {
        assert!(
            ["chair", "table", "plant"]
                .iter()
                .any(|l| name.ends_with(l)),
            "{name} is not a fixture object: {graph}"
        );
    }
    let stage = result
        .latencies
        .iter()
        .find(|l| l.stage == "perception.segment")
        .expect("the perception stage is timed");
    let integrated = result
        .latencies
        .iter()
        .find(|l| l.stage == "mapping.integrate")
        .unwrap();
    // Every frame mapping took went through perception first (when_missing: all of them).
    assert_eq!(stage.calls, integrated.calls);
    assert!(stage.calls >= 8 && stage.total_ms > 0.0, "{stage:?}");

    // The same frames without the route are refused: memory's label-overlap scorer (and
    // mapping's objects) need segmentation.
    let (stage, message) = episode(&records.path().join("unrouted"), None)
        .await
        .expect_err("frames without segmentation reach memory unsegmented");
    assert!(message.contains("frame.segmentation"), "{stage}: {message}");
}
