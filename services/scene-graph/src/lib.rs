//! The hierarchical 3D scene graph of GraphEQA (Hydra's layers): objects and the agent (layer 2),
//! regions and frontiers (layer 3), rooms (layer 4) and the building (layer 5), derived from
//! segmented RGB-D frames and the mapping service's 2D free-space grid.
//!
//! Pipeline stages, one private module each: `frame` (the per-frame input), `objects` (segments
//! to tracked objects), `places` (sparse regions over free space), `rooms` (Hydra's room
//! segmentation), [`enrichment`] (frontier–object links, default room labels), `snapshot`
//! (assembly of a consistent [`grapheqa_proto::v1::SceneGraph`]), and the forms the graph is
//! read in: [`prompt_form`], [`spark_dsg`], `topdown` (through
//! [`SceneGraphBuilder::render_topdown`]). [`accuracy`] scores a graph against ground truth;
//! `synthetic` (feature `testsuite`) renders analytic scenes for tests and benchmarks.
//!
//! [`SceneGraphBuilder`] is the entry point: the mapping service feeds it frames (cheap, every
//! frame), free-space grids, frontiers and the agent pose (the floor types of
//! [`grapheqa_core`]), and asks it for snapshots; the
//! expensive layout stages (places, rooms) run when it hands over a new grid (every
//! `layout_period_frames` frames).

pub mod accuracy;
mod config;
pub mod enrichment;
mod error;
mod frame;
mod grid;
mod objects;
mod places;
pub mod prompt_form;
mod rooms;
mod snapshot;
pub mod spark_dsg;
#[cfg(any(test, feature = "testsuite"))]
pub mod synthetic;
mod topdown;

pub use config::{DEPTH_RANGE_M, SceneGraphConfig};
pub use error::SceneGraphError;
pub use frame::FrameView;
pub use snapshot::{SceneGraphBuilder, UpdateCounts};
pub use topdown::MAX_PIXELS as TOPDOWN_MAX_PIXELS;

/// DESIGN.md's node ids: short, stable, one prefix per kind.
pub mod ids {
    /// `object_7`
    pub fn object(id: u32) -> String {
        format!("object_{id}")
    }
    /// `region_12`
    pub fn region(id: u32) -> String {
        format!("region_{id}")
    }
    /// `room_3`
    pub fn room(id: u32) -> String {
        format!("room_{id}")
    }
    /// `frontier_2`
    pub fn frontier(id: u32) -> String {
        format!("frontier_{id}")
    }
    /// The one building.
    pub const BUILDING: &str = "building_0";
    /// The one agent.
    pub const AGENT: &str = "agent";

    /// The number of an id made by one of the functions above (`"room_3"` -> 3 with `"room_"`).
    pub fn number(id: &str, prefix: &str) -> Option<u32> {
        id.strip_prefix(prefix)?.parse().ok()
    }
}
