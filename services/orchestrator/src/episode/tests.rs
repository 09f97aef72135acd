//! The loop's helpers, and the loop itself against in-memory fakes of the four services.

use std::collections::BTreeMap;

use grapheqa_proto::v1::{
    AgentNode, FrontierNode, GotoFrontierStep, ObjectNode, PlannerDecision, PlannerStep, RoomNode,
    SceneGraph, Vec3, planner_step,
};

use super::{
    act::{step_target, unvisited_frontiers_nearest_first},
    graph::{agent_position_line, agent_state_line, rooms_to_label},
    is_terminal,
};

fn graph() -> SceneGraph {
    SceneGraph {
        rooms: vec![
            RoomNode {
                id: "room_0".into(),
                label: "kitchen".into(),
                ..Default::default()
            },
            RoomNode {
                id: "room_1".into(),
                ..Default::default()
            },
        ],
        objects: vec![
            ObjectNode {
                id: "object_1".into(),
                label: "stove".into(),
                room_id: "room_0".into(),
                ..Default::default()
            },
            ObjectNode {
                id: "object_2".into(),
                label: "bed".into(),
                room_id: "room_1".into(),
                ..Default::default()
            },
        ],
        agent: Some(AgentNode {
            position: Some(Vec3 {
                x: 1.234,
                y: -2.0,
                z: 0.0,
            }),
            room_id: "room_0".into(),
            ..Default::default()
        }),
        ..Default::default()
    }
}

#[test]
fn terminates_on_the_flag_or_above_the_threshold() {
    let decision = |is_confident, confidence_level| PlannerDecision {
        is_confident,
        confidence_level,
        ..Default::default()
    };
    assert!(is_terminal(&decision(true, 0.1), 0.9));
    assert!(is_terminal(&decision(false, 0.91), 0.9));
    // Strictly above, as the paper states.
    assert!(!is_terminal(&decision(false, 0.9), 0.9));
    assert!(!is_terminal(&decision(false, 0.5), 0.9));
}

#[test]
fn agent_state_names_node_position_and_room() {
    assert_eq!(
        agent_state_line(&graph()),
        "The agent is currently at node agent at position [1.23, -2.00, 0.00] in room room_0 kitchen"
    );
    assert_eq!(
        agent_state_line(&SceneGraph::default()),
        "The agent's position is not known yet."
    );
}

#[test]
fn only_new_or_changed_rooms_are_relabelled() {
    let graph = graph();
    let first = rooms_to_label(&graph, &BTreeMap::new());
    assert_eq!(first.len(), 2);
    let mut labelled = BTreeMap::new();
    labelled.insert("room_0".to_string(), vec!["stove".to_string()]);
    labelled.insert("room_1".to_string(), vec!["bed".to_string()]);
    // room_1 still has no label in the graph, so it is asked again; room_0 is settled.
    let again = rooms_to_label(&graph, &labelled);
    assert_eq!(
        again.iter().map(|r| r.room_id.as_str()).collect::<Vec<_>>(),
        ["room_1"]
    );
    labelled.insert("room_0".to_string(), vec!["fridge".to_string()]);
    let changed = rooms_to_label(&graph, &labelled);
    assert!(changed.iter().any(|r| r.room_id == "room_0"));
}

#[test]
fn map_first_goes_to_the_nearest_frontier_not_yet_visited() {
    let at = |x: f64, y: f64| Vec3 { x, y, z: 0.0 };
    let mut graph = graph();
    graph.frontiers = [(8.0, 2.0), (2.0, -1.0), (1.5, -2.5), (-4.0, 0.0)]
        .iter()
        .enumerate()
        .map(|(i, (x, y))| FrontierNode {
            id: format!("frontier_{i}"),
            position: Some(at(*x, *y)),
            ..Default::default()
        })
        .collect();
    let ids = |visited: &[Vec3]| -> Vec<String> {
        unvisited_frontiers_nearest_first(&graph, visited, 1.0)
            .iter()
            .map(|(step, _)| step_target(step).unwrap().to_owned())
            .collect()
    };
    // The agent stands at (1.23, -2.0): frontier_2 is 0.5 m away, frontier_1 1.3 m.
    assert_eq!(
        ids(&[]),
        ["frontier_2", "frontier_1", "frontier_3", "frontier_0"]
    );
    // A frontier within 1 m of one walked to counts as visited, whatever its id now is.
    assert_eq!(
        ids(&[at(1.4, -2.0)]),
        ["frontier_1", "frontier_3", "frontier_0"]
    );
    assert_eq!(
        agent_position_line(&graph),
        "The agent is currently at position [1.23, -2.00, 0.00]"
    );
}

#[test]
fn step_targets_are_the_chosen_node() {
    let step = PlannerStep {
        step: Some(planner_step::Step::GotoFrontier(GotoFrontierStep {
            frontier_id: "frontier_4".into(),
            explanation_frontier: String::new(),
        })),
    };
    assert_eq!(step_target(&step), Some("frontier_4"));
    assert_eq!(step_target(&PlannerStep::default()), None);
}

/// In-memory fakes of the four services, recording what the loop sends them.
pub(crate) mod fakes {
    use std::{
        collections::VecDeque,
        sync::{Arc, Mutex},
    };

    use grapheqa_proto::{
        ErrorCode, ServiceError,
        service::{Environment, Mapping, Memory, MessageStream, Planner, ServiceStream},
        v1::{
            AddFramesRequest, AddFramesResponse, CameraIntrinsics, CloseEnvironmentSessionRequest,
            DeleteMapSessionRequest, DeleteMemorySessionRequest, DepthEncoding, DepthImage,
            EncodedImage, ExecuteRequest, ExecuteResponse, FrontierNode, GetOccupancyRequest,
            GetOccupancyResponse, GetSceneGraphRequest, GetSceneGraphResponse, InstanceLabel,
            IntegrateRequest, IntegrateResponse, JudgeAnswerRequest, JudgeAnswerResponse,
            LabelRoomsRequest, LabelRoomsResponse, OccupancyGrid, PathStatus, PlanPathRequest,
            PlanPathResponse, PlanRequest, PlanResponse, PlannerDecision, Pose, Pose2D, Quaternion,
            RenderTopDownRequest, RenderTopDownResponse, ResetRequest, ResetResponse, RgbImage,
            RoomLabel, SceneGraph, ScoredFrame, SegmentationImage, SensorFrame,
            SetRoomLabelsRequest, SetRoomLabelsResponse, TopKRequest, TopKResponse, Vec2, Vec3,
            plan_path_request,
        },
    };
    use tokio_stream::StreamExt as _;

    use crate::Services;

    /// Everything the services were sent, in order.
    #[derive(Debug, Default)]
    pub(crate) struct Log {
        pub(crate) frames_integrated: usize,
        /// `floor_z_m` of every integrated frame's request.
        pub(crate) floors_integrated: Vec<Option<f64>>,
        pub(crate) frames_remembered: usize,
        pub(crate) graph_requests: Vec<GetSceneGraphRequest>,
        pub(crate) labelled: Vec<Vec<String>>,
        pub(crate) top_k_requests: Vec<TopKRequest>,
        pub(crate) plans: Vec<PlanRequest>,
        pub(crate) executed: Vec<usize>,
        pub(crate) freed: Vec<&'static str>,
    }

    pub(crate) type Shared = Arc<Mutex<Log>>;

    fn log(shared: &Shared) -> std::sync::MutexGuard<'_, Log> {
        shared.lock().unwrap()
    }

    /// A map of one graph; paths to every frontier and object, of `poses_per_path` poses.
    pub(crate) struct FakeMapping {
        pub(crate) log: Shared,
        pub(crate) graph: SceneGraph,
        pub(crate) poses_per_path: usize,
    }

    #[grapheqa_proto::service::async_trait]
    impl Mapping for FakeMapping {
        async fn integrate(
            &self,
            frames: MessageStream<IntegrateRequest>,
        ) -> Result<ServiceStream<IntegrateResponse>, ServiceError> {
            let shared = Arc::clone(&self.log);
            Ok(Box::pin(frames.map(move |request| {
                let mut log = log(&shared);
                log.frames_integrated += 1;
                log.floors_integrated.push(request.floor_z_m);
                Ok(IntegrateResponse {
                    frame_index: request.frame.map_or(0, |f| f.index),
                    ..Default::default()
                })
            })))
        }

        /// A 2×1 grid: one occupied cell, one navigable.
        async fn get_occupancy(
            &self,
            _: GetOccupancyRequest,
        ) -> Result<GetOccupancyResponse, ServiceError> {
            Ok(GetOccupancyResponse {
                grid: Some(OccupancyGrid {
                    cell_size_m: 0.5,
                    origin: Some(Vec2 { x: -1.0, y: 0.0 }),
                    width: 2,
                    height: 1,
                    cells: vec![3, 2].into(),
                    navigable: vec![0, 1].into(),
                }),
                ..Default::default()
            })
        }

        async fn get_scene_graph(
            &self,
            request: GetSceneGraphRequest,
        ) -> Result<GetSceneGraphResponse, ServiceError> {
            let prompt = request.include_prompt_form;
            log(&self.log).graph_requests.push(request);
            Ok(GetSceneGraphResponse {
                graph: Some(self.graph.clone()),
                prompt_form_json: if prompt {
                    "{\"rooms\":[]}".into()
                } else {
                    String::new()
                },
                spark_dsg_json: "{}".into(),
            })
        }

        async fn set_room_labels(
            &self,
            _: SetRoomLabelsRequest,
        ) -> Result<SetRoomLabelsResponse, ServiceError> {
            Ok(SetRoomLabelsResponse::default())
        }

        async fn plan_path(
            &self,
            request: PlanPathRequest,
        ) -> Result<PlanPathResponse, ServiceError> {
            let Some(plan_path_request::Target::NodeId(id)) = request.target else {
                return Err(ServiceError::invalid_field("target", "missing"));
            };
            let known = self.graph.frontiers.iter().any(|f| f.id == id)
                || self.graph.objects.iter().any(|o| o.id == id);
            if !known {
                return Err(ServiceError::node_not_found(id, "no such node"));
            }
            let poses = (0..self.poses_per_path)
                .map(|k| Pose2D {
                    x: 0.2 * (k + 1) as f64,
                    y: 0.0,
                    yaw_rad: 0.0,
                })
                .collect();
            Ok(PlanPathResponse {
                status: PathStatus::Found.into(),
                poses,
                ..Default::default()
            })
        }

        async fn render_top_down(
            &self,
            _: RenderTopDownRequest,
        ) -> Result<RenderTopDownResponse, ServiceError> {
            Err(ServiceError::new(
                ErrorCode::Unimplemented,
                "no top-down in the fake",
            ))
        }

        async fn delete_map_session(&self, _: DeleteMapSessionRequest) -> Result<(), ServiceError> {
            log(&self.log).freed.push("mapping");
            Ok(())
        }

        async fn list_map_sessions(&self) -> Result<Vec<String>, ServiceError> {
            Err(unused("ListMapSessions"))
        }
    }

    /// A call the episode loop never makes.
    fn unused(rpc: &str) -> ServiceError {
        ServiceError::new(
            ErrorCode::Unimplemented,
            format!("the loop does not call {rpc}"),
        )
    }

    pub(crate) struct FakeMemory {
        pub(crate) log: Shared,
        /// Refuse queries with `SESSION_NOT_FOUND`, as a memory whose session expired or was
        /// deleted behind the episode's back.
        pub(crate) lost_session: bool,
    }

    fn ranked(name: &str) -> ScoredFrame {
        ScoredFrame {
            image: Some(EncodedImage {
                mime_type: "image/png".into(),
                data: name.as_bytes().to_vec().into(),
                ..Default::default()
            }),
            ..Default::default()
        }
    }

    #[grapheqa_proto::service::async_trait]
    impl Memory for FakeMemory {
        async fn add_frames(
            &self,
            mut frames: MessageStream<AddFramesRequest>,
        ) -> Result<AddFramesResponse, ServiceError> {
            while frames.next().await.is_some() {
                log(&self.log).frames_remembered += 1;
            }
            Ok(AddFramesResponse::default())
        }

        async fn top_k(&self, request: TopKRequest) -> Result<TopKResponse, ServiceError> {
            if self.lost_session {
                return Err(ServiceError::session_not_found(
                    &request.session_id,
                    format!("no memory session {:?}", request.session_id),
                ));
            }
            let k = request.k as usize;
            log(&self.log).top_k_requests.push(request);
            Ok(TopKResponse {
                frames: (0..k).map(|i| ranked(&format!("top_{i}"))).collect(),
                current_view: Some(ranked("current")),
                ..Default::default()
            })
        }

        async fn delete_memory_session(
            &self,
            _: DeleteMemorySessionRequest,
        ) -> Result<(), ServiceError> {
            log(&self.log).freed.push("memory");
            Ok(())
        }

        async fn list_memory_sessions(&self) -> Result<Vec<String>, ServiceError> {
            Err(unused("ListMemorySessions"))
        }
    }

    /// Answers with its script, one decision per `Plan`; past the script it never answers, as
    /// a model that hangs.
    pub(crate) struct FakePlanner {
        pub(crate) log: Shared,
        pub(crate) script: Mutex<VecDeque<Result<PlannerDecision, ServiceError>>>,
    }

    #[grapheqa_proto::service::async_trait]
    impl Planner for FakePlanner {
        async fn plan(&self, request: PlanRequest) -> Result<PlanResponse, ServiceError> {
            log(&self.log).plans.push(request);
            let next = self.script.lock().unwrap().pop_front();
            let Some(next) = next else {
                return std::future::pending().await;
            };
            Ok(PlanResponse {
                decision: Some(next?),
                ..Default::default()
            })
        }

        async fn label_rooms(
            &self,
            request: LabelRoomsRequest,
        ) -> Result<LabelRoomsResponse, ServiceError> {
            let rooms: Vec<String> = request.rooms.iter().map(|r| r.room_id.clone()).collect();
            log(&self.log).labelled.push(rooms);
            Ok(LabelRoomsResponse {
                labels: request
                    .rooms
                    .into_iter()
                    .map(|room| RoomLabel {
                        room_id: room.room_id,
                        label: "kitchen".into(),
                    })
                    .collect(),
                ..Default::default()
            })
        }

        async fn judge_answer(
            &self,
            _: JudgeAnswerRequest,
        ) -> Result<JudgeAnswerResponse, ServiceError> {
            Err(unused("JudgeAnswer"))
        }
    }

    /// Frames at every pose, 0.2 m apart; refuses `poses[refuse_at]` when a walk reaches it.
    pub(crate) struct FakeEnvironment {
        pub(crate) log: Shared,
        pub(crate) refuse_at: Option<usize>,
    }

    /// The height of the fake environment's floor.
    pub(crate) const FAKE_FLOOR_Z_M: f64 = 1.3;
    /// Where the fake environment says its start came from.
    pub(crate) const FAKE_START_SOURCE: &str = "the fake's start pose";

    /// The fake camera's frames: 4×2 pixels.
    pub(crate) const FAKE_FRAME_SIZE: (u32, u32) = (4, 2);

    /// A 4×2 RGB-D-segmented frame whose camera stands `index` metres along +x, facing +x
    /// (optical z), its pixels and depth derived from `index`.
    pub(crate) fn frame(index: u64) -> SensorFrame {
        let (w, h) = FAKE_FRAME_SIZE;
        let pixels = (w * h) as u64;
        let rgb: Vec<u8> = (0..pixels * 3)
            .map(|i| ((index * 7 + i) % 256) as u8)
            .collect();
        let depth: Vec<u8> = (0..pixels)
            .flat_map(|i| ((500 + 100 * index + i) as u16).to_le_bytes())
            .collect();
        let ids: Vec<u8> = (0..pixels)
            .flat_map(|i| u32::from(i % 2 == 1).to_le_bytes())
            .collect();
        // Camera to world: optical z along world +x, optical x along world -y, y along -z.
        SensorFrame {
            index,
            timestamp_ns: 1_000 + index as i64,
            world_from_camera: Some(Pose {
                translation: Some(Vec3 {
                    x: index as f64,
                    y: 0.5,
                    z: 1.5,
                }),
                rotation: Some(Quaternion {
                    w: 0.5,
                    x: -0.5,
                    y: 0.5,
                    z: -0.5,
                }),
            }),
            intrinsics: Some(CameraIntrinsics {
                width: w,
                height: h,
                fx: 2.5,
                fy: 2.5,
                cx: 2.0,
                cy: 1.0,
            }),
            rgb: Some(RgbImage {
                width: w,
                height: h,
                data: rgb.into(),
            }),
            depth: Some(DepthImage {
                width: w,
                height: h,
                encoding: DepthEncoding::U16Mm.into(),
                data: depth.into(),
            }),
            segmentation: Some(SegmentationImage {
                width: w,
                height: h,
                data: ids.into(),
                labels: vec![InstanceLabel {
                    instance_id: 1,
                    label: "chair".into(),
                    score: 0.0,
                }],
            }),
            agent_pose: None,
        }
    }

    #[grapheqa_proto::service::async_trait]
    impl Environment for FakeEnvironment {
        async fn reset(
            &self,
            request: ResetRequest,
        ) -> Result<ServiceStream<ResetResponse>, ServiceError> {
            let frames: Vec<_> = (0..2)
                .map(|i| {
                    Ok(ResetResponse {
                        session_id: request.session_id.clone(),
                        frame: Some(frame(i)),
                        floor_z_m: Some(FAKE_FLOOR_Z_M),
                        start_source: FAKE_START_SOURCE.into(),
                    })
                })
                .collect();
            Ok(Box::pin(tokio_stream::iter(frames)))
        }

        async fn execute(
            &self,
            request: ExecuteRequest,
        ) -> Result<ServiceStream<ExecuteResponse>, ServiceError> {
            if let Some(index) = self.refuse_at.filter(|i| *i < request.poses.len()) {
                return Err(ServiceError::pose_refused(
                    index,
                    format!("poses[{index}]: collides with a wall"),
                ));
            }
            log(&self.log).executed.push(request.poses.len());
            let frames: Vec<_> = (0..request.poses.len())
                .map(|k| {
                    Ok(ExecuteResponse {
                        frame: Some(frame(k as u64)),
                        distance_m: 0.2 * (k + 1) as f64,
                    })
                })
                .collect();
            Ok(Box::pin(tokio_stream::iter(frames)))
        }

        async fn close_environment_session(
            &self,
            _: CloseEnvironmentSessionRequest,
        ) -> Result<(), ServiceError> {
            log(&self.log).freed.push("environment");
            Ok(())
        }
    }

    /// The helpers' graph with two frontiers 6 m apart.
    pub(crate) fn house() -> SceneGraph {
        let mut graph = super::graph();
        graph.frontiers = [("frontier_0", 3.0), ("frontier_1", -3.0)]
            .iter()
            .map(|(id, x)| FrontierNode {
                id: (*id).into(),
                position: Some(Vec3 {
                    x: *x,
                    y: 0.0,
                    z: 0.0,
                }),
                ..Default::default()
            })
            .collect();
        graph
    }

    /// The four fakes over `graph`, sharing one log.
    pub(crate) fn services(
        graph: SceneGraph,
        script: Vec<Result<PlannerDecision, ServiceError>>,
        refuse_at: Option<usize>,
    ) -> (Services, Shared) {
        let log = Shared::default();
        let services = Services {
            mapping: Arc::new(FakeMapping {
                log: Arc::clone(&log),
                graph,
                poses_per_path: 5,
            }),
            memory: Arc::new(FakeMemory {
                log: Arc::clone(&log),
                lost_session: false,
            }),
            planner: Arc::new(FakePlanner {
                log: Arc::clone(&log),
                script: Mutex::new(script.into()),
            }),
            environment: Arc::new(FakeEnvironment {
                log: Arc::clone(&log),
                refuse_at,
            }),
            perception: None,
        };
        (services, log)
    }
}

/// The loop against the fakes: termination, failure stages, partial walks, variants.
mod episode_loop {
    use std::sync::Arc;

    use grapheqa_proto::{
        ERROR_DOMAIN, ErrorCode, ErrorDetail, ServiceError,
        v1::{
            EpisodeResult, GotoFrontierStep, PlannerDecision, PlannerStep, RunEpisodeRequest,
            Variant, planner_step,
        },
    };
    use std::path::{Path, PathBuf};
    use tonic::Code;

    use tokio::sync::mpsc;

    use super::fakes::{self, Shared};
    use crate::{
        Episode, EpisodeError, EventSink, FrameRecordConfig, LoopConfig, OrchestratorConfig,
        RecordWriter, Registry, Services, Stage,
    };

    fn decision(confident: bool, confidence: f64, target: Option<&str>) -> PlannerDecision {
        PlannerDecision {
            answer: "A".into(),
            is_confident: confident,
            confidence_level: confidence,
            steps: target
                .map(|id| PlannerStep {
                    step: Some(planner_step::Step::GotoFrontier(GotoFrontierStep {
                        frontier_id: id.into(),
                        explanation_frontier: "unexplored".into(),
                    })),
                })
                .into_iter()
                .collect(),
            ..Default::default()
        }
    }

    fn explore() -> Result<PlannerDecision, ServiceError> {
        Ok(decision(false, 0.5, Some("frontier_0")))
    }

    fn params(max_steps: u32) -> LoopConfig {
        LoopConfig {
            max_steps,
            ..OrchestratorConfig::default().episode
        }
    }

    struct Run {
        outcome: Result<(), EpisodeError>,
        result: EpisodeResult,
        log: Shared,
        /// The finished record, and the directory that holds it.
        record: PathBuf,
        _records: tempfile::TempDir,
    }

    async fn run_with(
        script: Vec<Result<PlannerDecision, ServiceError>>,
        refuse_at: Option<usize>,
        variant: Variant,
        params: LoopConfig,
    ) -> Run {
        run_keeping(script, refuse_at, variant, params, Default::default()).await
    }

    async fn run_keeping(
        script: Vec<Result<PlannerDecision, ServiceError>>,
        refuse_at: Option<usize>,
        variant: Variant,
        params: LoopConfig,
        frames: FrameRecordConfig,
    ) -> Run {
        let (services, log) = fakes::services(fakes::house(), script, refuse_at);
        run_on(services, log, variant, params, frames).await
    }

    async fn run_on(
        services: Services,
        log: Shared,
        variant: Variant,
        params: LoopConfig,
        frames: FrameRecordConfig,
    ) -> Run {
        let records = tempfile::tempdir().unwrap();
        let record = RecordWriter::create(records.path(), "ep-fake")
            .await
            .unwrap()
            .keeping_frames(frames);
        let (events, _client) = mpsc::channel(1024);
        let sink = EventSink::new("ep-fake".into(), events, Arc::new(Registry::new(4)));
        let request = RunEpisodeRequest {
            question: "Is there a stove in the kitchen?".into(),
            choices: vec!["Yes".into(), "No".into()],
            answer_key: "A".into(),
            ..Default::default()
        };
        let mut episode = Episode::new(
            "ep-fake".into(),
            request,
            params,
            variant,
            services,
            record,
            sink,
        );
        let outcome = episode.run().await;
        let result = episode.result();
        let record = episode.finish().await.finish().await.unwrap();
        Run {
            outcome,
            result,
            log,
            record,
            _records: records,
        }
    }

    async fn run(script: Vec<Result<PlannerDecision, ServiceError>>) -> Run {
        run_with(script, None, Variant::Full, params(20)).await
    }

    #[tokio::test]
    async fn a_confident_planner_ends_the_episode_without_walking() {
        let run = run(vec![Ok(decision(true, 0.2, Some("frontier_0")))]).await;
        run.outcome.unwrap();
        assert_eq!(run.result.planning_steps, 1);
        assert!(run.result.confident);
        assert_eq!(run.result.answer, "A");
        let log = run.log.lock().unwrap();
        assert!(log.executed.is_empty(), "{log:?}");
        // Every session is freed however the episode ends.
        assert_eq!(log.freed, ["mapping", "memory", "environment"]);
    }

    #[tokio::test]
    async fn confidence_strictly_above_the_threshold_ends_the_episode() {
        let run = run(vec![
            Ok(decision(false, 0.9, Some("frontier_0"))),
            Ok(decision(false, 0.91, Some("frontier_0"))),
        ])
        .await;
        run.outcome.unwrap();
        // 0.9 is not above 0.9: the first step walks, the second ends.
        assert_eq!(run.result.planning_steps, 2);
        assert!(run.result.confident);
        assert_eq!(run.log.lock().unwrap().executed, [5]);
    }

    #[tokio::test]
    async fn the_step_budget_ends_an_unconfident_episode() {
        let run = run_with(
            vec![explore(), explore(), explore()],
            None,
            Variant::Full,
            params(3),
        )
        .await;
        run.outcome.unwrap();
        assert_eq!(run.result.planning_steps, 3);
        assert!(!run.result.confident);
        let log = run.log.lock().unwrap();
        // No walk after the last plan: nothing would plan on it.
        assert_eq!(log.executed, [5, 5]);
        // Each plan carries the history of the steps before it.
        let history: Vec<usize> = log.plans.iter().map(|p| p.history.len()).collect();
        assert_eq!(history, [0, 1, 2]);
        // 2 reset frames and 2 walks of 5 poses, into mapping and memory alike.
        assert_eq!((log.frames_integrated, log.frames_remembered), (12, 12));
        // The environment's floor goes to mapping with the reset frames that open its session.
        let mut floors = vec![None; 12];
        floors[..2].fill(Some(fakes::FAKE_FLOOR_Z_M));
        assert_eq!(log.floors_integrated, floors);
        // The result says where the environment's start came from.
        assert_eq!(run.result.start_source, fakes::FAKE_START_SOURCE);
        // The trajectory is the two planned walks of 1 m each, nothing after.
        assert!((run.result.trajectory_length_m - 2.0).abs() < 1e-9);
    }

    #[tokio::test]
    async fn a_planner_failure_fails_the_planner_stage_with_its_code() {
        let down = ServiceError::new(ErrorCode::Unavailable, "model API down");
        let run = run(vec![explore(), Err(down.clone())]).await;
        let error = run.outcome.unwrap_err();
        assert_eq!(error.stage, Stage::Planner);
        assert_eq!(error.error, down);
        assert_eq!(error.message(), "Unavailable: model API down");
        // The partial result keeps the step that was taken.
        assert_eq!(run.result.planning_steps, 1);
        assert_eq!(run.log.lock().unwrap().freed.len(), 3);
    }

    #[tokio::test]
    async fn a_refused_pose_truncates_the_walk_to_the_poses_before_it() {
        let run = run_with(
            vec![explore(), Ok(decision(true, 1.0, None))],
            Some(3),
            Variant::Full,
            params(20),
        )
        .await;
        run.outcome.unwrap();
        assert_eq!(run.log.lock().unwrap().executed, [3]);
        assert!((run.result.trajectory_length_m - 0.6).abs() < 1e-9);

        // A refusal of the first pose leaves nothing to walk: the environment stage fails,
        // with the typed detail.
        let run = run_with(vec![explore()], Some(0), Variant::Full, params(20)).await;
        let error = run.outcome.unwrap_err();
        assert_eq!(error.stage, Stage::Environment);
        assert_eq!(
            error.error.detail(),
            Some(&ErrorDetail::PoseRefused { index: 0 })
        );
    }

    #[tokio::test]
    async fn a_refused_first_pose_fails_the_episode_with_the_environments_code_and_detail() {
        let run = run_with(vec![explore()], Some(0), Variant::Full, params(20)).await;
        let failed = run.outcome.unwrap_err().event(run.result.clone());
        assert_eq!(failed.stage, "environment");
        assert_eq!(failed.partial, Some(run.result));
        let error = failed.error.unwrap();
        assert_eq!(error.code, Code::InvalidArgument as i32);
        assert_eq!(
            (error.reason.as_str(), error.domain.as_str()),
            ("POSE_REFUSED", ERROR_DOMAIN)
        );
        assert_eq!(error.metadata["index"], "0");
        assert_eq!(error.message, "poses[0]: collides with a wall");
        // The event's error reads back as the environment sent it.
        assert_eq!(ServiceError::from(error).refused_pose(), Some(0));
    }

    #[tokio::test]
    async fn a_lost_memory_session_fails_the_episode_with_session_not_found() {
        let (mut services, log) = fakes::services(fakes::house(), vec![explore()], None);
        services.memory = Arc::new(fakes::FakeMemory {
            log: Arc::clone(&log),
            lost_session: true,
        });
        let run = run_on(services, log, Variant::Full, params(20), Default::default()).await;
        let error = run.outcome.unwrap_err();
        assert_eq!(error.stage, Stage::Memory);
        let failed = error.event(run.result.clone());
        assert_eq!(failed.stage, "memory");
        let error = failed.error.unwrap();
        assert_eq!(error.code, Code::NotFound as i32);
        assert_eq!(error.reason, "SESSION_NOT_FOUND");
        assert_eq!(error.metadata["session_id"], "ep-fake");
        // Nothing was planned on; the sessions are still freed.
        assert_eq!(run.result.planning_steps, 0);
        assert_eq!(run.log.lock().unwrap().freed.len(), 3);
    }

    /// What the first plan of `variant` was sent: graph shown, prompt form, images, and the
    /// scene-graph request.
    async fn first_plan(variant: Variant) -> (Shared, Run) {
        let run = run_with(
            vec![explore(), Ok(decision(true, 1.0, None))],
            None,
            variant,
            params(20),
        )
        .await;
        (Arc::clone(&run.log), run)
    }

    #[tokio::test]
    async fn each_variant_sends_the_planner_what_the_paper_gives_it() {
        let (log, run) = first_plan(Variant::Full).await;
        run.outcome.unwrap();
        {
            let log = log.lock().unwrap();
            let plan = &log.plans[0];
            assert!(plan.scene_graph.is_some() && !plan.scene_graph_prompt.is_empty());
            // K = 2 top frames, then the current view.
            assert_eq!(plan.images.len(), 3);
            assert_eq!(plan.images[2].data.as_ref(), b"current");
            assert!(!log.graph_requests[0].omit_frontier_object_edges);
            assert!(
                !log.labelled.is_empty(),
                "rooms are labelled for the planner"
            );
        }

        let (log, run) = first_plan(Variant::SceneGraphOnly).await;
        run.outcome.unwrap();
        {
            let log = log.lock().unwrap();
            assert!(log.plans[0].scene_graph.is_some());
            assert!(log.plans[0].images.is_empty());
            assert!(log.top_k_requests.is_empty(), "memory is not asked");
        }

        let (log, run) = first_plan(Variant::VisionOnly).await;
        run.outcome.unwrap();
        {
            let log = log.lock().unwrap();
            let plan = &log.plans[0];
            assert!(plan.scene_graph.is_none() && plan.scene_graph_prompt.is_empty());
            assert_eq!(plan.images.len(), 3);
            assert!(log.labelled.is_empty(), "no rooms labelled without a graph");
            // The state line has no graph terms, and a random frontier was walked to.
            let state = &log.plans[1].history[0].agent_state;
            assert!(
                state.starts_with("The agent is currently at position"),
                "{state}"
            );
            assert_eq!(log.executed, [5]);
        }

        let (log, run) = first_plan(Variant::NoEnrichment).await;
        run.outcome.unwrap();
        assert!(log.lock().unwrap().graph_requests[0].omit_frontier_object_edges);

        let (log, run) = first_plan(Variant::CurrentView).await;
        run.outcome.unwrap();
        {
            let log = log.lock().unwrap();
            assert_eq!(log.top_k_requests[0].k, 1);
            let images = &log.plans[0].images;
            assert_eq!(images.len(), 1);
            assert_eq!(images[0].data.as_ref(), b"current");
        }

        let (log, run) = first_plan(Variant::MapFirst).await;
        run.outcome.unwrap();
        {
            let log = log.lock().unwrap();
            // Both frontiers are walked to before the first plan, then the planner's step.
            assert_eq!(log.executed, [5, 5, 5]);
            assert!(
                !log.graph_requests[0].include_spark_dsg,
                "a mapping query, not a step"
            );
            assert!(log.plans[0].scene_graph.is_some());
        }
    }

    fn json(path: &Path) -> serde_json::Value {
        serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap_or_else(|e| {
            panic!("{}: {e}", path.display());
        })
    }

    #[tokio::test]
    async fn the_record_keeps_every_frame_the_environment_sent_with_its_camera() {
        let every = FrameRecordConfig {
            every_n: 1,
            downscale: 1,
        };
        let run = run_keeping(
            vec![explore(), explore(), explore()],
            None,
            Variant::Full,
            params(3),
            every,
        )
        .await;
        run.outcome.unwrap();
        // 2 reset frames, then two walks of 5: what the environment sent, in order.
        let sent: Vec<(u64, u32)> = [0, 1]
            .into_iter()
            .map(|i| (i, 0))
            .chain((0..5).map(|i| (i, 1)))
            .chain((0..5).map(|i| (i, 2)))
            .collect();
        let listing = json(&run.record.join("frames.json"));
        assert_eq!(listing["delivered"], 12);
        let kept = listing["kept"].as_array().unwrap();
        assert_eq!(kept.len(), sent.len());
        for (sequence, (entry, (index, steps))) in kept.iter().zip(&sent).enumerate() {
            assert_eq!(entry["sequence"], sequence);
            assert_eq!(entry["index"], *index);
            assert_eq!(entry["planningSteps"], *steps);
            let dir = run.record.join(entry["dir"].as_str().unwrap());
            assert_eq!(dir, run.record.join(format!("frames/{sequence:05}")));
            let expected = fakes::frame(*index);
            let meta = json(&dir.join("frame.json"));
            let k = expected.intrinsics.unwrap();
            assert_eq!(
                meta["intrinsics"],
                serde_json::json!({"width": k.width, "height": k.height, "fx": k.fx,
                    "fy": k.fy, "cx": k.cx, "cy": k.cy})
            );
            assert_eq!(
                meta["worldFromCamera"],
                serde_json::json!(expected.world_from_camera)
            );
            assert_eq!(meta["timestampNs"], expected.timestamp_ns);
            let rgb = image::open(dir.join("rgb.png")).unwrap().into_rgb8();
            assert_eq!(rgb.as_raw(), &expected.rgb.unwrap().data.to_vec());
            let depth = image::open(dir.join("depth.png")).unwrap().into_luma16();
            let sent_mm: Vec<u16> = expected
                .depth
                .unwrap()
                .data
                .chunks_exact(2)
                .map(|b| u16::from_le_bytes([b[0], b[1]]))
                .collect();
            assert_eq!(depth.as_raw(), &sent_mm);
            let segmentation = image::open(dir.join("segmentation.png"))
                .unwrap()
                .into_luma16();
            assert_eq!(segmentation.as_raw(), &[0, 1, 0, 1, 0, 1, 0, 1]);
            assert_eq!(meta["segmentation"]["labels"][0]["label"], "chair");
        }
        // Every planning step has its occupancy map; each walked step its planned path.
        for step in 0..3 {
            let dir = run.record.join(format!("steps/{step:02}"));
            let occupancy = image::open(dir.join("occupancy.png")).unwrap().into_luma8();
            assert_eq!(occupancy.dimensions(), (2, 1));
            assert_eq!(json(&dir.join("occupancy.json"))["cellSizeM"], 0.5);
            let path = dir.join("path.json");
            assert_eq!(path.is_file(), step < 2, "steps/{step:02}/path.json");
        }
        let path = json(&run.record.join("steps/00/path.json"));
        assert_eq!(path["targetId"], "frontier_0");
        let xs: Vec<f64> = path["poses"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["x"].as_f64().unwrap())
            .collect();
        assert_eq!(xs, [0.2, 0.4, 0.6000000000000001, 0.8, 1.0]);
    }

    #[tokio::test]
    async fn every_nth_frame_is_kept_at_the_configured_resolution_or_none() {
        let run = run_keeping(
            vec![explore(), explore()],
            None,
            Variant::Full,
            params(2),
            FrameRecordConfig {
                every_n: 3,
                downscale: 2,
            },
        )
        .await;
        run.outcome.unwrap();
        let listing = json(&run.record.join("frames.json"));
        // 2 reset frames and one walk of 5: sequences 0, 3, 6.
        assert_eq!(listing["delivered"], 7);
        let sequences: Vec<u64> = listing["kept"]
            .as_array()
            .unwrap()
            .iter()
            .map(|k| k["sequence"].as_u64().unwrap())
            .collect();
        assert_eq!(sequences, [0, 3, 6]);
        let meta = json(&run.record.join("frames/00003/frame.json"));
        assert_eq!(meta["intrinsics"]["width"], 2);
        assert_eq!(meta["intrinsics"]["fx"], 1.25);
        let rgb = image::open(run.record.join("frames/00003/rgb.png")).unwrap();
        assert_eq!((rgb.width(), rgb.height()), (2, 1));

        let none = run_keeping(
            vec![explore(), explore()],
            None,
            Variant::Full,
            params(2),
            FrameRecordConfig {
                every_n: 0,
                downscale: 1,
            },
        )
        .await;
        none.outcome.unwrap();
        assert_eq!(
            json(&none.record.join("frames.json"))["kept"],
            serde_json::json!([])
        );
        assert!(!none.record.join("frames").exists());
    }
}
