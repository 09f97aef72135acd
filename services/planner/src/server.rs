//! The gRPC edge of the planner service.

use grapheqa_proto::v1::{
    LabelRoomsRequest, LabelRoomsResponse, PlanRequest, PlanResponse,
    planner_service_server::{PlannerService, PlannerServiceServer},
};
use tonic::{Request, Response, Status};

use crate::PlannerConfig;

/// Implements `grapheqa.v1.PlannerService`.
#[derive(Debug, Clone, Default)]
pub struct PlannerGrpc;

impl PlannerGrpc {
    /// The service for `config`, ready to add to a [`grapheqa_runtime::ServiceSet`].
    pub fn server(_config: &PlannerConfig) -> PlannerServiceServer<Self> {
        PlannerServiceServer::new(Self)
    }
}

fn not_yet(rpc: &str) -> Status {
    Status::unimplemented(format!("{rpc} is not implemented yet (issue #7)"))
}

#[tonic::async_trait]
impl PlannerService for PlannerGrpc {
    async fn plan(&self, _request: Request<PlanRequest>) -> Result<Response<PlanResponse>, Status> {
        Err(not_yet("grapheqa.v1.PlannerService/Plan"))
    }

    async fn label_rooms(
        &self,
        _request: Request<LabelRoomsRequest>,
    ) -> Result<Response<LabelRoomsResponse>, Status> {
        Err(not_yet("grapheqa.v1.PlannerService/LabelRooms"))
    }
}
