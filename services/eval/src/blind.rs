//! Text-only baselines on a question set, without running episodes: both read the question
//! and its options and nothing else, so their success beside chance measures how far a
//! question set lets a guess from the text alone beat chance.
//!
//! * The rule prior: the planner's `prior` backend, common-sense tables any planner could
//!   hold ([`PRIOR_PLANNER`]).
//! * The fitted guesser ([`FrequencyGuesser`], lines labelled [`FITTED_PLANNER`]): for each wording, how often
//!   each option was right when it was offered, counted on the questions of other houses. It
//!   is the adversary a generator must beat: a rule prior misses what a table learns (every
//!   "How many cushions" answered "Three", every bottle in the kitchen).
//!
//! `grapheqa eval blind` scores both and writes their result lines, which `eval report
//! --prior` sets beside every planner.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::Path;
use std::sync::LazyLock;

use anyhow::Context as _;

use grapheqa_core::vocabulary::{is_padding_choice, normalise};
use grapheqa_planner::{BackendKind, PlannerConfig};
use grapheqa_proto::v1::{PlanRequest, SceneGraph};
use grapheqa_sim::ColourName;

use crate::report::{FITTED_PLANNER, PRIOR_PLANNER, wilson};
use crate::results::{EpisodeLine, Stop};
use crate::{EpisodeSpec, Scene};

/// Training questions a wording needs before its own counts are trusted over a coarser
/// wording's: fewer, and one lucky answer would decide.
const MIN_SUPPORT: u32 = 8;

/// The option indices of a multiple-choice question that a person may pick.
fn options(spec: &EpisodeSpec) -> impl Iterator<Item = (usize, &str)> {
    spec.choices
        .iter()
        .enumerate()
        .filter(|(_, c)| !is_padding_choice(c))
        .map(|(i, c)| (i, c.as_str()))
}

/// The index of the right choice.
fn answer_index(spec: &EpisodeSpec) -> Option<usize> {
    let letter = spec.answer_key.as_deref()?.chars().next()?;
    let index = (letter as usize).checked_sub('A' as usize)?;
    (index < spec.choices.len()).then_some(index)
}

fn letter(index: usize) -> String {
    char::from(b'A' + u8::try_from(index).unwrap_or(25).min(25)).to_string()
}

/// The wordings a question is counted under, finest first: its own words; the same without
/// colour names, so "where is the red bottle" learns from "where is the blue bottle"; its
/// category.
fn wordings(spec: &EpisodeSpec) -> [String; 3] {
    // The colour names as they appear between spaces, longest first ("dark blue" before
    // "blue"), made once: this runs for every question of every training and test house.
    static COLOURS: LazyLock<Vec<String>> = LazyLock::new(|| {
        let mut colours: Vec<String> = ColourName::ALL
            .iter()
            .map(|c| format!(" {} ", normalise(c.label())))
            .collect();
        colours.sort_by_key(|c| std::cmp::Reverse(c.len()));
        colours
    });
    let text = normalise(&spec.question);
    let mut plain = format!(" {text} ");
    for colour in COLOURS.iter() {
        plain = plain.replace(colour.as_str(), " ");
    }
    let plain = plain.split_whitespace().collect::<Vec<_>>().join(" ");
    [text, plain, format!("category {}", spec.category)]
}

/// One wording's counts: its questions, and per option (normalised) how often it was offered
/// and how often it was right.
#[derive(Debug, Clone, Default)]
struct Counts {
    questions: u32,
    options: BTreeMap<String, (u32, u32)>,
}

/// A per-wording frequency table of the answer when offered, fitted on training questions.
#[derive(Debug, Clone, Default)]
pub struct FrequencyGuesser {
    /// Per wording level of [`wordings`], the counts of each wording seen in training.
    levels: [BTreeMap<String, Counts>; 3],
}

impl FrequencyGuesser {
    /// Counts the multiple-choice questions of `train` that have an answer key.
    pub fn fit(train: &[EpisodeSpec]) -> Self {
        let mut guesser = Self::default();
        for spec in train {
            let Some(right) = answer_index(spec) else {
                continue;
            };
            for (level, wording) in guesser.levels.iter_mut().zip(wordings(spec)) {
                let counts = level.entry(wording).or_default();
                counts.questions += 1;
                for (i, option) in options(spec) {
                    let (offered, won) = counts.options.entry(normalise(option)).or_default();
                    *offered += 1;
                    *won += u32::from(i == right);
                }
            }
        }
        guesser
    }

    /// The option most often right when offered, under the finest wording of `spec` seen at
    /// least [`MIN_SUPPORT`] times (Laplace-smoothed rates, so an option never offered in
    /// training scores a half); the first option on a tie; `None` without options.
    pub fn guess(&self, spec: &EpisodeSpec) -> Option<usize> {
        let counts = self
            .levels
            .iter()
            .zip(wordings(spec))
            .find_map(|(level, wording)| {
                level.get(&wording).filter(|c| c.questions >= MIN_SUPPORT)
            });
        let rate = |option: &str| {
            let (offered, won) = counts
                .and_then(|c| c.options.get(&normalise(option)))
                .copied()
                .unwrap_or_default();
            (f64::from(won) + 1.0) / (f64::from(offered) + 2.0)
        };
        options(spec)
            .map(|(i, option)| (i, rate(option)))
            .fold(None, |best: Option<(usize, f64)>, (i, r)| match best {
                Some((_, b)) if b >= r => best,
                _ => Some((i, r)),
            })
            .map(|(i, _)| i)
    }
}

/// The houses or scenes of a question set, to keep training and test apart.
fn scenes(specs: &[EpisodeSpec]) -> BTreeSet<String> {
    specs
        .iter()
        .map(|s| match &s.scene {
            Scene::HouseSeed(seed) => format!("house {seed}"),
            Scene::SceneId(id) => format!("scene {id}"),
        })
        .collect()
}

/// A blind answer as a result line, as an episode that never moved would record it.
fn line(spec: &EpisodeSpec, planner: &str, answer: Option<usize>) -> EpisodeLine {
    let answer = answer.map(letter).unwrap_or_default();
    EpisodeLine {
        id: spec.id.clone(),
        dataset: spec.dataset.clone(),
        category: spec.category.clone(),
        floor: Some(spec.floor),
        planner: planner.to_owned(),
        shard: None,
        question: spec.question.clone(),
        answer_key: spec.answer_key.clone(),
        success: spec.answer_key.as_ref().map(|key| *key == answer),
        answer,
        confident: true,
        llm_match_score: None,
        judge_model: None,
        judge_rubric: None,
        planning_steps: 0,
        trajectory_length_m: 0.0,
        prompt_tokens: 0,
        completion_tokens: 0,
        latency_ms: BTreeMap::new(),
        wall_ms: 0.0,
        failure: None,
        start_source: None,
        question_hash: Some(spec.question_hash()),
        stop: Some(Stop::Confident),
    }
}

/// The rule prior's and, with training questions, the fitted guesser's result line for every
/// multiple-choice question of `test`. Refuses training questions from a house or scene of
/// the test set: a table fitted on the houses it is scored on reads their answers.
pub async fn lines(
    train: Option<&[EpisodeSpec]>,
    test: &[EpisodeSpec],
) -> anyhow::Result<Vec<EpisodeLine>> {
    let planner = grapheqa_stack::in_process::planner(&PlannerConfig {
        backend: BackendKind::Prior,
        ..PlannerConfig::default()
    })?;
    let fitted = match train {
        Some(train) => {
            let shared: Vec<String> = scenes(train).intersection(&scenes(test)).cloned().collect();
            anyhow::ensure!(
                shared.is_empty(),
                "the training questions come from {} of the test set's houses or scenes ({}…): \
                 fit on other houses",
                shared.len(),
                shared[0]
            );
            Some(FrequencyGuesser::fit(train))
        }
        None => None,
    };
    let mut out = Vec::new();
    for spec in test.iter().filter(|s| s.answer_key.is_some()) {
        let request = PlanRequest {
            question: spec.question.clone(),
            choices: spec.choices.clone(),
            scene_graph: Some(SceneGraph::default()),
            ..PlanRequest::default()
        };
        let reply = planner.plan(request).await?.decision.map(|d| d.answer);
        let prior = reply
            .and_then(|a| a.chars().next())
            .and_then(|c| (c as usize).checked_sub('A' as usize));
        out.push(line(spec, PRIOR_PLANNER, prior));
        if let Some(fitted) = &fitted {
            out.push(line(spec, FITTED_PLANNER, fitted.guess(spec)));
        }
    }
    Ok(out)
}

/// `grapheqa eval blind`: the blind lines of `test` (fitted on `train` when given), their
/// table, written as `dir/episodes.jsonl` (for `eval report --prior dir`) and `dir/blind.md`
/// when `dir` is given, and to `summary` when given. Returns the table.
pub async fn run(
    train: Option<&[EpisodeSpec]>,
    test: &[EpisodeSpec],
    dir: Option<&Path>,
    summary: Option<&Path>,
) -> anyhow::Result<String> {
    let lines = lines(train, test).await?;
    anyhow::ensure!(
        !lines.is_empty(),
        "no multiple-choice question with an answer key to guess"
    );
    let table = markdown(&rows(test, &lines));
    let write = |path: &Path, text: &str| -> anyhow::Result<()> {
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)?;
        }
        std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
    };
    if let Some(dir) = dir {
        let mut jsonl = String::new();
        for line in &lines {
            jsonl += &serde_json::to_string(line)?;
            jsonl.push('\n');
        }
        write(&dir.join("episodes.jsonl"), &jsonl)?;
        write(&dir.join("blind.md"), &table)?;
    }
    if let Some(summary) = summary {
        write(summary, &table)?;
    }
    Ok(table)
}

/// One group's questions, the successes of each blind planner and the summed chance of a
/// uniform guess over the real options.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BlindRow {
    pub questions: usize,
    pub chance: f64,
    /// Successes per planner label.
    pub successes: BTreeMap<String, usize>,
}

impl BlindRow {
    pub fn chance_pct(&self) -> f64 {
        100.0 * self.chance / self.questions.max(1) as f64
    }

    /// `planner`'s success in percent.
    pub fn pct(&self, planner: &str) -> f64 {
        let wins = self.successes.get(planner).copied().unwrap_or(0);
        100.0 * wins as f64 / self.questions.max(1) as f64
    }
}

/// The rows per category and `all` of the blind `lines` on `test`'s questions.
pub fn rows(test: &[EpisodeSpec], lines: &[EpisodeLine]) -> BTreeMap<String, BlindRow> {
    let specs: BTreeMap<&str, &EpisodeSpec> = test.iter().map(|s| (s.id.as_str(), s)).collect();
    let mut rows: BTreeMap<String, BlindRow> = BTreeMap::new();
    for spec in test.iter().filter(|s| s.answer_key.is_some()) {
        let real = options(spec).count().max(1);
        for group in [spec.category.clone(), "all".to_owned()] {
            let row = rows.entry(group).or_default();
            row.questions += 1;
            row.chance += 1.0 / real as f64;
        }
    }
    for l in lines {
        let Some(spec) = specs.get(l.id.as_str()) else {
            continue;
        };
        for group in [spec.category.clone(), "all".to_owned()] {
            let row = rows.entry(group).or_default();
            *row.successes.entry(l.planner.clone()).or_default() +=
                usize::from(l.success == Some(true));
        }
    }
    rows
}

/// The rows as a Markdown table: chance, then each planner's success with its 95 % Wilson
/// interval and its gap to chance.
pub fn markdown(rows: &BTreeMap<String, BlindRow>) -> String {
    let planners: BTreeSet<&str> = rows
        .values()
        .flat_map(|r| r.successes.keys().map(String::as_str))
        .collect();
    // The rule prior first, as the report orders them.
    let mut planners: Vec<&str> = planners.into_iter().collect();
    planners.sort_by_key(|p| (*p != PRIOR_PLANNER, *p));
    let mut out = String::from("| category | questions | chance % |");
    let mut rule = String::from("|---|---:|---:|");
    for p in &planners {
        let _ = write!(out, " {p} % (95 % CI) | {p} − chance |");
        rule.push_str("---:|---:|");
    }
    out.push('\n');
    out.push_str(&rule);
    out.push('\n');
    for (group, row) in rows {
        let chance = row.chance_pct();
        let _ = write!(out, "| {group} | {} | {chance:.1} |", row.questions);
        for p in &planners {
            let wins = row.successes.get(*p).copied().unwrap_or(0);
            let (lo, hi) = wilson(wins, row.questions);
            let pct = row.pct(p);
            let _ = write!(out, " {pct:.1} ({lo:.1}–{hi:.1}) | {:+.1} |", pct - chance);
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(id: &str, seed: u64, question: &str, choices: &[&str], answer: &str) -> EpisodeSpec {
        EpisodeSpec {
            id: id.into(),
            dataset: "synth".into(),
            category: "count".into(),
            question: question.into(),
            choices: choices.iter().map(|c| (*c).to_owned()).collect(),
            answer_key: Some(answer.into()),
            answer_text: None,
            extra_answers: Vec::new(),
            scene: Scene::HouseSeed(seed),
            floor: 0,
            start_pose: None,
        }
    }

    const COUNTS: [&str; 4] = ["None", "One", "Two", "Three"];

    /// The table learns what the wording gives away, in whatever position the option is
    /// offered, and backs off to a coarser wording (here: without the colour) when the exact
    /// one is rare.
    #[test]
    fn the_fitted_guesser_reads_an_answer_that_the_wording_gives_away() {
        let train: Vec<EpisodeSpec> = (0..20)
            .map(|i| {
                let mut choices = COUNTS;
                choices.rotate_left(i % 4);
                let right = choices.iter().position(|c| *c == "Three").unwrap();
                spec(
                    &format!("t{i}"),
                    i as u64,
                    "How many cushions are there in the living room?",
                    &choices,
                    &letter(right),
                )
            })
            .collect();
        let guesser = FrequencyGuesser::fit(&train);
        let test = spec(
            "q",
            99,
            "How many cushions are there in the living room?",
            &["Two", "Three", "None", "One"],
            "B",
        );
        assert_eq!(guesser.guess(&test), Some(1));
        // Rooms, not colours: "the red vase" backs off to "the vase"'s counts.
        let vases: Vec<EpisodeSpec> = (0..10)
            .map(|i| {
                let colour = ["blue", "white"][i % 2];
                spec(
                    &format!("v{i}"),
                    i as u64,
                    &format!("Where is the {colour} vase?"),
                    &["In the kitchen", "In the office", "In the bedroom"],
                    "B",
                )
            })
            .collect();
        let guesser = FrequencyGuesser::fit(&vases);
        let red = spec(
            "r",
            99,
            "Where is the red vase?",
            &[
                "In the bedroom",
                "In the kitchen",
                "In the office",
                "(Do not choose this option)",
            ],
            "C",
        );
        assert_eq!(guesser.guess(&red), Some(2));
    }

    /// The issue's bound for the generator: on houses 0–49 the rule prior is within 5 points
    /// of chance overall and 10 in every category (before the census it scored +39 overall).
    #[tokio::test]
    async fn the_rule_prior_scores_near_chance_on_fifty_houses() {
        let test = crate::datasets::synthetic(0..=49, &grapheqa_sim::HouseConfig::default());
        let rows = rows(&test, &lines(None, &test).await.unwrap());
        assert_eq!(rows["all"].questions, 500);
        for (category, row) in &rows {
            let bound = if category == "all" { 5.0 } else { 10.0 };
            let gap = row.pct(PRIOR_PLANNER) - row.chance_pct();
            assert!(
                gap.abs() <= bound,
                "{category}: prior − chance {gap:+.1}\n{}",
                markdown(&rows)
            );
        }
    }

    /// The generator against its adversary: a frequency guesser fitted on 100 other houses
    /// stays near chance on disjoint blocks of 50 houses (one storey) and 25 (two storeys).
    /// The bounds are three standard errors of ~500 questions overall and ~100 per category;
    /// before the per-wording balance the guesser scored +30 on counts. The committed
    /// 200-house summaries (`bench/results/blind-synth-4000-4199*.md`, fitted on 1,000
    /// houses) hold the finer bound.
    #[tokio::test]
    async fn the_fitted_guesser_scores_near_chance_on_held_out_blocks() {
        let one = grapheqa_sim::HouseConfig::default();
        let two = grapheqa_sim::HouseConfig {
            floors: 2,
            ..one.clone()
        };
        let cases = [
            (&one, 1000..=1099, vec![2000..=2049, 3000..=3049]),
            (&two, 1000..=1049, vec![5000..=5024]),
        ];
        for (house, train, blocks) in cases {
            let train = crate::datasets::synthetic(train, house);
            for block in blocks {
                let test = crate::datasets::synthetic(block.clone(), house);
                let rows = rows(&test, &lines(Some(&train), &test).await.unwrap());
                for (category, row) in &rows {
                    let bound = if category == "all" { 7.0 } else { 15.0 };
                    let gap = row.pct(FITTED_PLANNER) - row.chance_pct();
                    assert!(
                        gap <= bound,
                        "{} storeys, houses {block:?}, {category}: fitted − chance {gap:+.1}\n{}",
                        house.floors,
                        markdown(&rows)
                    );
                }
            }
        }
    }

    /// Fitting on the houses it is tested on is refused, naming a shared house.
    #[tokio::test]
    async fn training_on_a_test_house_is_refused() {
        let a = spec(
            "a",
            7,
            "How many cups are there in the kitchen?",
            &COUNTS,
            "A",
        );
        let error = lines(Some(std::slice::from_ref(&a)), std::slice::from_ref(&a))
            .await
            .unwrap_err()
            .to_string();
        assert!(error.contains("house 7"), "{error}");
    }

    /// Each blind planner's row counts its own successes over the same questions, beside
    /// the chance of a uniform guess over the real options.
    #[tokio::test]
    async fn rows_give_each_blind_planner_its_successes_beside_chance() {
        let train: Vec<EpisodeSpec> = (0..10)
            .map(|i| {
                spec(
                    &format!("t{i}"),
                    i,
                    "How many cups are there in the kitchen?",
                    &COUNTS,
                    "D",
                )
            })
            .collect();
        let test = vec![
            spec(
                "a",
                100,
                "How many cups are there in the kitchen?",
                &COUNTS,
                "D",
            ),
            spec(
                "b",
                101,
                "How many cups are there in the kitchen?",
                &COUNTS,
                "B",
            ),
        ];
        let lines = lines(Some(&train), &test).await.unwrap();
        assert_eq!(lines.len(), 4);
        let rows = rows(&test, &lines);
        let all = &rows["all"];
        assert_eq!(all.questions, 2);
        assert!((all.chance_pct() - 25.0).abs() < 1e-9);
        assert!((all.pct(FITTED_PLANNER) - 50.0).abs() < 1e-9, "{all:?}");
        let table = markdown(&rows);
        assert!(table.contains("blind-fitted % (95 % CI)"), "{table}");
        assert!(
            table
                .lines()
                .nth(2)
                .unwrap()
                .starts_with("| all | 2 | 25.0 |"),
            "{table}"
        );
    }
}
