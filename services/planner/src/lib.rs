//! Planner service: the hierarchical vision-language planner of GraphEQA (paper Section 3.4,
//! Appendix B) with schema-validated output. Stateless: every `Plan` call carries the question,
//! the scene graph, the images, the history and the step.
//!
//! Pipeline of one step: [`prompt`] assembles the prompt from the text files of `prompts/`;
//! [`schema`] builds the reply's JSON Schema from the graph's ids; a backend answers — the
//! `heuristic` baseline or the question-only `prior` offline, or a model over HTTP (`openai`, `anthropic`, both on
//! `http`'s timeouts and retries); `validate` checks the reply and [`Planner`] retries
//! with the error fed back. [`judge`] grades open-vocabulary answers (OpenEQA's LLM-Match).
//! Entry types: [`PlannerConfig`] (the `[planner]` table), [`Planner`] (the logic, also the
//! in-process [`grapheqa_proto::service::Planner`]) and [`PlannerGrpc`] (the gRPC edge);
//! [`prompt`], [`schema`] and [`judge`] are public for tools that measure or reuse one stage.
//! Test fixtures ([`fixture`]) and the mock model API (`mock_vlm`) need the `testsuite`
//! feature.

mod anthropic;
mod config;
mod error;
#[cfg(any(test, feature = "testsuite"))]
pub mod fixture;
mod heuristic;
mod http;
pub mod judge;
#[cfg(feature = "testsuite")]
pub mod mock_vlm;
mod model;
mod openai;
mod planner;
mod prior;
pub mod prompt;
mod rate_limit;
pub mod schema;
mod server;
mod validate;

pub use config::{
    AnthropicConfig, BackendKind, EnvHeader, HeaderSetting, HeuristicConfig, HttpConfig,
    JudgeBackend, JudgeConfig, OpenAiConfig, PlannerConfig, ResponseFormat,
};
pub use error::{BackendError, PlanError, ReplyError, SetupError};
pub use judge::STRING_MATCH_MODEL;
pub use planner::Planner;
pub use server::PlannerGrpc;
