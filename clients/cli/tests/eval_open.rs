//! `grapheqa eval` on open-vocabulary questions as a process: every episode's answer is judged
//! by the in-process planner's `JudgeAnswer` (here the heuristic backend's string-match
//! baseline) and its line carries the mark and rubric; a rerun writes nothing twice; the report
//! names the rubric. An `open-eqa:` run writes OpenEQA's predictions file, every question once.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::{path::Path, process::Command};

use serde_json::Value;

const BIN: &str = env!("CARGO_BIN_EXE_grapheqa");

/// Small frames and a short step budget keep a debug-build episode to a few seconds.
const CONFIG: &str = "[sim.camera]\nresolution = [96, 72]\n";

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
        assert_eq!(line["judge_rubric"], "string match (not LLM-Match)");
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
        report.contains("## Judged open-vocabulary answers"),
        "{report}"
    );
    let expected_pct = first
        .iter()
        .map(|l| (l["llm_match_score"].as_f64().unwrap() - 1.0) / 4.0 * 100.0)
        .sum::<f64>()
        / first.len() as f64;
    let row = format!(
        "| heuristic | string match (not LLM-Match) | string-match-judge-baseline | {} | {expected_pct:.1} |",
        first.len()
    );
    assert!(report.contains(&row), "{row} missing from\n{report}");
}

/// OpenEQA's shared question file. Its HM3D scenes are not here: each episode fails at the
/// environment (the simulator knows no HM3D scene) and predicts no answer, which is what
/// OpenEQA's scorer gets for a question the agent could not answer.
const OPEN_EQA: &str = "/work/shared/datasets/open-eqa/open-eqa-v0.json";

#[test]
fn an_open_eqa_run_writes_openeqas_predictions_file_with_every_question_once() {
    if !Path::new(OPEN_EQA).is_file() {
        // The dataset lives outside the repository; machines without it skip this.
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("grapheqa.toml"), CONFIG).unwrap();
    let results = dir.path().join("results");
    let output = Command::new(BIN)
        .args(["eval", "--dataset", &format!("open-eqa:{OPEN_EQA}")])
        .args(["--workers", "4", "--max-steps", "1", "--out"])
        .arg(&results)
        .arg("--config")
        .arg(dir.path().join("grapheqa.toml"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert!(stderr.contains("557 OpenEQA predictions"), "{stderr}");

    // Loaded as OpenEQA's evaluate-predictions.py loads them: the predictions and the dataset
    // given as --dataset hold the same question ids, as many, each once.
    let read = |name: &str| -> Vec<Value> {
        serde_json::from_str(&std::fs::read_to_string(results.join(name)).unwrap()).unwrap()
    };
    let predictions = read("open-eqa-predictions.json");
    let questions = read("open-eqa-questions.json");
    let ids = |rows: &[Value]| -> std::collections::BTreeSet<String> {
        rows.iter()
            .map(|r| r["question_id"].as_str().unwrap().to_owned())
            .collect()
    };
    assert_eq!(predictions.len(), 557);
    assert_eq!(ids(&predictions).len(), 557, "question ids are unique");
    assert_eq!(ids(&predictions), ids(&questions));
    let dataset: Vec<Value> =
        serde_json::from_str(&std::fs::read_to_string(OPEN_EQA).unwrap()).unwrap();
    assert!(ids(&questions).is_subset(&ids(&dataset)));
    assert!(predictions.iter().all(|p| p["answer"] == ""));
    // Every episode failed at the environment, and its line says so.
    let line = std::fs::read_to_string(results.join("episodes.jsonl")).unwrap();
    let first: Value = serde_json::from_str(line.lines().next().unwrap()).unwrap();
    assert!(
        first["failure"]
            .as_str()
            .unwrap()
            .starts_with("environment"),
        "{first}"
    );
}
