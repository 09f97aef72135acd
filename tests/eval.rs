//! `grapheqa eval`'s one code path: the runner of `grapheqa-eval` on the same questions against
//! the libraries in-process and against five servers on loopback ports (through the gRPC
//! client of the `Orchestrator` trait) writes the same result lines: answers, confidence,
//! planning steps, success and distance walked.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::{path::Path, sync::Arc, time::Duration};

use grapheqa_eval::{
    datasets,
    results::{self, EpisodeLine, ResultsFile},
    runner::{self, RunOptions},
};
use grapheqa_proto::service::Orchestrator;
use grapheqa_runtime::{
    client::{Connection, OrchestratorClient},
    security::ClientSecurity,
};
use grapheqa_stack::{InProcess, StackConfig};
use grapheqa_tests::{Stack, comparison_config};
use indicatif::ProgressBar;

/// Runs the first questions of house 0 on `orchestrator` into `file`; returns its lines.
async fn run(
    orchestrator: Arc<dyn Orchestrator>,
    config: &StackConfig,
    file: &Path,
) -> Vec<EpisodeLine> {
    let specs: Vec<_> = datasets::load("synth:0..0", &config.sim.house)
        .unwrap()
        .into_iter()
        .take(4)
        .collect();
    let mut results = ResultsFile::open(file).unwrap();
    let options = RunOptions {
        workers: 2,
        planner: "heuristic".into(),
        shard: None,
        max_steps: Some(3),
        variant: None,
        environment: None,
    };
    let stats = runner::run(
        specs,
        &mut results,
        orchestrator,
        None,
        options,
        &ProgressBar::hidden(),
    )
    .await
    .unwrap();
    assert_eq!((stats.ran, stats.failed), (4, 0), "{stats:?}");
    let (mut lines, _) = results::read_lines(file).unwrap();
    lines.sort_by(|a, b| a.id.cmp(&b.id));
    lines
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn eval_in_process_and_against_five_servers_writes_the_same_lines() {
    let dir = tempfile::tempdir().unwrap();
    let config = comparison_config(&dir.path().join("in-process"));
    let local = InProcess::build(&config).unwrap();
    let in_process = run(local.orchestrator, &config, &dir.path().join("a.jsonl")).await;

    let stack = Stack::start(comparison_config(&dir.path().join("grpc")), None).await;
    let connection = Connection::connect(&stack.orchestrator.url(), &ClientSecurity::default())
        .await
        .unwrap();
    let remote = Arc::new(OrchestratorClient::new(
        &connection,
        Duration::from_secs(30),
    ));
    let deployed = run(remote, &config, &dir.path().join("b.jsonl")).await;

    let outcome = |l: &EpisodeLine| {
        (
            l.id.clone(),
            l.answer.clone(),
            l.confident,
            l.planning_steps,
            l.success,
            (l.trajectory_length_m * 1e6).round(),
        )
    };
    assert_eq!(
        in_process.iter().map(outcome).collect::<Vec<_>>(),
        deployed.iter().map(outcome).collect::<Vec<_>>()
    );
    // The episodes walked and were answered, so equal lines say something.
    assert!(in_process.iter().any(|l| l.trajectory_length_m > 0.0));
    assert!(in_process.iter().all(|l| !l.answer.is_empty()));
    stack.assert_sessions_freed().await;
}
