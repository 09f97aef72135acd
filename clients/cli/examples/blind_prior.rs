//! The blind prior's success and chance per category on an HM-EQA-format questions file,
//! without running episodes (the prior reads only the question and its options):
//!
//!     grapheqa sim questions --seeds 0..49 --out q
//!     cargo run -p grapheqa-cli --example blind_prior -- q/questions.csv
//!
//! It measures how far a question set lets a guess from the text alone beat chance.

use std::{collections::BTreeMap, io::Write as _};

use anyhow::Context as _;
use grapheqa_planner::{BackendKind, Planner, PlannerConfig};
use grapheqa_proto::v1::{PlanRequest, SceneGraph};

#[tokio::main(flavor = "current_thread")]
async fn main() -> anyhow::Result<()> {
    let path = std::env::args()
        .nth(1)
        .context("usage: blind_prior QUESTIONS.csv")?;
    let text = std::fs::read_to_string(&path).with_context(|| format!("reading {path}"))?;
    let questions = grapheqa_sim::read_questions(&text)?;
    let planner = Planner::new(&PlannerConfig {
        backend: BackendKind::Prior,
        ..PlannerConfig::default()
    })?;
    // Per category: questions, prior successes, summed chance.
    let mut rows: BTreeMap<String, (usize, usize, f64)> = BTreeMap::new();
    for q in &questions {
        let request = PlanRequest {
            question: q.question.clone(),
            choices: q.choices.clone(),
            scene_graph: Some(SceneGraph::default()),
            ..PlanRequest::default()
        };
        let answer = planner.plan(&request).await?.decision.map(|d| d.answer);
        let real = q
            .choices
            .iter()
            .filter(|c| !c.to_lowercase().contains("do not choose"))
            .count()
            .max(1);
        for key in [q.label.clone(), "all".to_owned()] {
            let row = rows.entry(key).or_default();
            row.0 += 1;
            row.1 += usize::from(answer.as_deref() == Some(q.answer.as_str()));
            row.2 += 1.0 / real as f64;
        }
    }
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "| category | questions | prior success % | chance % | prior − chance (points) |"
    )?;
    writeln!(out, "|---|---:|---:|---:|---:|")?;
    for (category, (n, wins, chance)) in rows {
        let (prior, chance) = (100.0 * wins as f64 / n as f64, 100.0 * chance / n as f64);
        writeln!(
            out,
            "| {category} | {n} | {prior:.1} | {chance:.1} | {:+.1} |",
            prior - chance
        )?;
    }
    Ok(())
}
