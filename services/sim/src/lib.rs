//! Simulator: procedural houses, an RGB-D-semantic ray-cast renderer, an EQA question
//! generator, served as an `EnvironmentService`.
//!
//! The embedded default world and the ground truth every accuracy figure is measured against.
//!
//! * Houses: [`House::generate`]`(seed)` (or [`House::generate_with`] and a [`HouseConfig`])
//!   builds a seeded single-floor house; [`House::generate_storey`] builds one storey of a
//!   taller one (`HouseConfig::floors`, its ground floor at `HouseConfig::floor_z_m`); [`House::to_json`] / [`House::from_json`] save and load
//!   it. Ground truth: [`House::objects`] (each [`Object`] has `category`, `colour`, `state`,
//!   `room`, `support`, `bounds()`), [`House::rooms`] ([`Room::room_type`], [`Room::polygon`]),
//!   [`House::is_free`]`(x, y)`, [`House::clearance_m`], [`House::coverage_route`] (a
//!   `Vec<`[`BasePose`]`>`), and [`FreeSpace`] for shortest paths.
//! * Camera: [`CameraConfig`] (paper defaults: 640x480, HFOV 120 deg, 1.5 m, tilt -30 deg),
//!   [`CameraConfig::world_from_camera`]`(`[`BasePose`]`) -> glam::Affine3A` (optical convention
//!   x right, y down, z forward; world z-up), [`CameraConfig::intrinsics`].
//! * Rendering: [`Renderer::new`]`(&house, camera)`, [`Renderer::render`]`(pose) -> `[`Frame`]
//!   (RGB8, z-depth in f32 metres, u32 instance ids with an id -> label table);
//!   [`Frame::to_proto`] gives a `grapheqa_proto::v1::SensorFrame`, and [`route_frames`] a
//!   pose list's wire frames on the simulator's clock (index × 0.1 s). Object ids are
//!   [`Object::id`]; walls, floors, ceilings and stairs are [`WALL_ID`], [`FLOOR_ID`],
//!   [`CEILING_ID`], [`STAIRS_ID`].
//!
//! * Questions: [`generate_questions`] writes HM-EQA rows ([`EqaQuestion`]) and a start pose
//!   ([`StartPose`]); [`read_questions`] / [`read_start_poses`] load the real HM-EQA files and
//!   the synthetic ones alike, [`write_questions`] / [`write_start_poses`] write them.
//! * Tools: [`topdown_png`] (a floor plan), [`frame_files`] (a frame as PNGs and its pose),
//!   [`bench_renderer`] (frames per second).
//!
//! Entry types for the service: [`SimConfig`] (the `[sim]` table), [`Environments`] (every
//! session in-process, the [`grapheqa_proto::service::Environment`] that validates poses
//! before moving and streams the frames) and [`SimGrpc`], the gRPC edge over it.

mod bench;
mod camera;
mod catalog;
mod dataset;
mod environment;
mod freespace;
mod furniture;
mod generate;
mod house;
mod images;
mod noise;
mod questions;
mod render;
mod server;
mod service;

pub use bench::{BenchRow, bench_renderer};
pub use camera::{BasePose, CameraConfig};
pub use catalog::{Category, ColourName, RoomType};
pub use dataset::{
    DatasetError, EqaQuestion, StartPose, read_questions, read_start_poses, write_questions,
    write_start_poses,
};
pub use freespace::FreeSpace;
pub use generate::HouseConfig;
pub use house::{
    AGENT_RADIUS_M, Box3, House, Object, ObjectState, Opening, Part, Room, StructureKind,
    StructurePart,
};
pub use images::{frame_files, topdown_png};
pub use noise::SensorNoiseConfig;
pub use questions::{Census, HouseQuestions, QuestionConfig, generate_questions};
pub use render::{
    CEILING_ID, FLOOR_ID, FRAME_PERIOD_MS, Frame, Renderer, STAIRS_ID, WALL_ID, route_frames,
};
pub use server::SimGrpc;
pub use service::Environments;

use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig};
use serde::{Deserialize, Serialize};

/// Everything that can go wrong in the simulator, naming the field or input at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    #[error("house JSON is invalid: {0}")]
    HouseJson(String),
    #[error("{field} {reason}")]
    InvalidPose { field: String, reason: String },
    #[error("{field} {reason}")]
    Config { field: String, reason: String },
    #[error("image encoding failed: {0}")]
    Image(String),
}

/// Configuration of the sim service (the `[sim]` table).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimConfig {
    /// `[sim.server]`: listen address (default `0.0.0.0:50054`) and message limit.
    pub server: ServerConfig,
    /// `[sim.camera]`: image size, field of view, mount height and tilt.
    pub camera: CameraConfig,
    /// `[sim.house]`: how houses are generated from a seed.
    pub house: HouseConfig,
    /// `[sim.noise]`: optional sensor realism (off by default).
    pub noise: SensorNoiseConfig,
    /// Frames of the in-place turn streamed by `Reset` when the request asks for 0.
    pub look_around_frames: u32,
    /// Radius of the agent's base for collision checks, metres.
    pub agent_radius_m: f32,
    /// Most sessions open at once.
    pub max_sessions: usize,
    /// Most sessions one client (bearer token) may have open, so one cannot lock the others
    /// out; unset, all of `max_sessions`. Without auth every caller is the same client.
    pub max_sessions_per_client: Option<usize>,
    /// A session untouched this long is closed, seconds. Default 1800 (as mapping's and
    /// memory's: an agent that died without closing its session frees it in 30 min).
    pub idle_expiry_s: u64,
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
            look_around_frames: 8,
            agent_radius_m: AGENT_RADIUS_M,
            max_sessions: 64,
            max_sessions_per_client: None,
            idle_expiry_s: 1800,
            max_poses_per_execute: 2000,
            frame_period_ms: FRAME_PERIOD_MS,
            segmentation: true,
        }
    }
}

impl ServiceConfig for SimConfig {
    const SECTION: &'static str = "sim";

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
        if self.house.min_rooms > self.house.max_rooms || self.house.max_rooms > 16 {
            return Err(bad(
                "house.min_rooms/max_rooms",
                "must satisfy min <= max <= 16",
            ));
        }
        self.house.validate().map_err(invalid)?;
        if !(self.agent_radius_m > 0.0 && self.agent_radius_m < 0.44) {
            return Err(bad(
                "agent_radius_m",
                "must be in (0, 0.44) so doors stay passable",
            ));
        }
        if self.look_around_frames == 0
            || self.max_sessions == 0
            || self.max_sessions_per_client == Some(0)
            || self.max_poses_per_execute == 0
        {
            return Err(bad(
                "look_around_frames/max_sessions/max_sessions_per_client/max_poses_per_execute",
                "must be at least 1",
            ));
        }
        Ok(())
    }
}
