//! The one error type of the mapping library; `server` maps it to gRPC codes once.

use grapheqa_core::SessionError;

use crate::frame::FrameError;

/// Why a mapping request was refused. Every variant leaves the session's map unchanged.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MapError {
    /// The frame failed validation (the message names the field).
    #[error(transparent)]
    InvalidFrame(#[from] FrameError),
    /// A request field is unusable.
    #[error("{field}: {reason}")]
    InvalidRequest { field: String, reason: String },
    /// A frame for a session that does not exist and is not the start of one.
    #[error(
        "session_id: no map session {session_id:?} (deleted or expired?) and frame.index {frame_index} is not 0, which would start one"
    )]
    UnknownSessionForFrame {
        session_id: String,
        frame_index: u64,
    },
    /// No such session, no room for another, or no session id.
    #[error(transparent)]
    Session(#[from] SessionError),
    /// A path target id that names nothing in the map.
    #[error("target.node_id: no node {0:?} in this map")]
    NodeNotFound(String),
    /// The session would grow past its memory bound.
    #[error(
        "session {session_id:?} would need {needed_mib:.1} MiB of TSDF, over the bound of {bound_mib} MiB (sessions.max_memory_mib)"
    )]
    MemoryBound {
        session_id: String,
        needed_mib: f64,
        bound_mib: usize,
    },
    /// The scene graph refused an input (an unknown room id, a malformed grid).
    #[error(transparent)]
    SceneGraph(#[from] grapheqa_scene_graph::SceneGraphError),
}
