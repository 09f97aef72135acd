//! The gRPC edge of the orchestrator.

use std::sync::Arc;

use grapheqa_proto::v1::{
    GetEpisodeRequest, GetEpisodeResponse, ListEpisodesRequest, ListEpisodesResponse,
    RunEpisodeRequest, RunEpisodeResponse,
    orchestrator_service_server::{OrchestratorService, OrchestratorServiceServer},
};
use grapheqa_proto::{ErrorCode, ServiceError};
use tokio_stream::{StreamExt as _, wrappers::ReceiverStream};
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
        let (id, events) = self
            .orchestrator
            .run_episode(request.into_inner())
            .await
            .map_err(ServiceError::from)?;
        tracing::info!(episode = %id, "episode started");
        Ok(Response::new(Box::pin(ReceiverStream::new(events).map(Ok))))
    }

    async fn get_episode(
        &self,
        request: Request<GetEpisodeRequest>,
    ) -> Result<Response<GetEpisodeResponse>, Status> {
        let id = request.into_inner().episode_id;
        let record = self.orchestrator.registry().get(&id).ok_or_else(|| {
            ServiceError::new(
                ErrorCode::NotFound,
                format!(
                    "episode_id {}: no such episode",
                    grapheqa_proto::quoted(&id)
                ),
            )
        })?;
        Ok(Response::new(GetEpisodeResponse {
            record: Some(record),
        }))
    }

    async fn list_episodes(
        &self,
        _request: Request<ListEpisodesRequest>,
    ) -> Result<Response<ListEpisodesResponse>, Status> {
        Ok(Response::new(ListEpisodesResponse {
            records: self.orchestrator.registry().list(),
        }))
    }
}
