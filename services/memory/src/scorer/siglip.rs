//! The SigLIP scorer: image and text embeddings from two ONNX models (as optimum and
//! transformers.js export `google/siglip-base-patch16-224`), run by ONNX Runtime loaded at run
//! time from the PyPI `onnxruntime` wheel's library. Score = sigmoid(exp(logit_scale) · cos +
//! logit_bias), SigLIP's own head, with the two constants shipped beside the model.
//!
//! Image embeddings are computed once per kept frame, in batches; a new question embeds only
//! its text and re-scores the cached embeddings.

use std::{
    path::{Path, PathBuf},
    sync::{Mutex, PoisonError},
};

use grapheqa_onnx::ModelSettings;
use ort::{
    session::Session,
    value::{Tensor, TensorElementType, ValueType},
};
use serde::Deserialize;
use tokenizers::{PaddingParams, PaddingStrategy, Tokenizer, TruncationParams};

use super::{FrameFeatures, QueryFeatures, Scorer, preprocess::push_pixel_values};
use crate::{MemoryError, SigLipConfig, frame::Frame, task::Query};

/// Text length SigLIP was trained with (`padding="max_length"`, 64 tokens).
const TEXT_LENGTH: usize = 64;
/// SigLIP base's input side, used when the model's input shape leaves it open.
const DEFAULT_IMAGE_SIDE: u32 = 224;

/// `siglip.json` beside the models: the trained head constants.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SigLipHead {
    /// The raw `logit_scale` parameter; the scale applied is `exp(logit_scale)`.
    pub logit_scale: f32,
    pub logit_bias: f32,
}

/// SigLIP on ONNX Runtime.
#[derive(Debug)]
pub struct SigLip {
    vision: Mutex<Session>,
    text: Mutex<Session>,
    vision_output: String,
    text_output: String,
    text_has_attention_mask: bool,
    tokenizer: Tokenizer,
    head: SigLipHead,
    image_side: u32,
    batch_size: usize,
}

fn model_error(message: impl Into<String>) -> MemoryError {
    MemoryError::Model(message.into())
}

fn tensor_input(session: &Session, name: &str) -> Option<(TensorElementType, Vec<i64>)> {
    session
        .inputs()
        .iter()
        .find(|i| i.name() == name)
        .and_then(|i| match i.dtype() {
            ValueType::Tensor { ty, shape, .. } => Some((*ty, shape.to_vec())),
            _ => None,
        })
}

fn pick_output(session: &Session, file: &str, names: [&str; 2]) -> Result<String, MemoryError> {
    let outputs: Vec<&str> = session.outputs().iter().map(|o| o.name()).collect();
    names
        .iter()
        .find(|n| outputs.contains(n))
        .map(|n| (*n).to_owned())
        .ok_or_else(|| {
            model_error(format!(
                "{file} is not a SigLIP model: it has outputs {outputs:?}, expected `{}` or `{}`",
                names[0], names[1]
            ))
        })
}

fn normalise(mut v: Vec<f32>) -> Vec<f32> {
    let norm = v.iter().map(|x| x * x).sum::<f32>().sqrt().max(1e-12);
    v.iter_mut().for_each(|x| *x /= norm);
    v
}

impl SigLip {
    /// Loads `vision_model.onnx`, `text_model.onnx`, `tokenizer.json` and `siglip.json` from
    /// `config.model_dir`, checking they are a SigLIP pair.
    pub fn load(config: &SigLipConfig) -> Result<Self, MemoryError> {
        let settings = ModelSettings {
            table: "memory.siglip",
            ort_dylib_path: config.ort_dylib_path.as_deref(),
            execution_providers: &config.execution_providers,
            intra_threads: config.intra_threads,
        };
        let dir = &config.model_dir;
        let file = |name: &str| -> Result<PathBuf, MemoryError> {
            let path = dir.join(name);
            if path.is_file() {
                Ok(path)
            } else {
                Err(model_error(format!(
                    "{} is missing (model_dir = {}; see docs/memory.md for exporting SigLIP)",
                    path.display(),
                    dir.display()
                )))
            }
        };
        let session = |path: &Path| settings.session(path).map_err(|e| model_error(e.0));
        let vision = session(&file("vision_model.onnx")?)?;
        let text = session(&file("text_model.onnx")?)?;

        let image_side = match tensor_input(&vision, "pixel_values") {
            Some((TensorElementType::Float32, shape)) if shape.len() == 4 && shape[1] == 3 => {
                match (shape[2], shape[3]) {
                    (h, w) if h == w && h > 0 => h as u32,
                    (h, w) if h <= 0 && w <= 0 => DEFAULT_IMAGE_SIDE,
                    (h, w) => {
                        return Err(model_error(format!(
                            "vision_model.onnx takes {h}x{w} images; SigLIP takes square ones"
                        )));
                    }
                }
            }
            other => {
                return Err(model_error(format!(
                    "vision_model.onnx is not a SigLIP vision model: it needs a float32 input \
                     `pixel_values` [batch, 3, side, side], found {other:?}"
                )));
            }
        };
        match tensor_input(&text, "input_ids") {
            Some((TensorElementType::Int64, shape))
                if shape.len() == 2 && (shape[1] <= 0 || shape[1] == TEXT_LENGTH as i64) => {}
            other => {
                return Err(model_error(format!(
                    "text_model.onnx is not a SigLIP text model: it needs an int64 input \
                     `input_ids` [batch, {TEXT_LENGTH}], found {other:?}"
                )));
            }
        }
        let text_has_attention_mask = tensor_input(&text, "attention_mask").is_some();
        let vision_output = pick_output(
            &vision,
            "vision_model.onnx",
            ["image_embeds", "pooler_output"],
        )?;
        let text_output = pick_output(&text, "text_model.onnx", ["text_embeds", "pooler_output"])?;

        let tokenizer_path = file("tokenizer.json")?;
        let mut tokenizer = Tokenizer::from_file(&tokenizer_path).map_err(|e| {
            model_error(format!(
                "{} is not a tokenizer.json: {e}",
                tokenizer_path.display()
            ))
        })?;
        let pad_id = tokenizer
            .get_padding()
            .map(|p| p.pad_id)
            .or_else(|| tokenizer.token_to_id("<pad>"))
            .ok_or_else(|| {
                model_error("tokenizer.json has no padding setting and no <pad> token")
            })?;
        let pad_token = tokenizer
            .id_to_token(pad_id)
            .unwrap_or_else(|| "<pad>".into());
        tokenizer.with_padding(Some(PaddingParams {
            strategy: PaddingStrategy::Fixed(TEXT_LENGTH),
            pad_id,
            pad_token,
            ..PaddingParams::default()
        }));
        tokenizer
            .with_truncation(Some(TruncationParams {
                max_length: TEXT_LENGTH,
                ..TruncationParams::default()
            }))
            .map_err(|e| model_error(format!("tokenizer truncation: {e}")))?;

        let head_path = file("siglip.json")?;
        let head: SigLipHead = std::fs::read_to_string(&head_path)
            .map_err(|e| e.to_string())
            .and_then(|text| serde_json::from_str(&text).map_err(|e| e.to_string()))
            .map_err(|e| {
                model_error(format!(
                    "{}: {e} (expected {{\"logit_scale\": .., \"logit_bias\": ..}})",
                    head_path.display()
                ))
            })?;
        Ok(Self {
            vision: Mutex::new(vision),
            text: Mutex::new(text),
            vision_output,
            text_output,
            text_has_attention_mask,
            tokenizer,
            head,
            image_side,
            batch_size: config.batch_size,
        })
    }

    /// The head constants in use.
    pub fn head(&self) -> SigLipHead {
        self.head
    }

    /// The tensor a batch of images becomes (exposed for the preprocessing parity test).
    pub fn pixel_values(&self, images: &[&image::RgbImage]) -> Vec<f32> {
        let mut pixels = Vec::with_capacity(images.len() * 3 * (self.image_side as usize).pow(2));
        for image in images {
            push_pixel_values(image, self.image_side, &mut pixels);
        }
        pixels
    }

    /// Unit image embeddings of `images`, in batches of `batch_size`.
    pub fn embed_images(&self, images: &[&image::RgbImage]) -> Result<Vec<Vec<f32>>, MemoryError> {
        let side = i64::from(self.image_side);
        let mut session = self.vision.lock().unwrap_or_else(PoisonError::into_inner);
        let mut embeddings = Vec::with_capacity(images.len());
        for batch in images.chunks(self.batch_size) {
            let pixels = self.pixel_values(batch);
            let input = Tensor::from_array((vec![batch.len() as i64, 3, side, side], pixels))
                .map_err(|e| model_error(format!("pixel tensor: {e}")))?;
            let outputs = session
                .run(ort::inputs!["pixel_values" => input])
                .map_err(|e| model_error(format!("running vision_model.onnx: {e}")))?;
            embeddings.extend(rows(
                &outputs[self.vision_output.as_str()],
                batch.len(),
                "vision",
            )?);
        }
        Ok(embeddings)
    }

    /// The unit text embedding of `text`, tokenised and padded to 64 tokens.
    pub fn embed_text(&self, text: &str) -> Result<Vec<f32>, MemoryError> {
        let encoding = self
            .tokenizer
            .encode(text, true)
            .map_err(|e| model_error(format!("tokenising {text:?}: {e}")))?;
        let ids: Vec<i64> = encoding.get_ids().iter().map(|&id| i64::from(id)).collect();
        let shape = vec![1, ids.len() as i64];
        let ids = Tensor::from_array((shape.clone(), ids))
            .map_err(|e| model_error(format!("input_ids tensor: {e}")))?;
        let mut session = self.text.lock().unwrap_or_else(PoisonError::into_inner);
        let outputs = if self.text_has_attention_mask {
            let mask = Tensor::from_array((shape, vec![1i64; TEXT_LENGTH]))
                .map_err(|e| model_error(format!("attention_mask tensor: {e}")))?;
            session.run(ort::inputs!["input_ids" => ids, "attention_mask" => mask])
        } else {
            session.run(ort::inputs!["input_ids" => ids])
        }
        .map_err(|e| model_error(format!("running text_model.onnx: {e}")))?;
        rows(&outputs[self.text_output.as_str()], 1, "text")?
            .pop()
            .ok_or_else(|| model_error("text_model.onnx returned no embedding"))
    }

    /// SigLIP's probability that `image` shows `text`, from unit embeddings.
    pub fn probability(&self, text: &[f32], image: &[f32]) -> f32 {
        let cos: f32 = text.iter().zip(image).map(|(a, b)| a * b).sum();
        let logit = self.head.logit_scale.exp() * cos + self.head.logit_bias;
        1.0 / (1.0 + (-logit).exp())
    }
}

/// Splits a `[n, d]` float output into `n` unit rows.
fn rows(value: &ort::value::DynValue, n: usize, which: &str) -> Result<Vec<Vec<f32>>, MemoryError> {
    let (shape, data) = value
        .try_extract_tensor::<f32>()
        .map_err(|e| model_error(format!("{which} embedding is not a float32 tensor: {e}")))?;
    if shape.len() != 2 || shape[0] != n as i64 || shape[1] <= 0 {
        return Err(model_error(format!(
            "{which} embedding has shape {:?}, expected [{n}, dim]",
            &shape[..]
        )));
    }
    Ok(data
        .chunks_exact(shape[1] as usize)
        .map(|row| normalise(row.to_vec()))
        .collect())
}

impl Scorer for SigLip {
    fn name(&self) -> &'static str {
        "siglip"
    }

    fn batch_size(&self) -> usize {
        self.batch_size
    }

    fn embed_frames(&self, frames: &[&Frame]) -> Result<Vec<FrameFeatures>, MemoryError> {
        let images: Vec<&image::RgbImage> = frames.iter().map(|f| &f.pixels.rgb).collect();
        Ok(self
            .embed_images(&images)?
            .into_iter()
            .map(FrameFeatures::Embedding)
            .collect())
    }

    fn embed_query(&self, query: &Query) -> Result<QueryFeatures, MemoryError> {
        self.embed_text(&query.text).map(QueryFeatures::Embedding)
    }

    fn score(&self, query: &QueryFeatures, frames: &[&FrameFeatures]) -> Vec<f32> {
        frames
            .iter()
            .map(|frame| match (query, frame) {
                (QueryFeatures::Embedding(text), FrameFeatures::Embedding(image)) => {
                    self.probability(text, image)
                }
                _ => 0.0,
            })
            .collect()
    }
}
