//! The wiring table: each service's gRPC server set built from its configuration, the one
//! place that knows how, used by `grapheqa serve` (one service per process), by
//! [`crate::LoopbackStack`] (all of them) and by the cross-service tests.

use std::{path::Path, str::FromStr};

use anyhow::Context as _;
use grapheqa_mapping::{MappingConfig, MappingGrpc};
use grapheqa_memory::{MemoryConfig, MemoryGrpc};
use grapheqa_orchestrator::{OrchestratorConfig, server::OrchestratorGrpc};
use grapheqa_perception::{PerceptionConfig, PerceptionGrpc};
use grapheqa_planner::{PlannerConfig, PlannerGrpc};
use grapheqa_runtime::{ServerConfig, ServiceConfig, ServiceSet, config};
use grapheqa_sim::{SimConfig, SimGrpc};

/// A service `grapheqa serve` can run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Service {
    Mapping,
    Memory,
    Planner,
    Orchestrator,
    Sim,
    Perception,
}

impl Service {
    /// Every service, in the order `grapheqa serve --help` lists them.
    pub const ALL: [Self; 6] = [
        Self::Mapping,
        Self::Memory,
        Self::Planner,
        Self::Orchestrator,
        Self::Sim,
        Self::Perception,
    ];

    /// The lower-case name, as on the command line and in config tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Mapping => "mapping",
            Self::Memory => "memory",
            Self::Planner => "planner",
            Self::Orchestrator => "orchestrator",
            Self::Sim => "sim",
            Self::Perception => "perception",
        }
    }

    /// What it serves, for people.
    pub fn description(self) -> &'static str {
        match self {
            Self::Mapping => "grapheqa.v1.MappingService (default port 50051)",
            Self::Memory => "grapheqa.v1.MemoryService (default port 50052)",
            Self::Planner => "grapheqa.v1.PlannerService (default port 50053)",
            Self::Orchestrator => "grapheqa.v1.OrchestratorService (default port 50050)",
            Self::Sim => {
                "grapheqa.v1.EnvironmentService, the built-in simulator (default port 50054)"
            }
            Self::Perception => {
                "grapheqa.v1.PerceptionService, instance segmentation of RGB frames (default port 50055)"
            }
        }
    }
}

impl FromStr for Service {
    type Err = anyhow::Error;

    fn from_str(name: &str) -> anyhow::Result<Self> {
        Self::ALL
            .into_iter()
            .find(|service| service.name() == name)
            .with_context(|| format!("no service named {name:?}"))
    }
}

/// Loads one service's configuration, naming its table in errors.
pub fn load<C: ServiceConfig>(file: Option<&Path>) -> anyhow::Result<C> {
    config::load(file).with_context(|| format!("loading the [{}] configuration", C::SECTION))
}

fn set(server: &ServerConfig) -> anyhow::Result<ServiceSet> {
    Ok(ServiceSet::for_server(server)?)
}

pub fn mapping(config: &MappingConfig) -> anyhow::Result<ServiceSet> {
    Ok(set(&config.server)?.add_service(MappingGrpc::server(config)))
}

pub fn memory(config: &MemoryConfig) -> anyhow::Result<ServiceSet> {
    let service = MemoryGrpc::server(config).context("building the memory service")?;
    Ok(set(&config.server)?.add_service(service))
}

pub fn planner(config: &PlannerConfig) -> anyhow::Result<ServiceSet> {
    let service = PlannerGrpc::server(config).context("building the planner")?;
    Ok(set(&config.server)?.add_service(service))
}

pub fn orchestrator(config: &OrchestratorConfig) -> anyhow::Result<ServiceSet> {
    let service = OrchestratorGrpc::server(config).context("building the orchestrator")?;
    Ok(set(&config.server)?.add_service(service))
}

pub fn sim(config: &SimConfig) -> anyhow::Result<ServiceSet> {
    Ok(set(&config.server)?.add_service(SimGrpc::server(config)))
}

pub fn perception(config: &PerceptionConfig) -> anyhow::Result<ServiceSet> {
    let service = PerceptionGrpc::server(config).context("building the perception service")?;
    Ok(set(&config.server)?.add_service(service))
}

/// The configured listen address and server set of `service`, from `file` and the environment.
pub fn load_service(
    service: Service,
    file: Option<&Path>,
) -> anyhow::Result<(ServerConfig, ServiceSet)> {
    Ok(match service {
        Service::Mapping => {
            let config: MappingConfig = load(file)?;
            (config.server.clone(), mapping(&config)?)
        }
        Service::Memory => {
            let config: MemoryConfig = load(file)?;
            (config.server.clone(), memory(&config)?)
        }
        Service::Planner => {
            let config: PlannerConfig = load(file)?;
            (config.server.clone(), planner(&config)?)
        }
        Service::Orchestrator => {
            let config: OrchestratorConfig = load(file)?;
            (config.server.clone(), orchestrator(&config)?)
        }
        Service::Sim => {
            let config: SimConfig = load(file)?;
            (config.server.clone(), sim(&config)?)
        }
        Service::Perception => {
            let config: PerceptionConfig = load(file)?;
            (config.server.clone(), perception(&config)?)
        }
    })
}
