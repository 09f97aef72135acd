//! The small core below the services: what mapping, memory, the scene graph, the planner and
//! the simulator all read, written once. No gRPC, no I/O; each module is one shared idea.
//!
//! * [`Frame`]: the one decoder of the wire `SensorFrame`, with one label rule.
//! * [`Intrinsics`], [`world_from_mounted_camera`]: the camera and the optical convention.
//! * [`FreeSpaceGrid`], [`Frontier`], [`BasePose`]: the floor types mapping hands the scene graph.
//! * [`StableIds`]: ids that survive re-derivation (frontiers, regions, rooms).
//! * [`SessionStore`]: per-episode state, bounded and expiring, one error per condition.
//! * [`stable_hash`]: seeds and fingerprints that are the same on every machine.
//! * [`WorldExtent`]: the box every accepted coordinate lies in.
//! * [`record`]: the project's frame-record format ([`encode_frame`], [`decode_frame`]), what
//!   episode records and `grapheqa sim render` write and every replay reads.
//! * [`python_list`]: the Python list literals HM-EQA's and OpenEQA's files use.
//!
//! The `testsuite` feature adds `testsuite`: frames whose content a test controls.

mod camera;
mod frame;
mod grid;
mod hash;
mod ids;
mod onnx;
pub mod python_list;
pub mod record;
mod session;
#[cfg(feature = "testsuite")]
pub mod testsuite;
pub mod vocabulary;
mod world;

pub use camera::{Intrinsics, base_pose_below, world_from_mounted_camera};
pub use frame::{
    Frame, FrameError, MAX_IMAGE_PIXELS, MAX_IMAGE_SIDE_PX, MAX_LABEL_BYTES, Segmentation,
    normalize_label,
};
pub use grid::{BasePose, CellState, FreeSpaceGrid, Frontier, FrontierId, GridError};
pub use hash::stable_hash;
pub use ids::{Assignment, StableIds};
pub use onnx::ExecutionProviderKind;
pub use record::{FramePlace, RecordError, RecordedFrame, decode_frame, encode_frame};
pub use session::{
    MAX_SESSION_ID_BYTES, SessionError, SessionLimits, SessionSettings, SessionStore, lock,
};
pub use world::WorldExtent;
