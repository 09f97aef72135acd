//! The one error model of every `grapheqa.v1` service: a [`ServiceError`] has a code (one per
//! condition, the same in every service), a message for people, and an optional typed
//! [`ErrorDetail`] for programs. It crosses the wire as a gRPC status whose details
//! (`grpc-status-details-bin`) hold a `google.rpc.ErrorInfo` in the [`ERROR_DOMAIN`] domain, so
//! a caller in any language reads the refused pose or the missing session as a value, never by
//! parsing the message.
//!
//! The conversions below, to and from [`tonic::Status`] and to and from the
//! [`v1::ErrorStatus`] message a failed episode reports its stage's error in, are the only
//! place codes and details are translated.

use std::collections::HashMap;

use tonic::{Code, Status};
use tonic_types::{ErrorDetails, StatusExt as _};

use crate::v1;

/// The `ErrorInfo.domain` of every detail this project sends.
pub const ERROR_DOMAIN: &str = "grapheqa.v1";

/// What went wrong, one code per condition across services (the gRPC codes, by name).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ErrorCode {
    /// A request field is unusable; the message (and an [`ErrorDetail::Field`]) name it.
    InvalidArgument,
    /// A session, node or episode does not exist.
    NotFound,
    AlreadyExists,
    /// The server is at a configured bound: sessions, memory, running episodes, rate limits.
    ResourceExhausted,
    /// The request is well formed but the server's state cannot serve it (no frames yet, a
    /// model that is not loaded).
    FailedPrecondition,
    /// The service, or one it depends on, cannot be reached; retrying may help.
    Unavailable,
    DeadlineExceeded,
    Cancelled,
    Unauthenticated,
    PermissionDenied,
    Unimplemented,
    /// A bug or an I/O failure on the server.
    Internal,
    /// A code this model has no condition for (`UNKNOWN`, `ABORTED`, `OUT_OF_RANGE`,
    /// `DATA_LOSS`), kept with its message.
    Unknown,
}

impl ErrorCode {
    /// The gRPC code on the wire.
    pub fn grpc(self) -> Code {
        match self {
            Self::InvalidArgument => Code::InvalidArgument,
            Self::NotFound => Code::NotFound,
            Self::AlreadyExists => Code::AlreadyExists,
            Self::ResourceExhausted => Code::ResourceExhausted,
            Self::FailedPrecondition => Code::FailedPrecondition,
            Self::Unavailable => Code::Unavailable,
            Self::DeadlineExceeded => Code::DeadlineExceeded,
            Self::Cancelled => Code::Cancelled,
            Self::Unauthenticated => Code::Unauthenticated,
            Self::PermissionDenied => Code::PermissionDenied,
            Self::Unimplemented => Code::Unimplemented,
            Self::Internal => Code::Internal,
            Self::Unknown => Code::Unknown,
        }
    }

    fn from_grpc(code: Code) -> Self {
        match code {
            Code::InvalidArgument => Self::InvalidArgument,
            Code::NotFound => Self::NotFound,
            Code::AlreadyExists => Self::AlreadyExists,
            Code::ResourceExhausted => Self::ResourceExhausted,
            Code::FailedPrecondition => Self::FailedPrecondition,
            Code::Unavailable => Self::Unavailable,
            Code::DeadlineExceeded => Self::DeadlineExceeded,
            Code::Cancelled => Self::Cancelled,
            Code::Unauthenticated => Self::Unauthenticated,
            Code::PermissionDenied => Self::PermissionDenied,
            Code::Unimplemented => Self::Unimplemented,
            Code::Internal => Self::Internal,
            Code::Ok | Code::Unknown | Code::Aborted | Code::OutOfRange | Code::DataLoss => {
                Self::Unknown
            }
        }
    }
}

/// Structured detail a caller acts on. On the wire: `ErrorInfo.reason` names the variant and
/// `ErrorInfo.metadata` holds its fields under the same names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ErrorDetail {
    /// `INVALID_FIELD`: the request field (`frame.depth.data`, `poses[3]`) that is unusable.
    Field { field: String },
    /// `SESSION_NOT_FOUND`: no session has this id (never opened, deleted or expired).
    SessionNotFound { session_id: String },
    /// `NODE_NOT_FOUND`: a node id names nothing in this session's map.
    NodeNotFound { node_id: String },
    /// `TOO_MANY_SESSIONS`: the server holds its configured maximum of sessions.
    TooManySessions { max_sessions: u64 },
    /// `POSE_REFUSED`: the environment refuses `poses[index]` (and so the poses after it), so
    /// the caller can walk the poses before it.
    PoseRefused { index: u64 },
}

impl ErrorDetail {
    fn to_error_info(&self) -> (&'static str, HashMap<String, String>) {
        let one = |key: &str, value: String| HashMap::from([(key.to_owned(), value)]);
        match self {
            Self::Field { field } => ("INVALID_FIELD", one("field", field.clone())),
            Self::SessionNotFound { session_id } => {
                ("SESSION_NOT_FOUND", one("session_id", session_id.clone()))
            }
            Self::NodeNotFound { node_id } => ("NODE_NOT_FOUND", one("node_id", node_id.clone())),
            Self::TooManySessions { max_sessions } => (
                "TOO_MANY_SESSIONS",
                one("max_sessions", max_sessions.to_string()),
            ),
            Self::PoseRefused { index } => ("POSE_REFUSED", one("index", index.to_string())),
        }
    }

    /// The detail an `ErrorInfo` of our domain holds; `None` for other domains, unknown
    /// reasons or missing metadata.
    fn from_error_info(reason: &str, metadata: &HashMap<String, String>) -> Option<Self> {
        let text = |key: &str| metadata.get(key).cloned();
        let number = |key: &str| metadata.get(key)?.parse::<u64>().ok();
        Some(match reason {
            "INVALID_FIELD" => Self::Field {
                field: text("field")?,
            },
            "SESSION_NOT_FOUND" => Self::SessionNotFound {
                session_id: text("session_id")?,
            },
            "NODE_NOT_FOUND" => Self::NodeNotFound {
                node_id: text("node_id")?,
            },
            "TOO_MANY_SESSIONS" => Self::TooManySessions {
                max_sessions: number("max_sessions")?,
            },
            "POSE_REFUSED" => Self::PoseRefused {
                index: number("index")?,
            },
            _ => return None,
        })
    }
}

/// An error of any `grapheqa.v1` service, in-process or received over gRPC.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct ServiceError {
    code: ErrorCode,
    message: String,
    detail: Option<ErrorDetail>,
}

impl ServiceError {
    pub fn new(code: ErrorCode, message: impl Into<String>) -> Self {
        Self {
            code,
            message: message.into(),
            detail: None,
        }
    }

    /// The same error with `detail` attached.
    #[must_use]
    pub fn with_detail(mut self, detail: ErrorDetail) -> Self {
        self.detail = Some(detail);
        self
    }

    /// The same error (code and detail) with another message, e.g. one that says where in a
    /// stream it happened.
    #[must_use]
    pub fn with_message(mut self, message: impl Into<String>) -> Self {
        self.message = message.into();
        self
    }

    /// `INVALID_ARGUMENT` naming `field`.
    pub fn invalid_field(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::new(ErrorCode::InvalidArgument, message).with_detail(ErrorDetail::Field {
            field: field.into(),
        })
    }

    /// `NOT_FOUND` for a session id.
    pub fn session_not_found(session_id: impl Into<String>, message: impl Into<String>) -> Self {
        Self::new(ErrorCode::NotFound, message).with_detail(ErrorDetail::SessionNotFound {
            session_id: session_id.into(),
        })
    }

    /// `NOT_FOUND` for a node id.
    pub fn node_not_found(node_id: impl Into<String>, message: impl Into<String>) -> Self {
        Self::new(ErrorCode::NotFound, message).with_detail(ErrorDetail::NodeNotFound {
            node_id: node_id.into(),
        })
    }

    /// `RESOURCE_EXHAUSTED`: the server already holds `max_sessions` sessions.
    pub fn too_many_sessions(max_sessions: usize, message: impl Into<String>) -> Self {
        Self::new(ErrorCode::ResourceExhausted, message).with_detail(ErrorDetail::TooManySessions {
            max_sessions: max_sessions as u64,
        })
    }

    /// `INVALID_ARGUMENT`: the environment refuses `poses[index]`.
    pub fn pose_refused(index: usize, message: impl Into<String>) -> Self {
        Self::new(ErrorCode::InvalidArgument, message).with_detail(ErrorDetail::PoseRefused {
            index: index as u64,
        })
    }

    /// `INTERNAL`: a failure on the server's side, not the caller's.
    pub fn internal(message: impl Into<String>) -> Self {
        Self::new(ErrorCode::Internal, message)
    }

    pub fn code(&self) -> ErrorCode {
        self.code
    }

    pub fn message(&self) -> &str {
        &self.message
    }

    pub fn detail(&self) -> Option<&ErrorDetail> {
        self.detail.as_ref()
    }

    /// The index of the pose an environment refused, if that is what this error says.
    pub fn refused_pose(&self) -> Option<usize> {
        match self.detail {
            Some(ErrorDetail::PoseRefused { index }) => usize::try_from(index).ok(),
            _ => None,
        }
    }
}

/// Characters of a caller's value an error message quotes; a longer value is cut (its length
/// is given instead), so a megabyte id cannot flood logs or break gRPC's metadata limit.
const QUOTED_CHARS: usize = 64;

/// `value` as an error message should echo it: Debug-escaped (control characters shown, not
/// written) and cut after [`QUOTED_CHARS`] characters.
pub fn quoted(value: &str) -> String {
    match value.char_indices().nth(QUOTED_CHARS) {
        None => format!("{value:?}"),
        Some((end, _)) => format!("{:?}... ({} bytes)", &value[..end], value.len()),
    }
}

impl From<ServiceError> for Status {
    fn from(error: ServiceError) -> Self {
        let code = error.code.grpc();
        match &error.detail {
            Some(detail) => {
                let (reason, metadata) = detail.to_error_info();
                Status::with_error_details(
                    code,
                    error.message,
                    ErrorDetails::with_error_info(reason, ERROR_DOMAIN, metadata),
                )
            }
            None => Status::new(code, error.message),
        }
    }
}

impl From<Status> for ServiceError {
    fn from(status: Status) -> Self {
        let detail = status
            .get_error_details()
            .error_info()
            .filter(|info| info.domain == ERROR_DOMAIN)
            .and_then(|info| ErrorDetail::from_error_info(&info.reason, &info.metadata));
        Self {
            code: ErrorCode::from_grpc(status.code()),
            message: status.message().to_owned(),
            detail,
        }
    }
}

/// The error as a message (`EpisodeFailed.error`): the same code, message and `ErrorInfo`
/// fields as [`Status`] carries, so the orchestrator hands an upstream error on unchanged.
impl From<&ServiceError> for v1::ErrorStatus {
    fn from(error: &ServiceError) -> Self {
        let (reason, domain, metadata) = match &error.detail {
            Some(detail) => {
                let (reason, metadata) = detail.to_error_info();
                (reason.to_owned(), ERROR_DOMAIN.to_owned(), metadata)
            }
            None => Default::default(),
        };
        Self {
            code: error.code.grpc() as i32,
            message: error.message.clone(),
            reason,
            domain,
            metadata,
        }
    }
}

/// Read as [`From<Status>`] reads a status: another domain, an unknown reason or missing
/// metadata is no detail, and an unset code (a server older than the field) is `Unknown`.
impl From<v1::ErrorStatus> for ServiceError {
    fn from(status: v1::ErrorStatus) -> Self {
        let detail = (status.domain == ERROR_DOMAIN)
            .then(|| ErrorDetail::from_error_info(&status.reason, &status.metadata))
            .flatten();
        Self {
            code: ErrorCode::from_grpc(Code::from_i32(status.code)),
            message: status.message,
            detail,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trip(error: &ServiceError) -> ServiceError {
        ServiceError::from(Status::from(error.clone()))
    }

    #[test]
    fn every_detail_survives_the_wire_as_a_typed_value() {
        let errors = [
            ServiceError::invalid_field("frame.depth.data", "frame.depth.data: too short"),
            ServiceError::session_not_found("ep-1", "no map session \"ep-1\""),
            ServiceError::node_not_found("object_9", "no node"),
            ServiceError::too_many_sessions(64, "already 64 sessions"),
            ServiceError::pose_refused(35, "poses[35]: pose (6.96, 7.32) collides with a wall"),
            ServiceError::new(ErrorCode::Unavailable, "model API down"),
        ];
        for error in &errors {
            assert_eq!(&round_trip(error), error);
        }
        assert_eq!(round_trip(&errors[4]).refused_pose(), Some(35));
        assert_eq!(round_trip(&errors[0]).refused_pose(), None);
    }

    #[test]
    fn every_error_survives_the_error_status_message() {
        let errors = [
            ServiceError::invalid_field("overrides.top_k", "overrides.top_k must be at most 16"),
            ServiceError::session_not_found("ep-1", "no map session \"ep-1\""),
            ServiceError::node_not_found("object_9", "no node"),
            ServiceError::too_many_sessions(64, "already 64 sessions"),
            ServiceError::pose_refused(0, "poses[0]: collides with a wall"),
            ServiceError::new(ErrorCode::DeadlineExceeded, "deadline exceeded"),
        ];
        for error in &errors {
            assert_eq!(&ServiceError::from(v1::ErrorStatus::from(error)), error);
        }
        // The fields are the wire's: the gRPC code's number and the ErrorInfo's.
        let refused = v1::ErrorStatus::from(&errors[4]);
        assert_eq!(refused.code, Code::InvalidArgument as i32);
        assert_eq!(
            (refused.reason.as_str(), refused.domain.as_str()),
            ("POSE_REFUSED", ERROR_DOMAIN)
        );
        assert_eq!(
            refused.metadata,
            HashMap::from([("index".to_owned(), "0".to_owned())])
        );
        let plain = v1::ErrorStatus::from(&errors[5]);
        assert_eq!(plain.code, Code::DeadlineExceeded as i32);
        assert!(plain.reason.is_empty() && plain.domain.is_empty() && plain.metadata.is_empty());
        // A message from a server older than the field, or another domain's detail.
        assert_eq!(
            ServiceError::from(v1::ErrorStatus::default()).code(),
            ErrorCode::Unknown
        );
        let foreign = v1::ErrorStatus {
            domain: "example.com".into(),
            ..refused
        };
        assert_eq!(ServiceError::from(foreign).detail(), None);
    }

    #[test]
    fn codes_and_messages_are_the_grpc_ones() {
        let status = Status::from(ServiceError::too_many_sessions(2, "already 2 sessions"));
        assert_eq!(status.code(), Code::ResourceExhausted);
        assert_eq!(status.message(), "already 2 sessions");
        // A code without a condition of its own keeps its message.
        let error = ServiceError::from(Status::aborted("transaction aborted"));
        assert_eq!(error.code(), ErrorCode::Unknown);
        assert_eq!(error.to_string(), "transaction aborted");
    }

    #[test]
    fn a_status_from_elsewhere_has_no_detail_and_its_text_is_not_read() {
        // A message that looks like a refusal is only text: no detail is made from it.
        let plain = ServiceError::from(Status::invalid_argument("poses[3]: blocked"));
        assert_eq!(plain.detail(), None);
        assert_eq!(plain.refused_pose(), None);
        // Another domain's ErrorInfo with the same reason is not ours.
        let foreign = Status::with_error_details(
            Code::InvalidArgument,
            "refused",
            ErrorDetails::with_error_info(
                "POSE_REFUSED",
                "example.com",
                HashMap::from([("index".to_owned(), "3".to_owned())]),
            ),
        );
        assert_eq!(ServiceError::from(foreign).detail(), None);
    }

    #[test]
    fn quoted_values_are_escaped_and_cut() {
        assert_eq!(quoted("room_1"), "\"room_1\"");
        assert_eq!(quoted("a\nb"), "\"a\\nb\"");
        let long = "é".repeat(1000);
        let echoed = quoted(&long);
        assert!(echoed.ends_with("... (2000 bytes)"), "{echoed}");
        assert_eq!(echoed.chars().filter(|&c| c == 'é').count(), 64);
    }
}
