//! Mapping service: fuses RGB-D-semantic frames into a TSDF, derives a 2D occupancy map with
//! frontiers from it, and plans paths on that map (issue #4); the scene graph (issue #5) builds
//! on the same layers.
//!
//! The pipeline, one private module per stage, run per frame by
//! [`MapSession::integrate_frame`]:
//!
//! 1. `frame`: validates a wire `SensorFrame` into a [`Frame`] (the only place bad input is
//!    caught); `floor`: the session's [`Floor`], given by the request that creates the session
//!    or estimated from its first frame. Every height band below is relative to it.
//! 2. `tsdf`: [`TsdfLayer::integrate_frame`] fuses depth, colour and semantic label votes into
//!    block-hashed voxels.
//! 3. `occupancy`: [`OccupancyGrid::update_occupancy`] derives free / occupied / unexplored
//!    cells and the navigable island from the TSDF.
//! 4. `frontiers`: [`FrontierLayer::update_frontiers`] clusters frontier cells into frontiers
//!    whose ids persist.
//! 5. `paths`: A* on the navigable grid, resampled into poses facing the target.
//! 6. `render`: the top-down PNG.
//!
//! `session` keeps many maps at once; [`LocalMapping`] is the service in process (it
//! implements [`grapheqa_proto::service::Mapping`]); [`MappingGrpc`] is the thin gRPC edge over
//! it; [`MappingConfig`] holds every parameter. The stage types are public for the benchmarks,
//! the examples and the simulator tests.

mod config;
mod error;
mod floor;
mod frame;
mod frontiers;
mod labels;
mod occupancy;
mod paths;
mod render;
mod server;
mod service;
mod session;
mod tsdf;

#[cfg(test)]
mod test_scene;

pub use config::{
    FrontierConfig, MappingConfig, OccupancyConfig, PathConfig, SessionConfig, TsdfConfig,
};
pub use error::MapError;
pub use floor::{Floor, FloorSource};
pub use frame::Frame;
pub use frontiers::FrontierLayer;
pub use occupancy::{CellState, OccupancyGrid};
pub use server::MappingGrpc;
pub use service::LocalMapping;
pub use session::MapSession;
pub use tsdf::{BlockBand, DepthView, TsdfLayer};
