//! Every service on its own loopback port, each built by the same code as `grapheqa serve`
//! (`grapheqa_stack::wiring`), so a test can stop one of them or point the orchestrator at
//! another environment.

use std::time::Duration;

use grapheqa_orchestrator::ServiceUrls;
use grapheqa_proto::{
    MAX_MESSAGE_BYTES, MessageLimits,
    v1::{
        ListMapSessionsRequest, ListMemorySessionsRequest,
        mapping_service_client::MappingServiceClient, memory_service_client::MemoryServiceClient,
        orchestrator_service_client::OrchestratorServiceClient,
    },
};
use grapheqa_stack::{StackConfig, wiring};
use tonic::transport::Channel;

use crate::TestServer;

/// The configuration of tests that run the same episodes in-process and on a [`Stack`] and
/// compare them: 96×72 frames keep a debug build quick, and no record frames are written.
pub fn comparison_config(records: &std::path::Path) -> StackConfig {
    let mut config = StackConfig::default();
    config.sim.camera = grapheqa_sim::CameraConfig {
        resolution: [96, 72],
        ..grapheqa_sim::CameraConfig::default()
    };
    config.orchestrator.record_dir = records.to_owned();
    config.orchestrator.record_frames.every_n = 0;
    config
}

/// The five servers of one test.
#[derive(Debug)]
pub struct Stack {
    pub sim: TestServer,
    pub mapping: TestServer,
    pub memory: TestServer,
    /// `None` once a test has stopped it.
    pub planner: Option<TestServer>,
    pub orchestrator: TestServer,
}

impl Stack {
    /// Starts every service of `config`; the orchestrator calls the others on their loopback
    /// ports, and `environment` (a test's own `EnvironmentService`) instead of the simulator
    /// when given.
    #[allow(clippy::expect_used, reason = "a test without its stack cannot go on")]
    pub async fn start(mut config: StackConfig, environment: Option<String>) -> Self {
        let sim = TestServer::start(wiring::sim(&config.sim).expect("sim")).await;
        let mapping = TestServer::start(wiring::mapping(&config.mapping).expect("mapping")).await;
        let memory = TestServer::start(wiring::memory(&config.memory).expect("memory")).await;
        let planner = TestServer::start(wiring::planner(&config.planner).expect("planner")).await;
        config.orchestrator.services = ServiceUrls {
            environment: environment.unwrap_or_else(|| sim.url()),
            mapping: mapping.url(),
            memory: memory.url(),
            planner: planner.url(),
            // A test's own perception server, when it set one.
            perception: config.orchestrator.services.perception.clone(),
        };
        let orchestrator =
            TestServer::start(wiring::orchestrator(&config.orchestrator).expect("orchestrator"))
                .await;
        Self {
            sim,
            mapping,
            memory,
            planner: Some(planner),
            orchestrator,
        }
    }

    /// A client of the orchestrator with the project's message limits.
    pub async fn client(&self) -> OrchestratorServiceClient<Channel> {
        OrchestratorServiceClient::new(self.orchestrator.channel().await)
            .with_message_limits(MAX_MESSAGE_BYTES)
    }

    /// Live sessions in mapping and memory.
    #[allow(clippy::expect_used, reason = "a listing that fails fails the test")]
    pub async fn session_counts(&self) -> (usize, usize) {
        let mapping = MappingServiceClient::new(self.mapping.channel().await)
            .list_map_sessions(ListMapSessionsRequest {})
            .await
            .expect("list mapping sessions")
            .into_inner()
            .session_ids
            .len();
        let memory = MemoryServiceClient::new(self.memory.channel().await)
            .list_memory_sessions(ListMemorySessionsRequest {})
            .await
            .expect("list memory sessions")
            .into_inner()
            .session_ids
            .len();
        (mapping, memory)
    }

    /// Waits until every episode's cleanup has freed its sessions; panics after 5 s.
    pub async fn assert_sessions_freed(&self) {
        for _ in 0..100 {
            if self.session_counts().await == (0, 0) {
                return;
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        panic!("sessions left behind: {:?}", self.session_counts().await);
    }
}
