//! Issue 18: an episode on a simulator storey whose floor is not at world z = 0 — the upper
//! storey, at 4.3 m, of a building whose ground floor is at 1.3 m — through every service on
//! its own loopback port. The simulator reports the storey's floor height in `Reset`, the
//! orchestrator hands it to mapping, and mapping's height bands follow it: with the bands
//! fixed at z = 0 the whole floor read as obstacles and the agent could not move.
//!
//! On the tests' small camera, with two planning steps: whether the baseline answers right on
//! raised storeys is measured by `grapheqa eval --floor-z 1.3 --floors 2`, and that it answers
//! a ground-floor question right and walks on both storeys at 640×480 by `grapheqa bench
//! episodes`, not here.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use grapheqa_proto::v1::{LoopOverrides, RunEpisodeRequest, run_episode_response::Event};
use grapheqa_sim::HouseConfig;
use grapheqa_stack::StackConfig;
use grapheqa_tests::{Stack, frames, requests};

/// The `[sim.house]` of this test: two storeys, the ground floor at 1.3 m.
fn raised_house() -> HouseConfig {
    HouseConfig {
        floor_z_m: 1.3,
        floors: 2,
        ..HouseConfig::default()
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_episode_on_a_storey_above_world_zero_maps_that_floor_and_walks() {
    let mut config = StackConfig::default();
    config.sim.house = raised_house();
    config.sim.camera = frames::small_camera();
    let records = tempfile::tempdir().unwrap();
    config.orchestrator.record_dir = records.path().to_owned();
    config.orchestrator.record_frames.every_n = 0;
    let stack = Stack::start(config, None).await;

    let (seed, floor) = (2, 1);
    let mut request = RunEpisodeRequest {
        overrides: Some(LoopOverrides {
            max_steps: Some(2),
            ..Default::default()
        }),
        ..requests::episode_in_house(
            "Is there a bed on this floor?",
            vec!["Yes".into(), "No".into()],
            seed,
        )
    };
    let environment = request.environment.as_mut().unwrap();
    environment.scene.as_mut().unwrap().floor = floor;
    let mut stream = stack
        .client()
        .await
        .run_episode(request)
        .await
        .unwrap()
        .into_inner();
    let (mut id, mut last) = (String::new(), None);
    while let Some(event) = stream.message().await.unwrap() {
        id = event.episode_id;
        last = event.event;
    }
    let Some(Event::Finished(finished)) = last else {
        panic!("the episode did not finish: {last:?}");
    };
    let result = finished.result.unwrap();

    // Mapping's floor is the storey's: 1.3 m + one 3 m storey.
    let storey_z_m = 1.3 + 3.0;
    let occupancy: serde_json::Value = serde_json::from_slice(
        &std::fs::read(records.path().join(&id).join("steps/00/occupancy.json")).unwrap(),
    )
    .unwrap();
    let floor_z_m = occupancy["floorZM"].as_f64().expect("the map has a floor");
    assert!(
        (floor_z_m - storey_z_m).abs() < 1e-3,
        "mapped at z = {floor_z_m} m, the storey is at {storey_z_m} m"
    );
    // And on that floor the map is navigable: the agent walks.
    assert!(
        result.trajectory_length_m > 1.0,
        "the agent walked {} m",
        result.trajectory_length_m
    );
    stack.assert_sessions_freed().await;
}
