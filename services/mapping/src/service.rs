//! The mapping service in this process: [`LocalMapping`] implements
//! [`grapheqa_proto::service::Mapping`] over the [`SessionStore`], converting wire messages and
//! running the CPU work on blocking threads. The gRPC edge ([`crate::server`]) and in-process
//! callers both go through it, so each request is handled one way.
//!
//! `Integrate` answers with one acknowledgement per frame as soon as that frame is fused, with
//! its timings and map counts, so a sender sees per-frame latency and which frame failed. The
//! acknowledgements go through a small bounded channel: a sender that reads them is paced by
//! integration (back-pressure it can use to pace a robot or simulator).

use std::sync::Arc;
use std::time::Instant;

use grapheqa_core::BasePose;
use grapheqa_proto::geometry::vec3_from_proto;
use grapheqa_proto::service::{Mapping, MessageStream, ServiceStream, async_trait};
use grapheqa_proto::v1::{
    self, DeleteMapSessionRequest, GetOccupancyRequest, GetOccupancyResponse, GetSceneGraphRequest,
    GetSceneGraphResponse, IntegrateRequest, IntegrateResponse, MapCounts, PathStatus,
    PlanPathRequest, PlanPathResponse, RenderTopDownRequest, RenderTopDownResponse,
    SetRoomLabelsRequest, SetRoomLabelsResponse, plan_path_request::Target,
};
use grapheqa_proto::{Caller, ServiceError};
use grapheqa_scene_graph::{enrichment, prompt_form, spark_dsg};
use tokio::sync::mpsc;
use tokio_stream::StreamExt as _;
use tokio_stream::wrappers::ReceiverStream;

use crate::floor;
use crate::frame::Frame;
use crate::paths::PathOutcome;
use crate::render::{self, render_top_down};
use crate::session::{MapSession, PathTarget, SessionStore};
use crate::{MapError, MappingConfig};

/// The longest accepted path target node id, bytes.
const MAX_NODE_ID_BYTES: usize = 64;

/// Acks buffered per `Integrate` stream before integration waits for the caller to read.
const INTEGRATE_ACK_BUFFER: usize = 4;

/// The mapping service without gRPC: every session's map, seen as one caller's (anonymous
/// in-process; the gRPC edge takes [`Self::for_caller`] per request). Cloning is cheap (the
/// sessions are shared).
#[derive(Debug, Clone)]
pub struct LocalMapping {
    store: Arc<SessionStore>,
    caller: Caller,
}

impl LocalMapping {
    pub fn new(config: &MappingConfig) -> Self {
        Self {
            store: Arc::new(SessionStore::new(Arc::new(config.clone()))),
            caller: Caller::anonymous(),
        }
    }

    /// The same sessions as `caller` sees them: only its own, counted against its quota.
    pub fn for_caller(&self, caller: Caller) -> Self {
        Self {
            store: self.store.clone(),
            caller,
        }
    }

    /// The caller's live session ids, sorted.
    pub fn list_sessions(&self) -> Vec<String> {
        self.store.list(&self.caller)
    }

    /// Runs `work` on the session `session_id` on a blocking thread.
    async fn with_session<T: Send + 'static>(
        &self,
        session_id: String,
        work: impl FnOnce(&mut MapSession, &MappingConfig) -> Result<T, MapError> + Send + 'static,
    ) -> Result<T, ServiceError> {
        let (store, caller) = (self.store.clone(), self.caller.clone());
        blocking(move || store.with_session(&caller, &session_id, work)).await
    }
}

async fn blocking<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, MapError> + Send + 'static,
) -> Result<T, ServiceError> {
    tokio::task::spawn_blocking(work)
        .await
        .map_err(|error| ServiceError::internal(format!("mapping worker failed: {error}")))?
        .map_err(ServiceError::from)
}

/// Validates and fuses one request of a stream begun at `requested_at`; the frame is checked
/// before any session is created, and a session deleted since the stream began is not reopened
/// by it (a cancelled episode's frames still in flight when its sessions are freed).
fn integrate_one(
    store: &SessionStore,
    caller: &Caller,
    request: &IntegrateRequest,
    requested_at: Instant,
) -> Result<IntegrateResponse, MapError> {
    if request.session_id.is_empty() {
        return Err(MapError::InvalidRequest {
            field: "session_id".into(),
            reason: "is empty".into(),
        });
    }
    let frame = Frame::from_proto(request.frame.as_ref(), &store.config().world)?;
    let floor_z_m = floor::requested_floor(request.floor_z_m, store.config())?;
    let report =
        store.integrate_frame(caller, &request.session_id, &frame, floor_z_m, requested_at)?;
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

fn occupancy_response(session: &MapSession) -> GetOccupancyResponse {
    let grid = session.occupancy();
    let origin = grid.origin_m();
    let floor_z = f64::from(session.floor().z_m);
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
        floor: Some(session.floor().to_proto()),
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
        // Node ids are short (`object_12`); a long one is refused unechoed (issue 17: a 1 MiB
        // id echoed in the status broke the 16 KiB metadata limit).
        Some(Target::NodeId(id)) if id.len() > MAX_NODE_ID_BYTES => Err(MapError::InvalidRequest {
            field: "target.node_id".into(),
            reason: format!("{} bytes, more than {MAX_NODE_ID_BYTES}", id.len()),
        }),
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

#[async_trait]
impl Mapping for LocalMapping {
    async fn integrate(
        &self,
        mut frames: MessageStream<IntegrateRequest>,
    ) -> Result<ServiceStream<IntegrateResponse>, ServiceError> {
        let (acks, outbound) = mpsc::channel(INTEGRATE_ACK_BUFFER);
        let (store, caller) = (self.store.clone(), self.caller.clone());
        let began = Instant::now();
        tokio::spawn(async move {
            while let Some(request) = frames.next().await {
                let (store, caller) = (store.clone(), caller.clone());
                let ack = blocking(move || integrate_one(&store, &caller, &request, began)).await;
                // A refused frame ends the stream with its error; earlier frames stay fused.
                let refused = ack.is_err();
                if acks.send(ack).await.is_err() || refused {
                    break;
                }
            }
        });
        Ok(Box::pin(ReceiverStream::new(outbound)))
    }

    async fn get_occupancy(
        &self,
        request: GetOccupancyRequest,
    ) -> Result<GetOccupancyResponse, ServiceError> {
        self.with_session(request.session_id, |session, _| {
            Ok(occupancy_response(session))
        })
        .await
    }

    async fn get_scene_graph(
        &self,
        request: GetSceneGraphRequest,
    ) -> Result<GetSceneGraphResponse, ServiceError> {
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
    }

    /// Unknown rooms are refused and nothing changes.
    async fn set_room_labels(
        &self,
        request: SetRoomLabelsRequest,
    ) -> Result<SetRoomLabelsResponse, ServiceError> {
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
    }

    async fn plan_path(&self, request: PlanPathRequest) -> Result<PlanPathResponse, ServiceError> {
        let target = path_target(&request)?;
        self.with_session(request.session_id, move |session, config| {
            let (status, path) = match session.plan_path(&target, config)? {
                PathOutcome::Found(path) => (PathStatus::Found, path),
                PathOutcome::InView(path) => (PathStatus::InView, path),
                PathOutcome::Unreachable => {
                    return Ok(PlanPathResponse {
                        status: PathStatus::Unreachable.into(),
                        ..PlanPathResponse::default()
                    });
                }
            };
            Ok(PlanPathResponse {
                status: status.into(),
                poses: path.poses.into_iter().map(pose2d).collect(),
                length_m: f64::from(path.length_m),
            })
        })
        .await
    }

    async fn render_top_down(
        &self,
        request: RenderTopDownRequest,
    ) -> Result<RenderTopDownResponse, ServiceError> {
        let pixels_per_m = match request.pixels_per_m {
            0.0 => None,
            p if p.is_finite() && p > 0.0 => Some(p as f32),
            p => {
                return Err(MapError::InvalidRequest {
                    field: "pixels_per_m".into(),
                    reason: format!("{p} is not a positive number"),
                }
                .into());
            }
        };
        self.with_session(request.session_id, move |session, config| {
            // The scene graph's picture (rooms, objects, frontier links) once it has a layout;
            // the occupancy picture before.
            if let Some(png) = session.render_scene_graph(config) {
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
            let refused = |error: grapheqa_draw::DrawError| MapError::InvalidRequest {
                field: "pixels_per_m".into(),
                reason: format!("cannot draw the image: {error}"),
            };
            let view = render::view(session.occupancy(), pixels_per_m).map_err(refused)?;
            let (width, height) = render::image_size(&view).map_err(refused)?;
            session.check_render(width as usize * height as usize, config)?;
            let top_down = render_top_down(session, view).map_err(refused)?;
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
    }

    async fn delete_map_session(
        &self,
        request: DeleteMapSessionRequest,
    ) -> Result<(), ServiceError> {
        Ok(self.store.delete(&self.caller, &request.session_id)?)
    }

    async fn list_map_sessions(&self) -> Result<Vec<String>, ServiceError> {
        Ok(self.list_sessions())
    }
}

#[cfg(test)]
mod tests {
    use grapheqa_proto::{ErrorCode, ErrorDetail};

    use super::*;
    use crate::test_scene::{robot_camera, two_rooms};

    /// Frames turning on the spot at (1.5, 2) in the first of two rooms, facing the cabinet
    /// among them.
    fn look_around(session_id: &str, views: u64) -> Vec<IntegrateRequest> {
        let scene = two_rooms();
        (0..views)
            .map(|index| {
                let yaw = index as f32 * std::f32::consts::TAU / views as f32;
                IntegrateRequest {
                    session_id: session_id.into(),
                    frame: Some(scene.render(index, robot_camera(1.5, 2.0, yaw))),
                    floor_z_m: None,
                }
            })
            .collect()
    }

    async fn integrate(
        mapping: &dyn Mapping,
        requests: Vec<IntegrateRequest>,
    ) -> Vec<Result<IntegrateResponse, ServiceError>> {
        let acks = mapping
            .integrate(Box::pin(tokio_stream::iter(requests)))
            .await
            .unwrap();
        acks.collect().await
    }

    fn scene_graph_request(session_id: &str) -> GetSceneGraphRequest {
        GetSceneGraphRequest {
            session_id: session_id.into(),
            include_prompt_form: true,
            ..GetSceneGraphRequest::default()
        }
    }

    #[tokio::test]
    async fn frames_fused_through_the_trait_come_back_as_a_scene_graph() {
        let local = LocalMapping::new(&MappingConfig::default());
        let mapping: &dyn Mapping = &local;

        let acks = integrate(mapping, look_around("ep", 4)).await;
        let acked: Vec<u64> = acks
            .iter()
            .map(|a| a.as_ref().unwrap().frame_index)
            .collect();
        assert_eq!(acked, [0, 1, 2, 3], "one ack per frame, in order");
        let blocks = |ack: &Result<IntegrateResponse, ServiceError>| {
            ack.as_ref().unwrap().counts.as_ref().unwrap().blocks
        };
        assert!(blocks(&acks[3]) > blocks(&acks[0]), "the map grows");

        let response = mapping
            .get_scene_graph(scene_graph_request("ep"))
            .await
            .unwrap();
        let graph = response.graph.unwrap();
        let labels: Vec<&str> = graph.objects.iter().map(|o| o.label.as_str()).collect();
        assert!(labels.contains(&"cabinet"), "objects: {labels:?}");
        assert!(response.prompt_form_json.contains("cabinet"));
        assert!(response.spark_dsg_json.is_empty(), "not asked for");
        assert_eq!(local.list_sessions(), ["ep"]);

        mapping
            .delete_map_session(DeleteMapSessionRequest {
                session_id: "ep".into(),
            })
            .await
            .unwrap();
        assert!(local.list_sessions().is_empty());
    }

    #[tokio::test]
    async fn a_long_node_id_is_refused_without_echoing_it() {
        let local = LocalMapping::new(&MappingConfig::default());
        let error = local
            .plan_path(PlanPathRequest {
                session_id: "ep".into(),
                target: Some(Target::NodeId("x".repeat(1 << 20))),
            })
            .await
            .unwrap_err();
        assert_eq!(error.code(), ErrorCode::InvalidArgument, "{error}");
        assert_eq!(
            error.message(),
            "target.node_id: 1048576 bytes, more than 64"
        );
    }

    #[tokio::test]
    async fn an_unknown_session_is_not_found_with_its_id() {
        let local = LocalMapping::new(&MappingConfig::default());
        let mapping: &dyn Mapping = &local;
        let error = mapping
            .get_scene_graph(scene_graph_request("nowhere"))
            .await
            .unwrap_err();
        assert_eq!(error.code(), ErrorCode::NotFound, "{error}");
        assert_eq!(
            error.detail(),
            Some(&ErrorDetail::SessionNotFound {
                session_id: "nowhere".into()
            })
        );

        // A later frame of a session that was never started is refused, and ends the acks.
        let mut late = look_around("nowhere", 2);
        late.remove(0);
        let acks = integrate(mapping, late).await;
        assert_eq!(acks.len(), 1);
        let error = acks[0].as_ref().unwrap_err();
        assert_eq!(error.code(), ErrorCode::InvalidArgument, "{error}");
        assert_eq!(
            error.detail(),
            Some(&ErrorDetail::Field {
                field: "session_id".into()
            })
        );
    }
}
