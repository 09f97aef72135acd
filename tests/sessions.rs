//! One condition, one code, on every service that keeps state: a server at its session bound
//! answers `RESOURCE_EXHAUSTED` (with the bound as a typed detail where sessions are counted),
//! and an unknown session or episode is `NOT_FOUND` (naming the session). Each service runs on
//! its own loopback server and is called through the typed clients the orchestrator uses, so
//! the detail is read as a value after crossing the wire.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::time::Duration;

use grapheqa_proto::service::{Environment, Mapping, Memory, MessageStream, ServiceStream};
use grapheqa_proto::v1::{
    AddFramesRequest, ExecuteRequest, GetEpisodeRequest, GetSceneGraphRequest, IntegrateRequest,
    ResetRequest, SceneSpec, SensorFrame, Task, TopKRequest, orchestrator_service_client,
    scene_spec,
};
use grapheqa_proto::{ErrorCode, ErrorDetail, MAX_MESSAGE_BYTES, ServiceError};
use grapheqa_runtime::ServiceSet;
use grapheqa_runtime::client::{
    CallCredentials, CallDeadlines, Connection, EnvironmentClient, MappingClient, MemoryClient,
};
use grapheqa_tests::{TestServer, frames};
use tokio_stream::StreamExt as _;

const DEADLINE: Duration = Duration::from_secs(60);

async fn connection(server: &TestServer) -> Connection {
    Connection::new(
        server.channel().await,
        CallCredentials::new(None),
        MAX_MESSAGE_BYTES,
    )
}

fn one<T: Send + 'static>(message: T) -> MessageStream<T> {
    Box::pin(tokio_stream::iter([message]))
}

/// Drains `stream`; the first item error, or the error that opened it, is returned.
async fn drain<T>(stream: Result<ServiceStream<T>, ServiceError>) -> Result<usize, ServiceError> {
    let mut stream = stream?;
    let mut count = 0;
    while let Some(item) = stream.next().await {
        item?;
        count += 1;
    }
    Ok(count)
}

fn assert_full(error: &ServiceError, service: &str) {
    assert_eq!(
        error.code(),
        ErrorCode::ResourceExhausted,
        "{service}: {error:?}"
    );
    assert_eq!(
        error.detail(),
        Some(&ErrorDetail::TooManySessions { max_sessions: 1 }),
        "{service}: {error:?}"
    );
}

fn assert_unknown(error: &ServiceError, service: &str, session_id: &str) {
    assert_eq!(error.code(), ErrorCode::NotFound, "{service}: {error:?}");
    assert_eq!(
        error.detail(),
        Some(&ErrorDetail::SessionNotFound {
            session_id: session_id.into()
        }),
        "{service}: {error:?}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_full_server_and_an_unknown_session_have_one_code_each_on_every_service() {
    let frame: SensorFrame = frames::simulated(3, 1).remove(0);

    // Mapping: a frame opens a session.
    let mut config = grapheqa_mapping::MappingConfig::default();
    config.sessions.max_sessions = 1;
    let server = TestServer::start(
        ServiceSet::new().add_service(grapheqa_mapping::MappingGrpc::server(&config)),
    )
    .await;
    let mapping = MappingClient::new(&connection(&server).await, DEADLINE);
    let integrate = |session_id: &str| IntegrateRequest {
        session_id: session_id.into(),
        frame: Some(frame.clone()),
        floor_z_m: None,
    };
    assert_eq!(
        drain(mapping.integrate(one(integrate("a"))).await).await,
        Ok(1)
    );
    let full = drain(mapping.integrate(one(integrate("b"))).await)
        .await
        .unwrap_err();
    assert_full(&full, "mapping");
    let unknown = mapping
        .get_scene_graph(GetSceneGraphRequest {
            session_id: "nobody".into(),
            ..Default::default()
        })
        .await
        .unwrap_err();
    assert_unknown(&unknown, "mapping", "nobody");

    // Memory: a stream of frames opens a session.
    let config = grapheqa_memory::MemoryConfig {
        sessions: grapheqa_core::SessionSettings::with_max_sessions(1),
        ..Default::default()
    };
    let server = TestServer::start(
        ServiceSet::new().add_service(grapheqa_memory::MemoryGrpc::server(&config).unwrap()),
    )
    .await;
    let memory = MemoryClient::new(&connection(&server).await, DEADLINE);
    let add = |session_id: &str| AddFramesRequest {
        session_id: session_id.into(),
        frame: Some(frames::flat(0, 0.0, "sofa", [10, 200, 10])),
        starts_trajectory: false,
    };
    memory.add_frames(one(add("a"))).await.unwrap();
    let full = memory.add_frames(one(add("b"))).await.unwrap_err();
    assert_full(&full, "memory");
    let unknown = memory
        .top_k(TopKRequest {
            session_id: "nobody".into(),
            task: Some(Task {
                question: "Is there a sofa?".into(),
                ..Default::default()
            }),
            ..Default::default()
        })
        .await
        .unwrap_err();
    assert_unknown(&unknown, "memory", "nobody");

    // Simulator: a reset opens a session.
    let config = grapheqa_sim::SimConfig {
        sessions: grapheqa_core::SessionSettings::with_max_sessions(1),
        camera: frames::small_camera(),
        ..Default::default()
    };
    let server =
        TestServer::start(ServiceSet::new().add_service(grapheqa_sim::SimGrpc::server(&config)))
            .await;
    let deadlines = CallDeadlines {
        unary: DEADLINE,
        stream: DEADLINE,
    };
    let sim = EnvironmentClient::new(&connection(&server).await, deadlines);
    let reset = |session_id: &str| ResetRequest {
        session_id: session_id.into(),
        scene: Some(SceneSpec {
            scene: Some(scene_spec::Scene::HouseSeed(3)),
            floor: 0,
        }),
        look_around_frames: 1,
        start_pose: None,
    };
    assert_eq!(drain(sim.reset(reset("a")).await).await, Ok(1));
    let full = drain(sim.reset(reset("b")).await).await.unwrap_err();
    assert_full(&full, "sim");
    let unknown = drain(
        sim.execute(ExecuteRequest {
            session_id: "nobody".into(),
            ..Default::default()
        })
        .await,
    )
    .await
    .unwrap_err();
    assert_unknown(&unknown, "sim", "nobody");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_orchestrator_at_its_episode_bound_and_an_unknown_episode_use_the_same_codes() {
    // An environment that accepts connections and never answers keeps the first episode in
    // its reset, holding the only slot.
    let silent = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let environment = format!("http://{}", silent.local_addr().unwrap());
    let held = tokio::spawn(async move {
        let mut connections = Vec::new();
        while let Ok((connection, _)) = silent.accept().await {
            connections.push(connection);
        }
    });
    let records = tempfile::tempdir().unwrap();
    let mut config = grapheqa_orchestrator::OrchestratorConfig {
        max_running_episodes: 1,
        record_dir: records.path().to_owned(),
        ..Default::default()
    };
    config.services.environment = environment;
    let server = TestServer::start(
        ServiceSet::new()
            .add_service(grapheqa_orchestrator::server::OrchestratorGrpc::server(&config).unwrap()),
    )
    .await;
    let mut client =
        orchestrator_service_client::OrchestratorServiceClient::new(server.channel().await);
    let request = grapheqa_proto::v1::RunEpisodeRequest {
        question: "Is there a piano?".into(),
        choices: vec!["Yes".into(), "No".into()],
        environment: Some(grapheqa_proto::v1::EnvironmentTarget {
            scene: Some(SceneSpec {
                scene: Some(scene_spec::Scene::HouseSeed(3)),
                floor: 0,
            }),
            ..Default::default()
        }),
        ..Default::default()
    };
    let _first = client.run_episode(request.clone()).await.unwrap();
    let full = ServiceError::from(client.run_episode(request).await.unwrap_err());
    assert_eq!(full.code(), ErrorCode::ResourceExhausted, "{full:?}");
    let unknown = ServiceError::from(
        client
            .get_episode(GetEpisodeRequest {
                episode_id: "nobody".into(),
            })
            .await
            .unwrap_err(),
    );
    assert_eq!(unknown.code(), ErrorCode::NotFound, "{unknown:?}");
    held.abort();
}
