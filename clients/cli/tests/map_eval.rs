//! `grapheqa map eval` as a user runs it: a small house through the real in-process mapping
//! service, clean and noisy, printing the fixed, greppable figure lines.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_grapheqa");

/// Runs the command and returns its stdout.
fn map_eval(extra: &[&str]) -> String {
    let output = Command::new(BIN)
        .args([
            "map", "eval", "--seeds", "1..2", "--rooms", "4", "--width", "160", "--every", "3",
        ])
        .args(extra)
        .output()
        .expect("run grapheqa");
    assert!(
        output.status.success(),
        "map eval failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).unwrap()
}

/// The number after `prefix` on the one line that starts with it.
fn figure(stdout: &str, prefix: &str) -> f64 {
    let lines: Vec<&str> = stdout.lines().filter(|l| l.starts_with(prefix)).collect();
    assert_eq!(lines.len(), 1, "one {prefix:?} line in:\n{stdout}");
    lines[0][prefix.len()..].trim().parse().unwrap()
}

fn check_figures(stdout: &str) {
    for prefix in ["", "seed 1: ", "seed 2: "] {
        for name in ["object precision", "object recall", "rooms matched"] {
            let value = figure(stdout, &format!("{prefix}{name} "));
            assert!((0.0..=1.0).contains(&value), "{prefix}{name} {value}");
        }
        // A count per house, a mean overall.
        let frontiers = figure(stdout, &format!("{prefix}frontiers "));
        assert!(frontiers >= 0.0, "{prefix}frontiers {frontiers}");
        // "room count F/T": four true rooms per house.
        let line = stdout
            .lines()
            .find(|l| l.starts_with(&format!("{prefix}room count ")))
            .unwrap();
        let (found, truth) = line.rsplit_once(' ').unwrap().1.split_once('/').unwrap();
        let (found, truth): (usize, usize) = (found.parse().unwrap(), truth.parse().unwrap());
        assert_eq!(truth, if prefix.is_empty() { 8 } else { 4 }, "{line}");
        assert!(found > 0, "{line}");
    }
    for seed in ["seed 1: room iou ", "seed 2: room iou "] {
        let line = stdout.lines().find(|l| l.starts_with(seed)).unwrap();
        let ious: Vec<f64> = line[seed.len()..]
            .split(' ')
            .map(|v| v.parse().unwrap())
            .collect();
        assert_eq!(ious.len(), 4, "{line}");
        assert!(ious.iter().all(|v| (0.0..=1.0).contains(v)), "{line}");
    }
}

#[test]
fn map_eval_prints_every_figure_per_house_and_overall() {
    let clean = map_eval(&[]);
    check_figures(&clean);
    assert!(clean.contains("houses 2 (clean)"), "{clean}");
    // Four-room houses seen at 160 x 120: rooms are easy and what is mapped is right.
    assert!(figure(&clean, "rooms matched ") >= 0.75, "{clean}");
    assert!(figure(&clean, "object precision ") >= 0.8, "{clean}");

    let noisy = map_eval(&["--noise"]);
    check_figures(&noisy);
    assert!(
        noisy.contains("houses 2 (id reshuffling + label noise)"),
        "{noisy}"
    );
}

#[test]
fn an_empty_seed_range_is_refused() {
    let output = Command::new(BIN)
        .args(["map", "eval", "--seeds", "3..2"])
        .output()
        .unwrap();
    assert!(!output.status.success());
    assert!(
        String::from_utf8_lossy(&output.stderr).contains("--seeds"),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}
