//! Every service built from its library in this process and called through the traits of
//! [`grapheqa_proto::service`], with no network: what `grapheqa eval` runs by default and what
//! the tools that need one service (map evaluation, a judge) build. The counterpart of
//! [`crate::wiring`], which builds the same services as gRPC servers.

use std::sync::Arc;
use std::time::Duration;

use anyhow::Context as _;
use grapheqa_mapping::{LocalMapping, MappingConfig};
use grapheqa_memory::{LocalMemory, MemoryConfig};
use grapheqa_orchestrator::{Orchestrator, PerceptionMode, PerceptionRoute, Services};
use grapheqa_perception::{LocalPerception, PerceptionConfig};
use grapheqa_planner::PlannerConfig;
use grapheqa_proto::service;
use grapheqa_runtime::client::{CallDeadlines, Connection, EnvironmentClient};
use grapheqa_runtime::security::ClientSecurity;
use grapheqa_sim::{Environments, SimConfig};

use crate::StackConfig;

pub fn mapping(config: &MappingConfig) -> Arc<dyn service::Mapping> {
    Arc::new(LocalMapping::new(config))
}

pub fn memory(config: &MemoryConfig) -> anyhow::Result<Arc<dyn service::Memory>> {
    Ok(Arc::new(
        LocalMemory::new(config).context("building the memory service")?,
    ))
}

pub fn planner(config: &PlannerConfig) -> anyhow::Result<Arc<dyn service::Planner>> {
    Ok(Arc::new(
        grapheqa_planner::Planner::new(config).context("building the planner")?,
    ))
}

pub fn environment(config: &SimConfig) -> Arc<dyn service::Environment> {
    Arc::new(Environments::new(config.clone()))
}

pub fn perception(config: &PerceptionConfig) -> anyhow::Result<Arc<dyn service::Perception>> {
    Ok(Arc::new(
        LocalPerception::new(config).context("building the perception service")?,
    ))
}

/// A client of the environment at `url` (a Habitat bridge, a robot) with the orchestrator's
/// deadlines, for an in-process stack whose episodes run there.
pub async fn remote_environment(
    url: &str,
    security: &ClientSecurity,
    config: &StackConfig,
) -> anyhow::Result<Arc<dyn service::Environment>> {
    let connection = Connection::connect(url, security)
        .await
        .with_context(|| format!("connecting to the environment at {url}"))?;
    let seconds = Duration::from_secs_f64;
    let deadlines = CallDeadlines {
        unary: seconds(config.orchestrator.deadlines.rpc_s),
        stream: seconds(config.orchestrator.deadlines.frames_s),
    };
    Ok(Arc::new(EnvironmentClient::new(&connection, deadlines)))
}

/// An orchestrator whose episodes call the other services' libraries directly, and the
/// planner it uses (so a benchmark's judge is the same model).
#[derive(Clone)]
pub struct InProcess {
    pub orchestrator: Arc<dyn service::Orchestrator>,
    pub planner: Arc<dyn service::Planner>,
}

impl std::fmt::Debug for InProcess {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("InProcess").finish_non_exhaustive()
    }
}

impl InProcess {
    /// Builds every service of `config`. The perception service is built when
    /// `config.perception` is set; frames then go through it as
    /// `[orchestrator] perception_mode` says (default: those without segmentation).
    pub fn build(config: &StackConfig) -> anyhow::Result<Self> {
        Self::with_environment(config, environment(&config.sim))
    }

    /// As [`Self::build`], with episodes run in `environment` instead of the simulator: a
    /// Habitat bridge or a robot reached over gRPC while the rest stays in this process.
    pub fn with_environment(
        config: &StackConfig,
        environment: Arc<dyn service::Environment>,
    ) -> anyhow::Result<Self> {
        let planner = planner(&config.planner)?;
        let perception = match &config.perception {
            Some(perception_config) => Some(PerceptionRoute {
                service: perception(perception_config)?,
                mode: config
                    .orchestrator
                    .perception_mode
                    .unwrap_or(PerceptionMode::WhenMissing),
            }),
            None => None,
        };
        let services = Services {
            mapping: mapping(&config.mapping),
            memory: memory(&config.memory)?,
            planner: Arc::clone(&planner),
            environment,
            perception,
        };
        let orchestrator = Orchestrator::with_services(config.orchestrator.clone(), services);
        Ok(Self {
            orchestrator: Arc::new(orchestrator),
            planner,
        })
    }
}
