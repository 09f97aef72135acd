//! `grapheqa demo`: `ask` on a question the simulator generated for a house
//! ([`grapheqa_eval::episode::generated_question`]), with the ground-truth answer printed next
//! to the agent's.

use std::{io::Write as _, process::ExitCode};

use clap::Args;
use grapheqa_eval::episode;
use grapheqa_stack::StackConfig;

use crate::ask::{self, AskArgs, EpisodeArgs};

/// Run one generated question of a simulator house end to end and compare with the truth.
///
/// Needs no network and no model: the simulator, the label-overlap memory scorer and the
/// heuristic planner (a rule-based baseline) unless the config file says otherwise.
#[derive(Debug, Args)]
pub(crate) struct DemoArgs {
    /// Which of the house's generated questions (see `grapheqa sim questions`); with
    /// --floors, the ground floor's come first, then each storey's above.
    #[arg(long, default_value_t = 0)]
    question: usize,
    #[command(flatten)]
    episode: EpisodeArgs,
}

pub(crate) async fn run(args: DemoArgs) -> anyhow::Result<ExitCode> {
    // The houses the in-process simulator serves: `[sim.house]` with the flags applied.
    let mut house_config = StackConfig::load(args.episode.config.as_deref())?.sim.house;
    args.episode.house.apply(&mut house_config)?;
    let seed = args.episode.seed;
    let (house, question) = episode::generated_question(seed, args.question, &house_config)?;
    eprintln!(
        "house {seed} floor {} ({} rooms), {} question: {}",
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
        floor: house.floor,
        answer_key: Some(question.answer.clone()),
        episode: args.episode,
        orchestrator: None,
        perception: false,
        client: Default::default(),
    })
    .await?;
    let verdict = match result.success {
        Some(true) => "the agent is right",
        Some(false) => "the agent is wrong",
        None => "not scored",
    };
    writeln!(
        std::io::stdout().lock(),
        "ground truth: {} — {}\n{verdict}",
        question.answer,
        question.answer_text().unwrap_or("?")
    )?;
    Ok(ExitCode::SUCCESS)
}
