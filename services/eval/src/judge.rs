//! Grading open-vocabulary answers after an episode: OpenEQA's LLM-Match, asked of a planner's
//! `JudgeAnswer` (a 1–5 mark; the report turns it into (score − 1) / 4 × 100 %). The line
//! records the judge's model and rubric (our prompt, OpenEQA's prompt, or the string-match
//! baseline a planner without a judge model answers with), so marks of one rubric are never
//! mistaken for another's.

use std::sync::Arc;

use anyhow::Context as _;
use grapheqa_proto::{service::Planner, v1::JudgeAnswerRequest};

use crate::EpisodeSpec;

/// An episode whose answer needs a judge: no choices, and a free-form reference answer.
pub fn is_open_vocabulary(spec: &EpisodeSpec) -> bool {
    spec.choices.is_empty() && spec.answer_text.is_some()
}

/// One grade.
#[derive(Debug, Clone, PartialEq)]
pub struct Grade {
    /// 1 (wrong) to 5 (right).
    pub score: u32,
    /// The judge's model (`string-match-judge-baseline` for the offline baseline); `None` when
    /// no judge was asked because there was no answer, which scores 1.
    pub model: Option<String>,
    /// The rubric's name ([`grapheqa_planner::judge::rubric_name`]); `None` when no judge was
    /// asked.
    pub rubric: Option<String>,
}

/// A planner that grades, in-process or over gRPC; cheap to clone per episode.
#[derive(Clone)]
pub struct Judge {
    planner: Arc<dyn Planner>,
}

impl std::fmt::Debug for Judge {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Judge").finish_non_exhaustive()
    }
}

impl Judge {
    pub fn new(planner: Arc<dyn Planner>) -> Self {
        Self { planner }
    }

    /// Grades `answer` to `spec`'s question against its reference answer. An empty answer
    /// (the episode gave none) is wrong without asking.
    pub async fn grade(&self, spec: &EpisodeSpec, answer: &str) -> anyhow::Result<Grade> {
        let reference = spec
            .answer_text
            .clone()
            .with_context(|| format!("episode {}: no reference answer to judge by", spec.id))?;
        if answer.trim().is_empty() {
            return Ok(Grade {
                score: 1,
                model: None,
                rubric: None,
            });
        }
        let response = self
            .planner
            .judge_answer(JudgeAnswerRequest {
                question: spec.question.clone(),
                reference_answer: reference,
                extra_answers: spec.extra_answers.clone(),
                candidate_answer: answer.to_owned(),
            })
            .await
            .with_context(|| format!("judging episode {}", spec.id))?;
        anyhow::ensure!(
            (1..=5).contains(&response.score),
            "episode {}: the judge gave {} (expected 1 to 5)",
            spec.id,
            response.score
        );
        Ok(Grade {
            score: response.score,
            rubric: Some(grapheqa_planner::judge::rubric_name(response.rubric()).to_owned()),
            model: response.usage.map(|u| u.model),
        })
    }
}
