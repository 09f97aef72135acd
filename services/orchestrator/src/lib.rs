//! Orchestrator: runs GraphEQA episodes across the environment, mapping, memory and planner services.
//!
//! Entry types: [`OrchestratorConfig`] (the `[orchestrator]` table of the config file) and [`server::OrchestratorGrpc`],
//! the gRPC edge. The service's logic lands with issue #8; until then every RPC
//! answers `UNIMPLEMENTED` with a message saying so.

pub mod server;

use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig};
use serde::{Deserialize, Serialize};

/// Configuration of the orchestrator service.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OrchestratorConfig {
    /// `[orchestrator.server]`: listen address (default `0.0.0.0:50050`) and message limit.
    pub server: ServerConfig,
}

impl Default for OrchestratorConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50050),
        }
    }
}

impl ServiceConfig for OrchestratorConfig {
    const SECTION: &'static str = "orchestrator";

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)
    }
}
