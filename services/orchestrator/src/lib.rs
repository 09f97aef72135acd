//! Orchestrator: the GraphEQA episode loop (paper Fig. 2) across the environment, mapping,
//! memory and planner services.
//!
//! Entry types: [`OrchestratorConfig`] (the `[orchestrator]` table), [`Orchestrator`] (runs
//! episodes, keeps their records), [`server::OrchestratorGrpc`], the gRPC edge, and
//! [`Episode`], the loop itself, which runs against the service traits of
//! [`grapheqa_proto::service`] gathered in [`Services`] — gRPC clients in production,
//! in-process services or fakes elsewhere.
//!
//! Modules: `upstream` (the gRPC clients of the other services), `placement` (which mapping
//! and memory replica holds an episode's sessions), `episode` (the loop, one
//! module per stage: sense, graph, recall, decide, act, finish), `record` (the episode
//! directory, written atomically, and the frames, occupancy maps and paths it keeps), `registry` (running and finished episodes for
//! `GetEpisode`/`ListEpisodes`), `retention` (the oldest records deleted beyond a budget),
//! `variant` (the paper's baselines and ablations as loop options).

mod config;
mod episode;
mod orchestrator;
mod placement;
mod record;
mod registry;
mod retention;
pub mod server;
mod upstream;
mod variant;

pub use config::{
    Deadlines, ExternalEnvironments, LoopConfig, OrchestratorConfig, PerceptionMode, ServiceUrls,
    UpstreamClients,
};
pub use episode::{Episode, EpisodeError, EventSink, PerceptionRoute, Services, Stage};
pub use orchestrator::{Orchestrator, RunError};
pub use placement::PlacementConfig;
pub use record::{RecordWriter, frames::FrameRecordConfig};
pub use registry::Registry;
pub use retention::RecordRetention;
pub use upstream::UrlError;
