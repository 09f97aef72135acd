//! The gRPC edge of the orchestrator service.

use grapheqa_proto::v1::{
    GetEpisodeRequest, GetEpisodeResponse, ListEpisodesRequest, ListEpisodesResponse,
    RunEpisodeRequest, RunEpisodeResponse,
    orchestrator_service_server::{OrchestratorService, OrchestratorServiceServer},
};
use tonic::codegen::BoxStream;
use tonic::{Request, Response, Status};

use crate::OrchestratorConfig;

/// Implements `grapheqa.v1.OrchestratorService`.
#[derive(Debug, Clone, Default)]
pub struct OrchestratorGrpc;

impl OrchestratorGrpc {
    /// The service for `config`, ready to add to a [`grapheqa_runtime::ServiceSet`].
    pub fn server(_config: &OrchestratorConfig) -> OrchestratorServiceServer<Self> {
        OrchestratorServiceServer::new(Self)
    }
}

fn not_yet(rpc: &str) -> Status {
    Status::unimplemented(format!("{rpc} is not implemented yet (issue #8)"))
}

#[tonic::async_trait]
impl OrchestratorService for OrchestratorGrpc {
    type RunEpisodeStream = BoxStream<RunEpisodeResponse>;

    async fn run_episode(
        &self,
        _request: Request<RunEpisodeRequest>,
    ) -> Result<Response<Self::RunEpisodeStream>, Status> {
        Err(not_yet("grapheqa.v1.OrchestratorService/RunEpisode"))
    }

    async fn get_episode(
        &self,
        _request: Request<GetEpisodeRequest>,
    ) -> Result<Response<GetEpisodeResponse>, Status> {
        Err(not_yet("grapheqa.v1.OrchestratorService/GetEpisode"))
    }

    async fn list_episodes(
        &self,
        _request: Request<ListEpisodesRequest>,
    ) -> Result<Response<ListEpisodesResponse>, Status> {
        Err(not_yet("grapheqa.v1.OrchestratorService/ListEpisodes"))
    }
}
