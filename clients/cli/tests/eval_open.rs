//! `grapheqa eval` on open-vocabulary questions as a process: every episode's answer is judged
//! by the in-process planner's `JudgeAnswer` (here the heuristic backend's string-match
//! baseline) and its line carries the mark; a rerun writes nothing twice; the report shows the
//! LLM-Match section.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::{path::Path, process::Command};

use serde_json::Value;

const BIN: &str = env!("CARGO_BIN_EXE_grapheqa");

/// Small frames and a short step budget keep a debug-build episode to a few seconds.
const CONFIG: &str = "[sim.camera]\nwidth = 96\nheight = 72\n";

fn eval(dir: &Path) {
    let output = Command::new(BIN)
        .args(["eval", "--dataset", "synth-open:0..0", "--shard", "0/4"])
        .args(["--workers", "2", "--max-steps", "2", "--out"])
        .arg(dir.join("results"))
        .arg("--config")
        .arg(dir.join("grapheqa.toml"))
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

fn lines(dir: &Path) -> Vec<Value> {
    std::fs::read_to_string(dir.join("results/episodes.shard-0-of-4.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn open_vocabulary_answers_are_judged_once_and_reported_as_llm_match() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("grapheqa.toml"), CONFIG).unwrap();
    eval(dir.path());
    let first = lines(dir.path());
    assert!(!first.is_empty());
    for line in &first {
        assert!(line["id"].as_str().unwrap().starts_with("synth-open-0-"));
        assert_eq!(
            line["success"],
            Value::Null,
            "no answer key: no exact match"
        );
        let score = line["llm_match_score"].as_u64().unwrap();
        assert!((1..=5).contains(&score), "{line}");
        // The heuristic planner's answer was graded by its planner's string-match judge.
        assert!(!line["answer"].as_str().unwrap().is_empty());
        assert_eq!(line["judge_model"], "string-match-judge-baseline");
    }

    // A rerun skips every finished episode: nothing is judged or written again.
    eval(dir.path());
    assert_eq!(lines(dir.path()), first);

    let results = dir.path().join("results");
    std::fs::copy(
        results.join("episodes.shard-0-of-4.jsonl"),
        results.join("episodes.jsonl"),
    )
    .unwrap();
    let output = Command::new(BIN)
        .args(["eval", "report"])
        .arg(&results)
        .output()
        .unwrap();
    assert!(output.status.success());
    let report = String::from_utf8(output.stdout).unwrap();
    assert!(
        report.contains("## LLM-Match % (open-vocabulary answers)"),
        "{report}"
    );
    let expected_pct = first
        .iter()
        .map(|l| (l["llm_match_score"].as_f64().unwrap() - 1.0) / 4.0 * 100.0)
        .sum::<f64>()
        / first.len() as f64;
    let row = format!(
        "| heuristic | string-match-judge-baseline | {} | {expected_pct:.1} |",
        first.len()
    );
    assert!(report.contains(&row), "{row} missing from\n{report}");
}
