//! The one place that knows every GraphEQA-rs service (quickwit-serve's role): how each is
//! built and served ([`wiring`]), the one configuration file ([`StackConfig`]), all of them in
//! one process on loopback ports ([`LoopbackStack`]) and all of them from their libraries with
//! no network ([`InProcess`]), a deployment's services through their gRPC clients
//! ([`remote`]), the configuration in effect ([`StackConfig::effective`], `grapheqa config`)
//! and the generated configuration reference ([`reference`], `docs/configuration.md`,
//! `grapheqa config --reference`). The CLI and the evaluation engine build on it; no service
//! depends on it.

mod config;
pub mod in_process;
mod loopback;
pub mod reference;
pub mod remote;
pub mod wiring;

pub use config::{Effective, StackConfig};
pub use in_process::InProcess;
pub use loopback::LoopbackStack;
pub use wiring::Service;
