//! The gRPC edge of the orchestrator.

use std::sync::Arc;

use grapheqa_proto::v1::{
    GetEpisodeRequest, GetEpisodeResponse, ListEpisodesRequest, ListEpisodesResponse,
    RunEpisodeRequest, RunEpisodeResponse,
    orchestrator_service_server::{OrchestratorService, OrchestratorServiceServer},
};
use grapheqa_proto::{ErrorCode, ServiceError, service};
use tokio_stream::StreamExt as _;
use tonic::{Request, Response, Status, codegen::BoxStream};

use crate::{Orchestrator, OrchestratorConfig, RunError, upstream::UrlError};

/// Implements `grapheqa.v1.OrchestratorService`.
#[derive(Debug, Clone)]
pub struct OrchestratorGrpc {
    orchestrator: Arc<Orchestrator>,
}

impl OrchestratorGrpc {
    /// The service for `config`, ready to add to a [`grapheqa_runtime::ServiceSet`]. Fails
    /// only on unusable service URLs; the services themselves may start later.
    pub fn server(
        config: &OrchestratorConfig,
    ) -> Result<OrchestratorServiceServer<Self>, UrlError> {
        Ok(OrchestratorServiceServer::new(Self {
            orchestrator: Arc::new(Orchestrator::new(config.clone())?),
        }))
    }
}

/// The one mapping from orchestrator errors to the service error model: each variant's code,
/// and for an invalid argument the field as an `INVALID_FIELD` detail.
impl From<RunError> for ServiceError {
    fn from(error: RunError) -> Self {
        let message = error.to_string();
        match error {
            RunError::InvalidArgument { field, .. } => ServiceError::invalid_field(field, message),
            RunError::AlreadyExists(_) => ServiceError::new(ErrorCode::AlreadyExists, message),
            RunError::Busy(_) => ServiceError::new(ErrorCode::ResourceExhausted, message),
            RunError::Record(_) => ServiceError::internal(message),
        }
    }
}

#[tonic::async_trait]
impl OrchestratorService for OrchestratorGrpc {
    type RunEpisodeStream = BoxStream<RunEpisodeResponse>;

    async fn run_episode(
        &self,
        request: Request<RunEpisodeRequest>,
    ) -> Result<Response<Self::RunEpisodeStream>, Status> {
        let events = service::Orchestrator::run_episode(&*self.orchestrator, request.into_inner())
            .await?
            .map(|event| event.map_err(Status::from));
        Ok(Response::new(Box::pin(events)))
    }

    async fn get_episode(
        &self,
        request: Request<GetEpisodeRequest>,
    ) -> Result<Response<GetEpisodeResponse>, Status> {
        let response =
            service::Orchestrator::get_episode(&*self.orchestrator, request.into_inner()).await?;
        Ok(Response::new(response))
    }

    async fn list_episodes(
        &self,
        request: Request<ListEpisodesRequest>,
    ) -> Result<Response<ListEpisodesResponse>, Status> {
        let response =
            service::Orchestrator::list_episodes(&*self.orchestrator, request.into_inner()).await?;
        Ok(Response::new(response))
    }
}
