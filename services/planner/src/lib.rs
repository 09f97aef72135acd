//! Planner service: the hierarchical vision-language planner with schema-validated output.
//!
//! Entry types: [`PlannerConfig`] (the `[planner]` table of the config file) and [`server::PlannerGrpc`],
//! the gRPC edge. The service's logic lands with issue #7; until then every RPC
//! answers `UNIMPLEMENTED` with a message saying so.

pub mod server;

use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig};
use serde::{Deserialize, Serialize};

/// Configuration of the planner service.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlannerConfig {
    /// `[planner.server]`: listen address (default `0.0.0.0:50053`) and message limit.
    pub server: ServerConfig,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50053),
        }
    }
}

impl ServiceConfig for PlannerConfig {
    const SECTION: &'static str = "planner";

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)
    }
}
