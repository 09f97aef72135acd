//! `grapheqa bench episodes`: the accuracy checks that were whole-episode tests until issue 29
//! (`tests/episode.rs`'s easy questions and `tests/storeys.rs`; six to seven minutes each in a
//! debug build). Generated questions the heuristic baseline answers right and confidently at
//! the paper's 640×480 camera within 8 planning steps, and an episode on each storey of a
//! two-storey building raised to 1.3 m where the agent walks (more than 1 m). Each case is a
//! `synth:` episode run through [`Benchmark`] on the in-process stack, as `grapheqa eval`
//! runs it; the table says what each case answered, and a case that fails its check makes
//! [`EpisodesReport::failed`] non-zero, so the command is a usable check.

use std::{fmt::Write as _, ops::RangeInclusive, path::PathBuf, time::Instant};

use anyhow::Context as _;
use grapheqa_proto::v1::Variant;
use grapheqa_runtime::security::ClientSecurity;
use grapheqa_sim::{CameraConfig, HouseConfig};
use grapheqa_stack::StackConfig;
use indicatif::ProgressBar;

use crate::{EpisodeSpec, benchmark::Benchmark, results::EpisodeLine};

/// The step budget of every case (T_max), as the tests had it.
pub const MAX_STEPS: u32 = 8;
/// An episode "walks" when its trajectory is longer than this, metres: on a storey whose map
/// is wrong (bands at the wrong height read the floor as obstacles) the agent cannot move.
pub const WALKS_M: f64 = 1.0;

/// What a case must show.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Check {
    /// The answer is right and the planner confident before the budget ends.
    RightAndConfident,
    /// The answer is right and the agent walked more than [`WALKS_M`].
    RightAndWalks,
    /// The agent walked more than [`WALKS_M`] (the answer is not checked).
    Walks,
}

impl Check {
    fn name(self) -> &'static str {
        match self {
            Self::RightAndConfident => "right, confident",
            Self::RightAndWalks => "right, walks > 1 m",
            Self::Walks => "walks > 1 m",
        }
    }

    /// Why `line` fails this check; empty when it passes.
    pub fn failures(self, line: &EpisodeLine) -> Vec<String> {
        let mut failures: Vec<String> = line.failure.iter().cloned().collect();
        let right = matches!(self, Self::RightAndConfident | Self::RightAndWalks);
        if right && line.success != Some(true) {
            failures.push("wrong answer".into());
        }
        if self == Self::RightAndConfident && !line.confident {
            failures.push("not confident".into());
        }
        if matches!(self, Self::RightAndWalks | Self::Walks) && line.trajectory_length_m <= WALKS_M
        {
            failures.push(format!("walked {:.1} m", line.trajectory_length_m));
        }
        failures
    }
}

/// One case: a generated question by its `synth:` episode id, and its text, so a change to
/// the generator shows up as a mismatch of the named question instead of another question.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Case {
    pub id: &'static str,
    pub question: &'static str,
    pub check: Check,
}

/// Cases in houses built one way, run as one benchmark.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    /// The results directory's name under `--out`, and the table's heading.
    pub name: &'static str,
    pub house: HouseConfig,
    /// The `synth:` seeds whose questions hold the cases.
    pub seeds: RangeInclusive<u64>,
    pub cases: Vec<Case>,
}

/// The cases of the two former tests. Counts are left out: they offer "None", so the baseline
/// must see the whole room, and it mostly reaches T_max first.
pub fn groups() -> Vec<Group> {
    vec![
        Group {
            name: "easy-questions",
            house: HouseConfig::default(),
            seeds: 0..=2,
            cases: vec![
                Case {
                    id: "synth-2-0",
                    question: "What color is the coffee table in the living room?",
                    check: Check::RightAndConfident,
                },
                Case {
                    id: "synth-1-7",
                    question: "Is there a table in the kitchen?",
                    check: Check::RightAndConfident,
                },
                Case {
                    id: "synth-1-4",
                    question: "Where is the bottle?",
                    check: Check::RightAndConfident,
                },
            ],
        },
        Group {
            name: "raised-storeys",
            house: HouseConfig {
                floor_z_m: 1.3,
                floors: 2,
                ..HouseConfig::default()
            },
            seeds: 2..=2,
            cases: vec![
                // The raised ground floor (stairs included) answered as at z = 0.
                Case {
                    id: "synth-2-4",
                    question: "Where is the lamp?",
                    check: Check::RightAndWalks,
                },
                // The storey above, at 4.3 m: its map is navigable.
                Case {
                    id: "synth-2-f1-0",
                    question: "What color is the clock?",
                    check: Check::Walks,
                },
            ],
        },
    ]
}

/// Where and how to run.
#[derive(Debug, Clone)]
pub struct EpisodesOptions {
    /// Results directory: one benchmark directory per group (`episodes.jsonl`, `episodes/`
    /// records), replaced on every run.
    pub out: PathBuf,
    /// Episodes in flight at once (1: each case's wall time is its own).
    pub workers: usize,
}

/// One case's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub group: &'static str,
    pub case: Case,
    pub spec: EpisodeSpec,
    pub line: EpisodeLine,
}

impl Row {
    /// Why the case fails its check; empty when it passes.
    pub fn failures(&self) -> Vec<String> {
        self.case.check.failures(&self.line)
    }
}

/// Every case's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct EpisodesReport {
    pub rows: Vec<Row>,
    /// The system's load average (1, 5, 15 min) before and after the run, as /proc gives it.
    pub load: (Option<String>, Option<String>),
    pub elapsed_s: f64,
}

/// `1.00 0.75 0.50` from /proc/loadavg (Linux).
fn load_average() -> Option<String> {
    let text = std::fs::read_to_string("/proc/loadavg").ok()?;
    Some(
        text.split_whitespace()
            .take(3)
            .collect::<Vec<_>>()
            .join(" "),
    )
}

/// The case `case` among `specs`, checked to ask what it says.
fn find(specs: &[EpisodeSpec], case: &Case) -> anyhow::Result<EpisodeSpec> {
    let spec = specs
        .iter()
        .find(|s| s.id == case.id)
        .with_context(|| format!("case {}: no such generated question", case.id))?;
    anyhow::ensure!(
        spec.question == case.question,
        "case {}: the generator now asks {:?}, not {:?}",
        case.id,
        spec.question,
        case.question
    );
    Ok(spec.clone())
}

/// Runs every case of `groups` (see [`groups`]) with the heuristic planner, at the default
/// 640×480 camera and [`MAX_STEPS`], on the in-process stack; `progress` shows each group's
/// episodes as `grapheqa eval` shows them.
pub async fn run(
    groups: &[Group],
    options: &EpisodesOptions,
    progress: &ProgressBar,
) -> anyhow::Result<EpisodesReport> {
    let started = Instant::now();
    let load_before = load_average();
    let mut rows = Vec::new();
    for group in groups {
        let mut config = StackConfig::default();
        config.sim.house = group.house.clone();
        config.sim.camera = CameraConfig::default();
        let bench = Benchmark {
            dataset: format!("synth:{}..{}", group.seeds.start(), group.seeds.end()),
            choices: None,
            shard: None,
            label: "heuristic".into(),
            variant: Variant::Full,
            workers: options.workers,
            out: options.out.join(group.name),
            new_run: true,
            max_steps: Some(MAX_STEPS),
            orchestrator: None,
            environment: None,
            judge: None,
            security: ClientSecurity::default(),
        };
        let questions = bench.questions(&config.sim.house)?;
        let specs = group
            .cases
            .iter()
            .map(|case| find(&questions.specs, case))
            .collect::<anyhow::Result<Vec<_>>>()?;
        let (mut results, _) = bench.claim(&config, &questions.hash)?;
        bench
            .run(&config, specs.clone(), &mut results, progress)
            .await?;
        let path = bench.results_path();
        let (lines, _) = crate::results::read_lines(&path)
            .with_context(|| format!("reading {}", path.display()))?;
        for (case, spec) in group.cases.iter().zip(specs) {
            let line = lines
                .iter()
                .find(|l| l.id == case.id)
                .with_context(|| format!("case {}: no result in {}", case.id, path.display()))?;
            rows.push(Row {
                group: group.name,
                case: *case,
                spec,
                line: line.clone(),
            });
        }
    }
    Ok(EpisodesReport {
        rows,
        load: (load_before, load_average()),
        elapsed_s: started.elapsed().as_secs_f64(),
    })
}

/// `B — blue` for a letter and the choices it picks from.
fn lettered(letter: &str, spec: &EpisodeSpec) -> String {
    let index = letter
        .bytes()
        .next()
        .filter(|_| letter.len() == 1)
        .and_then(|b| b.checked_sub(b'A'));
    match index.and_then(|i| spec.choices.get(usize::from(i))) {
        Some(text) => format!("{letter} — {text}"),
        None => letter.to_owned(),
    }
}

impl EpisodesReport {
    /// Cases that failed their check.
    pub fn failed(&self) -> usize {
        self.rows
            .iter()
            .filter(|r| !r.failures().is_empty())
            .count()
    }

    /// The Markdown table the command prints: one row per case, grouped by house, then the
    /// verdict and the machine's load.
    pub fn table(&self) -> String {
        let [width, height] = CameraConfig::default().resolution;
        let mut table = format!(
            "heuristic planner, {width}x{height} camera, at most {MAX_STEPS} planning steps, \
             in-process\n"
        );
        let mut group = "";
        for row in &self.rows {
            if row.group != group {
                group = row.group;
                let _ = writeln!(table, "\n{group}\n");
                let _ = writeln!(
                    table,
                    "| case | question | expected | answer | right | confident | steps | path m | wall s | check |"
                );
                let _ = writeln!(table, "|---|---|---|---|---|---|--:|--:|--:|---|");
            }
            let (spec, line) = (&row.spec, &row.line);
            let yes_no = |b: bool| if b { "yes" } else { "no" };
            let failures = row.failures();
            let verdict = match failures.is_empty() {
                true => format!("ok ({})", row.case.check.name()),
                false => format!("FAIL: {}", failures.join(", ")),
            };
            let _ = writeln!(
                table,
                "| {} (floor {}) | {} | {} | {} | {} | {} | {} | {:.1} | {:.1} | {verdict} |",
                row.case.id,
                spec.floor,
                spec.question,
                lettered(spec.answer_key.as_deref().unwrap_or("?"), spec),
                lettered(&line.answer, spec),
                line.success.map_or("?", yes_no),
                yes_no(line.confident),
                line.planning_steps,
                line.trajectory_length_m,
                line.wall_ms / 1e3,
            );
        }
        let none = || "?".to_owned();
        let _ = writeln!(
            table,
            "\n{} of {} cases passed in {:.0} s; load average (1/5/15 min) {} before, {} after",
            self.rows.len() - self.failed(),
            self.rows.len(),
            self.elapsed_s,
            self.load.0.clone().unwrap_or_else(none),
            self.load.1.clone().unwrap_or_else(none),
        );
        table
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

    use super::*;
    use crate::datasets;

    fn line(answer: &str, success: Option<bool>, confident: bool, walked_m: f64) -> EpisodeLine {
        EpisodeLine {
            id: "synth-2-5".into(),
            dataset: "synth".into(),
            category: "existence".into(),
            floor: Some(0),
            planner: "heuristic".into(),
            shard: None,
            question: "Is there a monitor in the office?".into(),
            answer_key: Some("A".into()),
            answer: answer.into(),
            confident,
            success,
            llm_match_score: None,
            judge_model: None,
            judge_rubric: None,
            planning_steps: 3,
            trajectory_length_m: walked_m,
            prompt_tokens: 0,
            completion_tokens: 0,
            latency_ms: Default::default(),
            wall_ms: 12_345.0,
            failure: None,
            start_source: None,
            question_hash: None,
            stop: None,
        }
    }

    #[test]
    fn each_check_names_what_failed() {
        let right = line("A", Some(true), true, 4.0);
        for check in [Check::RightAndConfident, Check::RightAndWalks, Check::Walks] {
            assert!(check.failures(&right).is_empty(), "{check:?}");
        }
        let unsure = line("B", Some(false), false, 0.5);
        assert_eq!(
            Check::RightAndConfident.failures(&unsure),
            ["wrong answer", "not confident"]
        );
        assert_eq!(
            Check::RightAndWalks.failures(&unsure),
            ["wrong answer", "walked 0.5 m"]
        );
        assert_eq!(Check::Walks.failures(&unsure), ["walked 0.5 m"]);
        let failed = EpisodeLine {
            failure: Some("planner: unavailable".into()),
            ..line("A", Some(true), true, 4.0)
        };
        assert_eq!(Check::Walks.failures(&failed), ["planner: unavailable"]);
    }

    #[test]
    fn the_cases_are_the_questions_they_name() {
        for group in groups() {
            let specs = datasets::synthetic(group.seeds.clone(), &group.house);
            for case in &group.cases {
                find(&specs, case).unwrap();
            }
        }
        let group = &groups()[0];
        let specs = datasets::synthetic(group.seeds.clone(), &group.house);
        let renamed = Case {
            question: "Is there a piano in the office?",
            ..group.cases[1]
        };
        let error = find(&specs, &renamed).unwrap_err().to_string();
        assert!(error.contains("the generator now asks"), "{error}");
    }

    #[test]
    fn the_table_has_a_row_per_case_and_counts_the_failures() {
        let spec = datasets::synthetic(2..=2, &HouseConfig::default())
            .into_iter()
            .find(|s| s.id == "synth-2-5")
            .unwrap();
        let case = groups()[0].cases[1];
        let report = EpisodesReport {
            rows: vec![
                Row {
                    group: "easy-questions",
                    case,
                    spec: spec.clone(),
                    line: line(spec.answer_key.as_deref().unwrap(), Some(true), true, 4.0),
                },
                Row {
                    group: "easy-questions",
                    case,
                    spec: spec.clone(),
                    line: line("Z", Some(false), false, 0.0),
                },
            ],
            load: (Some("1.00 0.50 0.25".into()), None),
            elapsed_s: 30.0,
        };
        assert_eq!(report.failed(), 1);
        let table = report.table();
        let rows: Vec<&str> = table.lines().filter(|l| l.starts_with("| synth")).collect();
        assert_eq!(rows.len(), 2, "{table}");
        assert!(rows[0].contains("| yes | yes | 3 | 4.0 | 12.3 | ok (right, confident) |"));
        assert!(
            rows[1].ends_with("| FAIL: wrong answer, not confident |"),
            "{table}"
        );
        assert!(rows[1].contains("| Z | no | no |"), "{table}");
        assert!(table.contains("1 of 2 cases passed in 30 s"), "{table}");
        assert!(table.contains("1.00 0.50 0.25 before, ? after"), "{table}");
    }
}
