//! The planner's typed errors. `server` maps each to one gRPC code.

/// Why a model call failed after the HTTP layer's retries.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BackendError {
    #[error("model API timed out after {attempts} request(s)")]
    Timeout { attempts: u32 },
    #[error("model API rate limit (HTTP 429) persisted after {attempts} request(s)")]
    RateLimited { attempts: u32 },
    #[error("model API unavailable after {attempts} request(s): {message}")]
    Unavailable { attempts: u32, message: String },
    /// A 4xx other than 429: bad key, unknown model, schema the server rejects. Not retried.
    #[error("model API rejected the request with HTTP {status}: {message}")]
    Rejected { status: u16, message: String },
    #[error("model API reply is not the expected envelope: {0}")]
    Decode(String),
}

/// Why one model reply could not be used; fed back to the model on the next attempt.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReplyError {
    #[error("the reply was cut off at the output token limit")]
    Truncated,
    #[error("the model refused: {0}")]
    Refused(String),
    #[error("the reply does not follow the schema: {0}")]
    Invalid(String),
}

/// Why `Plan` or `LabelRooms` failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The request itself is malformed; `field` names the proto field.
    #[error("{field}: {message}")]
    InvalidArgument { field: String, message: String },
    #[error(transparent)]
    Backend(#[from] BackendError),
    /// Every attempt's reply was unusable; the last reason is kept. No action is invented.
    #[error("no valid reply in {attempts} attempt(s); last: {last}")]
    NoValidReply { attempts: u32, last: ReplyError },
}

impl PlanError {
    pub(crate) fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::InvalidArgument {
            field: field.into(),
            message: message.into(),
        }
    }
}

/// Why the planner could not be built from its configuration.
#[derive(Debug, thiserror::Error)]
pub enum SetupError {
    #[error("prompt file {path}: {source}")]
    Prompt {
        path: String,
        source: std::io::Error,
    },
    #[error("environment variable {0} (the configured API key variable) is not set")]
    MissingApiKey(String),
    #[error("HTTP client: {0}")]
    Http(String),
}
