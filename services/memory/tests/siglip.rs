//! The SigLIP scorer against the tiny committed model pair (`testdata/make_tiny_siglip.py`):
//! scores equal Python onnxruntime's within 1e-4, pixels equal transformers'
//! `SiglipImageProcessor` within 1e-2, and broken models are refused by name.
//!
//! These tests need ONNX Runtime's library: `scripts/install-onnxruntime.sh` installs it and
//! prints the `ORT_DYLIB_PATH` to export. Without it they fail and say so.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a failed step fails the test"
)]

use std::path::{Path, PathBuf};

use grapheqa_memory::{
    AddFramesSummary, MemoryConfig, MemoryError, MemoryStore, ScorerKind, SigLipConfig,
    scorer::{preprocess::push_pixel_values, siglip::SigLip},
};
use grapheqa_proto::Caller;
use grapheqa_proto::v1::{ImageLayout, RgbImage, SensorFrame, Task, TopKRequest};
use serde::Deserialize;

fn model_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("testdata/tiny-siglip")
}

#[derive(Deserialize)]
struct Expected {
    images: Vec<String>,
    texts: Vec<String>,
    scores: Vec<Vec<f64>>,
}

fn expected() -> Expected {
    serde_json::from_str(&std::fs::read_to_string(model_dir().join("expected.json")).unwrap())
        .unwrap()
}

fn load_image(name: &str) -> image::RgbImage {
    image::open(model_dir().join("images").join(name))
        .unwrap()
        .to_rgb8()
}

fn config(batch_size: usize) -> SigLipConfig {
    SigLipConfig {
        model_dir: model_dir(),
        ort_dylib_path: None,
        batch_size,
        intra_threads: 1,
        ..SigLipConfig::default()
    }
}

/// Loads the tiny pair, failing with the install hint when ONNX Runtime is missing.
fn siglip(batch_size: usize) -> SigLip {
    SigLip::load(&config(batch_size)).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn scores_match_python_onnxruntime() {
    let expected = expected();
    let images: Vec<image::RgbImage> = expected.images.iter().map(|n| load_image(n)).collect();
    let refs: Vec<&image::RgbImage> = images.iter().collect();
    // Batches of 3 over 4 images: one full batch and one partial.
    let model = siglip(3);
    let image_embeds = model.embed_images(&refs).unwrap();
    let mut worst = 0.0f64;
    for (text, row) in expected.texts.iter().zip(&expected.scores) {
        let text_embed = model.embed_text(text).unwrap();
        for (image_embed, &want) in image_embeds.iter().zip(row) {
            let got = f64::from(model.probability(&text_embed, image_embed));
            worst = worst.max((got - want).abs());
        }
    }
    assert!(
        worst < 1e-4,
        "largest score difference to Python onnxruntime: {worst}"
    );
    // Batching changes nothing: one image at a time gives the same embeddings.
    let single = siglip(1).embed_images(&refs).unwrap();
    for (a, b) in single.iter().zip(&image_embeds) {
        assert!(a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5));
    }
}

fn f16_to_f32(bits: u16) -> f32 {
    let sign = if bits & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exponent = i32::from((bits >> 10) & 0x1f);
    let mantissa = f32::from(bits & 0x3ff);
    sign * match exponent {
        0 => mantissa * 2f32.powi(-24),
        _ => (1.0 + mantissa / 1024.0) * 2f32.powi(exponent - 15),
    }
}

#[test]
fn preprocessing_matches_transformers_siglip_image_processor() {
    for name in ["noise_97x61", "stripes_320x240"] {
        let bytes = std::fs::read(model_dir().join(format!("pixel_values/{name}.f16"))).unwrap();
        let want: Vec<f32> = bytes
            .chunks_exact(2)
            .map(|b| f16_to_f32(u16::from_le_bytes([b[0], b[1]])))
            .collect();
        let mut got = Vec::new();
        push_pixel_values(&load_image(&format!("{name}.png")), 224, &mut got);
        assert_eq!(got.len(), want.len());
        let worst = got
            .iter()
            .zip(&want)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        let mean = got
            .iter()
            .zip(&want)
            .map(|(a, b)| (a - b).abs())
            .sum::<f32>()
            / got.len() as f32;
        assert!(
            worst <= 1e-2,
            "{name}: largest difference {worst} (mean {mean})"
        );
    }
}

#[test]
fn a_missing_library_says_how_to_install_it() {
    let err = SigLip::load(&SigLipConfig {
        ort_dylib_path: Some("/nonexistent/libonnxruntime.so".into()),
        ..config(1)
    })
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("does not exist") && err.contains("install-onnxruntime.sh"),
        "{err}"
    );
}

/// A copy of the tiny model with `change` applied.
fn broken_model(change: impl FnOnce(&Path)) -> Result<SigLip, MemoryError> {
    let dir = tempfile::tempdir().unwrap();
    for file in [
        "vision_model.onnx",
        "text_model.onnx",
        "tokenizer.json",
        "siglip.json",
    ] {
        std::fs::copy(model_dir().join(file), dir.path().join(file)).unwrap();
    }
    change(dir.path());
    SigLip::load(&SigLipConfig {
        model_dir: dir.path().to_owned(),
        ..config(1)
    })
}

#[test]
fn models_that_are_not_a_siglip_pair_are_refused_by_name() {
    // Make sure the library is there, so the errors below are about the models.
    siglip(1);
    let swapped = broken_model(|dir| {
        std::fs::copy(dir.join("text_model.onnx"), dir.join("vision_model.onnx")).unwrap();
    });
    let err = swapped.unwrap_err().to_string();
    assert!(
        err.contains("vision_model.onnx is not a SigLIP vision model")
            && err.contains("pixel_values"),
        "{err}"
    );

    let swapped = broken_model(|dir| {
        std::fs::copy(dir.join("vision_model.onnx"), dir.join("text_model.onnx")).unwrap();
    });
    assert!(swapped.unwrap_err().to_string().contains("input_ids"));

    let garbage =
        broken_model(|dir| std::fs::write(dir.join("vision_model.onnx"), b"not onnx").unwrap());
    assert!(
        garbage
            .unwrap_err()
            .to_string()
            .contains("not a loadable ONNX model")
    );

    let missing = broken_model(|dir| std::fs::remove_file(dir.join("tokenizer.json")).unwrap());
    assert!(
        missing
            .unwrap_err()
            .to_string()
            .contains("tokenizer.json is missing")
    );

    let head =
        broken_model(|dir| std::fs::write(dir.join("siglip.json"), "{\"scale\": 1}").unwrap());
    let err = head.unwrap_err().to_string();
    assert!(
        err.contains("siglip.json") && err.contains("logit_scale"),
        "{err}"
    );
}

/// A frame along the test corridor showing `image` and nothing else (no segmentation).
fn rgb_frame(index: u64, x_m: f64, image: &image::RgbImage) -> SensorFrame {
    let rgb = RgbImage {
        width: image.width(),
        height: image.height(),
        data: image.as_raw().clone().into(),
    };
    grapheqa_core::testsuite::along_corridor(index, x_m, rgb)
}

#[test]
fn the_service_ranks_rgb_only_frames_by_siglip_score() {
    let expected = expected();
    let mut config = MemoryConfig {
        scorer: ScorerKind::Siglip,
        siglip: config(2),
        ..MemoryConfig::default()
    };
    config.buffer.sample_every_n_frames = 1;
    let store = MemoryStore::new(config).unwrap_or_else(|e| panic!("{e}"));
    let mut summary = AddFramesSummary::default();
    for (i, name) in expected.images.iter().enumerate() {
        let frame = rgb_frame(i as u64, i as f64, &load_image(name));
        store
            .add_frame(
                &Caller::anonymous(),
                "ep",
                std::time::Instant::now(),
                Some(&frame),
                false,
                &mut summary,
            )
            .unwrap();
    }
    store.finish_stream(&Caller::anonymous(), "ep").unwrap();
    assert_eq!(summary.kept, 4);
    let answer = store
        .top_k(
            &Caller::anonymous(),
            &TopKRequest {
                session_id: "ep".into(),
                task: Some(Task {
                    keywords: vec!["red".into(), "bed".into()],
                    ..Task::default()
                }),
                k: 3,
                layout: ImageLayout::Separate as i32,
            },
        )
        .unwrap();
    assert_eq!(answer.query, "red bed");
    // Python's scores for "red bed" over the first three images (the fourth is the current view).
    let row = &expected.scores[1];
    let mut want: Vec<(u64, f64)> = (0..3).map(|i| (i as u64, row[i])).collect();
    want.sort_by(|a, b| b.1.total_cmp(&a.1));
    let got: Vec<(u64, f64)> = answer
        .frames
        .iter()
        .map(|f| (f.frame_index, f.score))
        .collect();
    for ((gi, gs), (wi, ws)) in got.iter().zip(&want) {
        assert_eq!(gi, wi);
        assert!((gs - ws).abs() < 1e-4, "{gs} vs {ws}");
    }
    let current = answer.current_view.unwrap();
    assert_eq!(current.frame_index, 3);
    assert!((current.score - row[3]).abs() < 1e-4);
}

/// Issue 20: a GPU provider the library lacks refuses the model (so the service
/// refuses to start) naming `siglip.execution_providers`, instead of running on the CPU
/// unannounced. The CPU-only wheel CI installs has no CUDA or TensorRT provider.
#[test]
fn a_gpu_provider_that_is_not_there_is_refused_by_name() {
    use grapheqa_memory::ExecutionProviderKind;
    for kind in [ExecutionProviderKind::Cuda, ExecutionProviderKind::Tensorrt] {
        let config = SigLipConfig {
            execution_providers: vec![kind, ExecutionProviderKind::Cpu],
            ..config(2)
        };
        let Err(error) = SigLip::load(&config) else {
            panic!("no GPU provider here, yet {kind:?} loaded")
        };
        let error = error.to_string();
        assert!(error.contains("siglip.execution_providers"), "{error}");
        assert!(error.contains("has no such provider"), "{error}");
    }
    let cpu = SigLipConfig {
        execution_providers: vec![ExecutionProviderKind::Cpu],
        ..config(2)
    };
    assert!(SigLip::load(&cpu).is_ok());
}
