//! The memory service's one error type, and its one mapping to the service error model (and
//! so to gRPC codes).

use grapheqa_proto::{ErrorCode, ServiceError};

/// Why a memory request failed. Every variant says what was wrong; none touches another
/// session's state.
#[derive(Debug, thiserror::Error)]
pub enum MemoryError {
    /// A request field is malformed (maps to `InvalidArgument`).
    #[error("{field}: {message}")]
    InvalidField { field: String, message: String },
    /// No such session, no room for another, or no session id (the shared store's errors,
    /// one code each across services).
    #[error(transparent)]
    Session(#[from] grapheqa_core::SessionError),
    /// The request is well-formed but the service cannot serve it in its current state
    /// (maps to `FailedPrecondition`): a session without frames.
    #[error("{0}")]
    NotReady(String),
    /// The configured model cannot be loaded or is not a SigLIP pair (maps to
    /// `FailedPrecondition`).
    #[error("SigLIP model: {0}")]
    Model(String),
    /// Encoding a returned image failed (maps to `Internal`).
    #[error("encoding an image: {0}")]
    Encode(String),
}

impl MemoryError {
    /// A malformed field, named as on the wire (`frame.rgb.data`).
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::InvalidField {
            field: field.into(),
            message: message.into(),
        }
    }
}

/// A frame the shared decoder refused: a malformed field like any other.
impl From<grapheqa_core::FrameError> for MemoryError {
    fn from(error: grapheqa_core::FrameError) -> Self {
        Self::InvalidField {
            field: error.field().to_owned(),
            message: match error {
                grapheqa_core::FrameError::Invalid { reason, .. } => reason,
                grapheqa_core::FrameError::Missing { .. } => "is missing".into(),
                grapheqa_core::FrameError::Geometry(geometry) => geometry.to_string(),
            },
        }
    }
}

impl From<MemoryError> for ServiceError {
    fn from(error: MemoryError) -> Self {
        let message = error.to_string();
        match error {
            MemoryError::InvalidField { field, .. } => ServiceError::invalid_field(field, message),
            MemoryError::Session(error) => error.into(),
            MemoryError::NotReady(_) | MemoryError::Model(_) => {
                ServiceError::new(ErrorCode::FailedPrecondition, message)
            }
            MemoryError::Encode(_) => ServiceError::internal(message),
        }
    }
}
