//! One GraphEQA episode: reset, then per planning step the scene graph (rooms labelled), the
//! task-relevant frames, the planner's decision, and — unless the planner is confident — a path
//! to the chosen node executed in the environment with its frames streamed back through
//! mapping and memory (paper Fig. 2 and Section 3.4). The request's [`Variant`] removes inputs
//! or changes who explores (see [`crate::variant`]).
//!
//! The loop runs against the service traits ([`Services`]), so it is the same over gRPC,
//! in-process or against test fakes. One module per stage: [`sense`] (environment frames into
//! mapping and memory), [`graph`] (the scene graph and its room labels), [`recall`] (the
//! task-relevant frames), [`decide`] (the planner's step and when it ends the episode), [`act`]
//! (paths and walks), [`finish`] (the result, the record and freeing the sessions).

mod act;
mod decide;
mod finish;
mod graph;
mod recall;
mod sense;

#[cfg(test)]
pub(crate) mod tests;

use std::{
    collections::BTreeMap,
    future::Future,
    sync::Arc,
    time::{Instant, SystemTime, UNIX_EPOCH},
};

use grapheqa_proto::{
    ServiceError,
    service::{Environment, Mapping, Memory, Perception, Planner},
    v1::{
        EpisodeFailed, EpisodeResult, ErrorStatus, HistoryEntry, MapCounts, PlannerDecided,
        PlannerStep, RunEpisodeRequest, RunEpisodeResponse, StepStarted, Variant,
        run_episode_response::Event,
    },
};
use rand::{SeedableRng as _, seq::SliceRandom as _};
use rand_chacha::ChaCha8Rng;
use tokio::sync::mpsc;

use crate::{
    LoopConfig, PerceptionMode,
    record::{RecordWriter, frames::KeptFrame},
    registry::Registry,
    variant::{Exploration, LoopInputs},
};

pub(crate) use decide::is_terminal;

/// The services one episode calls.
#[derive(Clone)]
pub struct Services {
    pub mapping: Arc<dyn Mapping>,
    pub memory: Arc<dyn Memory>,
    pub planner: Arc<dyn Planner>,
    pub environment: Arc<dyn Environment>,
    /// The segmenter frames go through before mapping and memory, and which frames.
    pub perception: Option<PerceptionRoute>,
}

/// Frames that go through the perception service on their way to mapping and memory.
#[derive(Clone)]
pub struct PerceptionRoute {
    pub service: Arc<dyn Perception>,
    pub mode: PerceptionMode,
}

impl std::fmt::Debug for PerceptionRoute {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PerceptionRoute")
            .field("mode", &self.mode)
            .finish_non_exhaustive()
    }
}

impl std::fmt::Debug for Services {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Services").finish_non_exhaustive()
    }
}

/// The pipeline stage an episode failed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    Environment,
    Perception,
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
            Self::Perception => "perception",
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

    /// The code and the server's message, for people (`EpisodeFailed.message`).
    pub fn message(&self) -> String {
        format!("{:?}: {}", self.error.code(), self.error.message())
    }

    /// The failure event of an episode that reached `partial`: the stage, the message, and
    /// the upstream error as a value (code and `ErrorInfo` detail), so no client parses text.
    pub fn event(&self, partial: EpisodeResult) -> EpisodeFailed {
        EpisodeFailed {
            stage: self.stage.as_str().into(),
            message: self.message(),
            partial: Some(partial),
            error: Some(ErrorStatus::from(&self.error)),
        }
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
    services: Services,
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
    /// Where the environment says the start came from.
    start_source: String,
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
    /// Frames the environment delivered in the episode, and those the record kept.
    frames_delivered: u64,
    frames_kept: Vec<KeptFrame>,
}

impl EpisodeState {
    fn time(&mut self, latency: &'static str, started: Instant) {
        let entry = self.latencies.entry(latency).or_default();
        entry.0 += started.elapsed().as_secs_f64() * 1e3;
        entry.1 += 1;
    }

    /// Awaits one service call, books its time under `latency`, and puts a failure in
    /// `stage`. Every unary call of the loop goes through here.
    async fn call<T>(
        &mut self,
        latency: &'static str,
        stage: Stage,
        call: impl Future<Output = Result<T, ServiceError>>,
    ) -> Result<T, EpisodeError> {
        let started = Instant::now();
        let response = call.await;
        self.time(latency, started);
        response.map_err(|error| EpisodeError::new(stage, error))
    }
}

impl Episode {
    #[allow(clippy::too_many_arguments, reason = "built once, by the orchestrator")]
    pub fn new(
        id: String,
        request: RunEpisodeRequest,
        params: LoopConfig,
        variant: Variant,
        services: Services,
        record: RecordWriter,
        events: EventSink,
    ) -> Self {
        // The client's episode id (empty when the server assigns one), the question and the
        // scene: the same request gives the same seed on any machine.
        let scene = serde_json::to_vec(&request.environment).unwrap_or_default();
        let seed = grapheqa_core::stable_hash(&[
            request.episode_id.as_bytes(),
            request.question.as_bytes(),
            &scene,
        ]);
        Self {
            id,
            request,
            params,
            inputs: LoopInputs::of(variant),
            services,
            record,
            events,
            state: EpisodeState::default(),
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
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
                    true => graph::agent_state_line(&graph),
                    false => graph::agent_position_line(&graph),
                },
                answer: decision.answer.clone(),
                is_confident: decision.is_confident,
                confidence_level: decision.confidence_level,
                action: decision.steps.first().cloned(),
            };
            // Confident, or out of planning steps: a walk now would never be planned on, so
            // it would only lengthen the trajectory (paper: the episode ends at T_max).
            if self.state.confident || step + 1 == self.params.max_steps {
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
                        .map(|id| act::frontier_step(id, "a random frontier (GraphEQA-Vis)"))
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

    async fn write(&self, relative: &str, bytes: &[u8]) -> Result<(), EpisodeError> {
        self.record
            .write(relative, bytes)
            .await
            .map_err(|e| EpisodeError::record(format!("{relative}: {e}")))
    }
}
