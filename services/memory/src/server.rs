//! The gRPC edge of the memory service.

use grapheqa_proto::v1::{
    AddFramesRequest, AddFramesResponse, DeleteMemorySessionRequest, DeleteMemorySessionResponse,
    ListMemorySessionsRequest, ListMemorySessionsResponse, TopKRequest, TopKResponse,
    memory_service_server::{MemoryService, MemoryServiceServer},
};
use tonic::{Request, Response, Status, Streaming};

use crate::MemoryConfig;

/// Implements `grapheqa.v1.MemoryService`.
#[derive(Debug, Clone, Default)]
pub struct MemoryGrpc;

impl MemoryGrpc {
    /// The service for `config`, ready to add to a [`grapheqa_runtime::ServiceSet`].
    pub fn server(_config: &MemoryConfig) -> MemoryServiceServer<Self> {
        MemoryServiceServer::new(Self)
    }
}

fn not_yet(rpc: &str) -> Status {
    Status::unimplemented(format!("{rpc} is not implemented yet (issue #6)"))
}

#[tonic::async_trait]
impl MemoryService for MemoryGrpc {
    async fn add_frames(
        &self,
        _request: Request<Streaming<AddFramesRequest>>,
    ) -> Result<Response<AddFramesResponse>, Status> {
        Err(not_yet("grapheqa.v1.MemoryService/AddFrames"))
    }

    async fn top_k(
        &self,
        _request: Request<TopKRequest>,
    ) -> Result<Response<TopKResponse>, Status> {
        Err(not_yet("grapheqa.v1.MemoryService/TopK"))
    }

    async fn list_memory_sessions(
        &self,
        _request: Request<ListMemorySessionsRequest>,
    ) -> Result<Response<ListMemorySessionsResponse>, Status> {
        Err(not_yet("grapheqa.v1.MemoryService/ListMemorySessions"))
    }

    async fn delete_memory_session(
        &self,
        _request: Request<DeleteMemorySessionRequest>,
    ) -> Result<Response<DeleteMemorySessionResponse>, Status> {
        Err(not_yet("grapheqa.v1.MemoryService/DeleteMemorySession"))
    }
}
