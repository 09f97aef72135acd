//! The one error type of the mapping library, and its one mapping to the service error model
//! (and so to gRPC codes).

use grapheqa_core::{GridError, SessionError};
use grapheqa_proto::{ErrorCode, ServiceError};
use grapheqa_scene_graph::SceneGraphError;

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
    /// The session would grow past its memory bound (with a frame, or for a render).
    #[error(
        "session {session_id:?} would need {needed_mib:.1} MiB with {what}, over the bound of {bound_mib} MiB (sessions.max_memory_mib); nothing changed"
    )]
    MemoryBound {
        session_id: String,
        what: &'static str,
        needed_mib: f64,
        bound_mib: usize,
    },
    /// The scene graph refused an input (an unknown room id, a malformed grid).
    #[error(transparent)]
    SceneGraph(#[from] SceneGraphError),
}

impl From<MapError> for ServiceError {
    fn from(error: MapError) -> Self {
        let message = error.to_string();
        match error {
            MapError::InvalidFrame(error) => ServiceError::invalid_field(error.field(), message),
            MapError::SceneGraph(
                SceneGraphError::Invalid { field, .. }
                | SceneGraphError::Grid(GridError { field, .. }),
            ) => ServiceError::invalid_field(field, message),
            MapError::InvalidRequest { field, .. } => ServiceError::invalid_field(field, message),
            MapError::UnknownSessionForFrame { .. } => {
                ServiceError::invalid_field("session_id", message)
            }
            MapError::Session(error) => error.into(),
            MapError::NodeNotFound(node_id) => ServiceError::node_not_found(node_id, message),
            MapError::MemoryBound { .. } => {
                ServiceError::new(ErrorCode::ResourceExhausted, message)
            }
            MapError::SceneGraph(SceneGraphError::UnknownRoom { room_id }) => {
                ServiceError::node_not_found(room_id, message)
            }
        }
    }
}
