//! The segmenter: a YOLO-seg ONNX model on ONNX Runtime (loaded as memory's SigLIP is, through
//! grapheqa-onnx), its input letterboxed and its outputs decoded by [`crate::decode`].

use std::{
    sync::{Mutex, PoisonError},
    time::Instant,
};

use grapheqa_onnx::ModelSettings;
use grapheqa_proto::v1;
use image::RgbImage;
use ort::{
    session::Session,
    value::{Tensor, TensorElementType, ValueType},
};

use crate::{
    PerceptionConfig, PerceptionError,
    decode::{self, DecodeParams, Instances, Letterbox, YoloOutputs},
};

/// The input side used when the model's input shape leaves it open (ultralytics' default).
const DEFAULT_INPUT_SIDE: usize = 640;

/// A segmented image and what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct Segmented {
    pub instances: Instances,
    /// The scene-graph label of each instance (by id - 1).
    pub labels: Vec<String>,
    pub inference_ms: f64,
    pub decode_ms: f64,
}

impl Segmented {
    /// The wire form: the simulator's `SegmentationImage`, with scores.
    pub fn to_proto(&self, width: u32, height: u32) -> v1::SegmentationImage {
        v1::SegmentationImage {
            width,
            height,
            data: self
                .instances
                .ids
                .iter()
                .flat_map(|id| id.to_le_bytes())
                .collect::<Vec<u8>>()
                .into(),
            labels: self
                .instances
                .instances
                .iter()
                .zip(&self.labels)
                .map(|(instance, label)| v1::InstanceLabel {
                    instance_id: instance.id,
                    label: label.clone(),
                    score: instance.score,
                })
                .collect(),
        }
    }
}

/// A YOLO-seg model ready to run.
#[derive(Debug)]
pub struct Segmenter {
    session: Mutex<Session>,
    input_name: String,
    input_w: usize,
    input_h: usize,
    detections_output: String,
    prototypes_output: String,
    /// The scene-graph label of each class; empty for an ignored class.
    labels: Vec<String>,
    params: DecodeParams,
}

fn model_error(message: impl Into<String>) -> PerceptionError {
    PerceptionError::Model(message.into())
}

/// The tensor output named `name`, else the first tensor output of rank `rank`.
fn pick_output(session: &Session, name: &str, rank: usize) -> Option<String> {
    let outputs = session.outputs();
    let rank_of = |dtype: &ValueType| match dtype {
        ValueType::Tensor { shape, .. } => Some(shape.len()),
        _ => None,
    };
    outputs
        .iter()
        .find(|o| o.name() == name)
        .or_else(|| outputs.iter().find(|o| rank_of(o.dtype()) == Some(rank)))
        .map(|o| o.name().to_owned())
}

impl Segmenter {
    /// Loads `config.model_path`, checking it has one float32 image input `[1, 3, h, w]` and
    /// the two YOLO-seg outputs.
    pub fn load(config: &PerceptionConfig) -> Result<Self, PerceptionError> {
        let path = &config.model_path;
        if !path.is_file() {
            return Err(model_error(format!(
                "perception.model_path {} does not exist (see docs/perception.md for exporting \
                 one)",
                path.display()
            )));
        }
        let session = ModelSettings {
            table: "perception",
            ort_dylib_path: config.ort_dylib_path.as_deref(),
            execution_providers: &config.execution_providers,
            intra_threads: config.intra_threads,
        }
        .session(path)?;
        let file = path.display();
        let (input_name, input_h, input_w) = match session.inputs() {
            [input] => match input.dtype() {
                ValueType::Tensor {
                    ty: TensorElementType::Float32,
                    shape,
                    ..
                } if shape.len() == 4 && shape[1] == 3 => {
                    let side = |d: i64| usize::try_from(d).ok().filter(|&d| d > 0);
                    (
                        input.name().to_owned(),
                        side(shape[2]).unwrap_or(DEFAULT_INPUT_SIDE),
                        side(shape[3]).unwrap_or(DEFAULT_INPUT_SIDE),
                    )
                }
                other => {
                    return Err(model_error(format!(
                        "{file}: the input must be float32 [1, 3, height, width], found {other:?}"
                    )));
                }
            },
            inputs => {
                return Err(model_error(format!(
                    "{file}: a YOLO-seg export has one image input, this model has {}",
                    inputs.len()
                )));
            }
        };
        let (Some(detections_output), Some(prototypes_output)) = (
            pick_output(&session, "output0", 3),
            pick_output(&session, "output1", 4),
        ) else {
            return Err(model_error(format!(
                "{file} is not in the YOLO-seg layout: it needs `output0` [1, 4 + classes + \
                 coefficients, anchors] and `output1` [1, coefficients, mask_h, mask_w]"
            )));
        };
        Ok(Self {
            session: Mutex::new(session),
            input_name,
            input_w,
            input_h,
            detections_output,
            prototypes_output,
            labels: config.labels(),
            params: DecodeParams {
                score_threshold: config.score_threshold,
                iou_threshold: config.iou_threshold,
                agnostic: config.agnostic_nms,
                max_instances: config.max_instances,
            },
        })
    }

    /// Segments `rgb` (a checked image); blocks while the model runs.
    pub fn segment(&self, rgb: RgbImage) -> Result<Segmented, PerceptionError> {
        let started = Instant::now();
        let letterbox = Letterbox::new(
            rgb.width() as usize,
            rgb.height() as usize,
            self.input_w,
            self.input_h,
        );
        let pixels = letterbox.input_tensor(rgb);
        let input =
            Tensor::from_array((vec![1, 3, self.input_h as i64, self.input_w as i64], pixels))
                .map_err(|e| model_error(format!("input tensor: {e}")))?;
        let preprocess_ms = started.elapsed().as_secs_f64() * 1e3;

        let inference = Instant::now();
        let mut session = self.session.lock().unwrap_or_else(PoisonError::into_inner);
        let outputs = session
            .run(ort::inputs![self.input_name.as_str() => input])
            .map_err(|e| model_error(format!("running the model: {e}")))?;
        let inference_ms = inference.elapsed().as_secs_f64() * 1e3;

        let decoding = Instant::now();
        let (det_shape, detections) = outputs[self.detections_output.as_str()]
            .try_extract_tensor::<f32>()
            .map_err(|e| model_error(format!("{} is not float32: {e}", self.detections_output)))?;
        let (proto_shape, prototypes) = outputs[self.prototypes_output.as_str()]
            .try_extract_tensor::<f32>()
            .map_err(|e| model_error(format!("{} is not float32: {e}", self.prototypes_output)))?;
        let dims = |shape: &[i64]| -> Vec<usize> {
            shape
                .iter()
                .map(|&d| usize::try_from(d).unwrap_or(0))
                .collect()
        };
        let (det, proto) = (dims(det_shape), dims(proto_shape));
        let classes = self.labels.len();
        let layout_ok = det.len() == 3
            && proto.len() == 4
            && det[0] == 1
            && proto[0] == 1
            && proto.iter().all(|&d| d > 0)
            && det[1] == 4 + classes + proto[1];
        if !layout_ok {
            return Err(model_error(format!(
                "outputs {det:?} and {proto:?} are not [1, 4 + {classes} classes + nm, anchors] \
                 and [1, nm, mask_h, mask_w]; perception.classes must list every class the \
                 model scores"
            )));
        }
        let yolo = YoloOutputs {
            detections,
            anchors: det[2],
            classes,
            prototypes,
            coefficients: proto[1],
            mask_h: proto[2],
            mask_w: proto[3],
        };
        let kept = decode::detections(&yolo, &self.params, |class| !self.labels[class].is_empty());
        let instances = decode::instances(&kept, &yolo, &letterbox);
        let labels = instances
            .instances
            .iter()
            .map(|i| self.labels[i.class].clone())
            .collect();
        Ok(Segmented {
            instances,
            labels,
            inference_ms,
            decode_ms: preprocess_ms + decoding.elapsed().as_secs_f64() * 1e3,
        })
    }
}
