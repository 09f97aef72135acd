//! `grapheqa ask`: the main job. Starts every service in this process (or uses a deployed
//! orchestrator), runs one episode in a simulator house and prints each step as it happens.
//! The request and the words are [`grapheqa_eval::episode`]'s; this module shows them.

use std::{io::Write as _, path::PathBuf, process::ExitCode, time::Duration};

use clap::Args;
use grapheqa_eval::{
    episode::{self, Ending, Followed},
    rerun, runner,
};
use grapheqa_proto::{
    service::ServiceStream,
    v1::{EpisodeResult, RunEpisodeResponse},
};
use grapheqa_runtime::security::ClientSecurity;
use grapheqa_stack::{LoopbackStack, StackConfig, remote, wiring};
use indicatif::{ProgressBar, ProgressStyle};

use crate::args::{ClientArgs, StoreyArgs};
use crate::variant::VariantArg;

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
    /// The storey of the house to start on (0 = ground floor; see --floors).
    #[arg(long, default_value_t = 0)]
    pub(crate) floor: u32,
    /// The correct answer letter, when known, so the result reports success.
    #[arg(long)]
    pub(crate) answer_key: Option<String>,
    #[command(flatten)]
    pub(crate) episode: EpisodeArgs,
    /// Use a deployed orchestrator at this URL instead of starting the services here.
    #[arg(long, conflicts_with = "rerun")]
    pub(crate) orchestrator: Option<String>,
    /// Also start the perception service here (the config's `[perception]` table: model,
    /// classes, label map) and route frames through it before mapping and memory
    /// (`[orchestrator] perception_mode`, default when_missing: frames without segmentation,
    /// such as `[sim] segmentation = false`'s).
    #[arg(long, conflicts_with = "orchestrator")]
    pub(crate) perception: bool,
    #[command(flatten)]
    pub(crate) client: ClientArgs,
}

/// The house, step budget, variant, configuration and records of one episode: the flags
/// `ask` and `demo` share.
#[derive(Debug, Args)]
pub(crate) struct EpisodeArgs {
    /// Simulator house seed.
    #[arg(long, default_value_t = 0)]
    pub(crate) seed: u64,
    #[command(flatten)]
    pub(crate) house: StoreyArgs,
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
    /// Also write the episode as a Rerun recording to this .rrd file (needs the Python
    /// package with rerun-sdk; not with `ask --orchestrator`, whose records stay on its host).
    #[arg(long)]
    pub(crate) rerun: Option<PathBuf>,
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
    let episode = &args.episode;
    let (stack, url) = match &args.orchestrator {
        Some(url) => (None, url.clone()),
        None => {
            let mut config = StackConfig::load(episode.config.as_deref())?;
            if args.perception {
                config.perception = Some(wiring::load(episode.config.as_deref())?);
            }
            episode.house.apply(&mut config.sim.house)?;
            if let Some(dir) = &episode.record_dir {
                config.orchestrator.record_dir = dir.clone();
            }
            let records = config.orchestrator.record_dir.clone();
            let started = LoopbackStack::start(config).await?;
            let url = started.orchestrator_url.clone();
            (Some((started, records)), url)
        }
    };
    let security = ClientSecurity::from(&args.client);
    let orchestrator = remote::orchestrator(&url, &security, Duration::from_secs(30)).await?;
    let spec = episode::asked(
        &args.question,
        &args.choices,
        episode.seed,
        args.floor,
        args.answer_key.as_deref(),
    );
    let variant = episode.variant.map(VariantArg::proto);
    let request = runner::request(&spec, episode.max_steps, variant, None);
    let events = orchestrator.run_episode(request).await?;
    let followed = watch(events, episode.max_steps.unwrap_or(20)).await?;
    let records = match stack {
        Some((stack, records)) => {
            stack.stop().await?;
            Some(records.join(&followed.episode_id))
        }
        None => None,
    };
    let result = match followed.ending {
        Some(Ending::Finished(result)) => result,
        Some(Ending::Failed(failed)) => {
            anyhow::bail!("the episode failed in {}: {}", failed.stage, failed.message)
        }
        None => anyhow::bail!("the orchestrator ended the stream without a result"),
    };
    let mut stdout = std::io::stdout().lock();
    stdout.write_all(episode::result_lines(&args.choices, &result).as_bytes())?;
    if let Some(record) = &records {
        writeln!(stdout, "record: {}", record.display())?;
    }
    drop(stdout);
    if let (Some(out), Some(record)) = (&episode.rerun, &records) {
        rerun::record(record, out)?;
        eprintln!("rerun: {}", out.display());
    }
    Ok(result)
}

/// Follows the episode on a progress line of `max_steps` steps, its decisions and walks
/// printed above it as they arrive.
async fn watch(
    events: ServiceStream<RunEpisodeResponse>,
    max_steps: u32,
) -> anyhow::Result<Followed> {
    let progress = ProgressBar::new(u64::from(max_steps));
    progress.set_style(
        ProgressStyle::with_template("{spinner} step {pos}/{len} {elapsed} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    progress.enable_steady_tick(Duration::from_millis(120));
    let followed = episode::follow(events, |event| {
        let shown = episode::show(event);
        if let Some(step) = shown.step {
            progress.set_position(u64::from(step));
        }
        if let Some(status) = shown.status {
            progress.set_message(status);
        }
        if let Some(line) = shown.line {
            say(&progress, &line);
        }
    })
    .await;
    progress.finish_and_clear();
    followed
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
