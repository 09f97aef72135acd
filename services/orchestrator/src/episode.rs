//! One GraphEQA episode: reset, then per planning step the scene graph (rooms labelled), the
//! task-relevant frames, the planner's decision, and — unless the planner is confident — a path
//! to the chosen node executed in the environment with its frames streamed back through
//! mapping and memory (paper Fig. 2 and Section 3.4). The request's [`Variant`] removes inputs
//! or changes who explores (see [`crate::variant`]).

use std::{
    collections::BTreeMap,
    sync::Arc,
    time::{Duration, Instant, SystemTime, UNIX_EPOCH},
};

use grapheqa_proto::ServiceError;
use grapheqa_proto::v1::{
    CloseEnvironmentSessionRequest, DeleteMapSessionRequest, DeleteMemorySessionRequest,
    EncodedImage, EpisodeResult, ExecuteRequest, GetSceneGraphRequest, GetSceneGraphResponse,
    GotoFrontierStep, HistoryEntry, ImageLayout, LabelRoomsRequest, MapCounts, MapUpdated,
    PathStatus, PlanPathRequest, PlanRequest, PlanResponse, PlannerDecided, PlannerDecision,
    PlannerStep, Pose2D, RenderTopDownRequest, ResetRequest, RoomObjects, RunEpisodeRequest,
    RunEpisodeResponse, SceneGraph, SetRoomLabelsRequest, StageLatency, StepStarted, Task,
    TopKRequest, TrajectoryExecuted, Variant, Vec3,
    environment_service_client::EnvironmentServiceClient, plan_path_request, planner_step,
    run_episode_response::Event,
};
use rand::{SeedableRng as _, seq::SliceRandom as _};
use rand_chacha::ChaCha8Rng;
use tokio::sync::mpsc;
use tokio_stream::{Stream, StreamExt as _};
use tonic::transport::Channel;

use crate::{
    Deadlines, LoopConfig,
    frames::{self, EnvironmentItem, FanoutSummary},
    record::RecordWriter,
    registry::Registry,
    upstream::Upstream,
    variant::{Exploration, LoopInputs, stable_hash},
};

/// The pipeline stage an episode failed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    Environment,
    Mapping,
    Memory,
    Planner,
    Path,
    Record,
}

impl Stage {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Environment => "environment",
            Self::Mapping => "mapping",
            Self::Memory => "memory",
            Self::Planner => "planner",
            Self::Path => "path",
            Self::Record => "record",
        }
    }
}

impl std::fmt::Display for Stage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Why an episode stopped early: the stage, and the upstream service's error as it sent it
/// (code, message, typed detail).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{stage} failed: {}", self.message())]
pub struct EpisodeError {
    pub stage: Stage,
    pub error: ServiceError,
}

impl EpisodeError {
    pub fn new(stage: Stage, error: impl Into<ServiceError>) -> Self {
        Self {
            stage,
            error: error.into(),
        }
    }

    /// The episode record could not be written.
    pub fn record(message: impl Into<String>) -> Self {
        Self::new(Stage::Record, ServiceError::internal(message))
    }

    /// The code and the server's message, as the episode's failure event reports them.
    pub fn message(&self) -> String {
        format!("{:?}: {}", self.error.code(), self.error.message())
    }
}

/// Where an episode's events go: the client's stream and the registry, in order.
#[derive(Debug, Clone)]
pub struct EventSink {
    episode_id: String,
    client: mpsc::Sender<RunEpisodeResponse>,
    registry: Arc<Registry>,
}

impl EventSink {
    pub fn new(
        episode_id: String,
        client: mpsc::Sender<RunEpisodeResponse>,
        registry: Arc<Registry>,
    ) -> Self {
        Self {
            episode_id,
            client,
            registry,
        }
    }

    /// Records `event` and sends it to the client; a slow client slows the episode (bounded
    /// channel), a gone one is noticed by [`Self::closed`].
    pub async fn emit(&self, event: Event) {
        let timestamp_ns = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map_or(0, |d| i64::try_from(d.as_nanos()).unwrap_or(i64::MAX));
        let response = RunEpisodeResponse {
            episode_id: self.episode_id.clone(),
            timestamp_ns,
            event: Some(event),
        };
        self.registry.push_event(&self.episode_id, response.clone());
        let _client_gone = self.client.send(response).await;
    }

    /// Resolves when the client has dropped its stream (cancelled the episode).
    pub async fn closed(&self) {
        self.client.closed().await;
    }
}

/// Everything one episode needs; owned by its task.
pub struct Episode {
    pub id: String,
    request: RunEpisodeRequest,
    params: LoopConfig,
    inputs: LoopInputs,
    deadlines: Deadlines,
    upstream: Upstream,
    environment: EnvironmentServiceClient<Channel>,
    record: RecordWriter,
    events: EventSink,
    state: EpisodeState,
    /// Chooses GraphEQA-Vis's random frontiers; seeded from the request, so a rerun of the same
    /// request walks the same way.
    rng: ChaCha8Rng,
}

impl std::fmt::Debug for Episode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Episode")
            .field("id", &self.id)
            .finish_non_exhaustive()
    }
}

/// What the episode has reached; becomes the result (or the partial result of a failure).
#[derive(Debug, Default)]
struct EpisodeState {
    environment_session: Option<String>,
    planning_steps: u32,
    trajectory_length_m: f64,
    answer: String,
    confident: bool,
    prompt_tokens: u64,
    completion_tokens: u64,
    history: Vec<HistoryEntry>,
    /// Per room, the sorted object labels it was last labelled from.
    labelled_rooms: BTreeMap<String, Vec<String>>,
    last_counts: Option<MapCounts>,
    latencies: BTreeMap<&'static str, (f64, u32)>,
}

impl EpisodeState {
    fn time(&mut self, stage: &'static str, started: Instant) {
        let entry = self.latencies.entry(stage).or_default();
        entry.0 += started.elapsed().as_secs_f64() * 1e3;
        entry.1 += 1;
    }
}

/// The planner's decision ends the episode (paper: `is_confident` or confidence > 0.9).
pub fn is_terminal(decision: &PlannerDecision, confidence_threshold: f64) -> bool {
    decision.is_confident || decision.confidence_level > confidence_threshold
}

/// X_t of the paper: where the agent is, in the graph's terms.
pub fn agent_state_line(graph: &SceneGraph) -> String {
    let Some(agent) = &graph.agent else {
        return "The agent's position is not known yet.".into();
    };
    let position = agent
        .position
        .as_ref()
        .map(|p| format!("[{:.2}, {:.2}, {:.2}]", p.x, p.y, p.z))
        .unwrap_or_else(|| "unknown".into());
    let room = graph.rooms.iter().find(|room| room.id == agent.room_id);
    let room = match room {
        Some(room) if !room.label.is_empty() => format!("{} {}", room.id, room.label),
        Some(room) => room.id.clone(),
        None => "unknown".into(),
    };
    format!("The agent is currently at node agent at position {position} in room {room}")
}

/// X_t without the graph's terms, for a planner that is shown no scene graph (GraphEQA-Vis).
pub fn agent_position_line(graph: &SceneGraph) -> String {
    match graph.agent.as_ref().and_then(|a| a.position.as_ref()) {
        Some(p) => format!(
            "The agent is currently at position [{:.2}, {:.2}, {:.2}]",
            p.x, p.y, p.z
        ),
        None => "The agent's position is not known yet.".into(),
    }
}

/// A step to a frontier the loop chose itself (not the planner), with why.
fn frontier_step(frontier_id: &str, why: &str) -> PlannerStep {
    PlannerStep {
        step: Some(planner_step::Step::GotoFrontier(GotoFrontierStep {
            frontier_id: frontier_id.to_owned(),
            explanation_frontier: why.to_owned(),
        })),
    }
}

fn planar_distance_m(a: &Vec3, b: &Vec3) -> f64 {
    (a.x - b.x).hypot(a.y - b.y)
}

/// The map-first walk's candidates: frontiers not within `visited_radius_m` of a frontier
/// already walked to, nearest to the agent first (straight line on the floor plane).
fn unvisited_frontiers_nearest_first(
    graph: &SceneGraph,
    visited: &[Vec3],
    visited_radius_m: f64,
) -> Vec<(PlannerStep, Vec3)> {
    let agent = graph
        .agent
        .as_ref()
        .and_then(|a| a.position)
        .unwrap_or_default();
    let mut frontiers: Vec<(f64, &str, Vec3)> = graph
        .frontiers
        .iter()
        .map(|f| (f.id.as_str(), f.position.unwrap_or_default()))
        .filter(|(_, at)| {
            visited
                .iter()
                .all(|v| planar_distance_m(v, at) > visited_radius_m)
        })
        .map(|(id, at)| (planar_distance_m(&agent, &at), id, at))
        .collect();
    frontiers.sort_by(|a, b| a.0.total_cmp(&b.0).then_with(|| a.1.cmp(b.1)));
    frontiers
        .into_iter()
        .map(|(_, id, at)| {
            (
                frontier_step(id, "mapping the house before planning (nearest frontier)"),
                at,
            )
        })
        .collect()
}

/// Rooms whose object set changed since they were last labelled, with their objects.
fn rooms_to_label(
    graph: &SceneGraph,
    labelled: &BTreeMap<String, Vec<String>>,
) -> Vec<RoomObjects> {
    graph
        .rooms
        .iter()
        .filter_map(|room| {
            let mut labels: Vec<String> = graph
                .objects
                .iter()
                .filter(|object| object.room_id == room.id)
                .map(|object| object.label.clone())
                .collect();
            labels.sort();
            let unchanged = labelled.get(&room.id) == Some(&labels) && !room.label.is_empty();
            (!unchanged && !labels.is_empty()).then(|| RoomObjects {
                room_id: room.id.clone(),
                object_labels: labels,
            })
        })
        .collect()
}

/// The node a planner step goes to.
pub fn step_target(step: &PlannerStep) -> Option<&str> {
    match step.step.as_ref()? {
        planner_step::Step::GotoObject(object) => Some(&object.object_id),
        planner_step::Step::GotoFrontier(frontier) => Some(&frontier.frontier_id),
    }
}

fn image_extension(image: &EncodedImage) -> &'static str {
    match image.mime_type.as_str() {
        "image/jpeg" => "jpg",
        _ => "png",
    }
}

impl Episode {
    #[allow(clippy::too_many_arguments, reason = "built once, by the orchestrator")]
    pub fn new(
        id: String,
        request: RunEpisodeRequest,
        params: LoopConfig,
        variant: Variant,
        deadlines: Deadlines,
        upstream: Upstream,
        environment: EnvironmentServiceClient<Channel>,
        record: RecordWriter,
        events: EventSink,
    ) -> Self {
        // The client's episode id (empty when the server assigns one), the question and the
        // scene: the same request gives the same seed on any machine.
        let scene = serde_json::to_vec(&request.environment).unwrap_or_default();
        let seed = stable_hash(&[
            request.episode_id.as_bytes(),
            request.question.as_bytes(),
            &scene,
        ]);
        Self {
            id,
            request,
            params,
            inputs: LoopInputs::of(variant),
            deadlines,
            upstream,
            environment,
            record,
            events,
            state: EpisodeState::default(),
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }

    fn rpc_deadline(&self) -> Duration {
        Duration::from_secs_f64(self.deadlines.rpc_s)
    }

    /// Runs the loop to its end. On error the episode's state is kept for [`Self::result`].
    pub async fn run(&mut self) -> Result<(), EpisodeError> {
        self.reset().await?;
        if self.inputs.map_first {
            self.map_house().await?;
        }
        for step in 0..self.params.max_steps {
            self.events
                .emit(Event::StepStarted(StepStarted { step }))
                .await;
            let (graph, prompt_form) = self.scene_graph(step).await?;
            let images = self.task_images().await?;
            let shown_graph = self.inputs.scene_graph.then_some(&graph);
            let plan = self.plan(step, shown_graph, prompt_form, images).await?;
            self.state.planning_steps = step + 1;
            let decision = plan.decision.clone().unwrap_or_default();
            self.state.answer = decision.answer.clone();
            self.state.confident = is_terminal(&decision, self.params.confidence_threshold);
            self.events
                .emit(Event::PlannerDecided(PlannerDecided {
                    step,
                    decision: Some(decision.clone()),
                    usage: plan.usage,
                    agent_room_id: graph
                        .agent
                        .as_ref()
                        .map(|a| a.room_id.clone())
                        .unwrap_or_default(),
                }))
                .await;
            let mut entry = HistoryEntry {
                step,
                agent_state: match self.inputs.scene_graph {
                    true => agent_state_line(&graph),
                    false => agent_position_line(&graph),
                },
                answer: decision.answer.clone(),
                is_confident: decision.is_confident,
                confidence_level: decision.confidence_level,
                action: decision.steps.first().cloned(),
            };
            if self.state.confident {
                self.state.history.push(entry);
                return Ok(());
            }
            let next = match self.inputs.exploration {
                Exploration::Planner => self.path_for(&decision.steps).await?,
                Exploration::RandomFrontier => {
                    let mut ids: Vec<&str> =
                        graph.frontiers.iter().map(|f| f.id.as_str()).collect();
                    ids.shuffle(&mut self.rng);
                    let steps: Vec<PlannerStep> = ids
                        .into_iter()
                        .map(|id| frontier_step(id, "a random frontier (GraphEQA-Vis)"))
                        .collect();
                    self.path_for(&steps).await?
                }
            };
            let Some((chosen, poses)) = next else {
                // Nothing reachable to do: the planner (or the random walk) has explored all
                // it can.
                self.state.history.push(entry);
                if decision.steps.is_empty() || self.inputs.exploration != Exploration::Planner {
                    return Ok(());
                }
                continue;
            };
            entry.action = Some(chosen.clone());
            self.state.history.push(entry);
            self.execute(step, &chosen, poses).await?;
        }
        Ok(())
    }

    async fn reset(&mut self) -> Result<(), EpisodeError> {
        let started = Instant::now();
        let target = self.request.environment.clone().unwrap_or_default();
        let reset = ResetRequest {
            scene: target.scene,
            start_pose: target.start_pose,
            look_around_frames: self.params.look_around_frames,
            session_id: self.id.clone(),
        };
        let deadline = Duration::from_secs_f64(self.deadlines.frames_s);
        let frames = self
            .environment
            .reset(self.upstream.request(reset, deadline))
            .await
            .map_err(|s| EpisodeError::new(Stage::Environment, s))?
            .into_inner();
        // The session exists from here on, whatever fails next.
        self.state.environment_session = Some(self.id.clone());
        let mut reported_session = None;
        let frames = frames.map(|item| {
            item.map(|response| {
                if !response.session_id.is_empty() {
                    reported_session = Some(response.session_id);
                }
                (response.frame.unwrap_or_default(), 0.0)
            })
        });
        let taken = self.take_frames(frames, "reset", started).await;
        if reported_session.is_some() {
            self.state.environment_session = reported_session;
        }
        taken.map(|_| ())
    }

    /// Streams an environment's frames into mapping and memory and books what they did:
    /// map sizes, distance walked, integration time, and the stage's latency since `started`.
    async fn take_frames(
        &mut self,
        frames: impl Stream<Item = EnvironmentItem>,
        stage: &'static str,
        started: Instant,
    ) -> Result<FanoutSummary, EpisodeError> {
        let summary = frames::fan_out(
            frames,
            self.upstream.mapping.clone(),
            self.upstream.memory.clone(),
            &self.id,
        )
        .await?;
        if summary.counts.is_some() {
            self.state.last_counts = summary.counts;
        }
        self.state.trajectory_length_m += summary.distance_m;
        let integrate = self.state.latencies.entry("mapping.integrate").or_default();
        integrate.0 += summary.integrate_ms + summary.update_ms;
        integrate.1 += summary.frames;
        self.state.time(stage, started);
        Ok(summary)
    }

    /// The graph as mapping holds it; with its prompt form and Spark-DSG form when it is for a
    /// planning step (the prompt form only when the planner is shown the graph).
    async fn get_scene_graph(
        &mut self,
        for_planning: bool,
    ) -> Result<GetSceneGraphResponse, EpisodeError> {
        let started = Instant::now();
        let request = GetSceneGraphRequest {
            session_id: self.id.clone(),
            include_prompt_form: for_planning && self.inputs.scene_graph,
            include_spark_dsg: for_planning,
            omit_frontier_object_edges: !self.inputs.frontier_object_edges,
        };
        let response = self
            .upstream
            .mapping
            .get_scene_graph(self.upstream.request(request, self.rpc_deadline()))
            .await
            .map_err(|s| EpisodeError::new(Stage::Mapping, s))?
            .into_inner();
        self.state.time("mapping.scene_graph", started);
        Ok(response)
    }

    /// The scene graph for this step, with changed rooms labelled through the planner and the
    /// labels written back to mapping first (when the planner is shown the graph).
    async fn scene_graph(&mut self, step: u32) -> Result<(SceneGraph, String), EpisodeError> {
        let mut response = self.get_scene_graph(true).await?;
        let graph = response.graph.clone().unwrap_or_default();
        let rooms = match self.inputs.scene_graph {
            true => rooms_to_label(&graph, &self.state.labelled_rooms),
            false => Vec::new(),
        };
        if !rooms.is_empty() {
            let started = Instant::now();
            let deadline = Duration::from_secs_f64(self.deadlines.planner_s);
            let labelled = self
                .upstream
                .planner
                .label_rooms(self.upstream.request(
                    LabelRoomsRequest {
                        rooms: rooms.clone(),
                        vocabulary: Vec::new(),
                    },
                    deadline,
                ))
                .await
                .map_err(|s| EpisodeError::new(Stage::Planner, s))?
                .into_inner();
            self.count_usage(labelled.usage.as_ref());
            self.state.time("planner.label_rooms", started);
            let started = Instant::now();
            self.upstream
                .mapping
                .set_room_labels(self.upstream.request(
                    SetRoomLabelsRequest {
                        session_id: self.id.clone(),
                        labels: labelled.labels,
                    },
                    self.rpc_deadline(),
                ))
                .await
                .map_err(|s| EpisodeError::new(Stage::Mapping, s))?;
            self.state.time("mapping.set_room_labels", started);
            for room in rooms {
                self.state
                    .labelled_rooms
                    .insert(room.room_id, room.object_labels);
            }
            response = self.get_scene_graph(true).await?;
        }
        let graph = response.graph.clone().unwrap_or_default();
        let mut counts = self.state.last_counts.unwrap_or_default();
        counts.objects = graph.objects.len() as u64;
        counts.regions = graph.regions.len() as u64;
        counts.rooms = graph.rooms.len() as u64;
        counts.frontiers = graph.frontiers.len() as u64;
        self.events
            .emit(Event::MapUpdated(MapUpdated {
                step,
                counts: Some(counts),
            }))
            .await;
        let dir = format!("steps/{step:02}");
        if !response.prompt_form_json.is_empty() {
            self.write(
                &format!("{dir}/scene_graph.prompt.json"),
                response.prompt_form_json.as_bytes(),
            )
            .await?;
        }
        self.write(
            &format!("{dir}/scene_graph.spark_dsg.json"),
            response.spark_dsg_json.as_bytes(),
        )
        .await?;
        Ok((graph, response.prompt_form_json))
    }

    /// The top-K frames for the question, best first, then the current view; only what the
    /// variant shows the planner.
    async fn task_images(&mut self) -> Result<Vec<EncodedImage>, EpisodeError> {
        if !self.inputs.images() {
            return Ok(Vec::new());
        }
        let started = Instant::now();
        let request = TopKRequest {
            session_id: self.id.clone(),
            task: Some(Task {
                question: self.request.question.clone(),
                choices: self.request.choices.clone(),
                keywords: Vec::new(),
            }),
            // Without top-K frames only the current view is kept; K = 0 would mean memory's
            // configured K, so the cheapest query is K = 1.
            k: match self.inputs.top_k_frames {
                true => self.params.top_k,
                false => 1,
            },
            layout: ImageLayout::Separate.into(),
        };
        let response = self
            .upstream
            .memory
            .top_k(self.upstream.request(request, self.rpc_deadline()))
            .await
            .map_err(|s| EpisodeError::new(Stage::Memory, s))?
            .into_inner();
        self.state.time("memory.top_k", started);
        let top_k = match self.inputs.top_k_frames {
            true => response.frames,
            false => Vec::new(),
        };
        let current_view = response.current_view.filter(|_| self.inputs.current_view);
        Ok(top_k
            .into_iter()
            .chain(current_view)
            .filter_map(|frame| frame.image)
            .collect())
    }

    /// One planning step; `graph` is `None` when the variant shows the planner no scene graph.
    async fn plan(
        &mut self,
        step: u32,
        graph: Option<&SceneGraph>,
        prompt_form: String,
        images: Vec<EncodedImage>,
    ) -> Result<PlanResponse, EpisodeError> {
        let started = Instant::now();
        let dir = format!("steps/{step:02}");
        for (i, image) in images.iter().enumerate() {
            let name = format!("{dir}/image_{}.{}", i + 1, image_extension(image));
            self.write(&name, &image.data).await?;
        }
        let request = PlanRequest {
            question: self.request.question.clone(),
            choices: self.request.choices.clone(),
            scene_graph: graph.cloned(),
            scene_graph_prompt: prompt_form,
            images,
            history: self.state.history.clone(),
            step,
        };
        let deadline = Duration::from_secs_f64(self.deadlines.planner_s);
        let response = self
            .upstream
            .planner
            .plan(self.upstream.request(request, deadline))
            .await
            .map_err(|s| EpisodeError::new(Stage::Planner, s))?
            .into_inner();
        self.state.time("planner.plan", started);
        self.count_usage(response.usage.as_ref());
        self.write(&format!("{dir}/prompt.txt"), response.prompt.as_bytes())
            .await?;
        self.write(
            &format!("{dir}/response.txt"),
            response.raw_response.as_bytes(),
        )
        .await?;
        let decision = serde_json::to_vec_pretty(&response.decision)
            .map_err(|e| EpisodeError::record(e.to_string()))?;
        self.write(&format!("{dir}/decision.json"), &decision)
            .await?;
        Ok(response)
    }

    fn count_usage(&mut self, usage: Option<&grapheqa_proto::v1::Usage>) {
        if let Some(usage) = usage {
            self.state.prompt_tokens += u64::from(usage.prompt_tokens);
            self.state.completion_tokens += u64::from(usage.completion_tokens);
        }
    }

    /// The first of the planner's steps that has a path, with that path. Unknown or
    /// unreachable targets are skipped (the next planning step sees the history).
    async fn path_for(
        &mut self,
        steps: &[PlannerStep],
    ) -> Result<Option<(PlannerStep, Vec<Pose2D>)>, EpisodeError> {
        for step in steps {
            let Some(target) = step_target(step) else {
                continue;
            };
            let started = Instant::now();
            let request = PlanPathRequest {
                session_id: self.id.clone(),
                target: Some(plan_path_request::Target::NodeId(target.to_owned())),
            };
            let result = self
                .upstream
                .mapping
                .plan_path(self.upstream.request(request, self.rpc_deadline()))
                .await;
            self.state.time("mapping.plan_path", started);
            match result {
                Ok(response) => {
                    let response = response.into_inner();
                    if response.status() == PathStatus::Found && !response.poses.is_empty() {
                        return Ok(Some((step.clone(), response.poses)));
                    }
                    tracing::info!(episode = %self.id, target, "target unreachable; trying the next step");
                }
                Err(status) if status.code() == tonic::Code::NotFound => {
                    tracing::info!(episode = %self.id, target, "target unknown to mapping; trying the next step");
                }
                Err(status) => return Err(EpisodeError::new(Stage::Path, status)),
            }
        }
        Ok(None)
    }

    /// SayPlanVision-like mapping before planning: walk to the nearest reachable frontier not
    /// yet walked to, until none is left or the trips or metres of the budget are spent. The
    /// walks count in the trajectory length; `map_first.json` in the record lists them.
    async fn map_house(&mut self) -> Result<(), EpisodeError> {
        let started = Instant::now();
        let mut visited: Vec<Vec3> = Vec::new();
        let mut trips = Vec::new();
        let mut stopped = "no reachable frontier is left";
        loop {
            if trips.len() >= self.params.map_first_max_trips as usize {
                stopped = "orchestrator.episode.map_first_max_trips reached";
                break;
            }
            if self.state.trajectory_length_m >= self.params.map_first_max_length_m {
                stopped = "orchestrator.episode.map_first_max_length_m reached";
                break;
            }
            let graph = self.get_scene_graph(false).await?.graph.unwrap_or_default();
            let candidates = unvisited_frontiers_nearest_first(
                &graph,
                &visited,
                self.params.map_first_visited_radius_m,
            );
            let steps: Vec<PlannerStep> = candidates.iter().map(|(s, _)| s.clone()).collect();
            let Some((chosen, poses)) = self.path_for(&steps).await? else {
                break;
            };
            if let Some((_, at)) = candidates.iter().find(|(s, _)| *s == chosen) {
                visited.push(*at);
            }
            let summary = self.walk(poses, "map_first.execute").await?;
            trips.push(serde_json::json!({
                "target_id": step_target(&chosen).unwrap_or_default(),
                "frames": summary.frames,
                "length_m": summary.distance_m,
            }));
        }
        self.state.time("map_first", started);
        tracing::info!(episode = %self.id, trips = trips.len(), length_m = self.state.trajectory_length_m, stopped, "house mapped before planning");
        let summary = serde_json::json!({
            "trips": trips,
            "length_m": self.state.trajectory_length_m,
            "stopped": stopped,
        });
        let json =
            serde_json::to_vec_pretty(&summary).map_err(|e| EpisodeError::record(e.to_string()))?;
        self.write("map_first.json", &json).await
    }

    async fn execute(
        &mut self,
        step: u32,
        chosen: &PlannerStep,
        poses: Vec<Pose2D>,
    ) -> Result<(), EpisodeError> {
        let summary = self.walk(poses, "execute").await?;
        self.events
            .emit(Event::TrajectoryExecuted(TrajectoryExecuted {
                step,
                target_id: step_target(chosen).unwrap_or_default().to_owned(),
                frames: summary.frames,
                length_m: summary.distance_m,
            }))
            .await;
        Ok(())
    }

    /// Walks `poses` in the environment, up to the first pose it refuses, with the frames going
    /// into mapping and memory; `stage` names the latency entry.
    async fn walk(
        &mut self,
        poses: Vec<Pose2D>,
        stage: &'static str,
    ) -> Result<FanoutSummary, EpisodeError> {
        let started = Instant::now();
        let session_id = self
            .state
            .environment_session
            .clone()
            .unwrap_or_else(|| self.id.clone());
        let deadline = Duration::from_secs_f64(self.deadlines.frames_s);
        let mut poses = poses;
        let stream = loop {
            let request = ExecuteRequest {
                session_id: session_id.clone(),
                poses: poses.clone(),
            };
            match self
                .environment
                .execute(self.upstream.request(request, deadline))
                .await
            {
                Ok(stream) => break stream,
                // The environment sees an obstacle the map does not (yet): walk up to it, as a
                // robot stops short, and let the new frames correct the map.
                Err(status) => {
                    let error = ServiceError::from(status);
                    match error.refused_pose() {
                        Some(index) if index > 0 && index < poses.len() => {
                            tracing::info!(episode = %self.id, index, "environment refused a pose; walking the path up to it");
                            poses.truncate(index);
                        }
                        _ => return Err(EpisodeError::new(Stage::Environment, error)),
                    }
                }
            }
        };
        let frames = stream.into_inner().map(|item| {
            item.map(|response| (response.frame.unwrap_or_default(), response.distance_m))
        });
        self.take_frames(frames, stage, started).await
    }

    async fn write(&self, relative: &str, bytes: &[u8]) -> Result<(), EpisodeError> {
        self.record
            .write(relative, bytes)
            .await
            .map_err(|e| EpisodeError::record(format!("{relative}: {e}")))
    }

    /// The metrics of the paper's Table 1 as reached so far.
    pub fn result(&self) -> EpisodeResult {
        let success = (!self.request.answer_key.is_empty() && !self.request.choices.is_empty())
            .then(|| {
                self.state
                    .answer
                    .trim()
                    .eq_ignore_ascii_case(self.request.answer_key.trim())
            });
        EpisodeResult {
            answer: self.state.answer.clone(),
            confident: self.state.confident,
            planning_steps: self.state.planning_steps,
            trajectory_length_m: self.state.trajectory_length_m,
            prompt_tokens: self.state.prompt_tokens,
            completion_tokens: self.state.completion_tokens,
            latencies: self
                .state
                .latencies
                .iter()
                .map(|(stage, (total_ms, calls))| StageLatency {
                    stage: (*stage).to_owned(),
                    total_ms: *total_ms,
                    calls: *calls,
                })
                .collect(),
            success,
        }
    }

    /// Writes the top-down map and the history, then frees the episode's sessions in mapping,
    /// memory and the environment. Best effort: a failure here is logged, not raised, so the
    /// record and the sessions are dealt with whatever happened before.
    pub async fn finish(&mut self) -> RecordWriter {
        let deadline = self.rpc_deadline();
        let topdown = self
            .upstream
            .mapping
            .render_top_down(self.upstream.request(
                RenderTopDownRequest {
                    session_id: self.id.clone(),
                    pixels_per_m: 0.0,
                },
                deadline,
            ))
            .await;
        match topdown {
            Ok(response) => {
                if let Some(image) = response.into_inner().image {
                    let name = format!("topdown.{}", image_extension(&image));
                    if let Err(error) = self.write(&name, &image.data).await {
                        tracing::warn!(episode = %self.id, %error, "cannot write the top-down map");
                    }
                }
            }
            Err(status) => {
                tracing::warn!(episode = %self.id, code = ?status.code(), "no top-down map: {}", status.message());
            }
        }
        match serde_json::to_vec_pretty(&self.state.history) {
            Ok(history) => {
                if let Err(error) = self.write("history.json", &history).await {
                    tracing::warn!(episode = %self.id, %error, "cannot write the history");
                }
            }
            Err(error) => tracing::warn!(episode = %self.id, %error, "cannot encode the history"),
        }
        let id = self.id.clone();
        let delete_map = self.upstream.request(
            DeleteMapSessionRequest {
                session_id: id.clone(),
            },
            deadline,
        );
        let delete_memory = self.upstream.request(
            DeleteMemorySessionRequest {
                session_id: id.clone(),
            },
            deadline,
        );
        let close_environment = self.state.environment_session.clone().map(|session_id| {
            self.upstream
                .request(CloseEnvironmentSessionRequest { session_id }, deadline)
        });
        let (mut mapping, mut memory) =
            (self.upstream.mapping.clone(), self.upstream.memory.clone());
        let mut environment = self.environment.clone();
        let mapping = mapping.delete_map_session(delete_map);
        let memory = memory.delete_memory_session(delete_memory);
        let environment = async move {
            match close_environment {
                Some(request) => environment
                    .close_environment_session(request)
                    .await
                    .map(|_| ()),
                None => Ok(()),
            }
        };
        let (mapping, memory, environment) = tokio::join!(mapping, memory, environment);
        for (service, result) in [
            ("mapping", mapping.map(|_| ())),
            ("memory", memory.map(|_| ())),
            ("environment", environment),
        ] {
            if let Err(status) = result
                && status.code() != tonic::Code::NotFound
            {
                tracing::warn!(episode = %id, service, code = ?status.code(), "cannot free the session: {}", status.message());
            }
        }
        self.record.clone()
    }
}

#[cfg(test)]
mod tests {
    use grapheqa_proto::v1::{AgentNode, FrontierNode, ObjectNode, RoomNode};

    use super::*;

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
}
