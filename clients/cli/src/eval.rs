//! `grapheqa eval`: run a benchmark (resumable, shardable), merge shards, report the tables.

use std::{
    io::Write as _,
    path::{Path, PathBuf},
    process::ExitCode,
    sync::Arc,
    time::Duration,
};

use anyhow::Context as _;
use clap::{Args, Subcommand, ValueEnum};
use grapheqa_eval::{
    datasets,
    fingerprint::{self, RunFingerprint},
    judge::{self, Judge},
    predictions, report, results, runner,
    shard::Shard,
};
use grapheqa_planner::BackendKind;
use grapheqa_proto::service::Orchestrator;
use grapheqa_runtime::{
    client::{Connection, OrchestratorClient, PlannerClient},
    security::ClientSecurity,
};
use grapheqa_stack::{InProcess, StackConfig, in_process};
use indicatif::{ProgressBar, ProgressStyle};

use crate::client::ClientArgs;
use crate::house::StoreyArgs;
use crate::variant::VariantArg;

/// Run a benchmark of many episodes, concurrently and resumably; or merge shards; or report.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub(crate) struct EvalArgs {
    #[command(subcommand)]
    action: Option<Action>,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(Debug, Subcommand)]
enum Action {
    /// Join a directory's shard files into episodes.jsonl (refuses missing or overlapping shards).
    Merge { dir: PathBuf },
    /// Print the paper's tables for a results directory; write report.md, report.csv and PNG charts.
    Report {
        dir: PathBuf,
        /// The blind prior's results directory (`eval --planner prior` on the same dataset), to
        /// compare every planner with; lines labelled `prior` in DIR are used as well.
        #[arg(long)]
        prior: Option<PathBuf>,
        /// Also write the Markdown report here (e.g. bench/results/NAME.md, to commit).
        #[arg(long)]
        summary: Option<PathBuf>,
    },
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Planner {
    /// The rule-based baseline (no network).
    Heuristic,
    /// The blind prior: answers from the question and options alone, never explores.
    Prior,
    /// The configured OpenAI-compatible backend ([planner.openai]).
    Openai,
    /// The configured Anthropic backend ([planner.anthropic]).
    Anthropic,
}

#[derive(Debug, Args)]
struct RunArgs {
    /// synth:A..B (simulator seeds), hm-eqa:DIR or open-eqa:FILE.json.
    #[arg(long)]
    dataset: Option<String>,
    /// OpenEQA only: a JSON file mapping question_id to {"choices": [...], "answer": "B"};
    /// the questions it names are asked as multiple choice and scored by exact match.
    #[arg(long)]
    choices: Option<PathBuf>,
    /// Planner backend of the in-process services (with --orchestrator: of the judge only).
    #[arg(long, value_enum, default_value_t = Planner::Heuristic)]
    planner: Planner,
    /// Name recorded on every result line; default: the planner backend's name, with the
    /// variant appended unless it is the full method (`heuristic-sg`).
    #[arg(long)]
    label: Option<String>,
    /// The method or one of the paper's baselines and ablations, for every episode.
    #[arg(long, value_enum, default_value_t = VariantArg::Full)]
    variant: VariantArg,
    /// Episodes in flight at once.
    #[arg(long, default_value_t = 1)]
    workers: usize,
    /// Results directory; a rerun of the same run (dataset, planner, variant, steps, config)
    /// skips finished episodes, another run is refused.
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// Delete the results already in --out (of any run) and start over.
    #[arg(long)]
    new_run: bool,
    /// Run only slice i of n (deterministic), writing episodes.shard-i-of-n.jsonl.
    #[arg(long)]
    shard: Option<Shard>,
    /// A deployed orchestrator; default: every service's library in this process.
    #[arg(long)]
    orchestrator: Option<String>,
    /// Also write one Rerun recording per episode record (OUT/episodes/<id>) into this
    /// directory, <id>.rrd (needs the Python package with rerun-sdk; not with --orchestrator).
    #[arg(long, conflicts_with = "orchestrator")]
    rerun: Option<PathBuf>,
    /// An external EnvironmentService every episode runs in, e.g. the Habitat bridge
    /// (`HabitatEnvironment` served from Python) for hm-eqa: and open-eqa: datasets; default:
    /// the orchestrator's environment (in-process: the simulator).
    #[arg(long)]
    environment: Option<String>,
    /// Planner that grades open-vocabulary answers (JudgeAnswer, OpenEQA's LLM-Match); default:
    /// the planner in this process (--planner, [planner]).
    #[arg(long)]
    judge: Option<String>,
    /// Planning step budget per episode (T_max); default from the config (20).
    #[arg(long)]
    max_steps: Option<u32>,
    /// TOML config file with a table per service.
    #[arg(long, env = "GRAPHEQA_CONFIG")]
    config: Option<PathBuf>,
    #[command(flatten)]
    house: StoreyArgs,
    #[command(flatten)]
    client: ClientArgs,
}

pub(crate) async fn run(args: EvalArgs) -> anyhow::Result<ExitCode> {
    match args.action {
        Some(Action::Merge { dir }) => {
            let n = results::merge(&dir)?;
            let merged = dir.join("episodes.jsonl");
            eprintln!("merged {n} episodes into {}", merged.display());
            if let Some(run) = fingerprint::read(&merged)? {
                let choices = run.choices.as_deref().map(Path::new);
                write_open_eqa_predictions(&dir, &run.dataset, choices, &merged)?;
            }
            Ok(ExitCode::SUCCESS)
        }
        Some(Action::Report {
            dir,
            prior,
            summary,
        }) => {
            let markdown = report::write_files(&dir, prior.as_deref(), summary.as_deref())?;
            std::io::stdout().lock().write_all(markdown.as_bytes())?;
            Ok(ExitCode::SUCCESS)
        }
        None => Box::pin(run_benchmark(args.run)).await,
    }
}

/// For an `open-eqa:` dataset, writes OpenEQA's predictions file next to `results` and says
/// how to score it.
fn write_open_eqa_predictions(
    dir: &Path,
    dataset: &str,
    choices: Option<&Path>,
    results: &Path,
) -> anyhow::Result<()> {
    if let Some(n) = predictions::write_for_dataset(dir, dataset, choices, results)? {
        eprintln!(
            "{n} OpenEQA predictions in {} (score: python evaluate-predictions.py {} --dataset {})",
            dir.join(predictions::FILE).display(),
            dir.join(predictions::FILE).display(),
            dir.join(predictions::QUESTIONS_FILE).display(),
        );
    }
    Ok(())
}

/// Peak resident memory of this process, from /proc (Linux).
fn peak_rss_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

async fn run_benchmark(args: RunArgs) -> anyhow::Result<ExitCode> {
    let dataset = args
        .dataset
        .context("--dataset is required (e.g. synth:0..49)")?;
    let backend = match args.planner {
        Planner::Heuristic => BackendKind::Heuristic,
        Planner::Prior => BackendKind::Prior,
        Planner::Openai => BackendKind::Openai,
        Planner::Anthropic => BackendKind::Anthropic,
    };
    let mut config = StackConfig::load(args.config.as_deref())?;
    config.planner.backend = backend;
    args.house.apply(&mut config.sim.house)?;
    // Synthetic questions come from the house configuration the in-process simulator serves
    // (with --orchestrator: the local [sim.house], which must match the deployed one).
    let mut specs = datasets::load(&dataset, &config.sim.house)?;
    if let Some(path) = &args.choices {
        specs = datasets::with_choices(specs, path)?;
    }
    if let Some(shard) = args.shard {
        specs = shard.select(specs);
    }
    let label = args.label.unwrap_or_else(|| {
        let backend = format!("{backend:?}").to_lowercase();
        match args.variant {
            VariantArg::Full => backend,
            variant => format!("{backend}-{}", variant.name()),
        }
    });
    let run = RunFingerprint {
        dataset: dataset.clone(),
        choices: args.choices.as_ref().map(|p| p.display().to_string()),
        planner: label.clone(),
        variant: args.variant.name().to_owned(),
        max_steps: args.max_steps,
        orchestrator: args
            .orchestrator
            .clone()
            .unwrap_or_else(|| "in-process".into()),
        environment: args.environment.clone(),
        config: RunFingerprint::config_hash(&config)?,
    };
    let file = args.out.join(
        args.shard
            .map_or_else(|| "episodes.jsonl".to_owned(), Shard::file_name),
    );
    if fingerprint::claim(&file, &run, args.new_run)? {
        eprintln!("--new-run: deleted the previous {}", file.display());
    }
    let mut results_file =
        results::ResultsFile::open(&file).with_context(|| format!("opening {}", file.display()))?;

    let security = ClientSecurity::from(&args.client);
    let (orchestrator, local_planner): (Arc<dyn Orchestrator>, _) = match &args.orchestrator {
        Some(url) => {
            let connection = Connection::connect(url, &security)
                .await
                .with_context(|| format!("connecting to the orchestrator at {url}"))?;
            let deadline = Duration::from_secs_f64(config.orchestrator.deadlines.rpc_s);
            (
                Arc::new(OrchestratorClient::new(&connection, deadline)),
                None,
            )
        }
        None => {
            let mut config = config.clone();
            config.orchestrator.record_dir = args.out.join("episodes");
            config.orchestrator.max_running_episodes = args.workers.max(1);
            let stack = match &args.environment {
                Some(url) => {
                    let environment =
                        in_process::remote_environment(url, &security, &config).await?;
                    InProcess::with_environment(&config, environment)?
                }
                None => InProcess::build(&config)?,
            };
            (stack.orchestrator, Some(stack.planner))
        }
    };
    let judge = match (&args.judge, local_planner) {
        _ if !specs.iter().any(judge::is_open_vocabulary) => None,
        (Some(url), _) => {
            let connection = Connection::connect(url, &security)
                .await
                .with_context(|| format!("connecting to the judge (a planner) at {url}"))?;
            let deadline = Duration::from_secs_f64(config.orchestrator.deadlines.planner_s);
            Some(Judge::new(Arc::new(PlannerClient::new(
                &connection,
                deadline,
            ))))
        }
        (None, Some(planner)) => Some(Judge::new(planner)),
        (None, None) => Some(Judge::new(in_process::planner(&config.planner)?)),
    };
    let progress = ProgressBar::new(0);
    progress.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} {msg} eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    progress.enable_steady_tick(Duration::from_millis(200));
    let options = runner::RunOptions {
        workers: args.workers,
        planner: label,
        shard: args.shard,
        max_steps: args.max_steps,
        variant: Some(args.variant.proto()),
        // In-process, the stack itself runs on the named environment.
        environment: args
            .environment
            .clone()
            .filter(|_| args.orchestrator.is_some()),
    };
    let outcome = runner::run(
        specs,
        &mut results_file,
        orchestrator,
        judge,
        options,
        &progress,
    )
    .await;
    progress.finish_and_clear();
    let stats = outcome?;
    if let Some(dir) = &args.rerun {
        let n = crate::rerun::record_all(&args.out.join("episodes"), dir)?;
        eprintln!("{n} Rerun recordings in {}", dir.display());
    }
    // A shard holds part of the questions: `eval merge` writes the predictions of the whole.
    if args.shard.is_none() {
        write_open_eqa_predictions(&args.out, &dataset, args.choices.as_deref(), &file)?;
    }
    eprintln!(
        "{} episodes run ({} skipped as done), {} successes, {} failed, {:.1} s, {:.1} episodes/min with {} workers{}; results in {}",
        stats.ran,
        stats.skipped,
        stats.successes,
        stats.failed,
        stats.elapsed.as_secs_f64(),
        stats.episodes_per_minute(),
        args.workers,
        peak_rss_mib().map_or_else(String::new, |m| format!(", peak RSS {m:.0} MiB")),
        file.display(),
    );
    Ok(ExitCode::SUCCESS)
}
