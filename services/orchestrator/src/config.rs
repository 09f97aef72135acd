//! The `[orchestrator]` table of the config file.

use std::path::PathBuf;

use crate::{FrameRecordConfig, PlacementConfig, RecordRetention};
use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig, security::ClientSecurity};
use serde::{Deserialize, Serialize};

/// Configuration of the orchestrator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OrchestratorConfig {
    /// `[orchestrator.server]`: listen address (default `0.0.0.0:50050`), over `[server]`.
    #[schemars(extend("x-inherits" = "server"))]
    pub server: ServerConfig,
    /// `[orchestrator.services]`: where the other services are.
    pub services: ServiceUrls,
    /// `[orchestrator.placement]`: how replicas of mapping and memory are found and avoided.
    #[serde(default)]
    pub placement: PlacementConfig,
    /// `[orchestrator.clients.<service>]`: how the orchestrator reaches each service: the
    /// file's shared `[client]` (TLS roots, client certificate, bearer token, compression;
    /// empty means plaintext without a token), overridden key by key by the service's table.
    pub clients: UpstreamClients,
    /// `[orchestrator.external_environments]`: which environments a request may name by
    /// address, and how they are reached (never with the services' credentials).
    pub external_environments: ExternalEnvironments,
    /// `[orchestrator.episode]`: the loop's parameters (paper defaults).
    pub episode: LoopConfig,
    /// `[orchestrator.deadlines]`: every RPC has one, so a stuck stage fails instead of hanging.
    pub deadlines: Deadlines,
    /// Directory that receives one sub-directory per episode.
    pub record_dir: PathBuf,
    /// `[orchestrator.record_retention]`: the oldest finished records are deleted beyond this.
    pub record_retention: RecordRetention,
    /// `[orchestrator.record_frames]`: which camera frames a record keeps, at what resolution.
    #[serde(default)]
    pub record_frames: FrameRecordConfig,
    /// Episodes allowed to run at once; more get `RESOURCE_EXHAUSTED`.
    pub max_running_episodes: usize,
    /// Finished episodes kept in memory for `GetEpisode`/`ListEpisodes` (their directories stay).
    pub max_kept_episodes: usize,
    /// Which frames go through the perception service before mapping and memory: `always`,
    /// `never` or `when_missing` (frames without segmentation). Unset: `when_missing` when
    /// `[orchestrator.services] perception` is set, else `never`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub perception_mode: Option<PerceptionMode>,
}

/// Which frames the orchestrator sends through the perception service.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PerceptionMode {
    /// Every frame, replacing the environment's segmentation.
    Always,
    /// None.
    Never,
    /// Frames that come without segmentation (a camera without a semantic sensor).
    WhenMissing,
}

impl PerceptionMode {
    /// Whether `frame` goes through the perception service.
    pub fn segments(self, frame: &grapheqa_proto::v1::SensorFrame) -> bool {
        match self {
            Self::Always => true,
            Self::Never => false,
            Self::WhenMissing => frame
                .segmentation
                .as_ref()
                .is_none_or(|s| s.data.is_empty()),
        }
    }
}

/// URLs of the services the orchestrator calls.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ServiceUrls {
    /// The default `EnvironmentService` (the built-in simulator); a request may name another.
    pub environment: String,
    /// One URL, a comma-separated list of replicas' URLs, or a URL whose DNS name resolves to
    /// every replica (a headless Service); each episode's session stays on one replica.
    pub mapping: String,
    /// As `mapping`.
    pub memory: String,
    pub planner: String,
    /// The `PerceptionService` that segments frames (see `perception_mode`); unset or empty,
    /// none (so a deployment can leave it to an environment variable).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub perception: Option<String>,
}

/// Per-service client settings, each the shared `[client]` with the service's own table over
/// it (the loader's [`ServiceConfig::INHERITS`]).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct UpstreamClients {
    /// `[orchestrator.clients.mapping]`.
    #[schemars(extend("x-inherits" = "client"))]
    pub mapping: ClientSecurity,
    /// `[orchestrator.clients.memory]`.
    #[schemars(extend("x-inherits" = "client"))]
    pub memory: ClientSecurity,
    /// `[orchestrator.clients.planner]`.
    #[schemars(extend("x-inherits" = "client"))]
    pub planner: ClientSecurity,
    /// `[orchestrator.clients.perception]`.
    #[schemars(extend("x-inherits" = "client"))]
    pub perception: ClientSecurity,
    /// `[orchestrator.clients.environment]`: the configured default environment
    /// (`[orchestrator.services] environment`).
    #[schemars(extend("x-inherits" = "client"))]
    pub environment: ClientSecurity,
}

impl UpstreamClients {
    /// Every service's settings, to change one key for all (the loopback stack's compression).
    pub fn all_mut(&mut self) -> [&mut ClientSecurity; 5] {
        [
            &mut self.mapping,
            &mut self.memory,
            &mut self.planner,
            &mut self.perception,
            &mut self.environment,
        ]
    }
}

/// Environments a `RunEpisode` request names by address (a robot, a Habitat bridge). They
/// are the client's choice, so they never receive the credentials of the configured services:
/// only `client`'s own settings, which send no token unless one is set here.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct ExternalEnvironments {
    /// Addresses a request may name. Empty allows any address while the orchestrator's own
    /// server is open, and none when it requires a token (`[orchestrator.server.auth]`).
    pub allowed_addresses: Vec<String>,
    /// `[orchestrator.external_environments.client]`: TLS roots, certificate and token for
    /// them; default plaintext without a token, so the deployment's token never reaches an
    /// address a client named.
    #[schemars(extend("x-keys-of" = "client"))]
    pub client: ClientSecurity,
}

/// The episode loop's parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LoopConfig {
    /// T_max: planning steps before the episode ends unconfident (paper and reference: 20).
    pub max_steps: u32,
    /// The episode ends when the planner says `is_confident` or its confidence exceeds this
    /// (paper: 0.9).
    pub confidence_threshold: f64,
    /// K: task-relevant frames shown to the planner besides the current view (paper: 2); 0
    /// asks memory for the paper's K. At most memory's `buffer.pixel_budget_frames` (8).
    pub top_k: u32,
    /// Frames of the initial turn in place; 0 leaves it to the environment (the built-in
    /// simulator turns in 8).
    pub look_around_frames: u32,
    /// SayPlanVision-like variant: at most this many walks to frontiers before planning.
    pub map_first_max_trips: u32,
    /// SayPlanVision-like variant: no new walk once the agent has walked this far, metres.
    pub map_first_max_length_m: f64,
    /// SayPlanVision-like variant: a frontier this close to one already walked to is taken as
    /// visited, so a frontier the agent cannot clear is not walked to again, metres.
    pub map_first_visited_radius_m: f64,
}

/// Per-call deadlines, seconds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Deadlines {
    /// Unary calls to mapping, memory and the environment.
    pub rpc_s: f64,
    /// A whole frame stream (reset or one trajectory), rendering and integration included.
    pub frames_s: f64,
    /// One `Plan` or `LabelRooms` call, model retries included: VLM APIs are slow.
    pub planner_s: f64,
}

impl Default for OrchestratorConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50050),
            placement: PlacementConfig::default(),
            services: ServiceUrls {
                environment: "http://127.0.0.1:50054".into(),
                mapping: "http://127.0.0.1:50051".into(),
                memory: "http://127.0.0.1:50052".into(),
                planner: "http://127.0.0.1:50053".into(),
                perception: None,
            },
            episode: LoopConfig {
                max_steps: 20,
                confidence_threshold: 0.9,
                top_k: 2,
                look_around_frames: 0,
                map_first_max_trips: 40,
                map_first_max_length_m: 200.0,
                map_first_visited_radius_m: 1.0,
            },
            deadlines: Deadlines {
                rpc_s: 30.0,
                frames_s: 300.0,
                planner_s: 300.0,
            },
            clients: UpstreamClients::default(),
            external_environments: ExternalEnvironments::default(),
            record_dir: PathBuf::from("episodes"),
            record_retention: RecordRetention::default(),
            record_frames: FrameRecordConfig::default(),
            max_running_episodes: 16,
            max_kept_episodes: 1000,
            perception_mode: None,
        }
    }
}

impl OrchestratorConfig {
    /// The perception mode in effect: the configured one, else `when_missing` with a
    /// perception URL and `never` without.
    pub fn effective_perception_mode(&self) -> PerceptionMode {
        self.perception_mode.unwrap_or(match self.perception_url() {
            Some(_) => PerceptionMode::WhenMissing,
            None => PerceptionMode::Never,
        })
    }

    /// `[orchestrator.services] perception` when it is set and not empty.
    pub fn perception_url(&self) -> Option<&str> {
        self.services
            .perception
            .as_deref()
            .filter(|url| !url.trim().is_empty())
    }
}

impl ServiceConfig for OrchestratorConfig {
    const SECTION: &'static str = "orchestrator";
    const INHERITS: &'static [(&'static str, &'static str)] = &[
        ("server", "server"),
        ("client", "clients.mapping"),
        ("client", "clients.memory"),
        ("client", "clients.planner"),
        ("client", "clients.perception"),
        ("client", "clients.environment"),
    ];

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)?;
        let invalid = |key: &str, message: String| ConfigError::Invalid {
            key: format!("orchestrator.{key}"),
            message,
        };
        self.episode
            .check()
            .map_err(|(key, message)| invalid(&format!("episode.{key}"), message))?;
        self.record_frames
            .check()
            .map_err(|(key, message)| invalid(&format!("record_frames.{key}"), message))?;
        self.placement
            .check()
            .map_err(|(key, message)| invalid(&format!("placement.{key}"), message))?;
        for (key, seconds) in [
            ("deadlines.rpc_s", self.deadlines.rpc_s),
            ("deadlines.frames_s", self.deadlines.frames_s),
            ("deadlines.planner_s", self.deadlines.planner_s),
        ] {
            if !(seconds.is_finite() && seconds > 0.0) {
                return Err(invalid(
                    key,
                    format!("must be a positive number of seconds, got {seconds}"),
                ));
            }
        }
        if self.perception_url().is_none()
            && let Some(mode @ (PerceptionMode::Always | PerceptionMode::WhenMissing)) =
                self.perception_mode
        {
            return Err(invalid(
                "perception_mode",
                format!(
                    "is {mode:?}, but orchestrator.services.perception is not set; set it to \
                     the perception service's URL, or use \"never\""
                ),
            ));
        }
        if self.max_running_episodes == 0 {
            return Err(invalid("max_running_episodes", "must be at least 1".into()));
        }
        Ok(())
    }
}

impl LoopConfig {
    /// Checks the parameters; on error returns the offending key and why.
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        if self.max_steps == 0 {
            return Err(("max_steps", "must be at least 1".into()));
        }
        if !(self.confidence_threshold > 0.0 && self.confidence_threshold <= 1.0) {
            return Err((
                "confidence_threshold",
                format!("must be in (0, 1], got {}", self.confidence_threshold),
            ));
        }
        if self.top_k > 16 {
            return Err(("top_k", format!("must be at most 16, got {}", self.top_k)));
        }
        for (key, metres) in [
            ("map_first_max_length_m", self.map_first_max_length_m),
            (
                "map_first_visited_radius_m",
                self.map_first_visited_radius_m,
            ),
        ] {
            if !(metres.is_finite() && metres >= 0.0) {
                return Err((key, format!("must be a finite distance >= 0, got {metres}")));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use grapheqa_proto::v1::{SegmentationImage, SensorFrame};

    use super::*;

    #[test]
    fn the_perception_mode_follows_the_url_and_a_mode_without_one_is_refused() {
        let mut config = OrchestratorConfig::default();
        assert_eq!(config.effective_perception_mode(), PerceptionMode::Never);
        // An empty URL (an unset environment variable in compose) is no URL.
        config.services.perception = Some(String::new());
        assert_eq!(config.effective_perception_mode(), PerceptionMode::Never);
        config.perception_mode = Some(PerceptionMode::Always);
        let error = config.validate().unwrap_err().to_string();
        assert!(error.contains("orchestrator.perception_mode"), "{error}");
        config.services.perception = Some("http://perception:50055".into());
        assert!(config.validate().is_ok());
        config.perception_mode = None;
        assert_eq!(
            config.effective_perception_mode(),
            PerceptionMode::WhenMissing
        );

        let segmented = SensorFrame {
            segmentation: Some(SegmentationImage {
                data: vec![0; 4].into(),
                ..SegmentationImage::default()
            }),
            ..SensorFrame::default()
        };
        let bare = SensorFrame::default();
        assert!(PerceptionMode::WhenMissing.segments(&bare));
        assert!(!PerceptionMode::WhenMissing.segments(&segmented));
        assert!(PerceptionMode::Always.segments(&segmented));
        assert!(!PerceptionMode::Never.segments(&bare));
    }
}
