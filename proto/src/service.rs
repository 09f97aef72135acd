//! One trait per service, with domain-typed methods: the `grapheqa.v1` messages are the data
//! model, errors are [`ServiceError`], and nothing of tonic shows. Each is implemented by the
//! service's library (in-process), by a thin gRPC client (`grapheqa_runtime::client`) and by
//! test fakes, so the episode loop, the benchmarks and the tools run the same against any of
//! them. The traits are dyn-compatible: callers hold `Arc<dyn Mapping>` and so on.

use std::pin::Pin;

/// The attribute implementations of these traits put on their `impl` blocks.
pub use async_trait::async_trait;
use tokio_stream::Stream;

use crate::ServiceError;
use crate::v1::{
    AddFramesRequest, AddFramesResponse, CloseEnvironmentSessionRequest, DeleteMapSessionRequest,
    DeleteMemorySessionRequest, ExecuteRequest, ExecuteResponse, GetEpisodeRequest,
    GetEpisodeResponse, GetOccupancyRequest, GetOccupancyResponse, GetSceneGraphRequest,
    GetSceneGraphResponse, IntegrateRequest, IntegrateResponse, JudgeAnswerRequest,
    JudgeAnswerResponse, LabelRoomsRequest, LabelRoomsResponse, ListEpisodesRequest,
    ListEpisodesResponse, PlanPathRequest, PlanPathResponse, PlanRequest, PlanResponse,
    RenderTopDownRequest, RenderTopDownResponse, ResetRequest, ResetResponse, RunEpisodeRequest,
    RunEpisodeResponse, SegmentRequest, SegmentResponse, SegmentStreamRequest,
    SegmentStreamResponse, SetRoomLabelsRequest, SetRoomLabelsResponse, TopKRequest, TopKResponse,
};

/// Messages a caller streams to a service.
pub type MessageStream<T> = Pin<Box<dyn Stream<Item = T> + Send + 'static>>;

/// Messages a service streams back; an item error ends the stream.
pub type ServiceStream<T> = Pin<Box<dyn Stream<Item = Result<T, ServiceError>> + Send + 'static>>;

/// The mapping service: fuses frames into a per-session map and answers queries on it.
#[async_trait]
pub trait Mapping: Send + Sync {
    /// Fuses a stream of frames into their session; one acknowledgement per fused frame.
    async fn integrate(
        &self,
        frames: MessageStream<IntegrateRequest>,
    ) -> Result<ServiceStream<IntegrateResponse>, ServiceError>;

    /// The session's occupancy grid, frontiers, agent pose and floor height.
    async fn get_occupancy(
        &self,
        request: GetOccupancyRequest,
    ) -> Result<GetOccupancyResponse, ServiceError>;

    async fn get_scene_graph(
        &self,
        request: GetSceneGraphRequest,
    ) -> Result<GetSceneGraphResponse, ServiceError>;

    /// Labels rooms; the answer names the graph version that carries the labels.
    async fn set_room_labels(
        &self,
        request: SetRoomLabelsRequest,
    ) -> Result<SetRoomLabelsResponse, ServiceError>;

    async fn plan_path(&self, request: PlanPathRequest) -> Result<PlanPathResponse, ServiceError>;

    async fn render_top_down(
        &self,
        request: RenderTopDownRequest,
    ) -> Result<RenderTopDownResponse, ServiceError>;

    async fn delete_map_session(
        &self,
        request: DeleteMapSessionRequest,
    ) -> Result<(), ServiceError>;

    /// The ids of the caller's open sessions.
    async fn list_map_sessions(&self) -> Result<Vec<String>, ServiceError>;
}

/// The memory service: keeps each session's task-relevant frames.
#[async_trait]
pub trait Memory: Send + Sync {
    /// Offers a stream of frames (one session per stream) and says what was kept.
    async fn add_frames(
        &self,
        frames: MessageStream<AddFramesRequest>,
    ) -> Result<AddFramesResponse, ServiceError>;

    async fn top_k(&self, request: TopKRequest) -> Result<TopKResponse, ServiceError>;

    async fn delete_memory_session(
        &self,
        request: DeleteMemorySessionRequest,
    ) -> Result<(), ServiceError>;

    /// The ids of the caller's open sessions.
    async fn list_memory_sessions(&self) -> Result<Vec<String>, ServiceError>;
}

/// The planner service: one decision per planning step, room labels, and grading of
/// open-vocabulary answers for the benchmarks.
#[async_trait]
pub trait Planner: Send + Sync {
    async fn plan(&self, request: PlanRequest) -> Result<PlanResponse, ServiceError>;

    async fn label_rooms(
        &self,
        request: LabelRoomsRequest,
    ) -> Result<LabelRoomsResponse, ServiceError>;

    /// OpenEQA's LLM-Match mark (1–5) of a candidate answer against the reference answers.
    async fn judge_answer(
        &self,
        request: JudgeAnswerRequest,
    ) -> Result<JudgeAnswerResponse, ServiceError>;
}

/// The orchestrator: runs episodes and keeps their records. Implemented in-process by
/// `grapheqa_orchestrator::Orchestrator` and over gRPC by `grapheqa_runtime::client`, so a
/// benchmark runs the same against either.
#[async_trait]
pub trait Orchestrator: Send + Sync {
    /// Starts an episode and streams its events; the last is `finished` or `failed`.
    async fn run_episode(
        &self,
        request: RunEpisodeRequest,
    ) -> Result<ServiceStream<RunEpisodeResponse>, ServiceError>;

    async fn get_episode(
        &self,
        request: GetEpisodeRequest,
    ) -> Result<GetEpisodeResponse, ServiceError>;

    async fn list_episodes(
        &self,
        request: ListEpisodesRequest,
    ) -> Result<ListEpisodesResponse, ServiceError>;
}

/// An environment the agent explores: the simulator, a Habitat bridge, a robot.
#[async_trait]
pub trait Environment: Send + Sync {
    /// Opens a session and streams its look-around frames.
    async fn reset(
        &self,
        request: ResetRequest,
    ) -> Result<ServiceStream<ResetResponse>, ServiceError>;

    /// Walks the poses and streams the frames along them. A refused pose is an error with
    /// [`crate::ErrorDetail::PoseRefused`] before anything moves.
    async fn execute(
        &self,
        request: ExecuteRequest,
    ) -> Result<ServiceStream<ExecuteResponse>, ServiceError>;

    async fn close_environment_session(
        &self,
        request: CloseEnvironmentSessionRequest,
    ) -> Result<(), ServiceError>;
}

/// The perception service: instance segmentation of colour frames for cameras without a
/// semantic sensor.
#[async_trait]
pub trait Perception: Send + Sync {
    async fn segment(&self, request: SegmentRequest) -> Result<SegmentResponse, ServiceError>;

    /// Segments a stream of images; one answer per image, in order.
    async fn segment_stream(
        &self,
        images: MessageStream<SegmentStreamRequest>,
    ) -> Result<ServiceStream<SegmentStreamResponse>, ServiceError>;
}
