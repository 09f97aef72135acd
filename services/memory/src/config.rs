//! The `[memory]` table of the config file.

use std::path::PathBuf;

use grapheqa_core::{SessionSettings, WorldExtent};
use grapheqa_onnx::ExecutionProviderKind;
use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig};
use serde::{Deserialize, Serialize};

/// K of a `TopK` request that asks for 0: the paper's 2 (an episode's K is the orchestrator's
/// `[orchestrator.episode] top_k`).
pub const PAPER_TOP_K: usize = 2;

/// Configuration of the memory service.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct MemoryConfig {
    /// `[memory.server]`: listen address (default `0.0.0.0:50052`), over `[server]`.
    #[schemars(extend("x-inherits" = "server"))]
    pub server: ServerConfig,
    /// `[memory.buffer]`: what is kept per session.
    pub buffer: BufferConfig,
    /// Which scorer ranks frames: `label_overlap` (default, no model) or `siglip`.
    pub scorer: ScorerKind,
    /// `[memory.siglip]`: the SigLIP model, used when `scorer = "siglip"`, over `[onnx]`.
    #[schemars(extend("x-inherits" = "onnx"))]
    pub siglip: SigLipConfig,
    /// How `TopK` encodes the images it returns: `jpeg` (default) or `png`.
    pub image_format: ImageFormat,
    /// JPEG quality 1–100 when `image_format = "jpeg"`.
    pub jpeg_quality: u8,
    /// `[memory.sessions]`: how many keyframe buffers, how long (default 256, 30 min idle),
    /// over `[sessions]`.
    #[schemars(extend("x-inherits" = "sessions"))]
    pub sessions: SessionSettings,
    /// The file's `[world]`: frames whose camera is outside `±half_extent_m` (default 500 m) on
    /// any axis are refused (as mapping refuses them).
    #[schemars(skip)]
    pub world: WorldExtent,
}

impl Default for MemoryConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50052),
            buffer: BufferConfig::default(),
            scorer: ScorerKind::LabelOverlap,
            siglip: SigLipConfig::default(),
            image_format: ImageFormat::Jpeg,
            jpeg_quality: 90,
            sessions: SessionSettings::with_max_sessions(256),
            world: WorldExtent::default(),
        }
    }
}

/// What a session's buffer keeps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct BufferConfig {
    /// Keep every n-th frame of a trajectory (the reference samples every 2nd).
    pub sample_every_n_frames: u32,
    /// A pixel whose brightest channel is at most this value counts as black.
    pub black_max_intensity: u8,
    /// Drop frames with at least this share of black pixels (reference: 0.3).
    pub black_fraction_max: f32,
    /// A frame whose camera is within this distance of a kept one ...
    pub duplicate_distance_m: f32,
    /// ... and within this rotation of it is a near-duplicate and is dropped.
    pub duplicate_angle_rad: f32,
    /// Which frames compete in `TopK`: `episode` (default) or `trajectory` (the reference).
    pub policy: BufferPolicy,
    /// Frames whose features (embeddings or label shares) a session keeps; the oldest go first.
    pub max_frames: usize,
    /// Frames whose pixels a session keeps: the best for the latest task (the newest before
    /// any task was asked). `TopK` can return at most this many.
    pub pixel_budget_frames: usize,
}

impl Default for BufferConfig {
    fn default() -> Self {
        Self {
            sample_every_n_frames: 2,
            black_max_intensity: 10,
            black_fraction_max: 0.3,
            duplicate_distance_m: 0.1,
            duplicate_angle_rad: 10f32.to_radians(),
            policy: BufferPolicy::Episode,
            max_frames: 2048,
            pixel_budget_frames: 8,
        }
    }
}

/// Which frames compete in `TopK`.
///
/// `Episode` is the default: the planner's question does not change during an episode, and the
/// most relevant view may have been seen several trajectories ago (the object was passed on the
/// way elsewhere); the reference's `Trajectory` forgets it as soon as the agent moves on, so the
/// planner loses evidence it already had.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum BufferPolicy {
    /// Every kept frame of the episode (bounded by `max_frames`).
    Episode,
    /// Only the frames of the latest trajectory (`starts_trajectory` begins a new one).
    Trajectory,
}

/// Which scorer ranks frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ScorerKind {
    /// Pixel share of segmentation labels that match the task words; needs no model.
    LabelOverlap,
    /// SigLIP image-text scores on ONNX Runtime.
    Siglip,
}

/// How returned images are encoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ImageFormat {
    Png,
    Jpeg,
}

/// The SigLIP model: a directory with `vision_model.onnx`, `text_model.onnx`,
/// `tokenizer.json` and `siglip.json` (`{"logit_scale": .., "logit_bias": ..}`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct SigLipConfig {
    /// The model directory.
    pub model_dir: PathBuf,
    /// `libonnxruntime.so`; when unset, `ORT_DYLIB_PATH` is used.
    pub ort_dylib_path: Option<PathBuf>,
    /// Frames per vision-model run.
    pub batch_size: usize,
    /// ONNX Runtime intra-op threads; 0 lets ONNX Runtime choose.
    pub intra_threads: usize,
    /// Execution providers in order of preference, as `[onnx] execution_providers`.
    pub execution_providers: Vec<ExecutionProviderKind>,
}

impl Default for SigLipConfig {
    fn default() -> Self {
        Self {
            model_dir: PathBuf::from("models/siglip-base-patch16-224"),
            ort_dylib_path: None,
            batch_size: 8,
            intra_threads: 0,
            execution_providers: vec![ExecutionProviderKind::Cpu],
        }
    }
}

impl ServiceConfig for MemoryConfig {
    const SECTION: &'static str = "memory";
    const INHERITS: &'static [(&'static str, &'static str)] = &[
        ("server", "server"),
        ("sessions", "sessions"),
        ("onnx", "siglip"),
        ("world", "world"),
    ];

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)?;
        let invalid = |key: &str, message: String| ConfigError::Invalid {
            key: format!("memory.{key}"),
            message,
        };
        self.world
            .validate()
            .map_err(|message| ConfigError::Invalid {
                key: "world.half_extent_m".into(),
                message,
            })?;
        let b = &self.buffer;
        if b.sample_every_n_frames == 0 {
            return Err(invalid(
                "buffer.sample_every_n_frames",
                "must be at least 1".into(),
            ));
        }
        if !(b.black_fraction_max > 0.0 && b.black_fraction_max <= 1.0) {
            return Err(invalid(
                "buffer.black_fraction_max",
                format!("must be in (0, 1], got {}", b.black_fraction_max),
            ));
        }
        if !(b.duplicate_distance_m >= 0.0 && b.duplicate_angle_rad >= 0.0) {
            return Err(invalid(
                "buffer.duplicate_distance_m",
                "duplicate thresholds must be non-negative".into(),
            ));
        }
        if b.pixel_budget_frames == 0 || b.max_frames < b.pixel_budget_frames {
            return Err(invalid(
                "buffer.pixel_budget_frames",
                format!(
                    "must be at least 1 and at most buffer.max_frames ({}), got {}",
                    b.max_frames, b.pixel_budget_frames
                ),
            ));
        }
        if self.siglip.batch_size == 0 {
            return Err(invalid("siglip.batch_size", "must be at least 1".into()));
        }
        if self.siglip.execution_providers.is_empty() {
            return Err(invalid(
                "siglip.execution_providers",
                "is empty; use [\"cpu\"] to run on the CPU".into(),
            ));
        }
        if !(1..=100).contains(&self.jpeg_quality) {
            return Err(invalid(
                "jpeg_quality",
                format!("must be in 1..=100, got {}", self.jpeg_quality),
            ));
        }
        self.sessions
            .check()
            .map_err(|(key, message)| invalid(&format!("sessions.{key}"), message))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_readme_config_loads_and_bad_values_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("grapheqa.toml");
        std::fs::write(
            &file,
            "[memory]\nscorer = \"siglip\"\n\n[memory.siglip]\n\
             model_dir = \"models/siglip-base-patch16-224\"\nbatch_size = 8\n\n\
             [memory.buffer]\npolicy = \"trajectory\"\nsample_every_n_frames = 2\n\
             black_fraction_max = 0.3\n",
        )
        .unwrap();
        let config: MemoryConfig = grapheqa_runtime::config::load(Some(&file)).unwrap();
        assert_eq!(config.scorer, ScorerKind::Siglip);
        assert_eq!(config.buffer.policy, BufferPolicy::Trajectory);
        assert_eq!(
            config.buffer.pixel_budget_frames, 8,
            "unset keys keep their defaults"
        );

        let bad = MemoryConfig {
            buffer: BufferConfig {
                pixel_budget_frames: 0,
                ..BufferConfig::default()
            },
            ..MemoryConfig::default()
        };
        assert!(
            bad.validate()
                .unwrap_err()
                .to_string()
                .contains("memory.buffer.pixel_budget_frames")
        );
    }
}
