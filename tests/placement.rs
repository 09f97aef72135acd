//! Session placement across replicas: two mapping and two memory servers behind one
//! orchestrator configured with both addresses. Concurrent episodes spread over both replicas
//! of each service, every call of an episode reaches the replica that holds its sessions, a
//! replica that dies fails only its own episodes, and later episodes avoid it.
//!
//! The environment is the simulator behind a gate: every episode walks once (a scripted model
//! always picks a frontier), and the walk waits at the gate, so the test can look at the
//! replicas while all episodes hold sessions, and stop one between two calls.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::{
    collections::HashSet,
    path::Path,
    sync::{
        Arc, Mutex,
        atomic::{AtomicUsize, Ordering},
    },
    time::Duration,
};

use grapheqa_orchestrator::ServiceUrls;
use grapheqa_proto::{
    MAX_MESSAGE_BYTES, MessageLimits,
    v1::{
        ExecuteRequest, ListMapSessionsRequest, ListMemorySessionsRequest, LoopOverrides,
        RunEpisodeRequest, mapping_service_client::MappingServiceClient,
        memory_service_client::MemoryServiceClient,
        orchestrator_service_client::OrchestratorServiceClient, run_episode_response::Event,
    },
};
use grapheqa_stack::{StackConfig, wiring};
use grapheqa_tests::{
    MockVlm, TestServer,
    environment::{HookFuture, SimProxy},
    requests,
};
use serde_json::Value;
use tokio::sync::Semaphore;
use tonic::{Status, transport::Channel};

/// An episode of two planning steps: one walk (through the gate), then the last plan.
fn episode(seed: u64) -> RunEpisodeRequest {
    RunEpisodeRequest {
        overrides: Some(LoopOverrides {
            max_steps: Some(2),
            ..Default::default()
        }),
        ..requests::episode_in_house("Is there a bed?", vec!["Yes".into(), "No".into()], seed)
    }
}

async fn map_sessions(server: &TestServer) -> usize {
    MappingServiceClient::new(server.channel().await)
        .list_map_sessions(ListMapSessionsRequest {})
        .await
        .unwrap()
        .into_inner()
        .session_ids
        .len()
}

async fn memory_sessions(server: &TestServer) -> usize {
    MemoryServiceClient::new(server.channel().await)
        .list_memory_sessions(ListMemorySessionsRequest {})
        .await
        .unwrap()
        .into_inner()
        .session_ids
        .len()
}

/// Waits until `count` walks have reached the gate; panics after 120 s.
async fn wait_for_walks(arrived: &AtomicUsize, count: usize) {
    for _ in 0..1200 {
        if arrived.load(Ordering::SeqCst) >= count {
            return;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    panic!(
        "{} of {count} walks reached the gate",
        arrived.load(Ordering::SeqCst)
    );
}

/// Starts `count` episodes at once, each on its own client; their last events, in order.
fn start_episodes(
    client: &OrchestratorServiceClient<Channel>,
    seeds: std::ops::Range<u64>,
) -> Vec<tokio::task::JoinHandle<(String, Event)>> {
    seeds
        .map(|seed| {
            let mut client = client.clone();
            tokio::spawn(async move {
                let mut events = client
                    .run_episode(episode(seed))
                    .await
                    .unwrap()
                    .into_inner();
                let (mut id, mut last) = (String::new(), None);
                while let Some(event) = events.message().await.unwrap() {
                    id = event.episode_id;
                    last = event.event;
                }
                (id, last.expect("a final event"))
            })
        })
        .collect()
}

/// `result.json`'s placement of an episode: (mapping URL, memory URL).
fn placement(records: &Path, id: &str) -> (String, String) {
    let result: Value =
        serde_json::from_slice(&std::fs::read(records.join(id).join("result.json")).unwrap())
            .unwrap();
    let url = |service: &str| result["placement"][service].as_str().unwrap().to_owned();
    (url("mapping"), url("memory"))
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn episodes_spread_over_replicas_and_a_dead_replica_fails_only_its_own() {
    let mut config = StackConfig::default();
    let vlm = MockVlm::walking().await;
    config.planner = vlm.planner_config();
    let records = tempfile::tempdir().unwrap();
    config.orchestrator.record_dir = records.path().to_owned();
    // Small frames and a short look-around: seventeen episodes on two cores.
    config.sim.camera.resolution = [96, 72];
    config.orchestrator.episode.look_around_frames = 4;
    config.orchestrator.record_frames.every_n = 0;

    let sim = TestServer::start(wiring::sim(&config.sim).unwrap()).await;
    let gate = Arc::new(Semaphore::new(0));
    let arrived = Arc::new(AtomicUsize::new(0));
    // The simulator, except that each session's first walk waits for a permit of `gate` (a walk
    // the simulator refuses part of is asked again, shorter, and passes).
    let walked = Mutex::new(HashSet::new());
    let environment = SimProxy::start(sim.channel().await, {
        let (gate, arrived) = (Arc::clone(&gate), Arc::clone(&arrived));
        move |request: &ExecuteRequest| -> HookFuture {
            let first = walked.lock().unwrap().insert(request.session_id.clone());
            let (gate, arrived) = (Arc::clone(&gate), Arc::clone(&arrived));
            Box::pin(async move {
                if first {
                    arrived.fetch_add(1, Ordering::SeqCst);
                    gate.acquire()
                        .await
                        .map_err(|_| Status::unavailable("gate closed"))?
                        .forget();
                }
                Ok(())
            })
        }
    })
    .await;
    let mut mapping = Vec::new();
    let mut memory = Vec::new();
    for _ in 0..2 {
        mapping.push(TestServer::start(wiring::mapping(&config.mapping).unwrap()).await);
        memory.push(TestServer::start(wiring::memory(&config.memory).unwrap()).await);
    }
    let planner = TestServer::start(wiring::planner(&config.planner).unwrap()).await;
    let list = |servers: &[TestServer]| {
        servers
            .iter()
            .map(TestServer::url)
            .collect::<Vec<_>>()
            .join(",")
    };
    config.orchestrator.services = ServiceUrls {
        environment: environment.url(),
        mapping: list(&mapping),
        memory: list(&memory),
        planner: planner.url(),
        perception: None,
    };
    let orchestrator = TestServer::start(wiring::orchestrator(&config.orchestrator).unwrap()).await;
    let client = OrchestratorServiceClient::new(orchestrator.channel().await)
        .with_message_limits(MAX_MESSAGE_BYTES);

    // Eight episodes at once: while all of them wait at the gate, each replica holds four.
    let running = start_episodes(&client, 0..8);
    wait_for_walks(&arrived, 8).await;
    for (i, server) in mapping.iter().enumerate() {
        assert_eq!(map_sessions(server).await, 4, "mapping replica {i}");
    }
    for (i, server) in memory.iter().enumerate() {
        assert_eq!(memory_sessions(server).await, 4, "memory replica {i}");
    }
    gate.add_permits(8);
    let mut on_first = 0;
    for task in running {
        let (id, last) = task.await.unwrap();
        assert!(matches!(last, Event::Finished(_)), "{id}: {last:?}");
        let (mapping_url, memory_url) = placement(records.path(), &id);
        on_first += usize::from(mapping_url == mapping[0].url());
        assert!(memory.iter().any(|m| m.url() == memory_url), "{memory_url}");
    }
    assert_eq!(on_first, 4, "result.json records where each episode ran");

    // Eight more; mapping replica 0 dies while they wait between two of its calls.
    let running = start_episodes(&client, 8..16);
    wait_for_walks(&arrived, 16).await;
    let dead = mapping.remove(0);
    let dead_url = dead.url();
    dead.stop().await.unwrap();
    gate.add_permits(8);
    let (mut failed, mut finished) = (0, 0);
    for task in running {
        let (id, last) = task.await.unwrap();
        let (mapping_url, _) = placement(records.path(), &id);
        if mapping_url == dead_url {
            let Event::Failed(failure) = &last else {
                panic!("{id} ran on the dead replica yet ended {last:?}");
            };
            assert_eq!(failure.stage, "mapping", "{failure:?}");
            assert!(failure.message.contains("Unavailable"), "{failure:?}");
            let code = failure.error.as_ref().map(|e| e.code);
            assert_eq!(code, Some(tonic::Code::Unavailable as i32), "{failure:?}");
            failed += 1;
        } else {
            assert!(matches!(last, Event::Finished(_)), "{id}: {last:?}");
            finished += 1;
        }
    }
    assert_eq!((failed, finished), (4, 4));

    // A later episode avoids the dead replica and runs to the end.
    gate.add_permits(1);
    let (id, last) = start_episodes(&client, 16..17).remove(0).await.unwrap();
    assert!(matches!(last, Event::Finished(_)), "{id}: {last:?}");
    assert_eq!(placement(records.path(), &id).0, mapping[0].url());

    // Every session the survivors held is freed, the dead replica's episodes' memory ones too.
    assert_eq!(map_sessions(&mapping[0]).await, 0);
    for server in &memory {
        assert_eq!(memory_sessions(server).await, 0);
    }
}
