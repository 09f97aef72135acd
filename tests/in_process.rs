//! The same episode loop in one process without a network: the orchestrator runs on the
//! service libraries themselves (mapping, memory, planner, simulator through their service
//! traits) and reaches the same outcome as over five gRPC servers.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::sync::Arc;

use grapheqa_orchestrator::{Orchestrator, Services};
use grapheqa_proto::v1::{
    EnvironmentTarget, EpisodeResult, LoopOverrides, RunEpisodeRequest, SceneSpec,
    run_episode_response::Event, scene_spec,
};
use grapheqa_tests::{Stack, comparison_config};

fn request() -> RunEpisodeRequest {
    RunEpisodeRequest {
        question: "Is there a refrigerator in the kitchen?".into(),
        choices: vec!["Yes".into(), "No".into()],
        environment: Some(EnvironmentTarget {
            scene: Some(SceneSpec {
                scene: Some(scene_spec::Scene::HouseSeed(2)),
                floor: 0,
            }),
            ..Default::default()
        }),
        overrides: Some(LoopOverrides {
            max_steps: Some(4),
            ..Default::default()
        }),
        answer_key: "A".into(),
        episode_id: "same-episode".into(),
    }
}

fn finished(event: Option<Event>) -> EpisodeResult {
    match event {
        Some(Event::Finished(finished)) => finished.result.unwrap(),
        other => panic!("expected the episode to finish, got {other:?}"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_loop_on_the_libraries_ends_as_it_does_over_grpc() {
    let records = tempfile::tempdir().unwrap();
    let config = comparison_config(&records.path().join("in-process"));
    let services = Services {
        mapping: Arc::new(grapheqa_mapping::LocalMapping::new(&config.mapping)),
        memory: Arc::new(grapheqa_memory::LocalMemory::new(&config.memory).unwrap()),
        planner: Arc::new(grapheqa_planner::Planner::new(&config.planner).unwrap()),
        environment: Arc::new(grapheqa_sim::Environments::new(config.sim.clone())),
        perception: None,
    };
    let orchestrator = Orchestrator::with_services(config.orchestrator.clone(), services);
    let (_, mut events) = orchestrator.run_episode(request()).await.unwrap();
    let mut last = None;
    while let Some(event) = events.recv().await {
        last = event.event;
    }
    let local = finished(last);

    let stack = Stack::start(comparison_config(&records.path().join("grpc")), None).await;
    let mut client = stack.client().await;
    let mut stream = client.run_episode(request()).await.unwrap().into_inner();
    let mut last = None;
    while let Some(event) = stream.message().await.unwrap() {
        last = event.event;
    }
    let remote = finished(last);

    // It walked: the frames of a trajectory went through mapping and memory both ways.
    assert!(local.trajectory_length_m > 0.0, "{local:?}");
    assert_eq!(
        (&local.answer, local.confident, local.planning_steps),
        (&remote.answer, remote.confident, remote.planning_steps)
    );
    assert_eq!(local.success, remote.success);
    assert!(
        (local.trajectory_length_m - remote.trajectory_length_m).abs() < 1e-9,
        "{} m in process, {} m over gRPC",
        local.trajectory_length_m,
        remote.trajectory_length_m
    );
    stack.assert_sessions_freed().await;
}
