//! The blind prior's success and chance per category on an HM-EQA-format questions file,
//! without running episodes (the prior reads only the question and its options):
//!
//!     grapheqa sim questions --seeds 0..49 --out q
//!     cargo run -p grapheqa-eval --example blind_prior -- q/questions.csv
//!
//! It measures how far a question set lets a guess from the text alone beat chance.

use std::io::Write as _;

use anyhow::Context as _;
use grapheqa_eval::blind;

#[tokio::main(flavor = "current_thread")]
async fn main() -> anyhow::Result<()> {
    let path = std::env::args()
        .nth(1)
        .context("usage: blind_prior QUESTIONS.csv")?;
    let text = std::fs::read_to_string(&path).with_context(|| format!("reading {path}"))?;
    let questions = grapheqa_sim::read_questions(&text)?;
    let rows = blind::score(&questions).await?;
    std::io::stdout()
        .lock()
        .write_all(blind::markdown(&rows).as_bytes())?;
    Ok(())
}
