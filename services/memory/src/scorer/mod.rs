//! Scoring: how relevant a frame is to the task. One trait, two scorers chosen by
//! `[memory] scorer`: [`label_overlap::LabelOverlap`] (the offline default, no model) and
//! [`siglip::SigLip`] (SigLIP image-text scores on ONNX Runtime).
//!
//! Frame features are computed once per frame when it is kept, so a new question re-scores
//! the buffer without looking at pixels again.

pub mod label_overlap;
pub mod preprocess;
pub mod siglip;

use std::{collections::HashSet, fmt::Debug, sync::Arc};

use crate::{MemoryConfig, MemoryError, ScorerKind, frame::Frame, task::Query};

/// What a scorer remembers of one frame.
#[derive(Debug, Clone, PartialEq)]
pub enum FrameFeatures {
    /// Canonical label words and the share of pixels each label covers.
    LabelShares(Vec<(Vec<String>, f32)>),
    /// A unit-length image embedding.
    Embedding(Vec<f32>),
}

/// What a scorer makes of the task.
#[derive(Debug, Clone, PartialEq)]
pub enum QueryFeatures {
    /// Canonical query words.
    Words(HashSet<String>),
    /// A unit-length text embedding.
    Embedding(Vec<f32>),
}

/// Scores frames against a task.
pub trait Scorer: Send + Sync + Debug {
    /// The config name: `label_overlap`, `siglip`.
    fn name(&self) -> &'static str;

    /// How many kept frames to gather before [`Scorer::embed_frames`] (1 = at once).
    fn batch_size(&self) -> usize;

    /// Refuses a frame this scorer could never use (checked on every received frame, before it
    /// touches a session).
    fn check_frame(&self, _frame: &Frame) -> Result<(), MemoryError> {
        Ok(())
    }

    /// Features of each frame, in order.
    fn embed_frames(&self, frames: &[&Frame]) -> Result<Vec<FrameFeatures>, MemoryError>;

    /// Features of the query.
    fn embed_query(&self, query: &Query) -> Result<QueryFeatures, MemoryError>;

    /// Scores of `frames` against `query`, higher is more relevant, in order. Features made by
    /// another scorer score 0.
    fn score(&self, query: &QueryFeatures, frames: &[&FrameFeatures]) -> Vec<f32>;
}

/// The scorer `config` asks for; a SigLIP model that cannot be loaded is an error here, at
/// startup, not at the first request.
pub fn build_scorer(config: &MemoryConfig) -> Result<Arc<dyn Scorer>, MemoryError> {
    Ok(match config.scorer {
        ScorerKind::LabelOverlap => Arc::new(label_overlap::LabelOverlap),
        ScorerKind::Siglip => Arc::new(siglip::SigLip::load(&config.siglip)?),
    })
}
