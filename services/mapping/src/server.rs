//! The gRPC edge of the mapping service.

use grapheqa_proto::v1::{
    DeleteMapSessionRequest, DeleteMapSessionResponse, GetOccupancyRequest, GetOccupancyResponse,
    GetSceneGraphRequest, GetSceneGraphResponse, IntegrateRequest, IntegrateResponse,
    ListMapSessionsRequest, ListMapSessionsResponse, PlanPathRequest, PlanPathResponse,
    RenderTopDownRequest, RenderTopDownResponse, SetRoomLabelsRequest, SetRoomLabelsResponse,
    mapping_service_server::{MappingService, MappingServiceServer},
};
use tonic::codegen::BoxStream;
use tonic::{Request, Response, Status, Streaming};

use crate::MappingConfig;

/// Implements `grapheqa.v1.MappingService`.
#[derive(Debug, Clone, Default)]
pub struct MappingGrpc;

impl MappingGrpc {
    /// The service for `config`, ready to add to a [`grapheqa_runtime::ServiceSet`].
    pub fn server(_config: &MappingConfig) -> MappingServiceServer<Self> {
        MappingServiceServer::new(Self)
    }
}

fn not_yet(rpc: &str) -> Status {
    Status::unimplemented(format!(
        "{rpc} is not implemented yet (issue #4 (TSDF, occupancy, frontiers, paths) and #5 (scene graph))"
    ))
}

#[tonic::async_trait]
impl MappingService for MappingGrpc {
    type IntegrateStream = BoxStream<IntegrateResponse>;

    async fn integrate(
        &self,
        _request: Request<Streaming<IntegrateRequest>>,
    ) -> Result<Response<Self::IntegrateStream>, Status> {
        Err(not_yet("grapheqa.v1.MappingService/Integrate"))
    }

    async fn get_occupancy(
        &self,
        _request: Request<GetOccupancyRequest>,
    ) -> Result<Response<GetOccupancyResponse>, Status> {
        Err(not_yet("grapheqa.v1.MappingService/GetOccupancy"))
    }

    async fn get_scene_graph(
        &self,
        _request: Request<GetSceneGraphRequest>,
    ) -> Result<Response<GetSceneGraphResponse>, Status> {
        Err(not_yet("grapheqa.v1.MappingService/GetSceneGraph"))
    }

    async fn plan_path(
        &self,
        _request: Request<PlanPathRequest>,
    ) -> Result<Response<PlanPathResponse>, Status> {
        Err(not_yet("grapheqa.v1.MappingService/PlanPath"))
    }

    async fn set_room_labels(
        &self,
        _request: Request<SetRoomLabelsRequest>,
    ) -> Result<Response<SetRoomLabelsResponse>, Status> {
        Err(not_yet("grapheqa.v1.MappingService/SetRoomLabels"))
    }

    async fn render_top_down(
        &self,
        _request: Request<RenderTopDownRequest>,
    ) -> Result<Response<RenderTopDownResponse>, Status> {
        Err(not_yet("grapheqa.v1.MappingService/RenderTopDown"))
    }

    async fn list_map_sessions(
        &self,
        _request: Request<ListMapSessionsRequest>,
    ) -> Result<Response<ListMapSessionsResponse>, Status> {
        Err(not_yet("grapheqa.v1.MappingService/ListMapSessions"))
    }

    async fn delete_map_session(
        &self,
        _request: Request<DeleteMapSessionRequest>,
    ) -> Result<Response<DeleteMapSessionResponse>, Status> {
        Err(not_yet("grapheqa.v1.MappingService/DeleteMapSession"))
    }
}
