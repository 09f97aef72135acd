//! What every GraphEQA-rs server needs, and nothing more.
//!
//! * [`serve`] runs a [`ServiceSet`] on a listener with `grpc.health.v1`, server reflection (v1
//!   and v1alpha), the 16 MiB message limit, a tracing span per request and graceful shutdown.
//! * [`client`]: the gRPC clients behind the service traits, with the token, the trace context
//!   and a deadline on every call, unary or streaming.
//! * [`security`]: TLS, mutual TLS and bearer tokens for servers ([`ServerConfig`]) and
//!   clients ([`security::ClientSecurity`]).
//! * [`config`] loads a service's typed configuration from its table of a TOML file with
//!   environment overrides.
//! * [`init_tracing`] sets up logs and, when `OTEL_EXPORTER_OTLP_ENDPOINT` is set, OTLP trace
//!   export; [`continue_trace`], [`inject_trace_metadata`] and [`inject_trace_headers`] carry
//!   W3C trace context across calls; [`shutdown_signal`] resolves on Ctrl-C or SIGTERM.
//! * [`inbound_messages`] hands a gRPC client stream to a service trait, keeping its transport
//!   error for the server edge.

pub mod client;
pub mod config;
mod inbound;
pub mod security;
mod serve;
mod telemetry;

pub use config::{ConfigError, ServerConfig, ServiceConfig};
pub use inbound::{InboundFault, inbound_messages};
pub use serve::{LoopbackServer, ServeError, ServiceSet, bind, serve};
pub use telemetry::{
    LogFormat, Telemetry, continue_trace, init_tracing, inject_trace_headers,
    inject_trace_metadata, meter, shutdown_signal,
};
