//! OpenEQA's predictions file, written next to our results after an `open-eqa:` run, so that
//! OpenEQA's own `evaluate-predictions.py` scores our answers with its own judge:
//! [`FILE`] holds `[{"question_id": ..., "answer": ...}]`, every question of the run once, and
//! [`QUESTIONS_FILE`] the dataset's rows of those questions, to pass as the script's
//! `--dataset` (it requires the predictions to cover the dataset exactly, and a run holds the
//! HM3D questions only).

use std::{collections::HashSet, path::Path};

use anyhow::Context as _;
use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::{EpisodeSpec, datasets, results::EpisodeLine};

/// The predictions file, in the results directory.
pub const FILE: &str = "open-eqa-predictions.json";
/// The dataset rows the predictions answer, in the results directory.
pub const QUESTIONS_FILE: &str = "open-eqa-questions.json";

/// One entry of OpenEQA's predictions format.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Prediction {
    pub question_id: String,
    pub answer: String,
}

/// OpenEQA's `question_id` of one of our `open-eqa` episode ids.
pub fn question_id(episode_id: &str) -> Option<&str> {
    episode_id.strip_prefix("open-eqa-")
}

/// One prediction per OpenEQA spec, in the specs' order: the episode's answer, as the choice's
/// text for a question asked as multiple choice (OpenEQA's judge reads words, not letters), ""
/// for an episode that gave none. An error when a spec has no result line, so a file that
/// misses questions is never written.
pub fn predictions(
    specs: &[EpisodeSpec],
    lines: &[EpisodeLine],
) -> anyhow::Result<Vec<Prediction>> {
    let by_id: std::collections::HashMap<&str, &EpisodeLine> =
        lines.iter().map(|l| (l.id.as_str(), l)).collect();
    let mut missing = Vec::new();
    let mut out = Vec::new();
    for spec in specs.iter().filter(|s| s.dataset == "open-eqa") {
        let Some(question_id) = question_id(&spec.id) else {
            continue;
        };
        let Some(line) = by_id.get(spec.id.as_str()) else {
            missing.push(spec.id.as_str());
            continue;
        };
        let letter = line.answer.trim();
        let choice = match letter.as_bytes() {
            [b] if b.is_ascii_uppercase() => spec.choices.get(usize::from(b - b'A')),
            _ => None,
        };
        out.push(Prediction {
            question_id: question_id.to_owned(),
            answer: choice.map_or_else(|| line.answer.clone(), Clone::clone),
        });
    }
    match missing.first() {
        Some(first) => anyhow::bail!(
            "{} OpenEQA questions have no result yet (first: {first}); run them before writing {FILE}",
            missing.len()
        ),
        None => Ok(out),
    }
}

/// Writes [`FILE`] and [`QUESTIONS_FILE`] into `dir` for the OpenEQA specs of a run, the
/// questions' rows taken from `dataset` (the `open-eqa:` JSON file) as they are. Returns the
/// number of predictions.
pub fn write(
    dir: &Path,
    dataset: &Path,
    specs: &[EpisodeSpec],
    lines: &[EpisodeLine],
) -> anyhow::Result<usize> {
    let predictions = predictions(specs, lines)?;
    let text = std::fs::read_to_string(dataset)
        .with_context(|| format!("reading {}", dataset.display()))?;
    let rows: Vec<Value> = serde_json::from_str(&text)
        .with_context(|| format!("{}: not a JSON list", dataset.display()))?;
    let asked: HashSet<&str> = predictions.iter().map(|p| p.question_id.as_str()).collect();
    let questions: Vec<&Value> = rows
        .iter()
        .filter(|row| {
            row.get("question_id")
                .and_then(Value::as_str)
                .is_some_and(|id| asked.contains(id))
        })
        .collect();
    anyhow::ensure!(
        questions.len() == predictions.len(),
        "{}: {} rows for {} predictions (question ids repeat or are missing)",
        dataset.display(),
        questions.len(),
        predictions.len()
    );
    for (name, json) in [
        (FILE, serde_json::to_string_pretty(&predictions)?),
        (QUESTIONS_FILE, serde_json::to_string_pretty(&questions)?),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, json + "\n")
            .with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(predictions.len())
}

/// For an `open-eqa:FILE` dataset (with `choices` when some questions were asked as multiple
/// choice), writes the predictions of the run in `results` into `dir`; the number written, or
/// `None` for other datasets.
pub fn write_for_dataset(
    dir: &Path,
    dataset: &str,
    choices: Option<&Path>,
    results: &Path,
) -> anyhow::Result<Option<usize>> {
    let Some(file) = dataset.strip_prefix("open-eqa:") else {
        return Ok(None);
    };
    let mut specs = datasets::open_eqa(Path::new(file))?;
    if let Some(choices) = choices {
        specs = datasets::with_choices(specs, choices)?;
    }
    let (lines, _) = crate::results::read_lines(results)?;
    Ok(Some(write(dir, Path::new(file), &specs, &lines)?))
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeSet;

    use super::*;

    const OPEN_EQA: &str = "/work/shared/datasets/open-eqa/open-eqa-v0.json";

    fn line(spec: &EpisodeSpec, answer: &str) -> EpisodeLine {
        EpisodeLine {
            id: spec.id.clone(),
            dataset: spec.dataset.clone(),
            category: spec.category.clone(),
            floor: Some(spec.floor),
            planner: "heuristic".into(),
            shard: None,
            question: spec.question.clone(),
            answer_key: spec.answer_key.clone(),
            answer: answer.into(),
            confident: false,
            success: None,
            llm_match_score: None,
            judge_model: None,
            judge_rubric: None,
            planning_steps: 0,
            trajectory_length_m: 0.0,
            prompt_tokens: 0,
            completion_tokens: 0,
            latency_ms: Default::default(),
            wall_ms: 0.0,
            failure: None,
            start_source: None,
            question_hash: None,
            stop: None,
        }
    }

    #[test]
    fn every_question_of_the_shared_open_eqa_file_is_predicted_once_in_openeqas_format() {
        let dataset = Path::new(OPEN_EQA);
        if !dataset.is_file() {
            // The dataset lives outside the repository; machines without it skip this.
            return;
        }
        let specs = datasets::open_eqa(dataset).unwrap();
        let mut lines: Vec<EpisodeLine> = specs
            .iter()
            .enumerate()
            .map(|(i, s)| line(s, if i % 3 == 0 { "" } else { "A red kettle." }))
            .collect();
        lines.reverse();
        let dir = tempfile::tempdir().unwrap();
        assert_eq!(write(dir.path(), dataset, &specs, &lines).unwrap(), 557);

        // Read back as OpenEQA's scorer reads the two files: lists of objects keyed by
        // question_id, the same ids on both sides, each once.
        let read = |name: &str| -> Vec<Value> {
            serde_json::from_str(&std::fs::read_to_string(dir.path().join(name)).unwrap()).unwrap()
        };
        let (predicted, questions) = (read(FILE), read(QUESTIONS_FILE));
        let ids = |rows: &[Value]| -> Vec<String> {
            rows.iter()
                .map(|r| r["question_id"].as_str().unwrap().to_owned())
                .collect()
        };
        let (predicted_ids, question_ids) = (ids(&predicted), ids(&questions));
        assert_eq!(predicted_ids.len(), question_ids.len());
        let unique: BTreeSet<&String> = predicted_ids.iter().collect();
        assert_eq!(unique.len(), predicted_ids.len(), "ids are unique");
        assert_eq!(unique, question_ids.iter().collect::<BTreeSet<_>>());
        for (prediction, row) in predicted.iter().zip(&questions) {
            let fields: BTreeSet<&str> = prediction
                .as_object()
                .unwrap()
                .keys()
                .map(String::as_str)
                .collect();
            assert_eq!(fields, BTreeSet::from(["answer", "question_id"]));
            assert!(prediction["answer"].is_string());
            // The questions' rows are the dataset's own, every field kept.
            assert!(
                row["episode_history"]
                    .as_str()
                    .unwrap()
                    .starts_with("hm3d-v0/")
            );
            assert!(row["question"].is_string() && row["answer"].is_string());
        }
        assert_eq!(
            questions
                .iter()
                .filter(|r| r.get("extra_answers").is_some())
                .count(),
            103
        );
        assert_eq!(predicted[1]["answer"], "A red kettle.");
        assert_eq!(predicted[0]["answer"], "");

        // A question without a result is refused rather than left out.
        let error = write(dir.path(), dataset, &specs, &lines[1..]).unwrap_err();
        assert!(
            error
                .to_string()
                .contains("1 OpenEQA questions have no result"),
            "{error}"
        );
    }

    #[test]
    fn a_multiple_choice_answer_is_predicted_as_its_choice() {
        let spec = EpisodeSpec {
            id: "open-eqa-q1".into(),
            dataset: "open-eqa".into(),
            category: "attribute recognition".into(),
            question: "What colour is the kettle?".into(),
            choices: vec!["red".into(), "blue".into()],
            answer_key: Some("B".into()),
            answer_text: Some("blue".into()),
            extra_answers: Vec::new(),
            scene: crate::Scene::SceneId("000-hm3d-BFRyYbPCCPE".into()),
            floor: 0,
            start_pose: None,
        };
        let open = EpisodeSpec {
            id: "open-eqa-q2".into(),
            choices: Vec::new(),
            ..spec.clone()
        };
        let got = predictions(
            &[spec.clone(), open.clone()],
            &[line(&spec, "B"), line(&open, "B")],
        )
        .unwrap();
        assert_eq!(
            got,
            [
                Prediction {
                    question_id: "q1".into(),
                    answer: "blue".into()
                },
                Prediction {
                    question_id: "q2".into(),
                    answer: "B".into()
                }
            ]
        );
    }
}
