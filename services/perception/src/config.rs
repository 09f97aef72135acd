//! The `[perception]` table of the config file.

use std::{collections::BTreeMap, path::PathBuf};

use grapheqa_onnx::ExecutionProviderKind;
use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig};
use serde::{Deserialize, Serialize};

/// Configuration of the perception service; its ONNX Runtime keys are over `[onnx]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
#[schemars(extend("x-inherits" = "onnx"))]
pub struct PerceptionConfig {
    /// `[perception.server]`: listen address (default `0.0.0.0:50055`), over `[server]`.
    #[schemars(extend("x-inherits" = "server"))]
    pub server: ServerConfig,
    /// The ONNX instance-segmentation model in the ultralytics YOLO-seg export layout
    /// (`output0` `[1, 4 + classes + coefficients, anchors]`, `output1` prototypes).
    pub model_path: PathBuf,
    /// The model's classes in output order: the training set's names, or the classes an
    /// open-vocabulary export (YOLO-World, YOLOE) was given before export. Their count must
    /// match the model's class-score rows.
    pub classes: Vec<String>,
    /// Model class → scene-graph label (the simulator's HM3D-style vocabulary, such as
    /// `"dining table" = "table"`); a class maps to itself when absent, and a class mapped to
    /// `""` is ignored (no candidate, no suppression).
    pub label_map: BTreeMap<String, String>,
    /// Smallest class score a detection needs, in (0, 1].
    pub score_threshold: f32,
    /// Non-maximum suppression drops a detection overlapping a better one by more than this
    /// IoU, in (0, 1].
    pub iou_threshold: f32,
    /// Suppress across classes (`true`) or only within a class (`false`, the default, as
    /// ultralytics predicts).
    pub agnostic_nms: bool,
    /// Most instances per image, the highest scores.
    pub max_instances: usize,
    /// `libonnxruntime.so`; when unset, `ORT_DYLIB_PATH` is used.
    pub ort_dylib_path: Option<PathBuf>,
    /// ONNX Runtime intra-op threads; 0 lets ONNX Runtime choose.
    pub intra_threads: usize,
    /// Execution providers in order of preference, as `[onnx] execution_providers`.
    pub execution_providers: Vec<ExecutionProviderKind>,
}

impl Default for PerceptionConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50055),
            model_path: PathBuf::from("models/yolo-seg.onnx"),
            classes: Vec::new(),
            label_map: BTreeMap::new(),
            score_threshold: 0.25,
            iou_threshold: 0.5,
            agnostic_nms: false,
            max_instances: 100,
            ort_dylib_path: None,
            intra_threads: 0,
            execution_providers: vec![ExecutionProviderKind::Cpu],
        }
    }
}

impl PerceptionConfig {
    /// The scene-graph label of each class (empty: ignored), by the label map.
    pub fn labels(&self) -> Vec<String> {
        self.classes
            .iter()
            .map(|class| {
                let label = self.label_map.get(class).unwrap_or(class);
                grapheqa_core::normalize_label(label)
            })
            .collect()
    }
}

impl ServiceConfig for PerceptionConfig {
    const SECTION: &'static str = "perception";
    const INHERITS: &'static [(&'static str, &'static str)] = &[("server", "server"), ("onnx", "")];

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)?;
        let invalid = |key: &str, message: String| ConfigError::Invalid {
            key: format!("perception.{key}"),
            message,
        };
        if self.classes.is_empty() {
            return Err(invalid(
                "classes",
                "is empty; list the model's classes in output order".into(),
            ));
        }
        if let Some(unknown) = self.label_map.keys().find(|k| !self.classes.contains(k)) {
            return Err(invalid(
                "label_map",
                format!("maps {unknown:?}, which is not one of perception.classes"),
            ));
        }
        let labels = self.labels();
        if let Some(long) = labels
            .iter()
            .find(|l| l.len() > grapheqa_core::MAX_LABEL_BYTES)
        {
            return Err(invalid(
                "label_map",
                format!(
                    "label {long:?} is longer than {} bytes",
                    grapheqa_core::MAX_LABEL_BYTES
                ),
            ));
        }
        for (key, value) in [
            ("score_threshold", self.score_threshold),
            ("iou_threshold", self.iou_threshold),
        ] {
            if !(value > 0.0 && value <= 1.0) {
                return Err(invalid(key, format!("must be in (0, 1], got {value}")));
            }
        }
        if self.max_instances == 0 || self.max_instances > u32::MAX as usize {
            return Err(invalid("max_instances", "must be at least 1".into()));
        }
        if self.execution_providers.is_empty() {
            return Err(invalid(
                "execution_providers",
                "is empty; use [\"cpu\"] to run on the CPU".into(),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The deployment's example table loads and validates, and its label map makes the
    /// scene graph's names of COCO's classes.
    #[test]
    fn the_example_config_is_valid_and_bad_values_are_named() {
        let example = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../deploy/perception.example.toml"
        );
        let config: PerceptionConfig =
            grapheqa_runtime::config::load(Some(std::path::Path::new(example))).unwrap();
        assert_eq!(config.classes.len(), 80);
        let labels = config.labels();
        let label = |class: &str| {
            let at = config.classes.iter().position(|c| c == class).unwrap();
            labels[at].as_str()
        };
        assert_eq!(
            (label("potted plant"), label("chair"), label("person")),
            ("plant", "chair", "")
        );

        let unknown = PerceptionConfig {
            label_map: BTreeMap::from([("sofa".into(), "couch".into())]),
            ..config.clone()
        };
        let error = unknown.validate().unwrap_err().to_string();
        assert!(error.contains("perception.label_map"), "{error}");
        let no_classes = PerceptionConfig::default().validate().unwrap_err();
        assert!(no_classes.to_string().contains("perception.classes"));
        let threshold = PerceptionConfig {
            iou_threshold: 0.0,
            ..config
        };
        let error = threshold.validate().unwrap_err().to_string();
        assert!(error.contains("perception.iou_threshold"), "{error}");
    }
}
