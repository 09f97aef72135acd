//! `grapheqa eval` as a process: killed in the middle of a run, then rerun, it finishes the
//! benchmark with every episode written exactly once and the lines from before the kill intact;
//! a rerun with other settings is refused instead of mixing runs.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::{
    collections::HashSet,
    path::Path,
    process::{Command, Stdio},
    thread::sleep,
    time::{Duration, Instant},
};

const BIN: &str = env!("CARGO_BIN_EXE_grapheqa");

/// Small frames, one planning step and a third of one house's questions keep the test short in
/// a debug build.
const CONFIG: &str = "[sim.camera]\nresolution = [96, 72]\n";

fn eval_command(dir: &Path) -> Command {
    let mut command = Command::new(BIN);
    command
        .args(["eval", "--dataset", "synth:0..0", "--shard", "0/3"])
        .args(["--workers", "2"])
        .args(["--max-steps", "1", "--out"])
        .arg(dir.join("results"))
        .arg("--config")
        .arg(dir.join("grapheqa.toml"))
        .stdout(Stdio::null())
        .stderr(Stdio::null());
    command
}

/// The complete (newline-terminated) lines of the results file; a torn last line is left out,
/// as the runner drops it on reopen.
fn lines(dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(dir.join("results/episodes.shard-0-of-3.jsonl"))
        .unwrap_or_default();
    let complete = text.rfind('\n').map_or("", |end| &text[..end]);
    complete.lines().map(str::to_owned).collect()
}

fn id(line: &str) -> String {
    let value: serde_json::Value = serde_json::from_str(line).unwrap();
    value["id"].as_str().unwrap().to_owned()
}

#[test]
fn a_killed_run_resumes_without_losing_or_repeating_episodes() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("grapheqa.toml"), CONFIG).unwrap();

    // The full benchmark, run to completion in a separate directory, is the expected set of ids.
    let reference = tempfile::tempdir().unwrap();
    std::fs::write(reference.path().join("grapheqa.toml"), CONFIG).unwrap();
    assert!(eval_command(reference.path()).status().unwrap().success());
    let expected: HashSet<String> = lines(reference.path()).iter().map(|l| id(l)).collect();
    assert!(
        expected.len() >= 3,
        "synth:0..0 has {} questions",
        expected.len()
    );

    // Kill -9 as soon as the first episode is on disk, while the others are in flight.
    let mut child = eval_command(dir.path()).spawn().unwrap();
    let deadline = Instant::now() + Duration::from_secs(600);
    while lines(dir.path()).is_empty() {
        assert!(Instant::now() < deadline, "no episode finished");
        assert!(child.try_wait().unwrap().is_none(), "eval exited early");
        sleep(Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let before = lines(dir.path());
    assert!(
        before.len() < expected.len(),
        "the kill came after the whole run"
    );

    assert!(eval_command(dir.path()).status().unwrap().success());
    let after = lines(dir.path());
    assert_eq!(
        &after[..before.len()],
        &before[..],
        "finished lines were rewritten"
    );
    let ids: Vec<String> = after.iter().map(|l| id(l)).collect();
    let unique: HashSet<String> = ids.iter().cloned().collect();
    assert_eq!(
        unique.len(),
        ids.len(),
        "an episode was written twice: {ids:?}"
    );
    assert_eq!(unique, expected);
}

#[test]
fn a_rerun_with_other_settings_is_refused_and_a_new_run_starts_over() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("grapheqa.toml"), CONFIG).unwrap();
    assert!(eval_command(dir.path()).status().unwrap().success());
    let first = lines(dir.path());
    assert!(!first.is_empty());

    let refused = eval_command(dir.path())
        .args(["--variant", "vis"])
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    assert!(!refused.status.success());
    let message = String::from_utf8_lossy(&refused.stderr);
    assert!(message.contains("another run"), "{message}");
    assert!(message.contains("variant"), "{message}");
    assert_eq!(
        lines(dir.path()),
        first,
        "a refused run leaves the results alone"
    );

    // The same settings resume (nothing left to do); --new-run replaces the results.
    assert!(eval_command(dir.path()).status().unwrap().success());
    assert_eq!(lines(dir.path()), first);
    let mut new_run = eval_command(dir.path());
    new_run.args(["--variant", "vis", "--new-run"]);
    assert!(new_run.status().unwrap().success());
    let planners: HashSet<String> = lines(dir.path())
        .iter()
        .map(|line| {
            let value: serde_json::Value = serde_json::from_str(line).unwrap();
            value["planner"].as_str().unwrap().to_owned()
        })
        .collect();
    assert_eq!(planners, HashSet::from(["heuristic-vis".to_owned()]));
}
