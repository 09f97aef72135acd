//! Starting episodes: request validation, ids, the concurrency bound, and the task that runs
//! an episode to its end (finished, failed or cancelled) and always frees its sessions.

use std::{
    path::PathBuf,
    sync::{
        Arc,
        atomic::{AtomicU64, Ordering},
    },
    time::{SystemTime, UNIX_EPOCH},
};

use grapheqa_proto::{
    ErrorCode, ServiceError,
    service::{self, ServiceStream},
    v1::{
        EpisodeFinished, EpisodeResult, EpisodeState, ErrorStatus, GetEpisodeRequest,
        GetEpisodeResponse, ListEpisodesRequest, ListEpisodesResponse, RunEpisodeRequest,
        RunEpisodeResponse, run_episode_response::Event,
    },
};
use tokio::sync::{Semaphore, mpsc};
use tokio_stream::{StreamExt as _, wrappers::ReceiverStream};
use tracing::Instrument as _;

use crate::{
    LoopConfig, OrchestratorConfig,
    episode::{Episode, EventSink, Services},
    record::RecordWriter,
    registry::{Registry, check_episode_id},
    retention::{self, RecordRetention},
    upstream::{Upstream, UrlError},
    variant::requested_variant,
};

/// Events buffered per client before the episode waits for it to read.
const EVENT_BUFFER: usize = 64;

/// Why an episode could not start. `From<RunError> for ServiceError` (in `server.rs`) is the
/// one mapping of each variant to its code and detail; callers match variants, never messages.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The request field `field` (`question`, `choices[1]`, `overrides.top_k`,
    /// `environment.address`...) is unusable; `message` says why, starting with the field.
    #[error("{message}")]
    InvalidArgument { field: String, message: String },
    #[error("episode {0} already exists")]
    AlreadyExists(String),
    #[error("{0} episodes are running, the configured maximum (orchestrator.max_running_episodes)")]
    Busy(usize),
    #[error("cannot create the episode record: {0}")]
    Record(std::io::Error),
}

impl RunError {
    fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::InvalidArgument {
            field: field.into(),
            message: message.into(),
        }
    }
}

/// Runs episodes and keeps their records.
#[derive(Debug)]
pub struct Orchestrator {
    config: OrchestratorConfig,
    upstream: Upstream,
    registry: Arc<Registry>,
    running: Arc<Semaphore>,
    next_id: AtomicU64,
}

fn now_ns() -> i64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| i64::try_from(d.as_nanos()).unwrap_or(i64::MAX))
}

/// The loop parameters of one episode: the configured ones with the request's overrides.
fn loop_params(config: &LoopConfig, request: &RunEpisodeRequest) -> Result<LoopConfig, RunError> {
    let mut params = config.clone();
    if let Some(overrides) = &request.overrides {
        if let Some(max_steps) = overrides.max_steps {
            params.max_steps = max_steps;
        }
        if let Some(threshold) = overrides.confidence_threshold {
            params.confidence_threshold = threshold;
        }
        if let Some(top_k) = overrides.top_k {
            params.top_k = top_k;
        }
    }
    params.check().map_err(|(key, message)| {
        let field = format!("overrides.{key}");
        RunError::invalid(&field, format!("{field} {message}"))
    })?;
    Ok(params)
}

fn check_request(request: &RunEpisodeRequest) -> Result<(), RunError> {
    let invalid = |field: &str, message: String| Err(RunError::invalid(field, message));
    if request.question.trim().is_empty() {
        return invalid("question", "question is empty".into());
    }
    if request.choices.len() > 26 {
        return invalid(
            "choices",
            format!(
                "choices has {} entries; at most 26 (A-Z)",
                request.choices.len()
            ),
        );
    }
    if let Some(i) = request.choices.iter().position(|c| c.trim().is_empty()) {
        return invalid(&format!("choices[{i}]"), format!("choices[{i}] is empty"));
    }
    let Some(environment) = &request.environment else {
        return invalid("environment", "environment is missing: give a scene (house seed, house JSON or scene id) or an address".into());
    };
    let has_scene = environment
        .scene
        .as_ref()
        .is_some_and(|s| s.scene.is_some());
    if !has_scene && environment.address.is_empty() {
        return invalid(
            "environment.scene",
            "environment.scene is missing: give a house seed, house JSON or scene id".into(),
        );
    }
    if !request.episode_id.is_empty() {
        check_episode_id(&request.episode_id)
            .map_err(|message| RunError::invalid("episode_id", message))?;
    }
    Ok(())
}

/// `result` as scored at the end: only an episode that finished can be a success (paper: a
/// crashed or abandoned run does not count, whatever its last answer was).
fn scored(mut result: EpisodeResult, finished: bool) -> EpisodeResult {
    if !finished {
        result.success = result.success.map(|_| false);
    }
    result
}

impl Orchestrator {
    pub fn new(config: OrchestratorConfig) -> Result<Self, UrlError> {
        let upstream = Upstream::connect_lazy(&config)?;
        Ok(Self::on(config, upstream))
    }

    /// An orchestrator whose episodes call `services` (in-process libraries, fakes) instead of
    /// the configured URLs; a request naming an environment address is refused.
    pub fn with_services(config: OrchestratorConfig, services: Services) -> Self {
        Self::on(config, Upstream::fixed(services))
    }

    fn on(config: OrchestratorConfig, upstream: Upstream) -> Self {
        Self {
            registry: Arc::new(Registry::new(config.max_kept_episodes)),
            running: Arc::new(Semaphore::new(config.max_running_episodes)),
            next_id: AtomicU64::new(0),
            upstream,
            config,
        }
    }

    pub fn registry(&self) -> &Registry {
        &self.registry
    }

    /// Starts an episode and returns its id and event stream. The episode runs in its own task;
    /// dropping the stream cancels it, and its sessions are freed however it ends.
    pub async fn run_episode(
        &self,
        request: RunEpisodeRequest,
    ) -> Result<(String, mpsc::Receiver<RunEpisodeResponse>), RunError> {
        check_request(&request)?;
        let params = loop_params(&self.config.episode, &request)?;
        let variant = requested_variant(&request)
            .map_err(|message| RunError::invalid("overrides.variant", message))?;
        let address = request
            .environment
            .as_ref()
            .map(|e| e.address.clone())
            .unwrap_or_default();
        let (services, placement) = self
            .upstream
            .services(&address)
            .await
            .map_err(|e| RunError::invalid(&e.field, e.to_string()))?;
        let permit = Arc::clone(&self.running)
            .try_acquire_owned()
            .map_err(|_| RunError::Busy(self.config.max_running_episodes))?;

        let id = if request.episode_id.is_empty() {
            let n = self.next_id.fetch_add(1, Ordering::Relaxed);
            format!("ep-{:x}-{n}", now_ns())
        } else {
            request.episode_id.clone()
        };
        if !self.registry.start(&id, request.clone(), now_ns()) {
            return Err(RunError::AlreadyExists(id));
        }
        let record = match RecordWriter::create(&self.config.record_dir, &id).await {
            Ok(record) => record.keeping_frames(self.config.record_frames),
            Err(error) => {
                self.registry
                    .end(&id, EpisodeState::Failed, Default::default());
                return Err(match error.kind() {
                    std::io::ErrorKind::AlreadyExists => RunError::AlreadyExists(id),
                    _ => RunError::Record(error),
                });
            }
        };
        if let Ok(json) = serde_json::to_vec_pretty(&request) {
            record
                .write("request.json", &json)
                .await
                .map_err(RunError::Record)?;
        }

        let (client, events) = mpsc::channel(EVENT_BUFFER);
        let sink = EventSink::new(id.clone(), client, Arc::clone(&self.registry));
        let mut episode = Episode::new(
            id.clone(),
            request,
            params,
            variant,
            services,
            record,
            sink.clone(),
        );
        let registry = Arc::clone(&self.registry);
        let (root, retention) = (self.config.record_dir.clone(), self.config.record_retention);
        // The episode's span is a child of the RunEpisode request's, so every call it makes
        // belongs to the client's trace and every log line names the episode.
        let span = tracing::info_span!("episode", episode_id = %id);
        if let Some(placement) = &placement {
            tracing::info!(parent: &span, mapping = placement.mapping.url(),
                memory = placement.memory.url(), "episode placed");
        }
        let episode_task = async move {
            let _permit = permit;
            // Held until the sessions are freed, so the replicas count this episode till then.
            let placement = placement;
            let outcome = tokio::select! {
                outcome = episode.run() => Some(outcome),
                () = sink.closed() => None,
            };
            let result = scored(episode.result(), matches!(outcome, Some(Ok(()))));
            let record = episode.finish().await;
            let (state, event, failure) = match outcome {
                Some(Ok(())) => (
                    EpisodeState::Finished,
                    Some(Event::Finished(EpisodeFinished {
                        result: Some(result.clone()),
                    })),
                    None,
                ),
                Some(Err(error)) => {
                    tracing::warn!(episode = %episode.id, %error, "episode failed");
                    if let Some(placement) = &placement {
                        placement.episode_failed(&error);
                    }
                    (
                        EpisodeState::Failed,
                        Some(Event::Failed(error.event(result.clone()))),
                        Some(error),
                    )
                }
                None => {
                    tracing::info!(episode = %episode.id, "client cancelled the episode");
                    (EpisodeState::Cancelled, None, None)
                }
            };
            let mut summary = serde_json::json!({
                "episode_id": episode.id,
                "state": state.as_str_name(),
                "variant": variant.as_str_name(),
                "result": result,
                "failure": failure.map(|e| serde_json::json!({
                    "stage": e.stage.as_str(),
                    "message": e.message(),
                    "error": ErrorStatus::from(&e.error),
                })),
            });
            // Which replica served each stateful service (none for handed-in services).
            if let Some(placement) = &placement {
                summary["placement"] = placement.to_json();
            }
            let written = match serde_json::to_vec_pretty(&summary) {
                Ok(json) => record.write("result.json", &json).await,
                Err(error) => Err(std::io::Error::other(error)),
            };
            match written.and(record.finish().await) {
                Ok(finished) => prune_records(root, retention, finished).await,
                Err(error) => {
                    tracing::warn!(episode = %episode.id, %error, "cannot complete the episode record");
                }
            }
            metrics::record(state, &result);
            registry.end(&episode.id, state, result);
            // The sessions are freed: the replicas stop counting this episode before its
            // client hears it ended.
            drop(placement);
            if let Some(event) = event {
                sink.emit(event).await;
            }
        };
        tokio::spawn(episode_task.instrument(span));
        Ok((id, events))
    }
}

/// Applies the record retention after `finished` was written, off the async threads.
async fn prune_records(root: PathBuf, retention: RecordRetention, finished: PathBuf) {
    let pruned =
        tokio::task::spawn_blocking(move || retention::prune(&root, &retention, &finished)).await;
    match pruned {
        Ok(Ok(deleted)) => {
            for path in deleted {
                tracing::info!(record = %path.display(), "old episode record deleted (record_retention)");
            }
        }
        Ok(Err(error)) => tracing::warn!(%error, "cannot apply record_retention"),
        Err(error) => tracing::warn!(%error, "record_retention worker failed"),
    }
}

/// The orchestrator in-process, as `grapheqa eval` and tests call it: the same logic as the
/// gRPC edge ([`crate::server`]), errors in the service model.
#[service::async_trait]
impl service::Orchestrator for Orchestrator {
    async fn run_episode(
        &self,
        request: RunEpisodeRequest,
    ) -> Result<ServiceStream<RunEpisodeResponse>, ServiceError> {
        let (id, events) = Orchestrator::run_episode(self, request).await?;
        tracing::info!(episode = %id, "episode started");
        Ok(Box::pin(ReceiverStream::new(events).map(Ok)))
    }

    async fn get_episode(
        &self,
        request: GetEpisodeRequest,
    ) -> Result<GetEpisodeResponse, ServiceError> {
        let id = request.episode_id;
        let record = self.registry.get(&id).ok_or_else(|| {
            ServiceError::new(
                ErrorCode::NotFound,
                format!(
                    "episode_id {}: no such episode",
                    grapheqa_proto::quoted(&id)
                ),
            )
        })?;
        Ok(GetEpisodeResponse {
            record: Some(record),
        })
    }

    async fn list_episodes(
        &self,
        _request: ListEpisodesRequest,
    ) -> Result<ListEpisodesResponse, ServiceError> {
        Ok(ListEpisodesResponse {
            records: self.registry.list(),
        })
    }
}

#[cfg(test)]
mod tests {
    use grapheqa_proto::v1::{
        EnvironmentTarget, GotoFrontierStep, LoopOverrides, PlannerDecision, PlannerStep,
        SceneSpec, planner_step, scene_spec,
    };
    use grapheqa_proto::{ErrorCode, ErrorDetail, ServiceError};

    use super::*;
    use crate::episode::tests::fakes;

    fn valid() -> RunEpisodeRequest {
        RunEpisodeRequest {
            question: "How many chairs are in the dining room?".into(),
            choices: vec!["2".into(), "4".into()],
            environment: Some(EnvironmentTarget {
                scene: Some(SceneSpec {
                    scene: Some(scene_spec::Scene::HouseSeed(3)),
                    floor: 0,
                }),
                ..Default::default()
            }),
            ..Default::default()
        }
    }

    fn message(result: Result<(), RunError>) -> String {
        result.unwrap_err().to_string()
    }

    /// The field the error names, as a client reads it: the `INVALID_FIELD` detail.
    fn field(result: Result<(), RunError>) -> String {
        let error = ServiceError::from(result.unwrap_err());
        assert_eq!(error.code(), ErrorCode::InvalidArgument);
        match error.detail() {
            Some(ErrorDetail::Field { field }) => field.clone(),
            other => panic!("no field detail: {other:?}"),
        }
    }

    #[test]
    fn requests_are_checked_field_by_field() {
        assert!(check_request(&valid()).is_ok());
        let mut request = valid();
        request.question = "  ".into();
        assert_eq!(message(check_request(&request)), "question is empty");
        assert_eq!(field(check_request(&request)), "question");
        let mut request = valid();
        request.choices[1] = String::new();
        assert_eq!(message(check_request(&request)), "choices[1] is empty");
        assert_eq!(field(check_request(&request)), "choices[1]");
        let mut request = valid();
        request.choices = vec!["x".into(); 27];
        assert_eq!(field(check_request(&request)), "choices");
        let mut request = valid();
        request.environment = None;
        assert!(message(check_request(&request)).starts_with("environment is missing"));
        assert_eq!(field(check_request(&request)), "environment");
        let mut request = valid();
        request.environment = Some(EnvironmentTarget::default());
        assert!(message(check_request(&request)).starts_with("environment.scene is missing"));
        assert_eq!(field(check_request(&request)), "environment.scene");
        let mut request = valid();
        request.episode_id = "../../etc".into();
        assert!(message(check_request(&request)).starts_with("episode_id"));
        assert_eq!(field(check_request(&request)), "episode_id");
        // An external environment may pick its own scene.
        let mut request = valid();
        request.environment = Some(EnvironmentTarget {
            address: "http://robot:50054".into(),
            ..Default::default()
        });
        assert!(check_request(&request).is_ok());
    }

    #[tokio::test]
    async fn an_unknown_variant_is_refused_before_anything_starts() {
        let records = tempfile::tempdir().unwrap();
        let orchestrator = Orchestrator::new(OrchestratorConfig {
            record_dir: records.path().to_owned(),
            ..OrchestratorConfig::default()
        })
        .unwrap();
        let mut request = valid();
        request.overrides = Some(LoopOverrides {
            variant: Some(42),
            ..Default::default()
        });
        let error = orchestrator.run_episode(request).await.unwrap_err();
        assert!(
            matches!(&error, RunError::InvalidArgument { field, message }
                if field == "overrides.variant" && message.starts_with("overrides.variant")),
            "{error}"
        );
        // Nothing was started or recorded.
        assert!(orchestrator.registry().list().is_empty());
        assert_eq!(std::fs::read_dir(records.path()).unwrap().count(), 0);
    }

    /// An orchestrator on the episode fakes; past its script the planner never answers.
    fn on_fakes(
        records: &std::path::Path,
        script: Vec<Result<PlannerDecision, ServiceError>>,
    ) -> (Orchestrator, fakes::Shared) {
        let (services, log) = fakes::services(fakes::house(), script, None);
        let config = OrchestratorConfig {
            record_dir: records.to_owned(),
            ..OrchestratorConfig::default()
        };
        (Orchestrator::with_services(config, services), log)
    }

    /// Polls `done` until it holds; a bounded wait so a regression fails instead of hanging.
    async fn eventually(what: &str, done: impl Fn() -> bool) {
        let waited = tokio::time::timeout(std::time::Duration::from_secs(20), async {
            while !done() {
                tokio::time::sleep(std::time::Duration::from_millis(10)).await;
            }
        })
        .await;
        assert!(waited.is_ok(), "timed out waiting for {what}");
    }

    #[tokio::test]
    async fn a_client_that_drops_its_stream_cancels_the_episode_and_frees_its_sessions() {
        let records = tempfile::tempdir().unwrap();
        let (orchestrator, log) = on_fakes(records.path(), Vec::new());
        let (id, events) = orchestrator.run_episode(valid()).await.unwrap();
        eventually("the first Plan call", || {
            !log.lock().unwrap().plans.is_empty()
        })
        .await;
        drop(events);

        let state = || orchestrator.registry().get(&id).map(|r| r.state());
        eventually("the cancelled state", || {
            state() == Some(EpisodeState::Cancelled)
        })
        .await;
        assert_eq!(
            log.lock().unwrap().freed,
            ["mapping", "memory", "environment"]
        );
        let summary: serde_json::Value = serde_json::from_slice(
            &std::fs::read(records.path().join(&id).join("result.json")).unwrap(),
        )
        .unwrap();
        assert_eq!(summary["state"], "EPISODE_STATE_CANCELLED");
        assert!(summary["failure"].is_null());
    }

    #[tokio::test]
    async fn a_failed_episode_is_no_success_even_when_its_last_answer_was_right() {
        // The planner answers right (A) unconfidently and walks, then goes down.
        let right = PlannerDecision {
            answer: "A".into(),
            confidence_level: 0.5,
            steps: vec![PlannerStep {
                step: Some(planner_step::Step::GotoFrontier(GotoFrontierStep {
                    frontier_id: "frontier_0".into(),
                    explanation_frontier: String::new(),
                })),
            }],
            ..Default::default()
        };
        let down = ServiceError::new(ErrorCode::Unavailable, "planner down");
        let records = tempfile::tempdir().unwrap();
        let (orchestrator, log) = on_fakes(records.path(), vec![Ok(right), Err(down)]);
        let mut request = valid();
        request.answer_key = "A".into();
        let (id, mut events) = orchestrator.run_episode(request).await.unwrap();
        let mut last = None;
        while let Some(event) = events.recv().await {
            last = event.event;
        }
        // The client hears the planner's code as a value, not only in the message.
        let Some(Event::Failed(failed)) = last else {
            panic!("expected a failure, got {last:?}");
        };
        assert_eq!(failed.stage, "planner");
        let error = failed.error.unwrap();
        assert_eq!(error.code, tonic::Code::Unavailable as i32);
        assert_eq!(error.message, "planner down");
        assert!(error.reason.is_empty() && error.metadata.is_empty());
        // So does result.json.
        let summary: serde_json::Value = serde_json::from_slice(
            &std::fs::read(records.path().join(&id).join("result.json")).unwrap(),
        )
        .unwrap();
        assert_eq!(summary["failure"]["error"]["code"], 14, "{summary}");

        let record = orchestrator.registry().get(&id).unwrap();
        assert_eq!(record.state(), EpisodeState::Failed);
        let result = record.result.unwrap();
        assert_eq!((result.answer.as_str(), result.planning_steps), ("A", 1));
        assert_eq!(result.success, Some(false));
        assert_eq!(log.lock().unwrap().executed, [5]);
    }

    #[tokio::test]
    async fn finished_records_beyond_the_retention_are_deleted_oldest_first() {
        let records = tempfile::tempdir().unwrap();
        let down = || Err(ServiceError::new(ErrorCode::Unavailable, "planner down"));
        let (services, _) = fakes::services(fakes::house(), vec![down(), down(), down()], None);
        let config = OrchestratorConfig {
            record_dir: records.path().to_owned(),
            record_retention: RecordRetention {
                max_episodes: 2,
                max_bytes: 0,
            },
            ..OrchestratorConfig::default()
        };
        let orchestrator = Orchestrator::with_services(config, services);
        for id in ["ep-1", "ep-2", "ep-3"] {
            let mut request = valid();
            request.episode_id = id.into();
            let (_, mut events) = orchestrator.run_episode(request).await.unwrap();
            while events.recv().await.is_some() {}
        }
        let mut kept: Vec<_> = std::fs::read_dir(records.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        kept.sort();
        assert_eq!(kept, ["ep-2", "ep-3"]);
        // The registry still answers for the deleted one.
        assert!(orchestrator.registry().get("ep-1").is_some());
    }

    #[tokio::test]
    async fn given_services_refuse_an_environment_address() {
        let records = tempfile::tempdir().unwrap();
        let (orchestrator, _) = on_fakes(records.path(), Vec::new());
        let mut request = valid();
        request.environment = Some(EnvironmentTarget {
            address: "http://robot:50054".into(),
            ..Default::default()
        });
        let error = orchestrator.run_episode(request).await.unwrap_err();
        assert!(
            matches!(&error, RunError::InvalidArgument { field, message }
                if field == "environment.address" && message.starts_with("environment.address")),
            "{error}"
        );
        assert!(orchestrator.registry().list().is_empty());
    }

    #[test]
    fn overrides_replace_the_configured_loop_and_are_checked() {
        let config = OrchestratorConfig::default().episode;
        let mut request = valid();
        request.overrides = Some(LoopOverrides {
            max_steps: Some(3),
            confidence_threshold: None,
            top_k: Some(4),
            ..Default::default()
        });
        let params = loop_params(&config, &request).unwrap();
        assert_eq!((params.max_steps, params.top_k), (3, 4));
        assert_eq!(params.confidence_threshold, 0.9);
        request.overrides = Some(LoopOverrides {
            confidence_threshold: Some(1.5),
            ..Default::default()
        });
        let error = loop_params(&config, &request).unwrap_err().to_string();
        assert!(
            error.starts_with("overrides.confidence_threshold"),
            "{error}"
        );
        assert_eq!(
            field(loop_params(&config, &request).map(drop)),
            "overrides.confidence_threshold"
        );
    }
}

/// The orchestrator's OpenTelemetry metrics: episodes by outcome, planning steps, trajectory
/// length.
mod metrics {
    use std::sync::LazyLock;

    use grapheqa_proto::v1::{EpisodeResult, EpisodeState};
    use opentelemetry::{
        KeyValue,
        metrics::{Counter, Histogram},
    };

    struct Instruments {
        episodes: Counter<u64>,
        steps: Histogram<u64>,
        length_m: Histogram<f64>,
    }

    static INSTRUMENTS: LazyLock<Instruments> = LazyLock::new(|| {
        let meter = grapheqa_runtime::meter();
        Instruments {
            episodes: meter
                .u64_counter("grapheqa.orchestrator.episodes")
                .with_description(
                    "Episodes ended, by state (finished, failed, cancelled) and success",
                )
                .build(),
            steps: meter
                .u64_histogram("grapheqa.orchestrator.planning_steps")
                .with_description("Planning steps per ended episode")
                .build(),
            length_m: meter
                .f64_histogram("grapheqa.orchestrator.trajectory_length")
                .with_unit("m")
                .with_description("Trajectory length per ended episode")
                .build(),
        }
    });

    pub(super) fn record(state: EpisodeState, result: &EpisodeResult) {
        let instruments = &*INSTRUMENTS;
        let success = match result.success {
            Some(true) => "yes",
            Some(false) => "no",
            None => "unknown",
        };
        let attributes = [
            KeyValue::new("state", state.as_str_name()),
            KeyValue::new("success", success),
        ];
        instruments.episodes.add(1, &attributes);
        instruments
            .steps
            .record(u64::from(result.planning_steps), &attributes);
        instruments
            .length_m
            .record(result.trajectory_length_m, &attributes);
    }
}
