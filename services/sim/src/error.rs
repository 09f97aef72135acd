//! The simulator's error type.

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
