//! Memory service: task-relevant visual memory, keeping the frames most relevant to the question (SigLIP on ONNX Runtime, or label overlap).
//!
//! Entry types: [`MemoryConfig`] (the `[memory]` table of the config file) and [`server::MemoryGrpc`],
//! the gRPC edge. The service's logic lands with issue #6; until then every RPC
//! answers `UNIMPLEMENTED` with a message saying so.

pub mod server;

use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig};
use serde::{Deserialize, Serialize};

/// Configuration of the memory service.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MemoryConfig {
    /// `[memory.server]`: listen address (default `0.0.0.0:50052`) and message limit.
    pub server: ServerConfig,
}

impl Default for MemoryConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50052),
        }
    }
}

impl ServiceConfig for MemoryConfig {
    const SECTION: &'static str = "memory";

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)
    }
}
