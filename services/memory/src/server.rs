//! The gRPC edge of the memory service: moves messages between the wire and
//! [`MemoryStore`], runs the CPU work off the async threads, and maps [`MemoryError`] to
//! status codes in one place.

use std::sync::Arc;

use grapheqa_proto::v1::{
    AddFramesRequest, AddFramesResponse, DeleteMemorySessionRequest, DeleteMemorySessionResponse,
    ListMemorySessionsRequest, ListMemorySessionsResponse, TopKRequest, TopKResponse,
    memory_service_server::{MemoryService, MemoryServiceServer},
};
use grapheqa_proto::{ErrorCode, ServiceError};
use tonic::{Request, Response, Status, Streaming};

use crate::{MemoryConfig, MemoryError, store::MemoryStore};

/// Implements `grapheqa.v1.MemoryService`.
#[derive(Debug, Clone)]
pub struct MemoryGrpc {
    store: Arc<MemoryStore>,
}

impl MemoryGrpc {
    /// The service for `config`, ready to add to a [`grapheqa_runtime::ServiceSet`]. Fails when
    /// the configured SigLIP model or ONNX Runtime cannot be loaded.
    pub fn server(config: &MemoryConfig) -> Result<MemoryServiceServer<Self>, MemoryError> {
        let store = MemoryStore::new(config.clone())?;
        tracing::info!(scorer = store.scorer_name(), "memory service ready");
        Ok(MemoryServiceServer::new(Self {
            store: Arc::new(store),
        }))
    }

    /// Runs `work` on the blocking pool: scoring and encoding are CPU-bound.
    async fn blocking<T: Send + 'static>(
        &self,
        work: impl FnOnce(&MemoryStore) -> Result<T, MemoryError> + Send + 'static,
    ) -> Result<T, ServiceError> {
        let store = self.store.clone();
        tokio::task::spawn_blocking(move || work(&store))
            .await
            .map_err(|e| ServiceError::internal(format!("memory worker failed: {e}")))?
            .map_err(ServiceError::from)
    }
}

/// The one mapping from memory errors to the service error model (and so to gRPC codes).
impl From<MemoryError> for ServiceError {
    fn from(error: MemoryError) -> Self {
        let message = error.to_string();
        match error {
            MemoryError::InvalidField { field, .. } => ServiceError::invalid_field(field, message),
            MemoryError::Session(error) => error.into(),
            MemoryError::NotReady(_) | MemoryError::Model(_) => {
                ServiceError::new(ErrorCode::FailedPrecondition, message)
            }
            MemoryError::Encode(_) => ServiceError::internal(message),
        }
    }
}

#[tonic::async_trait]
impl MemoryService for MemoryGrpc {
    async fn add_frames(
        &self,
        request: Request<Streaming<AddFramesRequest>>,
    ) -> Result<Response<AddFramesResponse>, Status> {
        let mut stream = request.into_inner();
        let mut summary = AddFramesResponse::default();
        let mut session_id: Option<String> = None;
        let mut position = 0u32;
        while let Some(message) = stream.message().await? {
            match &session_id {
                Some(id) if *id != message.session_id => {
                    return Err(Status::invalid_argument(format!(
                        "session_id: message {position} of the stream names {:?}, but the \
                         stream started with {id:?}; one stream feeds one session",
                        message.session_id
                    )));
                }
                Some(_) => {}
                None => session_id = Some(message.session_id.clone()),
            }
            let before = summary;
            summary = self
                .blocking(move |store| {
                    let mut summary = before;
                    store
                        .add_frame(
                            &message.session_id,
                            message.frame.as_ref(),
                            message.starts_trajectory,
                            &mut summary,
                        )
                        .map(|()| summary)
                })
                .await
                .map_err(|e| {
                    let message = format!("message {position}: {}", e.message());
                    Status::from(e.with_message(message))
                })?;
            position += 1;
        }
        let Some(session_id) = session_id else {
            return Err(Status::invalid_argument(
                "the AddFrames stream carried no messages",
            ));
        };
        self.blocking(move |store| store.finish_stream(&session_id))
            .await?;
        Ok(Response::new(summary))
    }

    async fn top_k(&self, request: Request<TopKRequest>) -> Result<Response<TopKResponse>, Status> {
        let request = request.into_inner();
        Ok(Response::new(
            self.blocking(move |store| store.top_k(&request)).await?,
        ))
    }

    async fn list_memory_sessions(
        &self,
        _request: Request<ListMemorySessionsRequest>,
    ) -> Result<Response<ListMemorySessionsResponse>, Status> {
        Ok(Response::new(ListMemorySessionsResponse {
            session_ids: self.store.list(),
        }))
    }

    async fn delete_memory_session(
        &self,
        request: Request<DeleteMemorySessionRequest>,
    ) -> Result<Response<DeleteMemorySessionResponse>, Status> {
        self.store
            .delete(&request.into_inner().session_id)
            .map_err(ServiceError::from)?;
        Ok(Response::new(DeleteMemorySessionResponse::default()))
    }
}
