//! What every GraphEQA-rs server needs, and nothing more.
//!
//! * [`serve`] runs a [`ServiceSet`] on a listener with `grpc.health.v1`, server reflection (v1
//!   and v1alpha), the 16 MiB message limit, a tracing span per request and graceful shutdown.
//! * [`config`] loads a service's typed configuration from its table of a TOML file with
//!   environment overrides.
//! * [`init_tracing`] sets up logs; [`shutdown_signal`] resolves on Ctrl-C or SIGTERM.

pub mod config;
mod serve;
mod telemetry;

pub use config::{ConfigError, ServerConfig, ServiceConfig};
pub use serve::{ServeError, ServiceSet, bind, serve};
pub use telemetry::{LogFormat, init_tracing, shutdown_signal};
