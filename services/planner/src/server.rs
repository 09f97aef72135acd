//! The gRPC edge of the planner service: decode, call [`Planner`], map errors once.

use std::sync::Arc;

use grapheqa_proto::v1::{
    JudgeAnswerRequest, JudgeAnswerResponse, LabelRoomsRequest, LabelRoomsResponse, PlanRequest,
    PlanResponse,
    planner_service_server::{PlannerService, PlannerServiceServer},
};
use grapheqa_proto::{ErrorCode, ServiceError};
use tonic::{Request, Response, Status};

use crate::{BackendError, PlanError, Planner, PlannerConfig, SetupError};

/// Implements `grapheqa.v1.PlannerService`.
#[derive(Debug, Clone)]
pub struct PlannerGrpc {
    planner: Arc<Planner>,
}

impl PlannerGrpc {
    /// The service for `config`, ready to add to a [`grapheqa_runtime::ServiceSet`]. Fails when
    /// a prompt file or the configured API key variable is missing.
    pub fn server(config: &PlannerConfig) -> Result<PlannerServiceServer<Self>, SetupError> {
        Ok(PlannerServiceServer::new(Self {
            planner: Arc::new(Planner::new(config)?),
        }))
    }
}

/// The one mapping from planner errors to the service error model (and so to gRPC codes).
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
            PlanError::Backend(BackendError::Rejected { .. }) => ErrorCode::FailedPrecondition,
            PlanError::Backend(BackendError::Unavailable { .. } | BackendError::Decode(_))
            | PlanError::NoValidReply { .. } => ErrorCode::Unavailable,
        };
        ServiceError::new(code, message)
    }
}

#[tonic::async_trait]
impl PlannerService for PlannerGrpc {
    async fn plan(&self, request: Request<PlanRequest>) -> Result<Response<PlanResponse>, Status> {
        let result = self.planner.plan(request.get_ref()).await;
        metrics::record(
            "plan",
            result.as_ref().ok().and_then(|r| r.usage.as_ref()),
            result.is_ok(),
        );
        Ok(Response::new(result.map_err(ServiceError::from)?))
    }

    async fn label_rooms(
        &self,
        request: Request<LabelRoomsRequest>,
    ) -> Result<Response<LabelRoomsResponse>, Status> {
        let result = self.planner.label_rooms(request.get_ref()).await;
        let usage = result.as_ref().ok().and_then(|r| r.usage.as_ref());
        metrics::record("label_rooms", usage, result.is_ok());
        Ok(Response::new(result.map_err(ServiceError::from)?))
    }

    async fn judge_answer(
        &self,
        request: Request<JudgeAnswerRequest>,
    ) -> Result<Response<JudgeAnswerResponse>, Status> {
        let result = self.planner.judge_answer(request.get_ref()).await;
        let usage = result.as_ref().ok().and_then(|r| r.usage.as_ref());
        metrics::record("judge_answer", usage, result.is_ok());
        Ok(Response::new(result.map_err(ServiceError::from)?))
    }
}

/// The planner's OpenTelemetry metrics: calls by RPC and outcome, model tokens, retries.
mod metrics {
    use std::sync::LazyLock;

    use grapheqa_proto::v1::Usage;
    use opentelemetry::{KeyValue, metrics::Counter};

    struct Instruments {
        calls: Counter<u64>,
        tokens: Counter<u64>,
        retries: Counter<u64>,
    }

    static INSTRUMENTS: LazyLock<Instruments> = LazyLock::new(|| {
        let meter = grapheqa_runtime::meter();
        Instruments {
            calls: meter
                .u64_counter("grapheqa.planner.calls")
                .with_description("Plan, LabelRooms and JudgeAnswer calls, by rpc and outcome")
                .build(),
            tokens: meter
                .u64_counter("grapheqa.planner.tokens")
                .with_description("Model tokens, by rpc and kind (prompt, completion)")
                .build(),
            retries: meter
                .u64_counter("grapheqa.planner.retries")
                .with_description("Model calls beyond the first, by rpc")
                .build(),
        }
    });

    pub(super) fn record(rpc: &'static str, usage: Option<&Usage>, ok: bool) {
        let instruments = &*INSTRUMENTS;
        let outcome = if ok { "ok" } else { "error" };
        instruments.calls.add(
            1,
            &[KeyValue::new("rpc", rpc), KeyValue::new("outcome", outcome)],
        );
        if let Some(usage) = usage {
            for (kind, tokens) in [
                ("prompt", usage.prompt_tokens),
                ("completion", usage.completion_tokens),
            ] {
                instruments.tokens.add(
                    u64::from(tokens),
                    &[KeyValue::new("rpc", rpc), KeyValue::new("kind", kind)],
                );
            }
            instruments.retries.add(
                u64::from(usage.attempts.saturating_sub(1)),
                &[KeyValue::new("rpc", rpc)],
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use tonic::Code;

    use super::*;
    use crate::ReplyError;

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
