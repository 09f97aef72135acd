//! Memory service: task-relevant visual memory (paper Section 3.3). Frames stream in while the
//! agent moves; the service keeps a bounded buffer per session and answers which K frames are
//! most relevant to the question, plus the current view, for the planner's next prompt.
//!
//! Pipeline stages, one module each: `frame` (validate a wire frame), `buffer` (sampling,
//! black-frame and duplicate filters, policy, bounded pixels), `task` (question → [`Query`]
//! words), [`scorer`] (label overlap or SigLIP on ONNX Runtime, one trait), [`composite`]
//! (the labelled "Image 1 … Image K+1" strip) and `store` (the sessions). The scorers and the
//! strip are public for the SigLIP tests and the benchmarks.
//!
//! Entry types: [`MemoryConfig`] (the `[memory]` table of the config file), [`MemoryStore`]
//! (the sessions, synchronous), [`LocalMemory`] (the service in process: it implements
//! [`grapheqa_proto::service::Memory`]) and [`MemoryGrpc`], the thin gRPC edge over it.

mod buffer;
pub mod composite;
mod config;
mod error;
mod frame;
pub mod scorer;
mod server;
mod service;
mod store;
mod task;

pub use config::{
    BufferConfig, BufferPolicy, ImageFormat, MemoryConfig, PAPER_TOP_K, ScorerKind, SigLipConfig,
};
pub use error::MemoryError;
/// The `execution_providers` values (shared with the perception service).
pub use grapheqa_onnx::ExecutionProviderKind;
pub use server::MemoryGrpc;
pub use service::LocalMemory;
pub use store::{AddFramesSummary, MemoryStore};
pub use task::Query;
