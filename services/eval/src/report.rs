//! The paper's tables from a results file: Table 1 (success, planning steps and trajectory
//! length over successes), success per category, and token and latency statistics.
//!
//! Success counts only episodes that finished (no stage failed), as the paper defines it; a
//! failed episode scores no success whatever its last answer. Confident successes (the planner
//! stopped itself), successes at T_max (the step budget ran out) and successes stopped
//! unconfident before T_max (nothing reachable left to explore) are reported apart, from each
//! line's [`Stop`]; unconfident lines that do not record it (written before it was) are in
//! none of the three, and the report says how many.
//! Averages of steps and length divide by the number of successes (the reference script divides
//! by the number of episodes, which understates both).
//!
//! Next to every planner the report puts the blind baselines on the same questions, per
//! category, and the gain over the better of them: the floor a method must beat. They are the
//! rule prior (`--planner prior` or `eval blind`, lines labelled [`PRIOR_PLANNER`]) and the
//! fitted text-only guesser (`eval blind --train`, [`FITTED_PLANNER`]); their lines come from
//! the same results file or a second one.
//!
//! Open-vocabulary episodes (OpenEQA) have no success; their LLM-Match mark `s` (1–5) counts as
//! OpenEQA does: LLM-Match % is the mean of (s − 1) / 4 × 100 over the judged episodes.

use std::{
    collections::{BTreeMap, BTreeSet, HashSet},
    fmt::Write as _,
    path::Path,
};

use anyhow::Context as _;
use grapheqa_planner::{STRING_MATCH_MODEL, judge};
use grapheqa_proto::v1::JudgeRubric;

use crate::{
    charts,
    results::{self, EpisodeLine, Stop},
};

/// HM-EQA's categories in the paper's order (HM-EQA's `label` spells counting `count`).
const CATEGORIES: [&str; 5] = ["identification", "count", "existence", "state", "location"];

/// The label the blind prior's lines carry (the default label of `--planner prior`).
pub const PRIOR_PLANNER: &str = "prior";

/// The label of the fitted text-only guesser's lines ([`crate::blind::FrequencyGuesser`]).
pub const FITTED_PLANNER: &str = "blind-fitted";

/// Whether lines labelled `planner` are a blind baseline's, compared with and not against.
fn is_blind(planner: &str) -> bool {
    planner == PRIOR_PLANNER || planner == FITTED_PLANNER
}

/// A success as the paper counts it: right, and the episode finished without a failure.
fn succeeded(line: &EpisodeLine) -> bool {
    line.failure.is_none() && line.success == Some(true)
}

/// The stage a failure names (`"planner: unavailable"` -> `planner`).
fn failed_stage(failure: &str) -> &str {
    failure
        .split_once(':')
        .map_or(failure, |(stage, _)| stage.trim())
}

/// Table 1's row for one planner.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub planner: String,
    pub episodes: usize,
    pub failed: usize,
    /// Episodes whose success is known (multiple choice with an answer key).
    pub scored: usize,
    pub successes: usize,
    pub success_pct: f64,
    /// Successes where the planner stopped itself, confident.
    pub confident_successes: usize,
    /// Successes answered when the step budget (T_max) ran out, not confident.
    pub tmax_successes: usize,
    /// Successes answered unconfident before T_max (nothing reachable left to explore).
    pub early_successes: usize,
    /// Unconfident successes whose line does not say whether T_max was reached.
    pub unknown_stop_successes: usize,
    /// Failed episodes per failing stage.
    pub failures_by_stage: BTreeMap<String, usize>,
    pub mean_steps_successes: f64,
    pub mean_length_successes_m: f64,
    pub prompt_tokens_per_step: f64,
    pub completion_tokens_per_step: f64,
    /// Episodes with an LLM-Match mark (open vocabulary).
    pub judged: usize,
    /// OpenEQA's LLM-Match %, over the judged episodes.
    pub llm_match_pct: Option<f64>,
}

fn mean(total: f64, n: usize) -> f64 {
    if n == 0 { 0.0 } else { total / n as f64 }
}

/// The 95 % Wilson score interval of `successes` of `n`, in percent: unlike the normal
/// approximation it stays inside 0–100 and is honest at the 50–500 questions of a benchmark.
pub fn wilson(successes: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 100.0);
    }
    const Z: f64 = 1.959_963_984_540_054;
    let (k, n) = (successes as f64, n as f64);
    let p = k / n;
    let centre = (p + Z * Z / (2.0 * n)) / (1.0 + Z * Z / n);
    let half = Z / (1.0 + Z * Z / n) * (p * (1.0 - p) / n + Z * Z / (4.0 * n * n)).sqrt();
    (
        100.0 * (centre - half).max(0.0),
        100.0 * (centre + half).min(1.0),
    )
}

/// One LLM-Match mark (1–5) as OpenEQA's percentage: (score − 1) / 4 × 100.
pub fn llm_match_percent(score: u32) -> f64 {
    (f64::from(score) - 1.0) / 4.0 * 100.0
}

/// LLM-Match % of the judged lines among `lines`: the mean of [`llm_match_percent`].
fn llm_match_pct<'a>(lines: impl IntoIterator<Item = &'a &'a EpisodeLine>) -> Option<f64> {
    let scores: Vec<f64> = lines
        .into_iter()
        .filter_map(|l| l.llm_match_score)
        .map(llm_match_percent)
        .collect();
    (!scores.is_empty()).then(|| mean(scores.iter().sum(), scores.len()))
}

fn by_planner(lines: &[EpisodeLine]) -> BTreeMap<&str, Vec<&EpisodeLine>> {
    let mut groups: BTreeMap<&str, Vec<&EpisodeLine>> = BTreeMap::new();
    for line in lines {
        groups.entry(line.planner.as_str()).or_default().push(line);
    }
    groups
}

fn summarise(planner: &str, lines: &[&EpisodeLine]) -> Summary {
    let successes: Vec<_> = lines.iter().filter(|l| succeeded(l)).collect();
    let mut failures_by_stage = BTreeMap::new();
    for failure in lines.iter().filter_map(|l| l.failure.as_deref()) {
        *failures_by_stage
            .entry(failed_stage(failure).to_owned())
            .or_default() += 1;
    }
    let scored = lines.iter().filter(|l| l.success.is_some()).count();
    let steps: u64 = lines.iter().map(|l| u64::from(l.planning_steps)).sum();
    let stopped = |how: Option<Stop>| successes.iter().filter(|l| l.stopped() == how).count();
    Summary {
        planner: planner.into(),
        episodes: lines.len(),
        failed: lines.iter().filter(|l| l.failure.is_some()).count(),
        scored,
        successes: successes.len(),
        success_pct: 100.0 * mean(successes.len() as f64, scored),
        confident_successes: stopped(Some(Stop::Confident)),
        tmax_successes: stopped(Some(Stop::TMax)),
        early_successes: stopped(Some(Stop::UnconfidentBeforeTMax)),
        unknown_stop_successes: stopped(None),
        failures_by_stage,
        mean_steps_successes: mean(
            successes.iter().map(|l| f64::from(l.planning_steps)).sum(),
            successes.len(),
        ),
        mean_length_successes_m: mean(
            successes.iter().map(|l| l.trajectory_length_m).sum(),
            successes.len(),
        ),
        prompt_tokens_per_step: mean(
            lines.iter().map(|l| l.prompt_tokens as f64).sum(),
            steps as usize,
        ),
        completion_tokens_per_step: mean(
            lines.iter().map(|l| l.completion_tokens as f64).sum(),
            steps as usize,
        ),
        judged: lines.iter().filter(|l| l.llm_match_score.is_some()).count(),
        llm_match_pct: llm_match_pct(lines),
    }
}

/// Table 1, one row per planner.
pub fn summaries(lines: &[EpisodeLine]) -> Vec<Summary> {
    by_planner(lines)
        .into_iter()
        .map(|(planner, lines)| summarise(planner, &lines))
        .collect()
}

/// Success % per planner and category (None where a category has no scored episode).
pub fn by_category(lines: &[EpisodeLine]) -> BTreeMap<String, BTreeMap<String, Option<f64>>> {
    let mut categories: Vec<String> = CATEGORIES.iter().map(|c| (*c).to_owned()).collect();
    for line in lines {
        if !categories.contains(&line.category) {
            categories.push(line.category.clone());
        }
    }
    by_planner(lines)
        .into_iter()
        .map(|(planner, lines)| {
            let row = categories
                .iter()
                .map(|category| {
                    let scored: Vec<_> = lines
                        .iter()
                        .filter(|l| &l.category == category && l.success.is_some())
                        .collect();
                    let wins = scored.iter().filter(|l| succeeded(l)).count();
                    let pct = (!scored.is_empty()).then(|| 100.0 * mean(wins as f64, scored.len()));
                    (category.clone(), pct)
                })
                .collect();
            (planner.to_owned(), row)
        })
        .collect()
}

/// LLM-Match % per planner and category, over the categories holding judged episodes (None
/// where a planner has no judged episode in a category).
pub fn llm_match_by_category(
    lines: &[EpisodeLine],
) -> BTreeMap<String, BTreeMap<String, Option<f64>>> {
    let categories: BTreeSet<&str> = lines
        .iter()
        .filter(|l| l.llm_match_score.is_some())
        .map(|l| l.category.as_str())
        .collect();
    by_planner(lines)
        .into_iter()
        .filter(|(_, mine)| mine.iter().any(|l| l.llm_match_score.is_some()))
        .map(|(planner, mine)| {
            let row = categories
                .iter()
                .map(|category| {
                    let pct = llm_match_pct(mine.iter().filter(|l| l.category == *category));
                    ((*category).to_owned(), pct)
                })
                .collect();
            (planner.to_owned(), row)
        })
        .collect()
}

/// Mean milliseconds per call of each stage, over all episodes.
pub fn latencies(lines: &[EpisodeLine]) -> BTreeMap<String, f64> {
    let mut totals: BTreeMap<String, (f64, u64)> = BTreeMap::new();
    for line in lines {
        for (stage, (ms, calls)) in &line.latency_ms {
            let entry = totals.entry(stage.clone()).or_default();
            entry.0 += ms;
            entry.1 += u64::from(*calls);
        }
    }
    totals
        .into_iter()
        .map(|(stage, (ms, calls))| (stage, mean(ms, calls as usize)))
        .collect()
}

/// The report as Markdown; `prior` holds the blind prior's lines for the comparison (those
/// among `lines` too).
pub fn markdown(lines: &[EpisodeLine], prior: &[EpisodeLine]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "## Table 1\n");
    let _ = writeln!(
        out,
        "| planner | episodes | failed | success % | confident success % | success at T_max % | success stopped unconfident before T_max % | planning steps (successes) | trajectory m (successes) | prompt tokens / step | completion tokens / step |"
    );
    let _ = writeln!(
        out,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    let summaries = summaries(lines);
    for s in &summaries {
        let _ = writeln!(
            out,
            "| {} | {} | {} | {:.1} | {:.1} | {:.1} | {:.1} | {:.2} | {:.1} | {:.0} | {:.0} |",
            s.planner,
            s.episodes,
            s.failed,
            s.success_pct,
            100.0 * mean(s.confident_successes as f64, s.scored),
            100.0 * mean(s.tmax_successes as f64, s.scored),
            100.0 * mean(s.early_successes as f64, s.scored),
            s.mean_steps_successes,
            s.mean_length_successes_m,
            s.prompt_tokens_per_step,
            s.completion_tokens_per_step
        );
    }
    let _ = writeln!(
        out,
        "\nSuccess counts only episodes that finished (no stage failed); percentages are of the \
         scored episodes. Confident: the planner stopped itself; at T_max: the step budget ran out \
         first; stopped unconfident before T_max: nothing reachable was left to explore. Steps \
         and trajectory length are averaged over successes."
    );
    for s in summaries.iter().filter(|s| s.unknown_stop_successes > 0) {
        let _ = writeln!(
            out,
            "\n{}: {} unconfident successes do not record whether they ran to T_max (lines \
             written before it was recorded, or a deployed orchestrator's unknown T_max) and \
             are in none of the three columns.",
            s.planner, s.unknown_stop_successes
        );
    }
    write_failures(&mut out, &summaries);
    write_prior(&mut out, lines, prior);
    let table = by_category(lines);
    if let Some(first) = table.values().next() {
        let _ = writeln!(out, "\n## Success % per category\n");
        let _ = writeln!(
            out,
            "| planner | {} |",
            first.keys().cloned().collect::<Vec<_>>().join(" | ")
        );
        let _ = writeln!(out, "|---|{}", "---:|".repeat(first.len()));
        for (planner, row) in &table {
            let cells: Vec<String> = row
                .values()
                .map(|pct| pct.map_or_else(|| "–".into(), |p| format!("{p:.1}")))
                .collect();
            let _ = writeln!(out, "| {planner} | {} |", cells.join(" | "));
        }
    }
    write_llm_match(&mut out, lines);
    let stages = latencies(lines);
    if !stages.is_empty() {
        let _ = writeln!(out, "\n## Latency per call\n");
        let _ = writeln!(out, "| stage | mean ms |");
        let _ = writeln!(out, "|---|---:|");
        for (stage, ms) in stages {
            let _ = writeln!(out, "| {stage} | {ms:.1} |");
        }
    }
    out
}

/// Failed episodes per planner and stage, when any failed.
fn write_failures(out: &mut String, summaries: &[Summary]) {
    if summaries.iter().all(|s| s.failures_by_stage.is_empty()) {
        return;
    }
    let _ = writeln!(out, "\n## Failures by stage\n");
    let _ = writeln!(out, "| planner | stage | episodes |");
    let _ = writeln!(out, "|---|---|---:|");
    for s in summaries {
        for (stage, n) in &s.failures_by_stage {
            let _ = writeln!(out, "| {} | {stage} | {n} |", s.planner);
        }
    }
}

/// One planner against the blind baselines on the questions it and the rule prior answered.
#[derive(Debug, Clone, PartialEq)]
pub struct PriorGain {
    pub planner: String,
    /// `all`, a category, or `floor N` when the questions are on more than one storey.
    pub group: String,
    /// Scored questions of the planner that the prior answered too.
    pub questions: usize,
    pub success_pct: f64,
    pub prior_pct: f64,
    /// The fitted guesser's success on the same questions, when it answered every one.
    pub fitted_pct: Option<f64>,
}

impl PriorGain {
    /// The better blind baseline's success: the floor this planner must beat.
    pub fn floor_pct(&self) -> f64 {
        self.fitted_pct
            .map_or(self.prior_pct, |f| f.max(self.prior_pct))
    }
}

/// The questions one row of the prior table is over.
enum Group<'a> {
    All,
    Category(&'a str),
    Floor(u32),
}

impl Group<'_> {
    fn holds(&self, line: &EpisodeLine) -> bool {
        match self {
            Group::All => true,
            Group::Category(category) => line.category == *category,
            Group::Floor(floor) => line.floor == Some(*floor),
        }
    }

    fn name(&self) -> String {
        match self {
            Group::All => "all".into(),
            Group::Category(category) => (*category).into(),
            Group::Floor(floor) => format!("floor {floor}"),
        }
    }
}

/// Every planner but the blind ones against them, overall (`all`), per category and, when
/// the questions are on several storeys, per floor, over the scored questions it and the rule
/// prior ran (matched by episode id); `blind` holds the rule prior's and the fitted guesser's
/// lines.
pub fn prior_gains(lines: &[EpisodeLine], blind: &[EpisodeLine]) -> Vec<PriorGain> {
    let scored = |label: &str| -> BTreeMap<&str, &EpisodeLine> {
        blind
            .iter()
            .filter(|l| l.planner == label && l.success.is_some())
            .map(|l| (l.id.as_str(), l))
            .collect()
    };
    let (prior, fitted) = (scored(PRIOR_PLANNER), scored(FITTED_PLANNER));
    let mut out = Vec::new();
    for (planner, mine) in by_planner(lines) {
        if is_blind(planner) {
            continue;
        }
        let both: Vec<(&EpisodeLine, &EpisodeLine)> = mine
            .iter()
            .filter(|l| l.success.is_some())
            .filter_map(|l| prior.get(l.id.as_str()).map(|p| (*l, *p)))
            .collect();
        let mut categories: Vec<&str> = CATEGORIES.to_vec();
        for (l, _) in &both {
            if !categories.contains(&l.category.as_str()) {
                categories.push(&l.category);
            }
        }
        let mut groups = vec![Group::All];
        groups.extend(categories.into_iter().map(Group::Category));
        let floors: BTreeSet<u32> = both.iter().filter_map(|(l, _)| l.floor).collect();
        if floors.len() > 1 {
            groups.extend(floors.into_iter().map(Group::Floor));
        }
        for group in groups {
            let pairs: Vec<_> = both.iter().filter(|(l, _)| group.holds(l)).collect();
            if pairs.is_empty() {
                continue;
            }
            let pct = |wins: usize| 100.0 * mean(wins as f64, pairs.len());
            let fitted: Option<Vec<&EpisodeLine>> = pairs
                .iter()
                .map(|(l, _)| fitted.get(l.id.as_str()).copied())
                .collect();
            out.push(PriorGain {
                planner: planner.to_owned(),
                group: group.name(),
                questions: pairs.len(),
                success_pct: pct(pairs.iter().filter(|(l, _)| succeeded(l)).count()),
                prior_pct: pct(pairs.iter().filter(|(_, p)| succeeded(p)).count()),
                fitted_pct: fitted.map(|f| pct(f.iter().filter(|l| succeeded(l)).count())),
            });
        }
    }
    out
}

/// Checks that the blind prior's lines asked the planners' questions: every id both hold must
/// carry the same [`crate::EpisodeSpec::question_hash`] on both lines, or the pairing by id
/// would set a planner against the prior on another question (another generator, another
/// question file). Refused naming how many ids and one example. Lines written before the hash
/// was recorded (`None` on either side) cannot be checked and are paired by id alone.
pub fn check_prior_questions(lines: &[EpisodeLine], prior: &[EpisodeLine]) -> anyhow::Result<()> {
    let prior: BTreeMap<&str, &str> = prior
        .iter()
        .filter_map(|l| Some((l.id.as_str(), l.question_hash.as_deref()?)))
        .collect();
    let mut paired = BTreeSet::new();
    let mut differ = BTreeMap::new();
    for line in lines.iter().filter(|l| !is_blind(&l.planner)) {
        let (Some(mine), Some(theirs)) =
            (line.question_hash.as_deref(), prior.get(line.id.as_str()))
        else {
            continue;
        };
        paired.insert(line.id.as_str());
        if mine != *theirs {
            differ.insert(line.id.as_str(), (*theirs, mine));
        }
    }
    if let Some((id, (theirs, mine))) = differ.iter().next() {
        anyhow::bail!(
            "the blind prior's results hold other questions under the same ids: {} of {} paired \
             ids differ (e.g. {id}: the prior's question hash {theirs}, the run's {mine}), so \
             the question set changed between the two runs; rerun `grapheqa eval blind` (or \
             `eval --planner prior`) on the same dataset with this build",
            differ.len(),
            paired.len()
        );
    }
    Ok(())
}

/// The planners against the blind prior, or why the comparison is missing.
fn write_prior(out: &mut String, lines: &[EpisodeLine], prior: &[EpisodeLine]) {
    let _ = writeln!(out, "\n## Against the blind prior\n");
    if prior.is_empty() {
        let _ = writeln!(
            out,
            "No blind-prior results are among this report's inputs, so no planner is compared \
             with the floor it must beat: run `grapheqa eval blind` on the same dataset (with \
             `--train` for the fitted guesser too) into another directory and pass it with \
             `--prior DIR`."
        );
        return;
    }
    let gains = prior_gains(lines, prior);
    if gains.is_empty() {
        let _ = writeln!(
            out,
            "The blind prior answered none of the other planners' questions (no episode id in \
             common)."
        );
        return;
    }
    let _ = writeln!(
        out,
        "The blind baselines answer from the question and options alone and never explore: the \
         rule prior from common-sense tables, the fitted guesser from how often each option was \
         right for the same wording in other houses (– when it did not run). Every column is \
         over the questions the planner and the rule prior both ran; the gain is over the better \
         baseline.\n"
    );
    let _ = writeln!(
        out,
        "| planner | category or floor | questions | success % | rule prior % | fitted guesser % | gain over the better (points) |"
    );
    let _ = writeln!(out, "|---|---|---:|---:|---:|---:|---:|");
    for g in gains {
        let fitted = g
            .fitted_pct
            .map_or_else(|| "–".to_owned(), |f| format!("{f:.1}"));
        let _ = writeln!(
            out,
            "| {} | {} | {} | {:.1} | {:.1} | {fitted} | {:+.1} |",
            g.planner,
            g.group,
            g.questions,
            g.success_pct,
            g.prior_pct,
            g.success_pct - g.floor_pct()
        );
    }
}

/// The rubric of a judged line, as the report names it: what the line records, or for lines
/// written before rubrics were recorded, the string-match baseline by its model name and our
/// prompt otherwise (the only prompt then).
fn rubric(line: &EpisodeLine) -> Option<&str> {
    match (&line.judge_rubric, &line.judge_model) {
        (Some(rubric), _) => Some(rubric),
        (None, Some(model)) if model == STRING_MATCH_MODEL => {
            Some(judge::rubric_name(JudgeRubric::StringMatch))
        }
        (None, Some(_)) => Some(judge::rubric_name(JudgeRubric::OurPrompt)),
        (None, None) => None,
    }
}

/// The judged section, when any episode was judged: per planner, the rubrics and judges, the
/// overall and per-category score %. Our rubric is called "LLM-Match (our prompt)"; only marks
/// given with OpenEQA's own prompt files are called "LLM-Match (OpenEQA's prompt)".
fn write_llm_match(out: &mut String, lines: &[EpisodeLine]) {
    let table = llm_match_by_category(lines);
    let Some(first) = table.values().next() else {
        return;
    };
    let _ = writeln!(out, "\n## Judged open-vocabulary answers\n");
    let _ = writeln!(
        out,
        "| planner | rubric | judge | judged | score % | {} |",
        first.keys().cloned().collect::<Vec<_>>().join(" | ")
    );
    let _ = writeln!(
        out,
        "|---|---|---|---:|---:|{}",
        "---:|".repeat(first.len())
    );
    let summaries: BTreeMap<String, Summary> = summaries(lines)
        .into_iter()
        .map(|s| (s.planner.clone(), s))
        .collect();
    let mut all_rubrics = BTreeSet::new();
    for (planner, row) in &table {
        let mine = || lines.iter().filter(|l| &l.planner == planner);
        let judges: BTreeSet<&str> = mine().filter_map(|l| l.judge_model.as_deref()).collect();
        let rubrics: BTreeSet<&str> = mine().filter_map(rubric).collect();
        all_rubrics.extend(rubrics.iter().copied());
        let summary = &summaries[planner];
        let cells: Vec<String> = row
            .values()
            .map(|pct| pct.map_or_else(|| "–".into(), |p| format!("{p:.1}")))
            .collect();
        let _ = writeln!(
            out,
            "| {planner} | {} | {} | {} | {:.1} | {} |",
            rubrics.into_iter().collect::<Vec<_>>().join(", "),
            judges.into_iter().collect::<Vec<_>>().join(", "),
            summary.judged,
            summary.llm_match_pct.unwrap_or_default(),
            cells.join(" | ")
        );
    }
    let _ = writeln!(
        out,
        "\nscore % = mean of (score − 1) / 4 × 100 over judged episodes (score 1–5), as OpenEQA \
         computes LLM-Match; an episode with no answer scores 1."
    );
    if all_rubrics.contains(judge::rubric_name(JudgeRubric::OurPrompt)) {
        let _ = writeln!(
            out,
            "LLM-Match (our prompt) grades with this project's rubric (`prompts/llm_match.txt`), \
             not OpenEQA's prompt: not comparable to published LLM-Match figures. For those, \
             give `[planner.judge]` OpenEQA's prompt files, or score `{}` with OpenEQA's \
             `evaluate-predictions.py`.",
            super::predictions::FILE
        );
    }
    if all_rubrics.contains(judge::rubric_name(JudgeRubric::StringMatch)) {
        let _ = writeln!(
            out,
            "`{STRING_MATCH_MODEL}` is the offline string-match judge, not an LLM: its marks are \
             not comparable to published LLM-Match figures."
        );
    }
}

/// Table 1 as CSV, written by the `csv` crate so a comma or quote in a planner or model name
/// stays inside its field.
pub fn csv(lines: &[EpisodeLine]) -> String {
    let mut writer = csv::Writer::from_writer(Vec::new());
    let rows = std::iter::once(
        [
            "planner",
            "episodes",
            "failed",
            "scored",
            "successes",
            "success_pct",
            "confident_successes",
            "tmax_successes",
            "early_successes",
            "mean_steps_successes",
            "mean_length_successes_m",
            "prompt_tokens_per_step",
            "completion_tokens_per_step",
            "judged",
            "llm_match_pct",
        ]
        .map(String::from),
    )
    .chain(summaries(lines).into_iter().map(|s| {
        [
            s.planner.clone(),
            s.episodes.to_string(),
            s.failed.to_string(),
            s.scored.to_string(),
            s.successes.to_string(),
            format!("{:.2}", s.success_pct),
            s.confident_successes.to_string(),
            s.tmax_successes.to_string(),
            s.early_successes.to_string(),
            format!("{:.3}", s.mean_steps_successes),
            format!("{:.3}", s.mean_length_successes_m),
            format!("{:.1}", s.prompt_tokens_per_step),
            format!("{:.1}", s.completion_tokens_per_step),
            s.judged.to_string(),
            s.llm_match_pct
                .map_or_else(String::new, |p| format!("{p:.2}")),
        ]
    }));
    for row in rows {
        // Writing to a Vec cannot fail.
        let _ = writer.write_record(&row);
    }
    writer
        .into_inner()
        .ok()
        .and_then(|bytes| String::from_utf8(bytes).ok())
        .unwrap_or_default()
}

/// Writes the report of the results directory `dir` (`episodes.jsonl`): `report.md`,
/// `report.csv` and the PNG charts beside it, and the Markdown also to `summary` when given
/// (e.g. `bench/results/NAME.md`, to commit). The blind prior's lines come from `dir` and from
/// `prior`'s results directory. Returns the Markdown.
pub fn write_files(
    dir: &Path,
    prior: Option<&Path>,
    summary: Option<&Path>,
) -> anyhow::Result<String> {
    let path = dir.join("episodes.jsonl");
    let (lines, _) = results::read_lines(&path)?;
    anyhow::ensure!(!lines.is_empty(), "{}: no episodes", path.display());
    let mut prior_lines: Vec<_> = lines
        .iter()
        .filter(|l| is_blind(&l.planner))
        .cloned()
        .collect();
    // The chart sets the prior's bars beside the planners', on the same questions.
    let mut charted = lines.clone();
    if let Some(prior) = prior {
        let path = prior.join("episodes.jsonl");
        let (more, _) = results::read_lines(&path)?;
        anyhow::ensure!(!more.is_empty(), "prior {}: no episodes", path.display());
        let asked: HashSet<&str> = lines.iter().map(|l| l.id.as_str()).collect();
        charted.extend(
            more.iter()
                .filter(|p| asked.contains(p.id.as_str()))
                .cloned(),
        );
        prior_lines.extend(more);
    }
    check_prior_questions(&lines, &prior_lines)
        .with_context(|| format!("pairing {} with the blind prior", path.display()))?;
    let markdown = markdown(&lines, &prior_lines);
    let write = |path: &Path, bytes: &[u8]| {
        std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
    };
    write(&dir.join("report.md"), markdown.as_bytes())?;
    if let Some(summary) = summary {
        if let Some(parent) = summary.parent() {
            std::fs::create_dir_all(parent)?;
        }
        write(summary, markdown.as_bytes())?;
    }
    write(&dir.join("report.csv"), csv(&lines).as_bytes())?;
    write(
        &dir.join("success_by_category.png"),
        &charts::success_by_category(&charted)?,
    )?;
    write(
        &dir.join("steps_histogram.png"),
        &charts::steps_histogram(&lines)?,
    )?;
    Ok(markdown)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::results::tests::line;

    /// Textbook values: 50 of 100 is 40.4–59.6 %, 0 of 10 reaches 27.8 %, 10 of 10 falls
    /// to 72.2 %.
    #[test]
    fn wilson_intervals_match_the_textbook_and_stay_in_range() {
        let close = |(lo, hi): (f64, f64), (a, b): (f64, f64)| {
            assert!((lo - a).abs() < 0.05 && (hi - b).abs() < 0.05, "{lo} {hi}");
        };
        close(wilson(50, 100), (40.38, 59.62));
        close(wilson(0, 10), (0.0, 27.75));
        close(wilson(10, 10), (72.25, 100.0));
        assert_eq!(wilson(0, 0), (0.0, 100.0));
    }

    #[test]
    fn a_comma_in_a_planner_name_stays_in_its_csv_field() {
        let mut lines = vec![line("a", "count", true, 2, 4.0)];
        lines[0].planner = "vlm \"q\", v2".into();
        let text = csv(&lines);
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let row = reader.records().next().unwrap().unwrap();
        assert_eq!(&row[0], "vlm \"q\", v2");
        assert_eq!(row.len(), 15, "{text}");
    }

    #[test]
    fn table_one_divides_by_successes_as_computed_by_hand() {
        let mut lines = vec![
            line("a", "count", true, 2, 4.0),
            line("b", "count", false, 10, 30.0),
            line("c", "state", true, 4, 8.0),
            line("d", "state", false, 6, 1.0),
        ];
        lines[3].failure = Some("planner: down".into());
        let s = &summaries(&lines)[0];
        assert_eq!((s.episodes, s.failed, s.successes, s.scored), (4, 1, 2, 4));
        assert_eq!(s.success_pct, 50.0);
        // Over the two successes: (2 + 4) / 2 and (4 + 8) / 2, not over all four episodes.
        assert_eq!(s.mean_steps_successes, 3.0);
        assert_eq!(s.mean_length_successes_m, 6.0);
        // 400 prompt tokens over 22 planning steps.
        assert!((s.prompt_tokens_per_step - 400.0 / 22.0).abs() < 1e-9);
        let categories = &by_category(&lines)["heuristic"];
        assert_eq!(categories["count"], Some(50.0));
        assert_eq!(categories["state"], Some(50.0));
        assert_eq!(categories["existence"], None);
        assert!(
            markdown(&lines, &[])
                .contains("| heuristic | 4 | 1 | 50.0 | 50.0 | 0.0 | 0.0 | 3.00 | 6.0 |")
        );
        assert!(
            csv(&lines)
                .lines()
                .nth(1)
                .unwrap()
                .starts_with("heuristic,4,1,4,2,50.00,2,0,0,3.000,6.000")
        );
    }

    /// An open-vocabulary line of `planner` with an LLM-Match mark.
    fn judged(
        id: &str,
        planner: &str,
        category: &str,
        score: u32,
        judge: Option<&str>,
    ) -> EpisodeLine {
        EpisodeLine {
            dataset: "open-eqa".into(),
            planner: planner.into(),
            answer_key: None,
            success: None,
            llm_match_score: Some(score),
            judge_model: judge.map(str::to_owned),
            ..line(id, category, false, 3, 2.0)
        }
    }

    #[test]
    fn llm_match_maps_marks_to_percent_as_computed_by_hand() {
        let mut lines = vec![
            judged("o1", "gpt-4o", "object recognition", 5, Some("mock-judge")),
            judged("o2", "gpt-4o", "object recognition", 2, Some("mock-judge")),
            judged(
                "o3",
                "gpt-4o",
                "spatial understanding",
                3,
                Some("mock-judge"),
            ),
            // No answer: 1 without a judge.
            judged("o4", "gpt-4o", "spatial understanding", 1, None),
            judged(
                "o5",
                "gpt-4o",
                "spatial understanding",
                4,
                Some("mock-judge"),
            ),
            judged(
                "h1",
                "heuristic",
                "object recognition",
                4,
                Some(STRING_MATCH_MODEL),
            ),
            line("m1", "count", true, 2, 4.0),
        ];
        lines[6].planner = "gpt-4o".into();
        lines.push(EpisodeLine {
            planner: "mc-only".into(),
            ..line("m2", "count", false, 2, 4.0)
        });
        let summaries = summaries(&lines);
        let by_name = |name: &str| summaries.iter().find(|s| s.planner == name).unwrap();
        let gpt = by_name("gpt-4o");
        // (100 + 25 + 50 + 0 + 75) / 5; success only over the one multiple-choice episode.
        assert_eq!((gpt.judged, gpt.llm_match_pct), (5, Some(50.0)));
        assert_eq!((gpt.scored, gpt.success_pct), (1, 100.0));
        assert_eq!(by_name("heuristic").llm_match_pct, Some(75.0));
        assert_eq!(by_name("mc-only").llm_match_pct, None);

        let table = llm_match_by_category(&lines);
        assert_eq!(
            table.len(),
            2,
            "planners without judged episodes are left out"
        );
        let gpt = &table["gpt-4o"];
        assert_eq!(gpt["object recognition"], Some(62.5));
        // (50 + 0 + 75) / 3.
        assert!((gpt["spatial understanding"].unwrap() - 125.0 / 3.0).abs() < 1e-9);
        assert_eq!(table["heuristic"]["spatial understanding"], None);

        let text = markdown(&lines, &[]);
        assert!(
            text.contains("| planner | rubric | judge | judged | score % | object recognition | spatial understanding |"),
            "{text}"
        );
        // Lines without a recorded rubric were graded with our prompt, the only one then.
        assert!(
            text.contains(
                "| gpt-4o | LLM-Match (our prompt) | mock-judge | 5 | 50.0 | 62.5 | 41.7 |"
            ),
            "{text}"
        );
        assert!(
            text.contains("| heuristic | string match (not LLM-Match) | string-match-judge-baseline | 1 | 75.0 | 75.0 | – |"),
            "{text}"
        );
        assert!(
            text.contains("LLM-Match (our prompt) grades with this project's rubric"),
            "{text}"
        );
        // Marks given with OpenEQA's prompt files are named so, and need no such note.
        let openeqa: Vec<EpisodeLine> = lines[..5]
            .iter()
            .map(|l| EpisodeLine {
                judge_rubric: l
                    .judge_model
                    .as_ref()
                    .map(|_| "LLM-Match (OpenEQA's prompt)".into()),
                ..l.clone()
            })
            .collect();
        let named = markdown(&openeqa, &[]);
        assert!(
            named.contains("| gpt-4o | LLM-Match (OpenEQA's prompt) | mock-judge | 5 | 50.0 |"),
            "{named}"
        );
        assert!(!named.contains("our prompt"), "{named}");
        assert!(
            text.contains("not comparable to published LLM-Match"),
            "{text}"
        );
        let csv = csv(&lines);
        let row = |name: &str| {
            csv.lines()
                .find(|l| l.starts_with(name))
                .unwrap()
                .to_owned()
        };
        assert!(row("gpt-4o,").ends_with(",5,50.00"), "{csv}");
        assert!(row("heuristic,").ends_with(",1,75.00"), "{csv}");
        assert!(row("mc-only,").ends_with(",0,"), "{csv}");
        // Without judged episodes there is no judged section.
        assert!(!markdown(&lines[6..], &[]).contains("Judged open-vocabulary"));
    }

    #[test]
    fn unconfident_stops_before_t_max_and_runs_to_t_max_are_counted_in_separate_rows() {
        let unsure = |id: &str, steps: u32, stop: Option<Stop>| EpisodeLine {
            confident: false,
            stop,
            ..line(id, "count", true, steps, 4.0)
        };
        let lines = vec![
            line("a", "count", true, 2, 4.0),
            unsure("b", 20, Some(Stop::TMax)),
            unsure("c", 4, Some(Stop::UnconfidentBeforeTMax)),
            unsure("d", 6, Some(Stop::UnconfidentBeforeTMax)),
            // A line from before the stop was recorded: in none of the three.
            unsure("e", 7, None),
        ];
        let s = &summaries(&lines)[0];
        assert_eq!(
            (
                s.successes,
                s.confident_successes,
                s.tmax_successes,
                s.early_successes,
                s.unknown_stop_successes
            ),
            (5, 1, 1, 2, 1)
        );
        let text = markdown(&lines, &[]);
        assert!(
            text.contains("| success at T_max % | success stopped unconfident before T_max % |"),
            "{text}"
        );
        assert!(
            text.contains("| heuristic | 5 | 0 | 100.0 | 20.0 | 20.0 | 40.0 |"),
            "{text}"
        );
        assert!(
            text.contains("heuristic: 1 unconfident successes do not record"),
            "{text}"
        );
        let csv = csv(&lines);
        assert!(
            csv.contains("confident_successes,tmax_successes,early_successes,"),
            "{csv}"
        );
        assert!(csv.contains(",100.00,1,1,2,"), "{csv}");
    }

    #[test]
    fn a_failed_episode_is_no_success_and_is_counted_by_stage() {
        let mut lines = vec![
            line("a", "count", true, 2, 4.0),
            line("b", "count", true, 20, 9.0),
            line("c", "state", true, 3, 1.0),
        ];
        // Right answer, but the mapping stage died: no success.
        lines[2].failure = Some("mapping: connection reset".into());
        lines[1].confident = false;
        lines[1].stop = Some(Stop::TMax);
        let s = &summaries(&lines)[0];
        assert_eq!(
            (s.successes, s.confident_successes, s.tmax_successes),
            (2, 1, 1)
        );
        assert_eq!(
            s.failures_by_stage,
            BTreeMap::from([("mapping".to_owned(), 1)])
        );
        assert_eq!(s.mean_steps_successes, 11.0);
        assert_eq!(by_category(&lines)["heuristic"]["state"], Some(0.0));
        let text = markdown(&lines, &[]);
        assert!(text.contains("| heuristic | mapping | 1 |"), "{text}");
        assert!(
            text.contains("| heuristic | 3 | 1 | 66.7 | 33.3 | 33.3 | 0.0 |"),
            "{text}"
        );
        assert!(text.contains("No blind-prior results"), "{text}");
    }

    #[test]
    fn a_prior_that_asked_other_questions_under_the_same_ids_is_refused() {
        let hashed = |id: &str, planner: &str, hash: Option<&str>| EpisodeLine {
            planner: planner.into(),
            question_hash: hash.map(str::to_owned),
            ..line(id, "count", true, 2, 4.0)
        };
        let lines = vec![
            hashed("a", "heuristic", Some("1111")),
            hashed("b", "heuristic", Some("2222")),
            hashed("c", "heuristic", None),
        ];
        let same = vec![
            hashed("a", PRIOR_PLANNER, Some("1111")),
            hashed("b", PRIOR_PLANNER, Some("2222")),
            // Written before hashes were recorded: paired by id alone.
            hashed("c", PRIOR_PLANNER, Some("3333")),
            hashed("z", PRIOR_PLANNER, Some("9999")),
        ];
        check_prior_questions(&lines, &same).unwrap();
        let mut other = same.clone();
        other[1].question_hash = Some("2223".into());
        let error = check_prior_questions(&lines, &other)
            .unwrap_err()
            .to_string();
        assert!(error.contains("1 of 2 paired ids differ"), "{error}");
        assert!(
            error.contains("b: the prior's question hash 2223, the run's 2222"),
            "{error}"
        );
        assert!(error.contains("the question set changed"), "{error}");

        // Through the report files: refused, and nothing written.
        let (run, prior) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
        let write = |dir: &Path, lines: &[EpisodeLine]| {
            let mut file = results::ResultsFile::open(&dir.join("episodes.jsonl")).unwrap();
            for line in lines {
                file.append(line).unwrap();
            }
        };
        write(run.path(), &lines);
        write(prior.path(), &other);
        let error = write_files(run.path(), Some(prior.path()), None).unwrap_err();
        assert!(
            format!("{error:#}").contains("paired ids differ"),
            "{error:#}"
        );
        assert!(!run.path().join("report.md").exists());
        let fresh = tempfile::tempdir().unwrap();
        write(fresh.path(), &same);
        write_files(run.path(), Some(fresh.path()), None).unwrap();
    }

    #[test]
    fn each_planner_is_set_against_the_prior_on_the_questions_both_ran() {
        let mut lines = vec![
            line("a", "count", true, 2, 4.0),
            line("b", "count", true, 3, 4.0),
            line("c", "state", false, 3, 4.0),
            line("d", "state", true, 3, 4.0),
        ];
        let mut prior = vec![
            line("a", "count", false, 1, 0.0),
            line("b", "count", true, 1, 0.0),
            line("c", "state", true, 1, 0.0),
        ];
        for p in &mut prior {
            p.planner = PRIOR_PLANNER.into();
        }
        // d has no prior answer: it is left out of both columns.
        let gains = prior_gains(&lines, &prior);
        let row = |c: &str| gains.iter().find(|g| g.group == c).unwrap().clone();
        assert_eq!(
            (
                row("all").questions,
                row("all").success_pct,
                row("all").prior_pct
            ),
            (3, 100.0 * (2.0 / 3.0), 100.0 * (2.0 / 3.0))
        );
        assert_eq!(
            (row("count").success_pct, row("count").prior_pct),
            (100.0, 50.0)
        );
        assert_eq!(
            (row("state").success_pct, row("state").prior_pct),
            (0.0, 100.0)
        );
        // One storey: no floor rows.
        assert!(!gains.iter().any(|g| g.group.starts_with("floor")));
        // Questions on two storeys: a row per floor, over the questions both ran there.
        lines[1].floor = Some(1);
        lines[2].floor = Some(1);
        let gains = prior_gains(&lines, &prior);
        let row = |c: &str| gains.iter().find(|g| g.group == c).unwrap().clone();
        assert_eq!(
            (
                row("floor 0").questions,
                row("floor 0").success_pct,
                row("floor 0").prior_pct
            ),
            (1, 100.0, 0.0)
        );
        assert_eq!(
            (
                row("floor 1").questions,
                row("floor 1").success_pct,
                row("floor 1").prior_pct
            ),
            (2, 50.0, 100.0)
        );
        // The prior's own lines in the same file are used and not compared with themselves.
        lines.extend(prior.clone());
        let text = markdown(&lines, &prior);
        assert!(
            text.contains("| heuristic | count | 2 | 100.0 | 50.0 | – | +50.0 |"),
            "{text}"
        );
        assert!(!text.contains("| prior | all"), "{text}");
        assert!(
            text.contains("| heuristic | floor 1 | 2 | 50.0 | 100.0 | – | -50.0 |"),
            "{text}"
        );
        // With the fitted guesser beside it, the gain is over the better of the two.
        let mut fitted = prior.clone();
        for (f, won) in fitted.iter_mut().zip([true, true, false]) {
            f.planner = FITTED_PLANNER.into();
            f.success = Some(won);
        }
        let blind: Vec<EpisodeLine> = prior.iter().chain(&fitted).cloned().collect();
        let text = markdown(&lines, &blind);
        assert!(
            text.contains("| heuristic | count | 2 | 100.0 | 50.0 | 100.0 | +0.0 |"),
            "{text}"
        );
        assert!(!text.contains("| blind-fitted | all"), "{text}");
        assert!(
            text.contains("| heuristic | state | 1 | 0.0 | 100.0 | 0.0 | -100.0 |"),
            "{text}"
        );
    }
}
