//! The `[sim]` table of the config file.

use grapheqa_core::SessionSettings;
use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig};
use serde::{Deserialize, Serialize};

use crate::{
    AGENT_RADIUS_M, CameraConfig, FRAME_PERIOD_MS, HouseConfig, SensorNoiseConfig, SimError,
};

/// Frames of the in-place turn `Reset` streams when the request asks for 0: a full turn in 45°
/// steps. An episode's look-around is the orchestrator's `[orchestrator.episode]
/// look_around_frames`, which asks for 0 by default.
pub const LOOK_AROUND_FRAMES: u32 = 8;

/// Configuration of the sim service (the `[sim]` table).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct SimConfig {
    /// `[sim.server]`: listen address (default `0.0.0.0:50054`), over `[server]`.
    #[schemars(extend("x-inherits" = "server"))]
    pub server: ServerConfig,
    /// `[sim.camera]`: image size, field of view, mount height and tilt.
    pub camera: CameraConfig,
    /// `[sim.house]`: how houses are generated from a seed.
    pub house: HouseConfig,
    /// `[sim.noise]`: optional sensor realism (off by default).
    pub noise: SensorNoiseConfig,
    /// Radius of the agent's base for collision checks, metres.
    pub agent_radius_m: f32,
    /// `[sim.sessions]`: how many simulated agents, how long (default 64, 30 min idle), over
    /// `[sessions]`.
    #[schemars(extend("x-inherits" = "sessions"))]
    pub sessions: SessionSettings,
    /// Most poses one `Execute` may ask for.
    pub max_poses_per_execute: usize,
    /// Simulated time between frames, milliseconds (frame timestamps are index x period, so
    /// runs are reproducible).
    pub frame_period_ms: u64,
    /// Frames carry the rendered instance segmentation (default); `false` sends colour and
    /// depth only, as a camera without a semantic sensor does (for the perception service).
    pub segmentation: bool,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50054),
            camera: CameraConfig::default(),
            house: HouseConfig::default(),
            noise: SensorNoiseConfig::default(),
            agent_radius_m: AGENT_RADIUS_M,
            sessions: SessionSettings::with_max_sessions(64),
            max_poses_per_execute: 2000,
            frame_period_ms: FRAME_PERIOD_MS,
            segmentation: true,
        }
    }
}

impl ServiceConfig for SimConfig {
    const SECTION: &'static str = "sim";
    const INHERITS: &'static [(&'static str, &'static str)] =
        &[("server", "server"), ("sessions", "sessions")];

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)?;
        let invalid = |e: SimError| match e {
            SimError::Config { field, reason } => ConfigError::Invalid {
                key: format!("{}.{field}", Self::SECTION),
                message: reason,
            },
            other => ConfigError::Invalid {
                key: Self::SECTION.into(),
                message: other.to_string(),
            },
        };
        self.camera.validate().map_err(invalid)?;
        self.noise.validate().map_err(invalid)?;
        let bad = |field: &str, reason: &str| {
            invalid(SimError::Config {
                field: field.into(),
                reason: reason.into(),
            })
        };
        let [fewest, most] = self.house.room_count_range;
        if fewest > most || most > 16 {
            return Err(bad(
                "house.room_count_range",
                &format!(
                    "must be [fewest, most] with fewest <= most <= 16, got [{fewest}, {most}]"
                ),
            ));
        }
        self.house.validate().map_err(invalid)?;
        if !(self.agent_radius_m > 0.0 && self.agent_radius_m < 0.44) {
            return Err(bad(
                "agent_radius_m",
                "must be in (0, 0.44) so doors stay passable",
            ));
        }
        if let Err((key, message)) = self.sessions.check() {
            return Err(bad(&format!("sessions.{key}"), &message));
        }
        if self.max_poses_per_execute == 0 {
            return Err(bad("max_poses_per_execute", "must be at least 1"));
        }
        Ok(())
    }
}
