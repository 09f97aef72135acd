//! The thin gRPC clients behind the service traits of [`grapheqa_proto::service`]. Every call
//! leaves through here: a [`CallCredentials`] interceptor on the channel adds the bearer token
//! and the current trace context to every request, unary or streaming, and each client sets
//! its deadline (`grpc-timeout`) per call. The frame streams into mapping and memory carry no
//! deadline of their own: they end with the environment stream that feeds them, which has one.

use std::{
    pin::Pin,
    task::{Context, Poll},
    time::Duration,
};

use grapheqa_proto::{
    ServiceError,
    service::{
        Environment, Mapping, Memory, MessageStream, Orchestrator, Perception, Planner,
        ServiceStream,
    },
    v1::{
        AddFramesRequest, AddFramesResponse, CloseEnvironmentSessionRequest,
        DeleteMapSessionRequest, DeleteMemorySessionRequest, ExecuteRequest, ExecuteResponse,
        GetEpisodeRequest, GetEpisodeResponse, GetOccupancyRequest, GetOccupancyResponse,
        GetSceneGraphRequest, GetSceneGraphResponse, IntegrateRequest, IntegrateResponse,
        JudgeAnswerRequest, JudgeAnswerResponse, LabelRoomsRequest, LabelRoomsResponse,
        ListEpisodesRequest, ListEpisodesResponse, ListMapSessionsRequest,
        ListMemorySessionsRequest, PlanPathRequest, PlanPathResponse, PlanRequest, PlanResponse,
        RenderTopDownRequest, RenderTopDownResponse, ResetRequest, ResetResponse,
        RunEpisodeRequest, RunEpisodeResponse, SegmentRequest, SegmentResponse,
        SegmentStreamRequest, SegmentStreamResponse, SetRoomLabelsRequest, SetRoomLabelsResponse,
        TopKRequest, TopKResponse, environment_service_client::EnvironmentServiceClient,
        mapping_service_client::MappingServiceClient, memory_service_client::MemoryServiceClient,
        orchestrator_service_client::OrchestratorServiceClient,
        perception_service_client::PerceptionServiceClient,
        planner_service_client::PlannerServiceClient,
    },
};
use tokio_stream::{Stream, StreamExt as _};
use tonic::{
    Request, Status,
    codec::CompressionEncoding,
    metadata::AsciiMetadataValue,
    service::{Interceptor, interceptor::InterceptedService},
    transport::Channel,
};
pub use tonic_health::pb::health_check_response::ServingStatus;

use crate::{
    inject_trace_metadata,
    security::{ClientSecurity, Compression, SecurityError, authorize},
};

/// Adds the bearer token (when one is configured) and the caller's trace context to every
/// request on a channel.
#[derive(Clone, Default)]
pub struct CallCredentials {
    bearer: Option<AsciiMetadataValue>,
}

impl std::fmt::Debug for CallCredentials {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // The token stays out of logs.
        f.debug_struct("CallCredentials")
            .field("token", &self.bearer.is_some())
            .finish()
    }
}

impl CallCredentials {
    pub fn new(bearer: Option<AsciiMetadataValue>) -> Self {
        Self { bearer }
    }
}

impl Interceptor for CallCredentials {
    fn call(&mut self, mut request: Request<()>) -> Result<Request<()>, Status> {
        authorize(&mut request, self.bearer.as_ref());
        inject_trace_metadata(&mut request);
        Ok(request)
    }
}

/// A channel with its credentials, the message size limit and the compression, from which the
/// service clients are made. Cloning is cheap (the channel is shared).
#[derive(Debug, Clone)]
pub struct Connection {
    channel: Channel,
    credentials: CallCredentials,
    max_message_bytes: usize,
    /// `None`: uncompressed both ways.
    compression: Option<CompressionEncoding>,
}

/// Why [`Connection::connect`] failed.
#[derive(Debug, thiserror::Error)]
pub enum ConnectError {
    #[error(transparent)]
    Security(#[from] SecurityError),
    #[error("cannot connect to {url}: {source}")]
    Unreachable {
        url: String,
        source: tonic::transport::Error,
    },
}

/// How long a call may take: unary calls, and whole streams (every frame rendered, sent and
/// taken).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CallDeadlines {
    pub unary: Duration,
    pub stream: Duration,
}

type Authed = InterceptedService<Channel, CallCredentials>;

/// A generated client on `connection`. With compression on, every client asks for compressed
/// responses (a server that cannot compress answers plainly), but only the frame sinks
/// (`sends`: mapping, memory, perception, which are ours and accept gzip) compress what they send: an
/// environment may be anyone's server, and its requests are small.
macro_rules! client {
    ($connection:expr, $client:ident, sends: $sends:expr) => {{
        let client =
            $client::with_interceptor($connection.channel.clone(), $connection.credentials.clone())
                .max_decoding_message_size($connection.max_message_bytes)
                .max_encoding_message_size($connection.max_message_bytes);
        match $connection.compression {
            Some(encoding) if $sends => {
                client.send_compressed(encoding).accept_compressed(encoding)
            }
            Some(encoding) => client.accept_compressed(encoding),
            None => client,
        }
    }};
}

impl Connection {
    /// A connection with gzip on (see the `client!` rule for which clients send it; every
    /// service of this project accepts it, [`grapheqa_proto::AcceptGzip`]).
    pub fn new(channel: Channel, credentials: CallCredentials, max_message_bytes: usize) -> Self {
        Self {
            channel,
            credentials,
            max_message_bytes,
            compression: Some(CompressionEncoding::Gzip),
        }
    }

    /// Dials `url` now with `security`'s TLS settings, token and compression, and the
    /// project's message limit: how a tool reaches one deployed service.
    pub async fn connect(url: &str, security: &ClientSecurity) -> Result<Self, ConnectError> {
        let channel = security
            .endpoint(url)?
            .connect_timeout(Duration::from_secs(10))
            .tcp_nodelay(true)
            .connect()
            .await
            .map_err(|source| ConnectError::Unreachable {
                url: url.to_owned(),
                source,
            })?;
        let credentials = CallCredentials::new(security.bearer()?);
        Ok(
            Self::new(channel, credentials, grapheqa_proto::MAX_MESSAGE_BYTES)
                .with_compression(security.compression),
        )
    }

    /// The same connection with `compression` on what it sends and asks for.
    #[must_use]
    pub fn with_compression(mut self, compression: Compression) -> Self {
        self.compression = match compression {
            Compression::Gzip => Some(CompressionEncoding::Gzip),
            Compression::None => None,
        };
        self
    }
}

/// `message` as a request the server abandons after `deadline`.
fn within<T>(message: T, deadline: Duration) -> Request<T> {
    let mut request = Request::new(message);
    request.set_timeout(deadline);
    request
}

/// A caller's message stream as tonic sends it. A named type rather than the boxed `dyn
/// Stream`, which rustc cannot prove `Send` for inside an `async_trait` future (a
/// "higher-ranked lifetime error").
struct Outgoing<T>(MessageStream<T>);

impl<T> Stream for Outgoing<T> {
    type Item = T;

    fn poll_next(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Option<T>> {
        self.0.as_mut().poll_next(cx)
    }
}

/// A server stream with its errors in the service error model.
fn service_stream<T: Send + 'static>(stream: tonic::Streaming<T>) -> ServiceStream<T> {
    Box::pin(stream.map(|item| item.map_err(ServiceError::from)))
}

/// [`Mapping`] over gRPC.
#[derive(Debug, Clone)]
pub struct MappingClient {
    client: MappingServiceClient<Authed>,
    deadline: Duration,
}

impl MappingClient {
    /// `deadline` bounds each unary call.
    pub fn new(connection: &Connection, deadline: Duration) -> Self {
        Self {
            client: client!(connection, MappingServiceClient, sends: true),
            deadline,
        }
    }
}

#[grapheqa_proto::service::async_trait]
impl Mapping for MappingClient {
    async fn integrate(
        &self,
        frames: MessageStream<IntegrateRequest>,
    ) -> Result<ServiceStream<IntegrateResponse>, ServiceError> {
        let response = self
            .client
            .clone()
            .integrate(Request::new(Outgoing(frames)))
            .await?;
        Ok(service_stream(response.into_inner()))
    }

    async fn get_occupancy(
        &self,
        request: GetOccupancyRequest,
    ) -> Result<GetOccupancyResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .get_occupancy(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }

    async fn get_scene_graph(
        &self,
        request: GetSceneGraphRequest,
    ) -> Result<GetSceneGraphResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .get_scene_graph(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }

    async fn set_room_labels(
        &self,
        request: SetRoomLabelsRequest,
    ) -> Result<SetRoomLabelsResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .set_room_labels(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }

    async fn plan_path(&self, request: PlanPathRequest) -> Result<PlanPathResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .plan_path(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }

    async fn render_top_down(
        &self,
        request: RenderTopDownRequest,
    ) -> Result<RenderTopDownResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .render_top_down(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }

    async fn delete_map_session(
        &self,
        request: DeleteMapSessionRequest,
    ) -> Result<(), ServiceError> {
        self.client
            .clone()
            .delete_map_session(within(request, self.deadline))
            .await?;
        Ok(())
    }

    async fn list_map_sessions(&self) -> Result<Vec<String>, ServiceError> {
        let response = self
            .client
            .clone()
            .list_map_sessions(within(ListMapSessionsRequest {}, self.deadline))
            .await?;
        Ok(response.into_inner().session_ids)
    }
}

/// [`Memory`] over gRPC.
#[derive(Debug, Clone)]
pub struct MemoryClient {
    client: MemoryServiceClient<Authed>,
    deadline: Duration,
}

impl MemoryClient {
    /// `deadline` bounds each unary call.
    pub fn new(connection: &Connection, deadline: Duration) -> Self {
        Self {
            client: client!(connection, MemoryServiceClient, sends: true),
            deadline,
        }
    }
}

#[grapheqa_proto::service::async_trait]
impl Memory for MemoryClient {
    async fn add_frames(
        &self,
        frames: MessageStream<AddFramesRequest>,
    ) -> Result<AddFramesResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .add_frames(Request::new(Outgoing(frames)))
            .await?;
        Ok(response.into_inner())
    }

    async fn top_k(&self, request: TopKRequest) -> Result<TopKResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .top_k(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }

    async fn delete_memory_session(
        &self,
        request: DeleteMemorySessionRequest,
    ) -> Result<(), ServiceError> {
        self.client
            .clone()
            .delete_memory_session(within(request, self.deadline))
            .await?;
        Ok(())
    }

    async fn list_memory_sessions(&self) -> Result<Vec<String>, ServiceError> {
        let response = self
            .client
            .clone()
            .list_memory_sessions(within(ListMemorySessionsRequest {}, self.deadline))
            .await?;
        Ok(response.into_inner().session_ids)
    }
}

/// [`Planner`] over gRPC; `deadline` covers one call with the model's retries.
#[derive(Debug, Clone)]
pub struct PlannerClient {
    client: PlannerServiceClient<Authed>,
    deadline: Duration,
}

impl PlannerClient {
    pub fn new(connection: &Connection, deadline: Duration) -> Self {
        Self {
            client: client!(connection, PlannerServiceClient, sends: false),
            deadline,
        }
    }
}

#[grapheqa_proto::service::async_trait]
impl Planner for PlannerClient {
    async fn plan(&self, request: PlanRequest) -> Result<PlanResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .plan(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }

    async fn label_rooms(
        &self,
        request: LabelRoomsRequest,
    ) -> Result<LabelRoomsResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .label_rooms(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }

    async fn judge_answer(
        &self,
        request: JudgeAnswerRequest,
    ) -> Result<JudgeAnswerResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .judge_answer(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }
}

/// [`Perception`] over gRPC.
#[derive(Debug, Clone)]
pub struct PerceptionClient {
    client: PerceptionServiceClient<Authed>,
    deadline: Duration,
}

impl PerceptionClient {
    /// `deadline` bounds each unary call; a stream ends with the frames that feed it.
    pub fn new(connection: &Connection, deadline: Duration) -> Self {
        Self {
            client: client!(connection, PerceptionServiceClient, sends: true),
            deadline,
        }
    }
}

#[grapheqa_proto::service::async_trait]
impl Perception for PerceptionClient {
    async fn segment(&self, request: SegmentRequest) -> Result<SegmentResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .segment(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }

    async fn segment_stream(
        &self,
        images: MessageStream<SegmentStreamRequest>,
    ) -> Result<ServiceStream<SegmentStreamResponse>, ServiceError> {
        let response = self
            .client
            .clone()
            .segment_stream(Request::new(Outgoing(images)))
            .await?;
        Ok(service_stream(response.into_inner()))
    }
}

/// [`Environment`] over gRPC: the simulator, a Habitat bridge or a robot adapter.
#[derive(Debug, Clone)]
pub struct EnvironmentClient {
    client: EnvironmentServiceClient<Authed>,
    deadlines: CallDeadlines,
}

impl EnvironmentClient {
    pub fn new(connection: &Connection, deadlines: CallDeadlines) -> Self {
        Self {
            client: client!(connection, EnvironmentServiceClient, sends: false),
            deadlines,
        }
    }
}

#[grapheqa_proto::service::async_trait]
impl Environment for EnvironmentClient {
    async fn reset(
        &self,
        request: ResetRequest,
    ) -> Result<ServiceStream<ResetResponse>, ServiceError> {
        let response = self
            .client
            .clone()
            .reset(within(request, self.deadlines.stream))
            .await?;
        Ok(service_stream(response.into_inner()))
    }

    async fn execute(
        &self,
        request: ExecuteRequest,
    ) -> Result<ServiceStream<ExecuteResponse>, ServiceError> {
        let response = self
            .client
            .clone()
            .execute(within(request, self.deadlines.stream))
            .await?;
        Ok(service_stream(response.into_inner()))
    }

    async fn close_environment_session(
        &self,
        request: CloseEnvironmentSessionRequest,
    ) -> Result<(), ServiceError> {
        self.client
            .clone()
            .close_environment_session(within(request, self.deadlines.unary))
            .await?;
        Ok(())
    }
}

/// [`Orchestrator`] over gRPC: a deployed orchestrator, as `grapheqa ask` and `grapheqa eval`
/// reach one. An episode's event stream has no deadline (it ends when the episode does: the
/// orchestrator bounds every stage); `deadline` bounds the record queries.
#[derive(Debug, Clone)]
pub struct OrchestratorClient {
    client: OrchestratorServiceClient<Authed>,
    deadline: Duration,
}

impl OrchestratorClient {
    pub fn new(connection: &Connection, deadline: Duration) -> Self {
        Self {
            client: client!(connection, OrchestratorServiceClient, sends: false),
            deadline,
        }
    }
}

#[grapheqa_proto::service::async_trait]
impl Orchestrator for OrchestratorClient {
    async fn run_episode(
        &self,
        request: RunEpisodeRequest,
    ) -> Result<ServiceStream<RunEpisodeResponse>, ServiceError> {
        let response = self.client.clone().run_episode(request).await?;
        Ok(service_stream(response.into_inner()))
    }

    async fn get_episode(
        &self,
        request: GetEpisodeRequest,
    ) -> Result<GetEpisodeResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .get_episode(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }

    async fn list_episodes(
        &self,
        request: ListEpisodesRequest,
    ) -> Result<ListEpisodesResponse, ServiceError> {
        let response = self
            .client
            .clone()
            .list_episodes(within(request, self.deadline))
            .await?;
        Ok(response.into_inner())
    }
}

/// Why [`check_health`] got no status.
#[derive(Debug, thiserror::Error)]
pub enum HealthError {
    #[error(transparent)]
    Security(#[from] SecurityError),
    #[error("not reachable: {0}")]
    Unreachable(tonic::transport::Error),
    #[error("health check failed: {:?}: {}", .0.code(), .0.message())]
    Failed(Status),
}

/// What `url`'s `grpc.health.v1.Health` says of `service` (empty: the whole server), within
/// `timeout`: the check probes and `grapheqa health` make.
pub async fn check_health(
    url: &str,
    security: &ClientSecurity,
    service: &str,
    timeout: Duration,
) -> Result<ServingStatus, HealthError> {
    let channel = security
        .endpoint(url)?
        .connect_timeout(timeout)
        .timeout(timeout)
        .connect()
        .await
        .map_err(HealthError::Unreachable)?;
    let request = tonic_health::pb::HealthCheckRequest {
        service: service.to_owned(),
    };
    let response = tonic_health::pb::health_client::HealthClient::new(channel)
        .check(request)
        .await
        .map_err(HealthError::Failed)?;
    Ok(response.into_inner().status())
}
