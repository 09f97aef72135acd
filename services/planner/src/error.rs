//! The planner's typed errors, and the one mapping from them to the service error model (and
//! so to gRPC codes).

use grapheqa_proto::{ErrorCode, ServiceError};

use crate::config::ResponseFormat;

/// Words of a rejection that point at the constrained-decoding fields we send.
const FORMAT_FIELDS: [&str; 5] = [
    "response_format",
    "json_schema",
    "guided_json",
    "structured_outputs",
    "'format'",
];

/// Why a model call failed after the HTTP layer's retries.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BackendError {
    #[error("model API timed out after {attempts} request(s)")]
    Timeout { attempts: u32 },
    #[error("model API rate limit (HTTP 429) persisted after {attempts} request(s)")]
    RateLimited { attempts: u32 },
    #[error("model API unavailable after {attempts} request(s): {message}")]
    Unavailable { attempts: u32, message: String },
    /// A 4xx other than 429, or a 5xx whose body is a request-validation error: bad key,
    /// unknown model, a body the server cannot take. Not retried.
    #[error("model API rejected the request with HTTP {status}: {message}")]
    Rejected { status: u16, message: String },
    /// The server refused the constrained-decoding field itself: a configuration to change, so
    /// the message names the setting.
    #[error(
        "the model server rejects planner.openai.response_format = \"{format}\" (HTTP {status}: \
         {message}); set planner.openai.response_format to the form this server takes: \
         json_schema, json_schema_nonstrict (one rejecting `strict: true`), json_object_schema \
         (llama-cpp-python), guided_json or structured_outputs (vLLM), ollama_format (Ollama's \
         /api), or json_object as the last resort"
    )]
    FormatRejected {
        format: &'static str,
        status: u16,
        message: String,
    },
    #[error("model API reply is not the expected envelope: {0}")]
    Decode(String),
}

impl BackendError {
    /// A rejection that names the constrained-decoding field becomes [`Self::FormatRejected`].
    pub(crate) fn naming_format(self, format: ResponseFormat) -> Self {
        match self {
            Self::Rejected { status, message }
                if FORMAT_FIELDS.iter().any(|field| message.contains(field)) =>
            {
                Self::FormatRejected {
                    format: format.name(),
                    status,
                    message,
                }
            }
            other => other,
        }
    }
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
    #[error("judge prompt {path}: {message}")]
    JudgePrompt { path: String, message: String },
    #[error("environment variable {0} (the configured API key variable) is not set")]
    MissingApiKey(String),
    #[error("HTTP client: {0}")]
    Http(String),
}

impl From<PlanError> for ServiceError {
    fn from(error: PlanError) -> Self {
        let message = error.to_string();
        let code = match error {
            PlanError::InvalidArgument { field, .. } => {
                return ServiceError::invalid_field(field, message);
            }
            PlanError::Backend(BackendError::Timeout { .. }) => ErrorCode::DeadlineExceeded,
            PlanError::Backend(BackendError::RateLimited { .. }) => ErrorCode::ResourceExhausted,
            // A key, model or schema the API refuses: fix the configuration.
            PlanError::Backend(
                BackendError::Rejected { .. } | BackendError::FormatRejected { .. },
            ) => ErrorCode::FailedPrecondition,
            PlanError::Backend(BackendError::Unavailable { .. } | BackendError::Decode(_))
            | PlanError::NoValidReply { .. } => ErrorCode::Unavailable,
        };
        ServiceError::new(code, message)
    }
}

#[cfg(test)]
mod tests {
    use tonic::{Code, Status};

    use super::*;

    #[test]
    fn each_error_has_one_code() {
        let cases = [
            (
                PlanError::invalid("question", "empty"),
                Code::InvalidArgument,
            ),
            (
                BackendError::Timeout { attempts: 3 }.into(),
                Code::DeadlineExceeded,
            ),
            (
                BackendError::RateLimited { attempts: 3 }.into(),
                Code::ResourceExhausted,
            ),
            (
                BackendError::Rejected {
                    status: 401,
                    message: "bad key".into(),
                }
                .into(),
                Code::FailedPrecondition,
            ),
            (
                BackendError::Unavailable {
                    attempts: 5,
                    message: "HTTP 503".into(),
                }
                .into(),
                Code::Unavailable,
            ),
            (
                PlanError::NoValidReply {
                    attempts: 3,
                    last: ReplyError::Truncated,
                },
                Code::Unavailable,
            ),
        ];
        for (error, code) in cases {
            let status = Status::from(ServiceError::from(error.clone()));
            assert_eq!(status.code(), code, "{error}");
            assert_eq!(status.message(), error.to_string());
        }
    }
}
