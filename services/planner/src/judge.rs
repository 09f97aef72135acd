//! Grading open-vocabulary answers (`JudgeAnswer`): OpenEQA's LLM-Match rule (Majumdar et al.,
//! CVPR 2024), where a language model marks a candidate answer from 1 (wrong) to 5 (right)
//! against the reference answer(s) of the question; benchmarks map the mark to a percentage as
//! (score − 1) / 4 × 100.
//!
//! The candidate is first cut as OpenEQA's scorer (`evaluate-predictions.py`) cuts it
//! ([`openeqa_cut`]). By default a model reads our system prompt `prompts/llm_match.txt` and
//! [`judge_user`] ([`JudgeRubric::OurPrompt`]); with `[planner.judge] openeqa_prompts_dir`
//! (OpenEQA's `prompts/`, holding `mmbench.txt` and `mmbench-extra.txt`) it
//! reads OpenEQA's prompt instead, filled in as OpenEQA fills it ([`OpenEqaPrompt`]), and is
//! called as OpenEQA calls it: free text under [`OPENEQA_SAMPLING`], the mark read by
//! [`parse_openeqa_mark`]. With our prompt, replies follow [`judge_schema`], read by
//! [`parse_score`]. Without a model the judge is the [`string_match`] baseline:
//! normalised string and token-overlap rules, NOT LLM-Match, its [`STRING_MATCH_MODEL`] name
//! recorded in the response's usage so results say so.

use std::{
    collections::HashMap,
    path::{Path, PathBuf},
};

use grapheqa_proto::v1::{JudgeAnswerRequest, JudgeRubric};
use serde_json::{Value, json};

use grapheqa_core::{python_list, vocabulary::number_value};

use crate::{
    error::{PlanError, SetupError},
    model::Sampling,
    schema::Schema,
};

/// The model name reported in the usage of a string-match judgement.
pub const STRING_MATCH_MODEL: &str = "string-match-judge-baseline";

/// The file of the judge's system prompt, in `prompts/` or the configured `prompts_dir`.
pub const PROMPT_FILE: &str = "llm_match.txt";

/// The judge's system prompt: the built-in copy, or [`PROMPT_FILE`] of `dir`.
pub fn system_prompt(dir: Option<&Path>) -> Result<String, SetupError> {
    let text = match dir {
        None => include_str!("../../../prompts/llm_match.txt").to_owned(),
        Some(dir) => read_prompt(&dir.join(PROMPT_FILE))?,
    };
    Ok(text.trim().to_owned())
}

fn read_prompt(path: &Path) -> Result<String, SetupError> {
    std::fs::read_to_string(path).map_err(|source| SetupError::Prompt {
        path: path.display().to_string(),
        source,
    })
}

/// The candidate as OpenEQA's scorer grades it: anything after the last full stop is dropped
/// (when the answer has a full stop that is not its last character), so a trailing remark
/// after the answer's sentence does not count.
pub fn openeqa_cut(answer: &str) -> &str {
    match answer.rfind('.') {
        Some(end) if end + 1 < answer.len() => &answer[..=end],
        _ => answer,
    }
}

/// The placeholders OpenEQA's LLM-Match prompts are written with (Python `str.format` fields).
const TEMPLATE_FIELDS: [&str; 4] = ["question", "answer", "prediction", "extra_answers"];

/// One OpenEQA prompt file: its text, checked to hold only [`TEMPLATE_FIELDS`].
#[derive(Debug, Clone, PartialEq)]
struct Template {
    path: PathBuf,
    text: String,
}

impl Template {
    fn load(path: &Path) -> Result<Self, SetupError> {
        let template = Self {
            path: path.to_owned(),
            // OpenEQA's `load_prompt` strips the file.
            text: read_prompt(path)?.trim().to_owned(),
        };
        template.fill(&HashMap::new()).map(|_| template)
    }

    /// The text with `{field}` replaced and `{{`/`}}` unescaped, as Python's `str.format`
    /// does for plain fields; a field missing from `values` is left empty.
    fn fill(&self, values: &HashMap<&str, String>) -> Result<String, SetupError> {
        let bad = |message: String| SetupError::JudgePrompt {
            path: self.path.display().to_string(),
            message,
        };
        let mut out = String::with_capacity(self.text.len());
        let mut rest = self.text.as_str();
        while let Some(at) = rest.find(['{', '}']) {
            out.push_str(&rest[..at]);
            let tail = &rest[at..];
            if let Some(after) = tail.strip_prefix("{{").or_else(|| tail.strip_prefix("}}")) {
                out.push_str(&tail[..1]);
                rest = after;
            } else if let Some(field) = tail.strip_prefix('{') {
                let close = field
                    .find('}')
                    .ok_or_else(|| bad(format!("an unclosed {{ at byte {at}")))?;
                let name = &field[..close];
                if !TEMPLATE_FIELDS.contains(&name) {
                    return Err(bad(format!(
                        "field {{{name}}} is none of {{question}}, {{answer}}, {{prediction}}, \
                         {{extra_answers}}"
                    )));
                }
                out.push_str(values.get(name).map_or("", String::as_str));
                rest = &field[close + 1..];
            } else {
                return Err(bad(format!("a single }} at byte {at}")));
            }
        }
        out.push_str(rest);
        Ok(out)
    }
}

/// OpenEQA's own LLM-Match prompts, as its scorer uses them: the single-answer file for a
/// question without further answers, the extra-answers file for one with them, sent as the one
/// user message with no system prompt.
#[derive(Debug, Clone, PartialEq)]
pub struct OpenEqaPrompt {
    single: Template,
    extra: Template,
}

impl OpenEqaPrompt {
    /// Loads `mmbench.txt` and `mmbench-extra.txt` from `dir` (open-eqa's `prompts/`), refusing
    /// fields OpenEQA's scorer does not fill.
    pub fn load(dir: &Path) -> Result<Self, SetupError> {
        Ok(Self {
            single: Template::load(&dir.join("mmbench.txt"))?,
            extra: Template::load(&dir.join("mmbench-extra.txt"))?,
        })
    }

    /// The prompt for `request`, its candidate already cut ([`openeqa_cut`]); extra answers
    /// are written as a Python list, as OpenEQA's `str.format` writes one.
    pub fn user(&self, request: &JudgeAnswerRequest, candidate: &str) -> String {
        let template = if request.extra_answers.is_empty() {
            &self.single
        } else {
            &self.extra
        };
        let values = HashMap::from([
            ("question", request.question.clone()),
            ("answer", request.reference_answer.clone()),
            ("prediction", candidate.to_owned()),
            ("extra_answers", python_list::repr(&request.extra_answers)),
        ]);
        // Both templates were filled once at load, so their fields are all known.
        template.fill(&values).unwrap_or_default()
    }
}

/// The rubric's name in results, as the report shows it.
pub fn rubric_name(rubric: JudgeRubric) -> &'static str {
    match rubric {
        JudgeRubric::OpenEqaPrompt => "LLM-Match (OpenEQA's prompt)",
        JudgeRubric::StringMatch => "string match (not LLM-Match)",
        JudgeRubric::OurPrompt | JudgeRubric::Unspecified => "LLM-Match (our prompt)",
    }
}

/// Rejects a request the judge cannot grade, naming the field.
pub fn check(request: &JudgeAnswerRequest) -> Result<(), PlanError> {
    for (field, text) in [
        ("question", &request.question),
        ("reference_answer", &request.reference_answer),
        ("candidate_answer", &request.candidate_answer),
    ] {
        if text.trim().is_empty() {
            return Err(PlanError::invalid(field, "empty"));
        }
    }
    for (i, extra) in request.extra_answers.iter().enumerate() {
        if extra.trim().is_empty() {
            return Err(PlanError::invalid(format!("extra_answers[{i}]"), "empty"));
        }
    }
    Ok(())
}

/// The user message: the question, the correct answer(s) and the candidate.
pub fn judge_user(request: &JudgeAnswerRequest) -> String {
    let mut out = format!(
        "QUESTION: {}\nCORRECT ANSWER: {}\n",
        request.question.trim(),
        request.reference_answer.trim()
    );
    for extra in &request.extra_answers {
        out.push_str(&format!("ALSO CORRECT: {}\n", extra.trim()));
    }
    out.push_str(&format!(
        "CANDIDATE ANSWER: {}\nYour mark (1 to 5):",
        request.candidate_answer.trim()
    ));
    out
}

/// OpenEQA's LLM-Match call (`get_llm_match_score`'s defaults): free text, at most 32 tokens,
/// temperature 0.2, seed 1234, read by [`parse_openeqa_mark`]; used with OpenEQA's prompt so the
/// model meets the protocol OpenEQA's own numbers came from.
pub(crate) const OPENEQA_SAMPLING: Sampling = Sampling {
    max_tokens: 32,
    temperature: 0.2,
    seed: 1234,
};

/// OpenEQA's prompts end with this tag; its scorer reads the mark after it.
const OPENEQA_MARK_TAG: &str = "Your mark:";

/// The mark as OpenEQA's scorer reads a reply (`parse_score`): the whole reply when it is only
/// digits, else the integer between `Your mark:` and the end of its line; clipped to 1–5 as its
/// final score clips. Where its scorer stops with an error, this one's error is shown to the
/// model, which is asked again.
pub fn parse_openeqa_mark(text: &str) -> Result<u32, String> {
    let mark = if !text.is_empty() && text.bytes().all(|b| b.is_ascii_digit()) {
        text
    } else {
        let at = text
            .find(OPENEQA_MARK_TAG)
            .ok_or_else(|| format!("no `{OPENEQA_MARK_TAG}` in the reply {text:?}"))?;
        let line = &text[at + OPENEQA_MARK_TAG.len()..];
        line.split('\n').next().unwrap_or_default().trim()
    };
    let mark: i64 = mark
        .parse()
        .map_err(|_| format!("the mark {mark:?} after `{OPENEQA_MARK_TAG}` is not an integer"))?;
    Ok(mark.clamp(1, 5) as u32)
}

/// The reply's schema: one integer mark, 1 to 5 (strict-mode form).
pub fn judge_schema() -> Schema {
    let leaf = |value: Value| Schema::Leaf(value);
    Schema::Object(vec![
        ("type".into(), leaf(json!("object"))),
        (
            "properties".into(),
            Schema::Object(vec![(
                "score".into(),
                leaf(json!({"type": "integer", "enum": [1, 2, 3, 4, 5]})),
            )]),
        ),
        ("required".into(), leaf(json!(["score"]))),
        ("additionalProperties".into(), leaf(json!(false))),
    ])
}

/// The mark in a judge's reply. Accepts what models actually send: the schema's
/// `{"score": 4}` (also `4.0` or `"4"` as the value), a bare `4`, or prose holding exactly one
/// integer ("Mark: 4"). Anything else, or a mark outside 1..=5, is an error the model is shown.
pub fn parse_score(text: &str) -> Result<u32, String> {
    let text = text.trim();
    let value = match serde_json::from_str::<Value>(text) {
        Ok(Value::Object(fields)) => match fields.get("score") {
            Some(score) => score.clone(),
            None => return Err("the reply has no `score` field".into()),
        },
        Ok(value) => value,
        Err(_) => Value::String(text.to_owned()),
    };
    let score = match &value {
        Value::Number(n) => n
            .as_f64()
            .filter(|f| f.fract() == 0.0)
            .ok_or_else(|| format!("the score {n} is not a whole number"))?,
        Value::String(s) => f64::from(only_integer(s)?),
        other => return Err(format!("the score {other} is not a number")),
    };
    if (1.0..=5.0).contains(&score) {
        Ok(score as u32)
    } else {
        Err(format!("the score {score} is outside 1 to 5"))
    }
}

/// The one integer written in `text`.
fn only_integer(text: &str) -> Result<u32, String> {
    let mut found: Vec<u32> = text
        .split(|c: char| !c.is_ascii_digit())
        .filter(|run| !run.is_empty())
        .map(|run| run.parse().unwrap_or(u32::MAX))
        .collect();
    found.dedup();
    match found[..] {
        [one] => Ok(one),
        [] => Err(format!("no integer mark in the reply {text:?}")),
        _ => Err(format!("more than one number in the reply {text:?}")),
    }
}

/// Words that carry no answer: articles, copulas, fillers.
const STOPWORDS: [&str; 16] = [
    "a", "an", "the", "is", "are", "was", "it", "its", "of", "in", "on", "at", "to", "and",
    "there", "this",
];

/// Lower case, punctuation as spaces, number words as digits, stopwords dropped.
fn tokens(text: &str) -> Vec<String> {
    text.to_lowercase()
        .split(|c: char| !c.is_alphanumeric())
        .filter(|word| !word.is_empty() && !STOPWORDS.contains(word))
        .map(|word| number_value(word).map_or_else(|| word.to_owned(), |n| n.to_string()))
        .collect()
}

/// Tokens `candidate` shares with `reference` (multisets). Token F1 is
/// 2 · common / (|reference| + |candidate|), compared in integers so thresholds are exact.
fn common_tokens(reference: &[String], candidate: &[String]) -> usize {
    let mut counts: HashMap<&str, usize> = HashMap::new();
    for token in reference {
        *counts.entry(token).or_default() += 1;
    }
    let mut common = 0;
    for token in candidate {
        if let Some(n) = counts.get_mut(token.as_str()).filter(|n| **n > 0) {
            *n -= 1;
            common += 1;
        }
    }
    common
}

/// A string-match judgement: the mark and the rule that gave it.
#[derive(Debug, Clone, PartialEq)]
pub struct StringMatch {
    pub score: u32,
    pub rule: &'static str,
    /// The reference answer the mark was earned against.
    pub reference: String,
}

/// The offline judge baseline ("string-match judge", not LLM-Match), over the reference and
/// every extra answer, best mark kept: 5 when the normalised candidate equals a reference or
/// contains it as a whole-word run; else by token F1 (≥ 2/3 → 4, ≥ 1/3 → 3, > 0 → 2); else 1.
/// Normalised means lower case, no punctuation, number words as digits, no stopwords.
pub fn string_match(request: &JudgeAnswerRequest) -> StringMatch {
    let candidate = tokens(&request.candidate_answer);
    let references = std::iter::once(&request.reference_answer).chain(&request.extra_answers);
    let mut best = StringMatch {
        score: 1,
        rule: "no token in common with any reference",
        reference: request.reference_answer.trim().to_owned(),
    };
    for reference in references {
        let wanted = tokens(reference);
        let (score, rule) = if wanted.is_empty() {
            continue;
        } else if candidate == wanted {
            (5, "same words as the reference")
        } else if candidate.windows(wanted.len()).any(|run| run == wanted) {
            (5, "the reference appears in the answer")
        } else {
            // F1 ≥ k/3  ⇔  3 · 2 · common ≥ k · (|reference| + |candidate|).
            let twice_common_x3 = 6 * common_tokens(&wanted, &candidate);
            let total = wanted.len() + candidate.len();
            if twice_common_x3 >= 2 * total {
                (4, "token F1 at least 2/3")
            } else if twice_common_x3 >= total {
                (3, "token F1 at least 1/3")
            } else if twice_common_x3 > 0 {
                (2, "token F1 below 1/3")
            } else {
                continue;
            }
        };
        if score > best.score {
            best = StringMatch {
                score,
                rule,
                reference: reference.trim().to_owned(),
            };
        }
    }
    best
}

impl StringMatch {
    /// The judgement as the response's raw text: the mark, the rule and the reference.
    pub fn to_json(&self) -> String {
        json!({"score": self.score, "judge": "string-match baseline", "rule": self.rule,
               "reference": self.reference})
        .to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request(reference: &str, extra: &[&str], candidate: &str) -> JudgeAnswerRequest {
        JudgeAnswerRequest {
            question: "What is on the kitchen counter?".into(),
            reference_answer: reference.into(),
            extra_answers: extra.iter().map(|e| (*e).to_owned()).collect(),
            candidate_answer: candidate.into(),
        }
    }

    fn mark(reference: &str, extra: &[&str], candidate: &str) -> u32 {
        string_match(&request(reference, extra, candidate)).score
    }

    #[test]
    fn answers_are_cut_after_their_last_full_stop_as_openeqa_cuts_them() {
        for (answer, cut) in [
            ("A kettle. I checked twice", "A kettle."),
            ("On the table.", "On the table."),
            ("No full stop", "No full stop"),
            ("3.5 m away", "3."),
            ("Red. Blue. Green", "Red. Blue."),
            ("", ""),
            ("é. ü", "é."),
        ] {
            assert_eq!(openeqa_cut(answer), cut, "{answer:?}");
        }
    }

    #[test]
    fn built_in_prompt_matches_the_prompts_directory() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../prompts");
        assert_eq!(
            system_prompt(Some(&dir)).unwrap(),
            system_prompt(None).unwrap()
        );
        let missing = tempfile::tempdir().unwrap();
        let error = system_prompt(Some(missing.path())).unwrap_err().to_string();
        assert!(error.contains(PROMPT_FILE), "{error}");
    }

    #[test]
    fn scores_are_read_from_json_bare_numbers_and_prose() {
        for (text, score) in [
            ("{\"score\": 4}", 4),
            ("{\"score\": 5.0}", 5),
            ("{\"score\": \"2\"}", 2),
            ("3", 3),
            (" 1\n", 1),
            ("\"5\"", 5),
            ("Mark: 4", 4),
            ("4 - mostly right", 4),
        ] {
            assert_eq!(parse_score(text), Ok(score), "{text}");
        }
        for text in [
            "{\"score\": 0}",
            "{\"score\": 6}",
            "{\"score\": 3.5}",
            "{\"mark\": 3}",
            "{\"score\": null}",
            "7",
            "-2",
            "four",
            "between 3 and 4",
            "",
        ] {
            assert!(parse_score(text).is_err(), "{text} should be rejected");
        }
    }

    #[test]
    fn openeqa_marks_are_read_as_its_scorer_reads_them() {
        for (text, mark) in [
            ("4", 4),
            ("Your mark: 3", 3),
            ("Your mark:2\n", 2),
            ("It names the kettle.\nYour mark:  5 \nThanks", 5),
            // Clipped to 1-5, as OpenEQA's final score clips.
            ("Your mark: 9", 5),
            ("Your mark: 0", 1),
            ("Your mark: -3", 1),
        ] {
            assert_eq!(parse_openeqa_mark(text), Ok(mark), "{text}");
        }
        // Not all digits and no tag, or no integer on the tag's line: its scorer raises.
        for text in [
            "",
            " 4",
            "4\n",
            "Mark: 4",
            "{\"score\": 4}",
            "Your mark: four",
            "Your mark:\n4",
        ] {
            assert!(
                parse_openeqa_mark(text).is_err(),
                "{text:?} should be rejected"
            );
        }
    }

    #[test]
    fn string_match_marks_exact_contained_overlapping_and_unrelated_answers() {
        assert_eq!(mark("A kettle.", &[], "the kettle"), 5);
        assert_eq!(mark("kettle", &[], "There is a kettle next to the sink"), 5);
        assert_eq!(mark("two", &[], "2"), 5);
        assert_eq!(mark("red mug", &[], "It is a red cup"), 3);
        assert_eq!(mark("white ceramic mug", &[], "white ceramic cup"), 4);
        assert_eq!(
            mark("blue striped towel", &[], "green striped cloth rag"),
            2
        );
        assert_eq!(mark("kettle", &[], "unknown"), 1);
        // A word inside another word is no match ("pan" in "panel").
        assert_eq!(mark("pan", &[], "panel"), 1);
    }

    #[test]
    fn the_best_reference_counts_and_is_recorded() {
        let judged = string_match(&request("toaster", &["bread toaster", "kettle"], "kettle"));
        assert_eq!(judged.score, 5);
        assert_eq!(judged.reference, "kettle");
        let raw: Value = serde_json::from_str(&judged.to_json()).unwrap();
        assert_eq!(raw["score"], 5);
        assert_eq!(raw["judge"], "string-match baseline");
    }

    #[test]
    fn empty_fields_are_named() {
        let cases = [
            (request(" ", &[], "x"), "reference_answer"),
            (request("x", &[], ""), "candidate_answer"),
            (request("x", &["y", " "], "x"), "extra_answers[1]"),
            (
                JudgeAnswerRequest {
                    question: "\n".into(),
                    ..request("x", &[], "x")
                },
                "question",
            ),
        ];
        for (request, field) in cases {
            let error = check(&request).unwrap_err();
            assert!(
                matches!(&error, PlanError::InvalidArgument { field: f, .. } if f == field),
                "{error}"
            );
        }
        assert!(check(&request("x", &["y"], "z")).is_ok());
    }

    #[test]
    fn the_user_message_lists_every_correct_answer() {
        let text = judge_user(&request("toaster", &["bread toaster"], " a toaster "));
        assert_eq!(
            text,
            "QUESTION: What is on the kitchen counter?\nCORRECT ANSWER: toaster\n\
             ALSO CORRECT: bread toaster\nCANDIDATE ANSWER: a toaster\nYour mark (1 to 5):"
        );
    }
}
