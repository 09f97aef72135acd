//! Simulator: procedural houses, an RGB-D-semantic ray-cast renderer, an EQA question generator, served as an EnvironmentService.
//!
//! Entry types: [`SimConfig`] (the `[sim]` table of the config file) and [`server::SimGrpc`],
//! the gRPC edge. The service's logic lands with issue #3; until then every RPC
//! answers `UNIMPLEMENTED` with a message saying so.

pub mod server;

use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig};
use serde::{Deserialize, Serialize};

/// Configuration of the sim service.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimConfig {
    /// `[sim.server]`: listen address (default `0.0.0.0:50054`) and message limit.
    pub server: ServerConfig,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50054),
        }
    }
}

impl ServiceConfig for SimConfig {
    const SECTION: &'static str = "sim";

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)
    }
}
