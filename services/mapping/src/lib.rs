//! Mapping service: fuses RGB-D-semantic frames into a TSDF, a 2D occupancy map with frontiers and the hierarchical scene graph, and plans paths on it.
//!
//! Entry types: [`MappingConfig`] (the `[mapping]` table of the config file) and [`server::MappingGrpc`],
//! the gRPC edge. The service's logic lands with issue #4 (TSDF, occupancy, frontiers, paths) and #5 (scene graph); until then every RPC
//! answers `UNIMPLEMENTED` with a message saying so.

pub mod server;

use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig};
use serde::{Deserialize, Serialize};

/// Configuration of the mapping service.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MappingConfig {
    /// `[mapping.server]`: listen address (default `0.0.0.0:50051`) and message limit.
    pub server: ServerConfig,
}

impl Default for MappingConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50051),
        }
    }
}

impl ServiceConfig for MappingConfig {
    const SECTION: &'static str = "mapping";

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)
    }
}
