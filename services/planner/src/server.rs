//! The gRPC edge of the planner service: calls [`Planner`] through its service trait
//! ([`grapheqa_proto::service::Planner`]; `JudgeAnswer`, which the orchestrator does not call,
//! directly), records the metrics and turns the [`ServiceError`] into a `Status`.

use std::sync::Arc;

use grapheqa_proto::v1::{
    JudgeAnswerRequest, JudgeAnswerResponse, LabelRoomsRequest, LabelRoomsResponse, PlanRequest,
    PlanResponse,
    planner_service_server::{PlannerService, PlannerServiceServer},
};
use grapheqa_proto::{ServiceError, service};
use tonic::{Request, Response, Status};

use crate::{Planner, PlannerConfig, SetupError};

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

#[tonic::async_trait]
impl PlannerService for PlannerGrpc {
    async fn plan(&self, request: Request<PlanRequest>) -> Result<Response<PlanResponse>, Status> {
        let result = service::Planner::plan(&*self.planner, request.into_inner()).await;
        metrics::record(
            "plan",
            result.as_ref().ok().and_then(|r| r.usage.as_ref()),
            result.is_ok(),
        );
        Ok(Response::new(result?))
    }

    async fn label_rooms(
        &self,
        request: Request<LabelRoomsRequest>,
    ) -> Result<Response<LabelRoomsResponse>, Status> {
        let result = service::Planner::label_rooms(&*self.planner, request.into_inner()).await;
        let usage = result.as_ref().ok().and_then(|r| r.usage.as_ref());
        metrics::record("label_rooms", usage, result.is_ok());
        Ok(Response::new(result?))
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
