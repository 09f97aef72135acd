//! The crate's one error type; every message names the input field at fault.

use grapheqa_core::GridError;

/// Why an input was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneGraphError {
    #[error("{field}: {reason}")]
    Invalid { field: &'static str, reason: String },
    #[error(transparent)]
    Grid(#[from] GridError),
    #[error("room_labels: unknown room id {room_id:?}")]
    UnknownRoom { room_id: String },
}

impl SceneGraphError {
    pub(crate) fn invalid(field: &'static str, reason: impl Into<String>) -> Self {
        Self::Invalid {
            field,
            reason: reason.into(),
        }
    }
}
