//! Benchmarks: datasets as episode specs ([`datasets`]), deterministic shards ([`shard`]),
//! append-only result files that resume ([`results`]) only the run that started them
//! ([`fingerprint`]), the concurrent runner ([`runner`]) with
//! LLM-Match grading of open-vocabulary answers ([`judge`]), OpenEQA's predictions file for its
//! own scorer ([`predictions`]), and the paper's tables ([`report`]) and charts ([`charts`]).

pub mod blind;
pub mod charts;
pub mod datasets;
pub mod fingerprint;
pub mod judge;
pub mod predictions;
pub mod report;
pub mod results;
pub mod runner;
pub mod shard;

use serde::{Deserialize, Serialize};

/// Where an episode happens.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Scene {
    /// A simulator house.
    HouseSeed(u64),
    /// A scene an external environment knows (an HM3D scene for a Habitat bridge).
    SceneId(String),
}

/// One question to run, from any dataset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeSpec {
    /// Unique within the benchmark; results are keyed by it.
    pub id: String,
    pub dataset: String,
    /// HM-EQA's label (identification, count, existence, state, location) or OpenEQA's category.
    pub category: String,
    pub question: String,
    /// Empty for open-vocabulary questions.
    pub choices: Vec<String>,
    /// The correct letter for multiple choice.
    pub answer_key: Option<String>,
    /// The correct answer's text (the choice, or OpenEQA's free-form answer).
    pub answer_text: Option<String>,
    /// Further correct free-form answers (OpenEQA's `extra_answers`), shown to the judge.
    #[serde(default)]
    pub extra_answers: Vec<String>,
    pub scene: Scene,
    pub floor: u32,
    /// Start pose in the z-up world (x, y metres, yaw radians); none lets the environment pick.
    pub start_pose: Option<[f64; 3]>,
}
