//! Runs episode specs against an orchestrator (in-process or deployed: any
//! [`Orchestrator`]), `workers` at a time, appending one result line per episode as it ends
//! and skipping those already in the results file.

use std::{
    sync::Arc,
    time::{Duration, Instant},
};

use anyhow::Context as _;
use grapheqa_proto::{
    service::Orchestrator,
    v1::{
        EnvironmentTarget, LoopOverrides, Pose2D, RunEpisodeRequest, SceneSpec, Variant, scene_spec,
    },
};
use indicatif::ProgressBar;
use tokio::{sync::Semaphore, task::JoinSet};

use crate::{
    EpisodeSpec, Scene,
    episode::{self, Ending},
    judge::{self, Judge},
    report,
    results::ResultsFile,
    results::{EpisodeLine, Stop},
    shard::Shard,
};

/// How to run.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Episodes in flight at once.
    pub workers: usize,
    /// Name of the planner configuration, recorded on every line.
    pub planner: String,
    pub shard: Option<Shard>,
    /// T_max sent with every request; `None` keeps the orchestrator's. When given it is also
    /// the budget a line's [`Stop`] is judged against (an unconfident episode without it
    /// records none).
    pub max_steps: Option<u32>,
    /// The method or a baseline/ablation for every episode; `None` keeps the server's default.
    pub variant: Option<Variant>,
    /// An external environment every episode runs in (a Habitat bridge); `None`: the
    /// orchestrator's configured one.
    pub environment: Option<String>,
}

/// What a run did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunStats {
    pub ran: usize,
    pub skipped: usize,
    pub successes: usize,
    pub failed: usize,
    pub elapsed: Duration,
}

impl RunStats {
    pub fn episodes_per_minute(&self) -> f64 {
        self.ran as f64 / self.elapsed.as_secs_f64().max(1e-9) * 60.0
    }
}

/// The `RunEpisode` request of `spec`: its question, choices and answer key, in its scene from
/// its start pose (none: the environment picks one), with the step budget and variant given
/// (`None`: the server's) in `environment` (`None`: the orchestrator's own). `grapheqa ask`
/// sends its question through it too.
pub fn request(
    spec: &EpisodeSpec,
    max_steps: Option<u32>,
    variant: Option<Variant>,
    environment: Option<&str>,
) -> RunEpisodeRequest {
    let scene = match &spec.scene {
        Scene::HouseSeed(seed) => scene_spec::Scene::HouseSeed(*seed),
        Scene::SceneId(id) => scene_spec::Scene::SceneId(id.clone()),
    };
    RunEpisodeRequest {
        question: spec.question.clone(),
        choices: spec.choices.clone(),
        environment: Some(EnvironmentTarget {
            scene: Some(SceneSpec {
                scene: Some(scene),
                floor: spec.floor,
            }),
            start_pose: spec
                .start_pose
                .map(|[x, y, yaw_rad]| Pose2D { x, y, yaw_rad }),
            address: environment.unwrap_or_default().to_owned(),
        }),
        overrides: Some(LoopOverrides {
            max_steps,
            variant: variant.map(Into::into),
            ..Default::default()
        }),
        answer_key: spec.answer_key.clone().unwrap_or_default(),
        episode_id: String::new(),
    }
}

/// Runs one episode to its end, and has an open-vocabulary answer judged. `Err` only when the
/// orchestrator could not be reached or broke the stream, or the judge failed: then nothing is
/// recorded, so a rerun tries the episode again.
async fn run_one(
    orchestrator: Arc<dyn Orchestrator>,
    judge: Option<Judge>,
    spec: EpisodeSpec,
    options: Arc<RunOptions>,
) -> anyhow::Result<EpisodeLine> {
    let started = Instant::now();
    let request = request(
        &spec,
        options.max_steps,
        options.variant,
        options.environment.as_deref(),
    );
    let events = orchestrator
        .run_episode(request)
        .await
        .with_context(|| format!("starting episode {}", spec.id))?;
    let followed = episode::follow(events, |_| {})
        .await
        .with_context(|| format!("episode {}", spec.id))?;
    let (result, failure) = match followed.ending {
        Some(Ending::Finished(result)) => (result, None),
        Some(Ending::Failed(failed)) => (
            failed.partial.unwrap_or_default(),
            Some(format!("{}: {}", failed.stage, failed.message)),
        ),
        None => anyhow::bail!("episode {}: no final event", spec.id),
    };
    let grade = match &judge {
        Some(judge) => Some(judge.grade(&spec, &result.answer).await?),
        None => None,
    };
    let question_hash = spec.question_hash();
    let stop = if failure.is_some() {
        None
    } else {
        Stop::of(result.confident, result.planning_steps, options.max_steps)
    };
    Ok(EpisodeLine {
        id: spec.id,
        dataset: spec.dataset,
        category: spec.category,
        floor: Some(spec.floor),
        planner: options.planner.clone(),
        shard: options.shard.map(|s| s.to_string()),
        question: spec.question,
        answer_key: spec.answer_key,
        answer: result.answer,
        confident: result.confident,
        success: result.success,
        llm_match_score: grade.as_ref().map(|g| g.score),
        judge_rubric: grade.as_ref().and_then(|g| g.rubric.clone()),
        judge_model: grade.and_then(|g| g.model),
        planning_steps: result.planning_steps,
        trajectory_length_m: result.trajectory_length_m,
        prompt_tokens: result.prompt_tokens,
        completion_tokens: result.completion_tokens,
        latency_ms: result
            .latencies
            .into_iter()
            .map(|l| (l.stage, (l.total_ms, l.calls)))
            .collect(),
        wall_ms: started.elapsed().as_secs_f64() * 1e3,
        failure,
        start_source: Some(result.start_source).filter(|s| !s.is_empty()),
        question_hash: Some(question_hash),
        stop,
    })
}

/// Runs every spec not yet in `results` on `orchestrator`; `judge` grades open-vocabulary
/// answers and is required when the specs to run hold any.
pub async fn run(
    specs: Vec<EpisodeSpec>,
    results: &mut ResultsFile,
    orchestrator: Arc<dyn Orchestrator>,
    judge: Option<Judge>,
    options: RunOptions,
    progress: &ProgressBar,
) -> anyhow::Result<RunStats> {
    let started = Instant::now();
    let total = specs.len();
    let todo: Vec<EpisodeSpec> = specs
        .into_iter()
        .filter(|s| !results.is_done(&s.id))
        .collect();
    let skipped = total - todo.len();
    progress.set_length(todo.len() as u64);
    anyhow::ensure!(
        judge.is_some() || !todo.iter().any(judge::is_open_vocabulary),
        "open-vocabulary episodes need a judge (a planner)"
    );
    let options = Arc::new(options);
    let slots = Arc::new(Semaphore::new(options.workers.max(1)));
    let mut running = JoinSet::new();
    let mut stats = RunStats {
        ran: 0,
        skipped,
        successes: 0,
        failed: 0,
        elapsed: Duration::ZERO,
    };
    // Sum of LLM-Match % and judged episodes so far, for the progress line.
    let mut llm_match = (0.0, 0usize);
    let mut record =
        |line: anyhow::Result<EpisodeLine>, stats: &mut RunStats| -> anyhow::Result<()> {
            let line = line?;
            if let Some(score) = line.llm_match_score {
                llm_match.0 += report::llm_match_percent(score);
                llm_match.1 += 1;
            }
            stats.ran += 1;
            stats.successes += usize::from(line.success == Some(true));
            stats.failed += usize::from(line.failure.is_some());
            results
                .append(&line)
                .with_context(|| format!("appending to {}", results.path().display()))?;
            progress.inc(1);
            let judged = match llm_match {
                (_, 0) => String::new(),
                (sum, n) => format!(" judged {:.1}% of {n}", sum / n as f64),
            };
            progress.set_message(format!(
                "success {}/{} failed {}{judged}",
                stats.successes, stats.ran, stats.failed
            ));
            Ok(())
        };
    for spec in todo {
        let permit = Arc::clone(&slots).acquire_owned().await?;
        let (orchestrator, options) = (Arc::clone(&orchestrator), Arc::clone(&options));
        let judge = judge.clone().filter(|_| judge::is_open_vocabulary(&spec));
        running.spawn(async move {
            let line = run_one(orchestrator, judge, spec, options).await;
            drop(permit);
            line
        });
        // Write whatever finished meanwhile, so lines land as episodes end.
        while let Some(done) = running.try_join_next() {
            record(done?, &mut stats)?;
        }
    }
    while let Some(done) = running.join_next().await {
        record(done?, &mut stats)?;
    }
    stats.elapsed = started.elapsed();
    Ok(stats)
}
