//! The gRPC edge of the mapping service: converts messages, runs the library on blocking
//! threads, and maps [`MapError`] to the service error model in one place (`From<MapError> for ServiceError`).
//!
//! `Integrate` is bidirectional streaming: the client streams frames and gets one
//! acknowledgement per frame as soon as that frame is fused, with its timings and map counts.
//! Client streaming would give one answer at the end, so a sender could neither see per-frame
//! latency nor learn which frame failed; with one ack per frame (and a small bounded channel)
//! the sender is back-pressured by integration and can pace a robot or simulator on it.

use std::sync::Arc;

use grapheqa_proto::geometry::vec3_from_proto;
use grapheqa_proto::v1::{
    self, DeleteMapSessionRequest, DeleteMapSessionResponse, GetOccupancyRequest,
    GetOccupancyResponse, GetSceneGraphRequest, GetSceneGraphResponse, IntegrateRequest,
    IntegrateResponse, ListMapSessionsRequest, ListMapSessionsResponse, MapCounts, PathStatus,
    PlanPathRequest, PlanPathResponse, RenderTopDownRequest, RenderTopDownResponse,
    SetRoomLabelsRequest, SetRoomLabelsResponse,
    mapping_service_server::{MappingService, MappingServiceServer},
    plan_path_request::Target,
};
use grapheqa_proto::{ErrorCode, ServiceError};
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;
use tonic::codegen::BoxStream;
use tonic::{Request, Response, Status, Streaming};

use grapheqa_scene_graph::{SceneGraphError, enrichment, prompt_form, spark_dsg};

use grapheqa_core::{BasePose, GridError};

use crate::frame::Frame;
use crate::paths::PathOutcome;
use crate::render::{self, render_top_down};
use crate::session::{MapSession, PathTarget, SessionStore, lock};
use crate::{MapError, MappingConfig};

/// Acks buffered per `Integrate` stream before integration waits for the client to read.
const INTEGRATE_ACK_BUFFER: usize = 4;

/// Implements `grapheqa.v1.MappingService` over a [`SessionStore`].
#[derive(Debug, Clone)]
pub struct MappingGrpc {
    store: Arc<SessionStore>,
}

impl MappingGrpc {
    pub fn new(config: &MappingConfig) -> Self {
        Self {
            store: Arc::new(SessionStore::new(Arc::new(config.clone()))),
        }
    }

    /// The service for `config`, ready to add to a [`grapheqa_runtime::ServiceSet`].
    pub fn server(config: &MappingConfig) -> MappingServiceServer<Self> {
        MappingServiceServer::new(Self::new(config))
            .max_decoding_message_size(config.server.max_message_bytes)
            .max_encoding_message_size(config.server.max_message_bytes)
    }

    /// Runs `work` on the session `session_id` on a blocking thread.
    async fn with_session<T: Send + 'static>(
        &self,
        session_id: String,
        work: impl FnOnce(&mut MapSession, &MappingConfig) -> Result<T, MapError> + Send + 'static,
    ) -> Result<T, Status> {
        let store = self.store.clone();
        blocking(move || {
            let session = store.get(&session_id)?;
            let mut session = lock(&session);
            work(&mut session, store.config())
        })
        .await
    }
}

/// The one mapping from library errors to the service error model (and so to gRPC codes).
impl From<MapError> for ServiceError {
    fn from(error: MapError) -> Self {
        let message = error.to_string();
        match error {
            MapError::InvalidFrame(error) => ServiceError::invalid_field(error.field(), message),
            MapError::SceneGraph(
                SceneGraphError::Invalid { field, .. }
                | SceneGraphError::Grid(GridError { field, .. }),
            ) => ServiceError::invalid_field(field, message),
            MapError::InvalidRequest { field, .. } => ServiceError::invalid_field(field, message),
            MapError::UnknownSessionForFrame { .. } => {
                ServiceError::invalid_field("session_id", message)
            }
            MapError::Session(error) => error.into(),
            MapError::NodeNotFound(node_id) => ServiceError::node_not_found(node_id, message),
            MapError::MemoryBound { .. } => {
                ServiceError::new(ErrorCode::ResourceExhausted, message)
            }
            MapError::SceneGraph(SceneGraphError::UnknownRoom { room_id }) => {
                ServiceError::node_not_found(room_id, message)
            }
        }
    }
}

fn status(error: MapError) -> Status {
    ServiceError::from(error).into()
}

async fn blocking<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, MapError> + Send + 'static,
) -> Result<T, Status> {
    tokio::task::spawn_blocking(work)
        .await
        .map_err(|error| Status::internal(format!("mapping worker failed: {error}")))?
        .map_err(status)
}

/// Validates and fuses one request; the frame is checked before any session is created.
fn integrate_one(
    store: &SessionStore,
    request: &IntegrateRequest,
) -> Result<IntegrateResponse, MapError> {
    if request.session_id.is_empty() {
        return Err(MapError::InvalidRequest {
            field: "session_id".into(),
            reason: "is empty".into(),
        });
    }
    let frame = Frame::from_proto(request.frame.as_ref())?;
    let session = store.session_for_frame(&request.session_id, frame.index)?;
    let mut session = lock(&session);
    let report = session.integrate_frame(&frame, store.config())?;
    Ok(IntegrateResponse {
        frame_index: report.frame_index,
        integrate_ms: report.integrate_ms,
        update_ms: report.update_ms,
        counts: Some(MapCounts {
            blocks: report.blocks as u64,
            frontiers: report.frontier_count as u64,
            ..MapCounts::default()
        }),
    })
}

fn pose2d(pose: BasePose) -> v1::Pose2D {
    v1::Pose2D {
        x: f64::from(pose.position_m.x),
        y: f64::from(pose.position_m.y),
        yaw_rad: f64::from(pose.yaw_rad),
    }
}

fn occupancy_response(session: &MapSession, config: &MappingConfig) -> GetOccupancyResponse {
    let grid = session.occupancy();
    let origin = grid.origin_m();
    let floor_z = f64::from(config.occupancy.floor_z_m);
    GetOccupancyResponse {
        grid: Some(v1::OccupancyGrid {
            cell_size_m: f64::from(grid.cell_size_m()),
            origin: Some(v1::Vec2 {
                x: f64::from(origin.x),
                y: f64::from(origin.y),
            }),
            width: grid.width() as u32,
            height: grid.height() as u32,
            cells: grid
                .cells()
                .iter()
                .map(|c| *c as u8)
                .collect::<Vec<u8>>()
                .into(),
            navigable: grid
                .navigable()
                .iter()
                .map(|&n| u8::from(n))
                .collect::<Vec<u8>>()
                .into(),
        }),
        frontiers: session
            .frontiers()
            .frontiers()
            .iter()
            .map(|f| v1::FrontierNode {
                id: f.id.to_string(),
                position: Some(v1::Vec3 {
                    x: f64::from(f.position_m.x),
                    y: f64::from(f.position_m.y),
                    z: floor_z,
                }),
                unexplored_area_m2: f64::from(f.unexplored_area_m2),
                ..v1::FrontierNode::default()
            })
            .collect(),
        agent_pose: session.agent_pose().map(pose2d),
    }
}

/// Width and height from a PNG's IHDR chunk.
fn png_size(png: &[u8]) -> (u32, u32) {
    let read = |at: usize| {
        png.get(at..at + 4)
            .and_then(|b| b.try_into().ok())
            .map_or(0, u32::from_be_bytes)
    };
    (read(16), read(20))
}

fn path_target(request: &PlanPathRequest) -> Result<PathTarget, MapError> {
    match &request.target {
        Some(Target::NodeId(id)) if !id.is_empty() => Ok(PathTarget::Node(id.clone())),
        Some(Target::NodeId(_)) => Err(MapError::InvalidRequest {
            field: "target.node_id".into(),
            reason: "is empty".into(),
        }),
        Some(Target::Point(point)) => vec3_from_proto(Some(point), "target.point")
            .map(PathTarget::Point)
            .map_err(|error| MapError::InvalidRequest {
                field: "target.point".into(),
                reason: error.to_string(),
            }),
        None => Err(MapError::InvalidRequest {
            field: "target".into(),
            reason: "is missing (node_id or point)".into(),
        }),
    }
}

#[tonic::async_trait]
impl MappingService for MappingGrpc {
    type IntegrateStream = BoxStream<IntegrateResponse>;

    async fn integrate(
        &self,
        request: Request<Streaming<IntegrateRequest>>,
    ) -> Result<Response<Self::IntegrateStream>, Status> {
        let mut inbound = request.into_inner();
        let (acks, outbound) = mpsc::channel(INTEGRATE_ACK_BUFFER);
        let store = self.store.clone();
        tokio::spawn(async move {
            loop {
                let request = match inbound.message().await {
                    Ok(Some(request)) => request,
                    Ok(None) => break,
                    Err(status) => {
                        let _ = acks.send(Err(status)).await;
                        break;
                    }
                };
                let store = store.clone();
                let ack = blocking(move || integrate_one(&store, &request)).await;
                // A refused frame ends the stream with its status; earlier frames stay fused.
                let refused = ack.is_err();
                if acks.send(ack).await.is_err() || refused {
                    break;
                }
            }
        });
        Ok(Response::new(Box::pin(ReceiverStream::new(outbound))))
    }

    async fn get_occupancy(
        &self,
        request: Request<GetOccupancyRequest>,
    ) -> Result<Response<GetOccupancyResponse>, Status> {
        let request = request.into_inner();
        self.with_session(request.session_id, |session, config| {
            Ok(occupancy_response(session, config))
        })
        .await
        .map(Response::new)
    }

    async fn get_scene_graph(
        &self,
        request: Request<GetSceneGraphRequest>,
    ) -> Result<Response<GetSceneGraphResponse>, Status> {
        let request = request.into_inner();
        let (prompt, spark) = (request.include_prompt_form, request.include_spark_dsg);
        let omit_edges = request.omit_frontier_object_edges;
        self.with_session(request.session_id, move |session, _| {
            let mut graph = session.scene_graph()?;
            if omit_edges {
                graph = Arc::new(enrichment::without_frontier_object_edges(&graph));
            }
            Ok(GetSceneGraphResponse {
                prompt_form_json: if prompt {
                    prompt_form::to_json(&graph)
                } else {
                    String::new()
                },
                spark_dsg_json: if spark {
                    spark_dsg::to_json(&graph)
                } else {
                    String::new()
                },
                graph: Some(Arc::unwrap_or_clone(graph)),
            })
        })
        .await
        .map(Response::new)
    }

    async fn plan_path(
        &self,
        request: Request<PlanPathRequest>,
    ) -> Result<Response<PlanPathResponse>, Status> {
        let request = request.into_inner();
        let target = path_target(&request).map_err(status)?;
        self.with_session(request.session_id, move |session, config| {
            Ok(match session.plan_path(&target, config)? {
                PathOutcome::Found(path) => PlanPathResponse {
                    status: PathStatus::Found.into(),
                    poses: path.poses.into_iter().map(pose2d).collect(),
                    length_m: f64::from(path.length_m),
                },
                PathOutcome::Unreachable => PlanPathResponse {
                    status: PathStatus::Unreachable.into(),
                    ..PlanPathResponse::default()
                },
            })
        })
        .await
        .map(Response::new)
    }

    async fn set_room_labels(
        &self,
        request: Request<SetRoomLabelsRequest>,
    ) -> Result<Response<SetRoomLabelsResponse>, Status> {
        let request = request.into_inner();
        let labels: Vec<(String, String)> = request
            .labels
            .into_iter()
            .map(|label| (label.room_id, label.label))
            .collect();
        self.with_session(request.session_id, move |session, _| {
            Ok(SetRoomLabelsResponse {
                graph_version: session.set_room_labels(&labels)?,
            })
        })
        .await
        .map(Response::new)
    }

    async fn render_top_down(
        &self,
        request: Request<RenderTopDownRequest>,
    ) -> Result<Response<RenderTopDownResponse>, Status> {
        let request = request.into_inner();
        let pixels_per_m = match request.pixels_per_m {
            0.0 => render::DEFAULT_PIXELS_PER_M,
            p if p.is_finite() && p > 0.0 => p as f32,
            p => {
                return Err(status(MapError::InvalidRequest {
                    field: "pixels_per_m".into(),
                    reason: format!("{p} is not a positive number"),
                }));
            }
        };
        self.with_session(request.session_id, move |session, _| {
            // The scene graph's picture (rooms, objects, frontier links) once it has a layout;
            // the occupancy picture before.
            if let Some(png) = session.render_scene_graph() {
                let png = png?;
                let (width, height) = png_size(&png);
                return Ok(RenderTopDownResponse {
                    image: Some(v1::EncodedImage {
                        mime_type: "image/png".into(),
                        data: png.into(),
                        width,
                        height,
                    }),
                });
            }
            let top_down = render_top_down(session, pixels_per_m).map_err(|error| {
                MapError::InvalidRequest {
                    field: "pixels_per_m".into(),
                    reason: format!("cannot encode the image: {error}"),
                }
            })?;
            Ok(RenderTopDownResponse {
                image: Some(v1::EncodedImage {
                    mime_type: "image/png".into(),
                    data: top_down.png.into(),
                    width: top_down.width,
                    height: top_down.height,
                }),
            })
        })
        .await
        .map(Response::new)
    }

    async fn list_map_sessions(
        &self,
        _request: Request<ListMapSessionsRequest>,
    ) -> Result<Response<ListMapSessionsResponse>, Status> {
        Ok(Response::new(ListMapSessionsResponse {
            session_ids: self.store.list(),
        }))
    }

    async fn delete_map_session(
        &self,
        request: Request<DeleteMapSessionRequest>,
    ) -> Result<Response<DeleteMapSessionResponse>, Status> {
        self.store
            .delete(&request.into_inner().session_id)
            .map_err(status)?;
        Ok(Response::new(DeleteMapSessionResponse {}))
    }
}
