//! `grapheqa demo`: `ask` on a question the simulator generated for a house, with the
//! ground-truth answer printed next to the agent's.

use std::{io::Write as _, path::PathBuf, process::ExitCode};

use anyhow::Context as _;
use clap::Args;
use grapheqa_sim::{Census, House, QuestionConfig, generate_questions};
use grapheqa_stack::StackConfig;

use crate::{
    ask::{self, AskArgs},
    house::StoreyArgs,
    variant::VariantArg,
};

/// Run one generated question of a simulator house end to end and compare with the truth.
///
/// Needs no network and no model: the simulator, the label-overlap memory scorer and the
/// heuristic planner (a rule-based baseline) unless the config file says otherwise.
#[derive(Debug, Args)]
pub(crate) struct DemoArgs {
    /// Simulator house seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Which of the house's generated questions (see `grapheqa sim questions`); with
    /// --floors, the ground floor's come first, then each storey's above.
    #[arg(long, default_value_t = 0)]
    question: usize,
    #[command(flatten)]
    house: StoreyArgs,
    /// Planning step budget (T_max); default from the config (20).
    #[arg(long)]
    max_steps: Option<u32>,
    /// The method or one of the paper's baselines and ablations; default: full.
    #[arg(long, value_enum)]
    variant: Option<VariantArg>,
    /// TOML config file with a table per service.
    #[arg(long, env = "GRAPHEQA_CONFIG")]
    config: Option<PathBuf>,
    /// Where episode records go (default `episodes/`).
    #[arg(long)]
    record_dir: Option<PathBuf>,
    /// Also write the episode as a Rerun recording to this .rrd file (needs the Python
    /// package with rerun-sdk).
    #[arg(long)]
    rerun: Option<PathBuf>,
}

pub(crate) async fn run(args: DemoArgs) -> anyhow::Result<ExitCode> {
    // The houses the in-process simulator serves: `[sim.house]` with the flags applied.
    let mut house_config = StackConfig::load(args.config.as_deref())?.sim.house;
    args.house.apply(&mut house_config)?;
    let census = Census::of(&house_config);
    let storeys: Vec<House> = (0..house_config.floors)
        .map(|floor| House::generate_storey(args.seed, floor, &house_config))
        .collect();
    let questions: Vec<_> = storeys
        .iter()
        .flat_map(|storey| {
            generate_questions(storey, &census, &QuestionConfig::default())
                .questions
                .into_iter()
                .map(move |q| (storey, q))
        })
        .collect();
    let count = questions.len();
    let (house, question) = questions
        .get(args.question)
        .with_context(|| {
            format!(
                "house {} has {count} questions; --question {} is out of range",
                args.seed, args.question
            )
        })?
        .clone();
    eprintln!(
        "house {} floor {} ({} rooms), {} question: {}",
        args.seed,
        house.floor,
        house.rooms.len(),
        question.label,
        question.question
    );
    for (i, choice) in question.choices.iter().enumerate() {
        eprintln!("  {}. {choice}", char::from(b'A' + i as u8));
    }
    let result = ask::ask(&AskArgs {
        question: question.question.clone(),
        choices: question.choices.clone(),
        seed: args.seed,
        floor: house.floor,
        house: args.house.clone(),
        answer_key: Some(question.answer.clone()),
        max_steps: args.max_steps,
        variant: args.variant,
        config: args.config,
        record_dir: args.record_dir,
        rerun: args.rerun,
        orchestrator: None,
        perception: false,
        client: Default::default(),
    })
    .await?;
    writeln!(
        std::io::stdout().lock(),
        "ground truth: {} — {}",
        question.answer,
        question.answer_text().unwrap_or("?")
    )?;
    let verdict = match result.success {
        Some(true) => "the agent is right",
        Some(false) => "the agent is wrong",
        None => "not scored",
    };
    writeln!(std::io::stdout().lock(), "{verdict}")?;
    Ok(ExitCode::SUCCESS)
}
