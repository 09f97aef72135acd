//! Planner service: the hierarchical vision-language planner of GraphEQA (paper Section 3.4,
//! Appendix B) with schema-validated output. Stateless: every `Plan` call carries the question,
//! the scene graph, the images, the history and the step.
//!
//! Pipeline of one step: [`prompt`] assembles the prompt from the text files of `prompts/`;
//! [`schema`] builds the reply's JSON Schema from the graph's ids; a backend answers — the
//! [`heuristic`] baseline offline, or a model over HTTP ([`openai`], [`anthropic`], both on
//! [`http`]'s timeouts and retries); [`validate`] checks the reply and [`planner::Planner`] retries
//! with the error fed back. [`judge`] grades open-vocabulary answers (OpenEQA's LLM-Match).
//! Entry types: [`PlannerConfig`] (the `[planner]` table),
//! [`planner::Planner`] (the logic) and [`server::PlannerGrpc`] (the gRPC edge).

pub mod anthropic;
pub mod config;
pub mod error;
pub mod fixture;
pub mod heuristic;
pub mod http;
pub mod judge;
pub mod model;
pub mod openai;
pub mod planner;
pub mod prompt;
pub mod schema;
pub mod server;
pub mod validate;

pub use config::{BackendKind, PlannerConfig};
pub use error::{BackendError, PlanError, ReplyError, SetupError};
pub use planner::Planner;
