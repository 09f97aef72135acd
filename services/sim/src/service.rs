//! The simulator as an in-process [`Environment`]: decodes the requests, runs the session
//! steps of [`crate::environment`] off the async runtime (house generation and pose checks are
//! CPU-bound) and streams the frames rendered along the poses. The gRPC edge
//! ([`crate::server`]) only turns the [`ServiceError`]s into statuses.

use std::sync::Arc;
use std::time::Instant;

use grapheqa_proto::v1::{
    CloseEnvironmentSessionRequest, ExecuteRequest, ExecuteResponse, ResetRequest, ResetResponse,
    SceneSpec, SensorFrame, scene_spec,
};
use grapheqa_proto::{
    Caller, ErrorCode, ServiceError,
    service::{self, Environment, ServiceStream},
};
use tokio::sync::mpsc;
use tokio_stream::{StreamExt as _, wrappers::ReceiverStream};

use crate::camera::BasePose;
use crate::environment::{EnvironmentError, RenderJob, Scene, Sessions};
use crate::render::frame_timestamp_ns;
use crate::{SimConfig, SimError};

/// Every environment session of one simulator, in-process, seen as one caller's (anonymous
/// in-process; the gRPC edge takes [`Self::for_caller`] per request). Cloning shares them.
#[derive(Debug, Clone)]
pub struct Environments {
    sessions: Arc<Sessions>,
    caller: Caller,
}

impl Environments {
    pub fn new(config: SimConfig) -> Self {
        Self {
            sessions: Arc::new(Sessions::new(config)),
            caller: Caller::anonymous(),
        }
    }

    /// The same sessions as `caller` sees them: only its own, counted against its quota.
    pub fn for_caller(&self, caller: Caller) -> Self {
        Self {
            sessions: self.sessions.clone(),
            caller,
        }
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

/// The house a `Reset` asks for.
fn scene(spec: Option<SceneSpec>) -> Result<Scene, EnvironmentError> {
    let spec = spec.ok_or_else(|| EnvironmentError::request("scene", "is missing"))?;
    let floor = spec.floor;
    match spec.scene {
        Some(scene_spec::Scene::HouseSeed(seed)) => Ok(Scene::Seed { seed, floor }),
        Some(scene_spec::Scene::HouseJson(json)) => Ok(Scene::Json { json, floor }),
        Some(scene_spec::Scene::SceneId(id)) => Err(EnvironmentError::request(
            "scene.scene_id",
            format!(
                "{}: the simulator has no named scenes; use house_seed or house_json",
                grapheqa_proto::quoted(&id)
            ),
        )),
        None => Err(EnvironmentError::request("scene.scene", "is missing")),
    }
}

/// Runs `work` on a blocking thread.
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
    make: impl Fn(&str, SensorFrame, f64) -> T + Send + 'static,
) -> ServiceStream<T> {
    let (sender, receiver) = mpsc::channel::<T>(FRAMES_IN_FLIGHT);
    let noise = config.noise.clone();
    let segmentation = config.segmentation;
    let period_ms = config.frame_period_ms;
    tokio::task::spawn_blocking(move || {
        for (k, (pose, distance)) in job.poses.iter().zip(&job.distance_m).enumerate() {
            let index = job.first_frame + k as u64;
            let mut frame = job.world.renderer.render(*pose);
            noise.apply(&mut frame, index);
            let mut wire = frame.to_proto(index, frame_timestamp_ns(index, period_ms));
            if !segmentation {
                wire.segmentation = None;
            }
            let message = make(&job.session_id, wire, *distance);
            // The caller went away: stop rendering.
            if sender.blocking_send(message).is_err() {
                break;
            }
        }
    });
    Box::pin(ReceiverStream::new(receiver).map(Ok))
}

/// The requests as the session calls, every failure an [`EnvironmentError`].
impl Environments {
    /// Opens the session and plans the look-around turn.
    async fn reset_job(&self, request: ResetRequest) -> Result<RenderJob, EnvironmentError> {
        let requested_at = Instant::now();
        let scene = scene(request.scene)?;
        let start = request
            .start_pose
            .as_ref()
            .map(|p| BasePose::from_proto(Some(p), "start_pose"))
            .transpose()?;
        let session_id = (!request.session_id.is_empty()).then_some(request.session_id);
        let (sessions, caller) = (self.sessions.clone(), self.caller.clone());
        let look = request.look_around_frames;
        blocking("reset", move || {
            sessions.reset(&caller, scene, start, look, session_id, requested_at)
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
        let (sessions, caller) = (self.sessions.clone(), self.caller.clone());
        blocking("execute", move || {
            sessions.execute(&caller, &request.session_id, &poses)
        })
        .await
    }
}

#[service::async_trait]
impl Environment for Environments {
    async fn reset(
        &self,
        request: ResetRequest,
    ) -> Result<ServiceStream<ResetResponse>, ServiceError> {
        let start_source = match request.start_pose {
            Some(_) => "simulator: the request's start pose",
            None => "simulator: the house's start pose",
        };
        let job = self.reset_job(request).await?;
        let floor_z_m = job.world.house.floor_z_m;
        Ok(stream(job, self.sessions.config(), move |id, frame, _| {
            ResetResponse {
                session_id: id.to_owned(),
                frame: Some(frame),
                floor_z_m: Some(f64::from(floor_z_m)),
                start_source: start_source.into(),
            }
        }))
    }

    async fn execute(
        &self,
        request: ExecuteRequest,
    ) -> Result<ServiceStream<ExecuteResponse>, ServiceError> {
        let job = self.execute_job(request).await?;
        Ok(stream(
            job,
            self.sessions.config(),
            |_, frame, distance_m| ExecuteResponse {
                frame: Some(frame),
                distance_m,
            },
        ))
    }

    async fn close_environment_session(
        &self,
        request: CloseEnvironmentSessionRequest,
    ) -> Result<(), ServiceError> {
        Ok(self.sessions.close(&self.caller, &request.session_id)?)
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

    use grapheqa_proto::ErrorDetail;
    use grapheqa_proto::v1::Pose2D;

    use super::*;
    use crate::{CameraConfig, House, StructureKind};

    fn config() -> SimConfig {
        SimConfig {
            // Small frames keep the debug build quick; the checks do not depend on the size.
            camera: CameraConfig {
                resolution: [48, 36],
                ..CameraConfig::default()
            },
            ..SimConfig::default()
        }
    }

    fn pose(p: BasePose) -> Pose2D {
        p.into()
    }

    async fn collect<T>(mut frames: ServiceStream<T>) -> Vec<T> {
        let mut out = Vec::new();
        while let Some(item) = frames.next().await {
            out.push(item.unwrap());
        }
        out
    }

    async fn execute(
        environment: &dyn Environment,
        session_id: &str,
        poses: Vec<Pose2D>,
    ) -> Result<Vec<ExecuteResponse>, ServiceError> {
        let request = ExecuteRequest {
            session_id: session_id.into(),
            poses,
        };
        Ok(collect(environment.execute(request).await?).await)
    }

    #[tokio::test]
    async fn the_service_trait_streams_frames_refuses_poses_typed_and_knows_its_sessions() {
        let environments = Environments::new(config());
        let environment: &dyn Environment = &environments;
        let house = House::generate_with(3, &config().house);
        let route = house.coverage_route();

        let reset = ResetRequest {
            scene: Some(SceneSpec {
                scene: Some(scene_spec::Scene::HouseSeed(3)),
                floor: 0,
            }),
            look_around_frames: 4,
            ..ResetRequest::default()
        };
        let frames = collect(environment.reset(reset).await.unwrap()).await;
        assert_eq!(frames.len(), 4);
        let id = frames[0].session_id.clone();
        let poses: Vec<Pose2D> = frames
            .iter()
            .map(|m| m.frame.as_ref().unwrap().agent_pose.unwrap())
            .collect();
        for (k, (message, at)) in frames.iter().zip(&poses).enumerate() {
            assert_eq!(message.session_id, id);
            assert_eq!(message.frame.as_ref().unwrap().index, k as u64);
            // A turn in place at the first viewpoint.
            assert!((at.x - f64::from(route[0].x)).abs() < 1e-5, "{at:?}");
            assert!((at.y - f64::from(route[0].y)).abs() < 1e-5, "{at:?}");
        }
        assert!((poses[1].yaw_rad - poses[0].yaw_rad).abs() > 1.0);

        // Two reachable poses, then one in an inside wall: refused as poses[2], typed.
        let (lo, hi) = house.bounds_xy();
        let wall = house
            .structure
            .iter()
            .filter(|s| s.kind == StructureKind::Wall)
            .map(|s| s.part.bounds.centre())
            .find(|c| c.x > lo.x + 0.5 && c.x < hi.x - 0.5 && c.y > lo.y + 0.5 && c.y < hi.y - 0.5)
            .unwrap();
        let into_wall = vec![
            pose(route[1]),
            pose(route[2]),
            pose(BasePose::new(wall.x, wall.y, 0.0)),
        ];
        let error = execute(environment, &id, into_wall).await.unwrap_err();
        assert_eq!(error.code(), ErrorCode::InvalidArgument);
        assert_eq!(error.detail(), Some(&ErrorDetail::PoseRefused { index: 2 }));
        assert!(error.message().contains("collides"), "{error}");
        let outside = vec![pose(BasePose::new(lo.x - 2.0, lo.y - 2.0, 0.0))];
        let error = execute(environment, &id, outside).await.unwrap_err();
        assert_eq!(error.refused_pose(), Some(0));
        assert!(error.message().contains("outside the house"), "{error}");

        // Nothing moved: from the start, staying put costs nothing, and the frame count goes
        // on from the look-around.
        let stay = execute(environment, &id, vec![pose(route[0])])
            .await
            .unwrap();
        assert_eq!(stay[0].distance_m, 0.0);
        assert_eq!(stay[0].frame.as_ref().unwrap().index, 4);

        let unknown = execute(environment, "never-opened", vec![pose(route[0])])
            .await
            .unwrap_err();
        assert_eq!(unknown.code(), ErrorCode::NotFound);
        assert_eq!(
            unknown.detail(),
            Some(&ErrorDetail::SessionNotFound {
                session_id: "never-opened".into()
            })
        );
        let close = |session_id: &str| CloseEnvironmentSessionRequest {
            session_id: session_id.into(),
        };
        environment
            .close_environment_session(close(&id))
            .await
            .unwrap();
        let closed = environment
            .close_environment_session(close(&id))
            .await
            .unwrap_err();
        assert_eq!(closed.code(), ErrorCode::NotFound);
    }

    /// Issue 18: `scene.floor` opens that storey of a taller house; the start is on its floor,
    /// the frames' camera stands above it, and `Reset` reports the floor's height for mapping.
    #[tokio::test]
    async fn a_reset_opens_the_storey_asked_for_and_reports_its_floor() {
        let mut config = config();
        config.house.floors = 2;
        config.house.floor_z_m = 1.3;
        let environments = Environments::new(config.clone());
        let environment: &dyn Environment = &environments;
        let reset = |floor| ResetRequest {
            scene: Some(SceneSpec {
                scene: Some(scene_spec::Scene::HouseSeed(3)),
                floor,
            }),
            look_around_frames: 2,
            ..ResetRequest::default()
        };
        for floor in 0..2u32 {
            let storey = House::generate_storey(3, floor, &config.house);
            let frames = collect(environment.reset(reset(floor)).await.unwrap()).await;
            let floor_z = 1.3 + 3.0 * f64::from(floor);
            for message in &frames {
                assert!((message.floor_z_m.unwrap() - floor_z).abs() < 1e-5);
                let frame = message.frame.as_ref().unwrap();
                let camera_z = frame
                    .world_from_camera
                    .as_ref()
                    .unwrap()
                    .translation
                    .unwrap()
                    .z;
                assert!((camera_z - (floor_z + 1.5)).abs() < 1e-5, "{camera_z}");
                let at = frame.agent_pose.unwrap();
                assert!(
                    storey.is_free(at.x as f32, at.y as f32),
                    "floor {floor}: {at:?}"
                );
            }
        }
        let error = collect_error(environment.reset(reset(2)).await);
        assert_eq!(error.code(), ErrorCode::InvalidArgument);
        assert!(error.message().starts_with("scene.floor is 2"), "{error}");
    }

    /// Issue 30: the start the question generator emits for houses whose route begins on a
    /// cell at the radius's very edge (1002, 3033) or never leaves it (64) is accepted by
    /// `Reset`, where the route's first pose as the start row rounds it was refused.
    #[tokio::test]
    async fn the_generated_start_of_a_house_once_unplayable_is_accepted_by_reset() {
        let environments = Environments::new(config());
        let environment: &dyn Environment = &environments;
        let reset = |seed, start: BasePose| ResetRequest {
            scene: Some(SceneSpec {
                scene: Some(scene_spec::Scene::HouseSeed(seed)),
                floor: 0,
            }),
            start_pose: Some(pose(start)),
            look_around_frames: 1,
            ..ResetRequest::default()
        };
        for seed in [64, 1002, 3033] {
            let house = House::generate_with(seed, &config().house);
            let first = house.coverage_route()[0];
            let old = crate::StartPose::from_base_pose("old".into(), first).base_pose();
            let error = collect_error(environment.reset(reset(seed, old)).await);
            assert!(
                error.message().contains("collides"),
                "house {seed}: {error}"
            );
            let start = crate::questions::playable_start(&house, 0.0).unwrap();
            let frames = collect(
                environment
                    .reset(reset(seed, start.base_pose()))
                    .await
                    .unwrap(),
            )
            .await;
            assert_eq!(frames.len(), 1, "house {seed}");
        }
    }

    fn collect_error<T>(result: Result<T, ServiceError>) -> ServiceError {
        match result {
            Ok(_) => panic!("the request was not refused"),
            Err(error) => error,
        }
    }
}
