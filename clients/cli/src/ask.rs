//! `grapheqa ask`: the main job. Starts every service in this process (or uses a deployed
//! orchestrator), runs one episode in a simulator house and prints each step as it happens.

use std::{io::Write as _, path::PathBuf, process::ExitCode, time::Duration};

use anyhow::Context as _;
use clap::Args;
use grapheqa_proto::{
    service::{Orchestrator as _, ServiceStream},
    v1::{
        EnvironmentTarget, EpisodeResult, LoopOverrides, PlannerDecided, RunEpisodeRequest,
        RunEpisodeResponse, SceneSpec, planner_step, run_episode_response::Event, scene_spec,
    },
};
use grapheqa_runtime::{
    client::{Connection, OrchestratorClient},
    security::ClientSecurity,
};
use grapheqa_stack::{LoopbackStack, StackConfig, wiring};
use indicatif::{ProgressBar, ProgressStyle};
use tokio_stream::StreamExt as _;

use crate::client::ClientArgs;
use crate::house::StoreyArgs;
use crate::variant::{self, VariantArg};

/// Ask a question about a simulator house and watch the agent explore to answer it.
///
/// With no configuration it needs no network and no model: the built-in simulator, the
/// label-overlap memory scorer and the heuristic planner (a rule-based baseline, not a VLM).
/// Point the planner at a VLM API in the config file to run the real thing.
#[derive(Debug, Args)]
pub(crate) struct AskArgs {
    /// The question, e.g. "How many chairs are in the dining room?".
    pub(crate) question: String,
    /// Answer choices separated by ';' (lettered A, B, ...); none for an open question.
    #[arg(long, value_delimiter = ';')]
    pub(crate) choices: Vec<String>,
    /// Simulator house seed.
    #[arg(long, default_value_t = 0)]
    pub(crate) seed: u64,
    /// The storey of the house to start on (0 = ground floor; see --floors).
    #[arg(long, default_value_t = 0)]
    pub(crate) floor: u32,
    #[command(flatten)]
    pub(crate) house: StoreyArgs,
    /// The correct answer letter, when known, so the result reports success.
    #[arg(long)]
    pub(crate) answer_key: Option<String>,
    /// Planning step budget (T_max); default from the config (20).
    #[arg(long)]
    pub(crate) max_steps: Option<u32>,
    /// The method or one of the paper's baselines and ablations; default: full.
    #[arg(long, value_enum)]
    pub(crate) variant: Option<VariantArg>,
    /// TOML config file with a table per service (`[planner]`, `[memory]`, ...).
    #[arg(long, env = "GRAPHEQA_CONFIG")]
    pub(crate) config: Option<PathBuf>,
    /// Where episode records go (default `episodes/`).
    #[arg(long)]
    pub(crate) record_dir: Option<PathBuf>,
    /// Use a deployed orchestrator at this URL instead of starting the services here.
    #[arg(long)]
    pub(crate) orchestrator: Option<String>,
    /// Also start the perception service here (the config's `[perception]` table: model,
    /// classes, label map) and route frames through it before mapping and memory
    /// (`[orchestrator] perception_mode`, default when_missing: frames without segmentation,
    /// such as `[sim] segmentation = false`'s).
    #[arg(long, conflicts_with = "orchestrator")]
    pub(crate) perception: bool,
    /// Also write the episode as a Rerun recording to this .rrd file (needs the Python
    /// package with rerun-sdk; not with --orchestrator, whose records stay on its host).
    #[arg(long, conflicts_with = "orchestrator")]
    pub(crate) rerun: Option<PathBuf>,
    #[command(flatten)]
    pub(crate) client: ClientArgs,
}

pub(crate) async fn run(args: AskArgs) -> anyhow::Result<ExitCode> {
    let result = ask(&args).await?;
    Ok(match result.confident {
        true => ExitCode::SUCCESS,
        false => ExitCode::from(2),
    })
}

/// Runs the episode and prints it; returns its result.
pub(crate) async fn ask(args: &AskArgs) -> anyhow::Result<EpisodeResult> {
    let (stack, url, records) = match &args.orchestrator {
        Some(url) => (None, url.clone(), None),
        None => {
            let mut config = StackConfig::load(args.config.as_deref())?;
            if args.perception {
                config.perception = Some(wiring::load(args.config.as_deref())?);
            }
            args.house.apply(&mut config.sim.house)?;
            if let Some(dir) = &args.record_dir {
                config.orchestrator.record_dir = dir.clone();
            }
            let records = config.orchestrator.record_dir.clone();
            let started = LoopbackStack::start(config).await?;
            let url = started.orchestrator_url.clone();
            (Some(started), url, Some(records))
        }
    };
    let connection = Connection::connect(&url, &ClientSecurity::from(&args.client))
        .await
        .with_context(|| format!("connecting to the orchestrator at {url}"))?;
    let orchestrator = OrchestratorClient::new(&connection, Duration::from_secs(30));
    let events = orchestrator.run_episode(episode_request(args)).await?;
    let (episode_id, outcome) = watch(events, args.max_steps.unwrap_or(20)).await?;
    if let Some(stack) = stack {
        stack.stop().await?;
    }
    let result = outcome.context("the orchestrator ended the stream without a result")??;
    print_result(args, &result, &episode_id)?;
    if let (Some(out), Some(records)) = (&args.rerun, records) {
        crate::rerun::record(&records.join(&episode_id), out)?;
    }
    Ok(result)
}

/// The episode `args` ask for, in a simulator house.
fn episode_request(args: &AskArgs) -> RunEpisodeRequest {
    RunEpisodeRequest {
        question: args.question.clone(),
        choices: args.choices.clone(),
        environment: Some(EnvironmentTarget {
            scene: Some(SceneSpec {
                scene: Some(scene_spec::Scene::HouseSeed(args.seed)),
                floor: args.floor,
            }),
            ..Default::default()
        }),
        overrides: Some(LoopOverrides {
            max_steps: args.max_steps,
            variant: variant::override_value(args.variant),
            ..Default::default()
        }),
        answer_key: args.answer_key.clone().unwrap_or_default(),
        episode_id: String::new(),
    }
}

/// Shows the episode's events as they arrive, on a progress line of `max_steps` steps; returns
/// the episode id and how it ended (`None` when the stream ended without an outcome).
async fn watch(
    mut events: ServiceStream<RunEpisodeResponse>,
    max_steps: u32,
) -> anyhow::Result<(String, Option<anyhow::Result<EpisodeResult>>)> {
    let progress = ProgressBar::new(u64::from(max_steps));
    progress.set_style(
        ProgressStyle::with_template("{spinner} step {pos}/{len} {elapsed} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    progress.enable_steady_tick(Duration::from_millis(120));
    let mut episode_id = String::new();
    let mut outcome = None;
    while let Some(event) = events.next().await {
        let event = event?;
        episode_id = event.episode_id;
        match event.event {
            Some(Event::StepStarted(started)) => {
                progress.set_position(u64::from(started.step));
                progress.set_message("mapping, remembering, planning…");
            }
            Some(Event::MapUpdated(map)) => {
                let counts = map.counts.unwrap_or_default();
                progress.set_message(format!(
                    "{} objects, {} rooms, {} frontiers; planning…",
                    counts.objects, counts.rooms, counts.frontiers
                ));
            }
            Some(Event::PlannerDecided(decided)) => say(&progress, &describe_decision(&decided)),
            Some(Event::TrajectoryExecuted(trajectory)) => say(
                &progress,
                &format!(
                    "         walked {:.1} m to {} ({} frames)",
                    trajectory.length_m, trajectory.target_id, trajectory.frames
                ),
            ),
            Some(Event::Finished(finished)) => {
                outcome = Some(Ok(finished.result.unwrap_or_default()));
            }
            Some(Event::Failed(failed)) => {
                outcome = Some(Err(anyhow::anyhow!(
                    "the episode failed in {}: {}",
                    failed.stage,
                    failed.message
                )));
            }
            None => {}
        }
    }
    progress.finish_and_clear();
    Ok((episode_id, outcome))
}

/// The answer, whether it is right (when the key is known) and where the record is.
fn print_result(args: &AskArgs, result: &EpisodeResult, episode_id: &str) -> anyhow::Result<()> {
    let mut stdout = std::io::stdout().lock();
    let choice = answer_text(&args.choices, &result.answer);
    writeln!(
        stdout,
        "answer: {}{} ({}) after {} planning steps, {:.1} m",
        result.answer,
        choice,
        if result.confident {
            "confident"
        } else {
            "not confident: step budget reached"
        },
        result.planning_steps,
        result.trajectory_length_m,
    )?;
    if let Some(success) = result.success {
        writeln!(stdout, "correct: {}", if success { "yes" } else { "no" })?;
    }
    if args.orchestrator.is_none() {
        let dir = args
            .record_dir
            .clone()
            .unwrap_or_else(|| PathBuf::from("episodes"));
        writeln!(stdout, "record: {}", dir.join(episode_id).display())?;
    }
    Ok(())
}

/// Prints a step line above the progress line, or plainly when stderr is not a terminal (the
/// progress line is hidden there, and so would be its lines).
fn say(progress: &ProgressBar, line: &str) {
    if progress.is_hidden() {
        eprintln!("{line}");
    } else {
        progress.println(line);
    }
}

/// " — <choice text>" for a letter answer.
fn answer_text(choices: &[String], answer: &str) -> String {
    let mut letters = answer.trim().chars();
    match (letters.next(), letters.next()) {
        (Some(letter), None) if letter.is_ascii_uppercase() => {
            let index = usize::from(letter as u8 - b'A');
            choices
                .get(index)
                .map(|text| format!(" — {text}"))
                .unwrap_or_default()
        }
        _ => String::new(),
    }
}

fn describe_decision(decided: &PlannerDecided) -> String {
    let decision = decided.decision.clone().unwrap_or_default();
    let action = match decision.steps.first().and_then(|s| s.step.as_ref()) {
        Some(planner_step::Step::GotoObject(object)) => format!(
            "go to {} in {}: {}",
            object.object_id, object.room_id, object.explanation_object
        ),
        Some(planner_step::Step::GotoFrontier(frontier)) => format!(
            "explore {}: {}",
            frontier.frontier_id, frontier.explanation_frontier
        ),
        None => "no further step".into(),
    };
    let room = if decided.agent_room_id.is_empty() {
        "?"
    } else {
        &decided.agent_room_id
    };
    format!(
        "step {:>2} in {room}: answer {} at confidence {:.2}{}\n         {action}",
        decided.step + 1,
        decision.answer,
        decision.confidence_level,
        if decision.is_confident {
            " (confident)"
        } else {
            ""
        },
    )
}
