//! `grapheqa eval`: run a benchmark (resumable, shardable), merge shards, report the tables.
//! The run is [`grapheqa_eval::benchmark`]'s; this module parses arguments and reports.

use std::{io::Write as _, path::Path, path::PathBuf, process::ExitCode, time::Duration};

use anyhow::Context as _;
use clap::{Args, Subcommand, ValueEnum};
use grapheqa_eval::{
    benchmark::{self, Benchmark},
    blind, datasets, predictions, report, rerun,
    shard::Shard,
};
use grapheqa_planner::BackendKind;
use grapheqa_runtime::security::ClientSecurity;
use grapheqa_stack::StackConfig;
use indicatif::{ProgressBar, ProgressStyle};

use crate::args::{ClientArgs, StoreyArgs};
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
        /// The blind baselines' results directory (`eval blind --out`, or `eval --planner
        /// prior`, on the same dataset), to compare every planner with; blind lines in DIR
        /// are used as well.
        #[arg(long)]
        prior: Option<PathBuf>,
        /// Also write the Markdown report here (e.g. bench/results/NAME.md, to commit).
        #[arg(long)]
        summary: Option<PathBuf>,
    },
    /// Score the blind baselines on a dataset's questions without running episodes: the rule
    /// prior, and with --train a text-only guesser fitted on other houses' questions.
    Blind(BlindArgs),
}

#[derive(Debug, Args)]
struct BlindArgs {
    /// The questions to guess: synth:A..B, hm-eqa:DIR or open-eqa:FILE.json (multiple choice).
    #[arg(long)]
    dataset: String,
    /// Questions of other houses to fit the guesser on, e.g. synth:1000..1999.
    #[arg(long)]
    train: Option<String>,
    /// Write episodes.jsonl (both baselines' lines, for `eval report --prior DIR`) and blind.md here.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Also write the table here (e.g. bench/results/NAME.md, to commit).
    #[arg(long)]
    summary: Option<PathBuf>,
    /// TOML config file; its [sim.house] makes the synthetic questions.
    #[arg(long, env = "GRAPHEQA_CONFIG")]
    config: Option<PathBuf>,
    #[command(flatten)]
    house: StoreyArgs,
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
            let (n, predictions) = benchmark::merge(&dir)?;
            let merged = dir.join("episodes.jsonl");
            eprintln!("merged {n} episodes into {}", merged.display());
            report_predictions(&dir, predictions);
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
        Some(Action::Blind(args)) => {
            let mut config = StackConfig::load(args.config.as_deref())?;
            args.house.apply(&mut config.sim.house)?;
            let house = &config.sim.house;
            let test = datasets::load(&args.dataset, house)?;
            let train = args
                .train
                .as_deref()
                .map(|train| datasets::load(train, house))
                .transpose()?;
            let table = blind::run(
                train.as_deref(),
                &test,
                args.out.as_deref(),
                args.summary.as_deref(),
            )
            .await?;
            std::io::stdout().lock().write_all(table.as_bytes())?;
            Ok(ExitCode::SUCCESS)
        }
        None => Box::pin(run_benchmark(args.run)).await,
    }
}

/// Says where OpenEQA's predictions file is and how to score it, when one was written.
fn report_predictions(dir: &Path, predictions: Option<usize>) {
    if let Some(n) = predictions {
        eprintln!(
            "{n} OpenEQA predictions in {} (score: python evaluate-predictions.py {} --dataset {})",
            dir.join(predictions::FILE).display(),
            dir.join(predictions::FILE).display(),
            dir.join(predictions::QUESTIONS_FILE).display(),
        );
    }
}

/// The progress line of a run of many episodes (the runner sets its length and message).
pub(crate) fn progress_bar() -> ProgressBar {
    let progress = ProgressBar::new(0);
    progress.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} {msg} eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    progress.enable_steady_tick(Duration::from_millis(200));
    progress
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
    let variant = args.variant.proto();
    let run = Benchmark {
        dataset,
        choices: args.choices,
        shard: args.shard,
        label: args
            .label
            .unwrap_or_else(|| benchmark::default_label(backend, variant)),
        variant,
        workers: args.workers,
        out: args.out,
        new_run: args.new_run,
        max_steps: args.max_steps,
        orchestrator: args.orchestrator,
        environment: args.environment,
        judge: args.judge,
        security: ClientSecurity::from(&args.client),
    };
    let questions = run.questions(&config.sim.house)?;
    let (mut results, deleted) = run.claim(&config, &questions.hash)?;
    if deleted {
        eprintln!(
            "--new-run: deleted the previous {}",
            run.results_path().display()
        );
    }
    let progress = progress_bar();
    let outcome = run
        .run(&config, questions.specs, &mut results, &progress)
        .await;
    progress.finish_and_clear();
    let finished = outcome?;
    if let Some(dir) = &args.rerun {
        let written = rerun::record_all(&run.records_dir(), dir)?;
        for recording in &written {
            eprintln!("rerun: {}", recording.display());
        }
        eprintln!("{} Rerun recordings in {}", written.len(), dir.display());
    }
    report_predictions(&run.out, finished.predictions);
    let stats = finished.stats;
    eprintln!(
        "{} episodes run ({} skipped as done), {} successes, {} failed, {:.1} s, {:.1} episodes/min with {} workers{}; results in {}",
        stats.ran,
        stats.skipped,
        stats.successes,
        stats.failed,
        stats.elapsed.as_secs_f64(),
        stats.episodes_per_minute(),
        run.workers,
        benchmark::peak_rss_mib().map_or_else(String::new, |m| format!(", peak RSS {m:.0} MiB")),
        run.results_path().display(),
    );
    Ok(ExitCode::SUCCESS)
}
