//! The blind prior on a question file, without running episodes: it reads only the question
//! and its options, so its success beside chance measures how far a question set lets a guess
//! from the text alone beat chance.

use std::collections::BTreeMap;

use grapheqa_planner::{BackendKind, PlannerConfig};
use grapheqa_proto::v1::{PlanRequest, SceneGraph};
use grapheqa_sim::EqaQuestion;

/// One category's questions, the prior's successes and the summed chance of a uniform guess.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BlindRow {
    pub questions: usize,
    pub successes: usize,
    pub chance: f64,
}

impl BlindRow {
    pub fn prior_pct(&self) -> f64 {
        100.0 * self.successes as f64 / self.questions.max(1) as f64
    }

    pub fn chance_pct(&self) -> f64 {
        100.0 * self.chance / self.questions.max(1) as f64
    }
}

/// The prior's row per category, and `all`.
pub async fn score(questions: &[EqaQuestion]) -> anyhow::Result<BTreeMap<String, BlindRow>> {
    let planner = grapheqa_stack::in_process::planner(&PlannerConfig {
        backend: BackendKind::Prior,
        ..PlannerConfig::default()
    })?;
    let mut rows: BTreeMap<String, BlindRow> = BTreeMap::new();
    for q in questions {
        let request = PlanRequest {
            question: q.question.clone(),
            choices: q.choices.clone(),
            scene_graph: Some(SceneGraph::default()),
            ..PlanRequest::default()
        };
        let answer = planner.plan(request).await?.decision.map(|d| d.answer);
        let real = q.options().count();
        for key in [q.label.clone(), "all".to_owned()] {
            let row = rows.entry(key).or_default();
            row.questions += 1;
            row.successes += usize::from(answer.as_deref() == Some(q.answer.as_str()));
            row.chance += 1.0 / real.max(1) as f64;
        }
    }
    Ok(rows)
}

/// The rows as a markdown table.
pub fn markdown(rows: &BTreeMap<String, BlindRow>) -> String {
    let mut out = String::from(
        "| category | questions | prior success % | chance % | prior − chance (points) |\n\
         |---|---:|---:|---:|---:|\n",
    );
    for (category, row) in rows {
        let (prior, chance) = (row.prior_pct(), row.chance_pct());
        out += &format!(
            "| {category} | {} | {prior:.1} | {chance:.1} | {:+.1} |\n",
            row.questions,
            prior - chance
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use grapheqa_sim::{Census, House, HouseConfig, QuestionConfig, generate_questions};
    use rayon::prelude::*;

    /// The bound: on any 50 houses the prior is within 5 points of chance overall and
    /// 10 in every category (the generator before the census scored +39 points overall).
    #[tokio::test]
    async fn the_blind_prior_scores_near_chance_on_fifty_houses() {
        let census = Census::of(&HouseConfig::default());
        let questions: Vec<EqaQuestion> = (0..50u64)
            .into_par_iter()
            .flat_map_iter(|seed| {
                generate_questions(&House::generate(seed), &census, &QuestionConfig::default())
                    .questions
            })
            .collect();
        let rows = score(&questions).await.unwrap();
        assert_eq!(rows["all"].questions, 500);
        for (category, row) in &rows {
            let bound = if category == "all" { 5.0 } else { 10.0 };
            let gap = row.prior_pct() - row.chance_pct();
            assert!(
                gap.abs() <= bound,
                "{category}: prior − chance {gap:+.1}\n{}",
                markdown(&rows)
            );
        }
    }
}
