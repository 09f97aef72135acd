//! The evaluation engine: benchmarks of whole episodes, map evaluation and the developer
//! benchmarks. It calls every service through the traits of [`grapheqa_proto::service`], so
//! one code path runs against the libraries in-process or against a deployment.
//!
//! Episodes: datasets as episode specs ([`datasets`]), deterministic shards ([`shard`]),
//! append-only result files that resume ([`results`]) only the run that started them
//! ([`fingerprint`]), the concurrent runner over any orchestrator ([`runner`]) with LLM-Match
//! grading of open-vocabulary answers by any planner ([`judge`]), OpenEQA's predictions file
//! for its own scorer ([`predictions`]), the blind prior ([`blind`]), and the paper's tables
//! ([`report`]) and charts ([`charts`]); [`benchmark`] puts them together as one run of
//! `grapheqa eval`. One episode watched by a person (`grapheqa ask`): [`episode`]; Rerun
//! recordings of episode records: [`rerun`]. Maps: [`map`] scores a mapping service's scene
//! graph against a simulator house's truth. Speed and accuracy checks: [`bench`](mod@bench).

pub mod bench;
pub mod benchmark;
pub mod blind;
pub mod charts;
pub mod datasets;
pub mod episode;
pub mod fingerprint;
pub mod judge;
pub mod map;
pub mod predictions;
pub mod report;
pub mod rerun;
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

impl EpisodeSpec {
    /// A stable hash of everything the question is (id, wording, choices, answers, scene,
    /// storey and start: its JSON), 16 hex digits: two runs paired by id asked the same
    /// question only when these agree. FNV-1a ([`grapheqa_core::stable_hash`]).
    pub fn question_hash(&self) -> String {
        // Serialising plain strings, numbers and a unit enum cannot fail.
        let json = serde_json::to_vec(self).unwrap_or_default();
        format!("{:016x}", grapheqa_core::stable_hash(&[&json]))
    }
}

/// A stable hash of a question set, in order: FNV-1a over each question's
/// [`EpisodeSpec::question_hash`], 16 hex digits. A changed wording, answer, start or order
/// changes it.
pub fn question_set_hash(specs: &[EpisodeSpec]) -> String {
    let hashes: Vec<String> = specs.iter().map(EpisodeSpec::question_hash).collect();
    let parts: Vec<&[u8]> = hashes.iter().map(|h| h.as_bytes()).collect();
    format!("{:016x}", grapheqa_core::stable_hash(&parts))
}
