//! The vocabulary of the ONNX Runtime settings (`[onnx]`, over which memory's SigLIP scorer and
//! the perception service's segmenter set theirs): a config value, with no ONNX Runtime in it.

use serde::{Deserialize, Serialize};

/// An ONNX Runtime execution provider a model can run on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum ExecutionProviderKind {
    Cpu,
    Cuda,
    Tensorrt,
}
