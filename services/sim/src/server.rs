//! The gRPC edge of the sim service: converts messages, maps [`EnvironmentError`] to the
//! service error model once, and streams frames rendered off the async runtime.

use std::sync::Arc;

use grapheqa_proto::v1::{
    CloseEnvironmentSessionRequest, CloseEnvironmentSessionResponse, ExecuteRequest,
    ExecuteResponse, ResetRequest, ResetResponse, SceneSpec,
    environment_service_server::{EnvironmentService, EnvironmentServiceServer},
    scene_spec,
};
use grapheqa_proto::{ErrorCode, ServiceError};
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;
use tonic::codegen::BoxStream;
use tonic::{Request, Response, Status};

use crate::camera::BasePose;
use crate::environment::{EnvironmentError, Environments, RenderJob, Scene};
use crate::{SimConfig, SimError};

/// Implements `grapheqa.v1.EnvironmentService` over [`Environments`].
#[derive(Debug, Clone)]
pub struct SimGrpc {
    environments: Arc<Environments>,
}

impl SimGrpc {
    /// The service for `config`, ready to add to a [`grapheqa_runtime::ServiceSet`].
    pub fn server(config: &SimConfig) -> EnvironmentServiceServer<Self> {
        EnvironmentServiceServer::new(Self {
            environments: Arc::new(Environments::new(config.clone())),
        })
    }
}

/// The one mapping from environment errors to the service error model (and so to gRPC codes).
impl From<EnvironmentError> for ServiceError {
    fn from(error: EnvironmentError) -> Self {
        let message = error.to_string();
        match error {
            EnvironmentError::Session(error) => error.into(),
            EnvironmentError::PoseRefused { index, .. } => {
                ServiceError::pose_refused(index, message)
            }
            EnvironmentError::Blocked { field, .. } => ServiceError::invalid_field(field, message),
            EnvironmentError::TooManyPoses { .. } => ServiceError::invalid_field("poses", message),
            EnvironmentError::Invalid(SimError::InvalidPose { field, .. }) => {
                ServiceError::invalid_field(field, message)
            }
            EnvironmentError::Invalid(_) => ServiceError::new(ErrorCode::InvalidArgument, message),
            EnvironmentError::Request { field, .. } => ServiceError::invalid_field(field, message),
            EnvironmentError::Internal(_) => ServiceError::internal(message),
        }
    }
}

fn status(error: EnvironmentError) -> Status {
    ServiceError::from(error).into()
}

/// The house a `Reset` asks for.
fn scene(spec: Option<SceneSpec>) -> Result<Scene, EnvironmentError> {
    let spec = spec.ok_or_else(|| EnvironmentError::request("scene", "is missing"))?;
    if spec.floor != 0 {
        return Err(EnvironmentError::request(
            "scene.floor",
            format!("is {}: simulator houses have one floor (0)", spec.floor),
        ));
    }
    match spec.scene {
        Some(scene_spec::Scene::HouseSeed(seed)) => Ok(Scene::Seed(seed)),
        Some(scene_spec::Scene::HouseJson(json)) => Ok(Scene::Json(json)),
        Some(scene_spec::Scene::SceneId(id)) => Err(EnvironmentError::request(
            "scene.scene_id",
            format!("{id:?}: the simulator has no named scenes; use house_seed or house_json"),
        )),
        None => Err(EnvironmentError::request("scene.scene", "is missing")),
    }
}

/// Runs `work` on a blocking thread (house generation and pose checks are CPU-bound).
async fn blocking<T: Send + 'static>(
    what: &str,
    work: impl FnOnce() -> Result<T, EnvironmentError> + Send + 'static,
) -> Result<T, EnvironmentError> {
    tokio::task::spawn_blocking(work)
        .await
        .map_err(|e| EnvironmentError::Internal(format!("{what} task failed: {e}")))?
}

/// Frames buffered ahead of a slow client.
const FRAMES_IN_FLIGHT: usize = 2;

/// Renders `job`'s poses on a blocking thread and streams them as `make(frame, distance)`.
fn stream<T: Send + 'static>(
    job: RenderJob,
    config: &SimConfig,
    make: impl Fn(&str, grapheqa_proto::v1::SensorFrame, f64) -> T + Send + 'static,
) -> BoxStream<T> {
    let (sender, receiver) = mpsc::channel::<Result<T, Status>>(FRAMES_IN_FLIGHT);
    let noise = config.noise.clone();
    let period_ns = i64::try_from(config.frame_period_ms)
        .unwrap_or(i64::MAX / 1_000_000)
        .saturating_mul(1_000_000);
    tokio::task::spawn_blocking(move || {
        for (k, (pose, distance)) in job.poses.iter().zip(&job.distance_m).enumerate() {
            let index = job.first_frame + k as u64;
            let mut frame = job.world.renderer.render(*pose);
            noise.apply(&mut frame, index);
            let timestamp = i64::try_from(index)
                .unwrap_or(i64::MAX)
                .saturating_mul(period_ns);
            let message = make(&job.session_id, frame.to_proto(index, timestamp), *distance);
            // The client went away: stop rendering.
            if sender.blocking_send(Ok(message)).is_err() {
                break;
            }
        }
    });
    Box::pin(ReceiverStream::new(receiver))
}

/// The requests as the library's calls, every failure an [`EnvironmentError`].
impl SimGrpc {
    /// Opens the session and plans the look-around turn.
    async fn reset_job(&self, request: ResetRequest) -> Result<RenderJob, EnvironmentError> {
        let scene = scene(request.scene)?;
        let start = request
            .start_pose
            .as_ref()
            .map(|p| BasePose::from_proto(Some(p), "start_pose"))
            .transpose()?;
        let session_id = (!request.session_id.is_empty()).then_some(request.session_id);
        let environments = self.environments.clone();
        let look = request.look_around_frames;
        blocking("reset", move || {
            environments.reset(scene, start, look, session_id)
        })
        .await
    }

    /// Checks the poses and moves the session.
    async fn execute_job(&self, request: ExecuteRequest) -> Result<RenderJob, EnvironmentError> {
        if request.session_id.is_empty() {
            return Err(EnvironmentError::request("session_id", "is empty"));
        }
        let poses: Vec<_> = request
            .poses
            .iter()
            .enumerate()
            .map(|(i, p)| BasePose::from_proto(Some(p), &format!("poses[{i}]")))
            .collect();
        let environments = self.environments.clone();
        blocking("execute", move || {
            environments.execute(&request.session_id, &poses)
        })
        .await
    }
}

#[tonic::async_trait]
impl EnvironmentService for SimGrpc {
    type ResetStream = BoxStream<ResetResponse>;

    async fn reset(
        &self,
        request: Request<ResetRequest>,
    ) -> Result<Response<Self::ResetStream>, Status> {
        let job = self.reset_job(request.into_inner()).await.map_err(status)?;
        Ok(Response::new(stream(
            job,
            self.environments.config(),
            |id, frame, _| ResetResponse {
                session_id: id.to_owned(),
                frame: Some(frame),
            },
        )))
    }

    type ExecuteStream = BoxStream<ExecuteResponse>;

    async fn execute(
        &self,
        request: Request<ExecuteRequest>,
    ) -> Result<Response<Self::ExecuteStream>, Status> {
        let job = self
            .execute_job(request.into_inner())
            .await
            .map_err(status)?;
        Ok(Response::new(stream(
            job,
            self.environments.config(),
            |_, frame, distance_m| ExecuteResponse {
                frame: Some(frame),
                distance_m,
            },
        )))
    }

    async fn close_environment_session(
        &self,
        request: Request<CloseEnvironmentSessionRequest>,
    ) -> Result<Response<CloseEnvironmentSessionResponse>, Status> {
        self.environments
            .close(&request.into_inner().session_id)
            .map_err(status)?;
        Ok(Response::new(CloseEnvironmentSessionResponse {}))
    }
}
