//! The gRPC edge of the sim service.

use grapheqa_proto::v1::{
    CloseEnvironmentSessionRequest, CloseEnvironmentSessionResponse, ExecuteRequest,
    ExecuteResponse, ResetRequest, ResetResponse,
    environment_service_server::{EnvironmentService, EnvironmentServiceServer},
};
use tonic::codegen::BoxStream;
use tonic::{Request, Response, Status};

use crate::SimConfig;

/// Implements `grapheqa.v1.EnvironmentService`.
#[derive(Debug, Clone, Default)]
pub struct SimGrpc;

impl SimGrpc {
    /// The service for `config`, ready to add to a [`grapheqa_runtime::ServiceSet`].
    pub fn server(_config: &SimConfig) -> EnvironmentServiceServer<Self> {
        EnvironmentServiceServer::new(Self)
    }
}

fn not_yet(rpc: &str) -> Status {
    Status::unimplemented(format!("{rpc} is not implemented yet (issue #3)"))
}

#[tonic::async_trait]
impl EnvironmentService for SimGrpc {
    type ResetStream = BoxStream<ResetResponse>;

    async fn reset(
        &self,
        _request: Request<ResetRequest>,
    ) -> Result<Response<Self::ResetStream>, Status> {
        Err(not_yet("grapheqa.v1.EnvironmentService/Reset"))
    }

    type ExecuteStream = BoxStream<ExecuteResponse>;

    async fn execute(
        &self,
        _request: Request<ExecuteRequest>,
    ) -> Result<Response<Self::ExecuteStream>, Status> {
        Err(not_yet("grapheqa.v1.EnvironmentService/Execute"))
    }

    async fn close_environment_session(
        &self,
        _request: Request<CloseEnvironmentSessionRequest>,
    ) -> Result<Response<CloseEnvironmentSessionResponse>, Status> {
        Err(not_yet(
            "grapheqa.v1.EnvironmentService/CloseEnvironmentSession",
        ))
    }
}
