//! Simulator: procedural houses, an RGB-D-semantic ray-cast renderer, an EQA question
//! generator, served as an `EnvironmentService`.
//!
//! The embedded default world and the ground truth every accuracy figure is measured against.
//!
//! * Houses: [`House::generate`]`(seed)` (or [`House::generate_with`] and a [`HouseConfig`])
//!   builds a seeded single-floor house; [`House::to_json`] / [`House::from_json`] save and load
//!   it. Ground truth: [`House::objects`] (each [`Object`] has `category`, `colour`, `state`,
//!   `room`, `support`, `bounds()`), [`House::rooms`] ([`Room::room_type`], [`Room::polygon`]),
//!   [`House::is_free`]`(x, y)`, [`House::clearance_m`], [`House::coverage_route`] (a
//!   `Vec<`[`BasePose`]`>`), and [`FreeSpace`] for shortest paths.
//! * Camera: [`CameraConfig`] (paper defaults: 640x480, HFOV 120 deg, 1.5 m, tilt -30 deg),
//!   [`CameraConfig::world_from_camera`]`(`[`BasePose`]`) -> glam::Affine3A` (optical convention
//!   x right, y down, z forward; world z-up), [`CameraConfig::intrinsics`].
//! * Rendering: [`Renderer::new`]`(&house, camera)`, [`Renderer::render`]`(pose) -> `[`Frame`]
//!   (RGB8, z-depth in f32 metres, u32 instance ids with an id -> label table);
//!   [`Frame::to_proto`] gives a `grapheqa_proto::v1::SensorFrame`. Object ids are
//!   [`Object::id`]; walls, floors and ceilings are [`WALL_ID`], [`FLOOR_ID`], [`CEILING_ID`].
//!
//! Entry types for the service: [`SimConfig`] (the `[sim]` table) and [`server::SimGrpc`].

pub mod camera;
pub mod catalog;
pub mod freespace;
mod furniture;
mod generate;
pub mod house;
pub mod images;
pub mod render;
pub mod server;

pub use camera::{BasePose, CameraConfig, Intrinsics};
pub use catalog::{Category, ColourName, RoomType};
pub use freespace::FreeSpace;
pub use generate::HouseConfig;
pub use house::{Box3, House, Object, ObjectState, Opening, Part, Room};
pub use render::{CEILING_ID, FLOOR_ID, Frame, Renderer, WALL_ID};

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

/// Configuration of the sim service.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimConfig {
    /// `[sim.server]`: listen address (default `0.0.0.0:50054`) and message limit.
    pub server: ServerConfig,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50054),
        }
    }
}

impl ServiceConfig for SimConfig {
    const SECTION: &'static str = "sim";

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)
    }
}
