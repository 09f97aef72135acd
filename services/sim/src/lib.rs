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
//!   [`storey_questions`] enumerates every storey of a range of seeds with its questions, the
//!   one order of the synthetic benchmark.
//! * Tools: [`topdown_png`] (a floor plan), [`bench_renderer`] (frames per second), and what
//!   `grapheqa sim` writes to disk: [`write_render`] (a one-frame record), [`write_capture`]
//!   (a TUM RGB-D camera directory), [`write_question_set`] (a synthetic HM-EQA).
//!
//! Entry types for the service: [`SimConfig`] (the `[sim]` table), [`Environments`] (every
//! session in-process, the [`grapheqa_proto::service::Environment`] that validates poses
//! before moving and streams the frames) and [`SimGrpc`], the gRPC edge over it.

mod bench;
mod camera;
mod catalog;
mod config;
mod dataset;
mod environment;
mod error;
mod export;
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
pub use config::{LOOK_AROUND_FRAMES, SimConfig};
pub use dataset::{
    DatasetError, EqaQuestion, StartPose, read_questions, read_start_poses, write_questions,
    write_start_poses,
};
pub use error::SimError;
pub use export::{
    ExportError, QuestionSet, viewpoint, write_capture, write_question_set, write_render,
};
pub use freespace::FreeSpace;
pub use generate::HouseConfig;
pub use house::{
    AGENT_RADIUS_M, Box3, House, Object, ObjectState, Opening, Part, Room, StructureKind,
    StructurePart,
};
pub use images::topdown_png;
pub use noise::SensorNoiseConfig;
pub use questions::{Census, HouseQuestions, QuestionConfig, generate_questions, storey_questions};
pub use render::{
    CEILING_ID, FLOOR_ID, FRAME_PERIOD_MS, Frame, Renderer, STAIRS_ID, WALL_ID, route_frames,
};
pub use server::SimGrpc;
pub use service::Environments;
