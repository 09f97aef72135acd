//! Optional sensor realism, off by default: depth noise, missing depth, segmentation label
//! noise and per-frame instance-id reshuffling (a segmenter that does not keep ids).

use std::collections::BTreeMap;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::SimError;
use crate::render::Frame;

/// Noise parameters; every default is "off".
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct SensorNoiseConfig {
    /// Standard deviation of depth noise per metre of depth (0.01 = 1 cm at 1 m, 4 cm at 4 m,
    /// growing linearly like a stereo sensor's quantisation).
    pub depth_sigma_per_m: f32,
    /// Fraction of depth pixels reported missing (0).
    pub depth_dropout: f32,
    /// Fraction of object instances per frame given a wrong (random vocabulary) label.
    pub label_flip: f32,
    /// Replace instance ids by fresh random ids every frame (labels kept), so ids carry no
    /// identity across frames.
    pub reshuffle_ids: bool,
    /// Seed mixed with the frame index, so noisy runs are reproducible.
    pub seed: u64,
}

impl Default for SensorNoiseConfig {
    fn default() -> Self {
        Self {
            depth_sigma_per_m: 0.0,
            depth_dropout: 0.0,
            label_flip: 0.0,
            reshuffle_ids: false,
            seed: 0,
        }
    }
}

impl SensorNoiseConfig {
    pub fn validate(&self) -> Result<(), SimError> {
        let fraction = |v: f32, field: &str| {
            if (0.0..=1.0).contains(&v) {
                Ok(())
            } else {
                Err(SimError::Config {
                    field: field.into(),
                    reason: "must be in [0, 1]".into(),
                })
            }
        };
        fraction(self.depth_dropout, "noise.depth_dropout")?;
        fraction(self.label_flip, "noise.label_flip")?;
        if !(self.depth_sigma_per_m >= 0.0 && self.depth_sigma_per_m < 1.0) {
            return Err(SimError::Config {
                field: "noise.depth_sigma_per_m".into(),
                reason: "must be in [0, 1)".into(),
            });
        }
        Ok(())
    }

    pub fn is_off(&self) -> bool {
        self.depth_sigma_per_m == 0.0
            && self.depth_dropout == 0.0
            && self.label_flip == 0.0
            && !self.reshuffle_ids
    }

    /// Applies the noise to `frame`, frame `index` of a stream.
    pub fn apply(&self, frame: &mut Frame, index: u64) {
        if self.is_off() {
            return;
        }
        let mut rng =
            ChaCha8Rng::seed_from_u64(self.seed ^ index.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        if self.depth_sigma_per_m > 0.0 || self.depth_dropout > 0.0 {
            for d in frame.depth_m.iter_mut().filter(|d| **d > 0.0) {
                if self.depth_dropout > 0.0 && rng.random_bool(f64::from(self.depth_dropout)) {
                    *d = 0.0;
                } else if self.depth_sigma_per_m > 0.0 {
                    *d = (*d + gaussian(&mut rng) * self.depth_sigma_per_m * *d).max(0.0);
                }
            }
        }
        if self.label_flip > 0.0 {
            let vocabulary = crate::catalog::Category::ALL;
            for label in frame.labels.values_mut() {
                if rng.random_bool(f64::from(self.label_flip)) {
                    *label = vocabulary[rng.random_range(0..vocabulary.len())]
                        .label()
                        .to_owned();
                }
            }
        }
        if self.reshuffle_ids {
            let fresh: BTreeMap<u32, u32> = frame
                .labels
                .keys()
                .map(|&id| (id, rng.random_range(1..u32::MAX)))
                .collect();
            for id in frame.instance_ids.iter_mut().filter(|id| **id != 0) {
                *id = fresh.get(id).copied().unwrap_or(0);
            }
            frame.labels = std::mem::take(&mut frame.labels)
                .into_iter()
                .filter_map(|(id, label)| fresh.get(&id).map(|&new| (new, label)))
                .collect();
        }
    }
}

/// A standard normal sample (Box-Muller).
fn gaussian(rng: &mut ChaCha8Rng) -> f32 {
    let u1: f32 = rng.random_range(f32::EPSILON..1.0);
    let u2: f32 = rng.random_range(0.0..1.0);
    (-2.0 * u1.ln()).sqrt() * (std::f32::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{CameraConfig, House, Renderer};

    fn frame() -> Frame {
        let house = House::generate(6);
        let camera = CameraConfig {
            resolution: [64, 48],
            ..CameraConfig::default()
        };
        Renderer::new(&house, camera)
            .unwrap()
            .render(house.coverage_route()[2])
    }

    #[test]
    fn off_by_default_changes_nothing() {
        let clean = frame();
        let mut noisy = clean.clone();
        SensorNoiseConfig::default().apply(&mut noisy, 3);
        assert_eq!(noisy, clean);
    }

    #[test]
    fn reshuffled_ids_keep_segments_and_labels_but_not_ids() {
        let clean = frame();
        let noise = SensorNoiseConfig {
            reshuffle_ids: true,
            ..SensorNoiseConfig::default()
        };
        let (mut a, mut b) = (clean.clone(), clean.clone());
        noise.apply(&mut a, 1);
        noise.apply(&mut b, 2);
        assert_ne!(a.instance_ids, b.instance_ids, "fresh ids per frame");
        for (i, (&old, &new)) in clean.instance_ids.iter().zip(&a.instance_ids).enumerate() {
            assert_eq!(clean.labels[&old], a.labels[&new], "pixel {i}");
        }
        let segments = |f: &Frame| f.labels.len();
        assert_eq!(segments(&a), segments(&clean));
    }

    #[test]
    fn depth_noise_and_dropout_are_reproducible_and_bounded() {
        let clean = frame();
        let noise = SensorNoiseConfig {
            depth_sigma_per_m: 0.01,
            depth_dropout: 0.2,
            ..SensorNoiseConfig::default()
        };
        let (mut a, mut b) = (clean.clone(), clean.clone());
        noise.apply(&mut a, 5);
        noise.apply(&mut b, 5);
        assert_eq!(a, b);
        let dropped = a.depth_m.iter().filter(|d| **d == 0.0).count() as f32;
        let fraction = dropped / a.depth_m.len() as f32;
        assert!((0.15..0.25).contains(&fraction), "{fraction}");
        for (&d0, &d) in clean.depth_m.iter().zip(&a.depth_m) {
            if d > 0.0 {
                assert!((d - d0).abs() < 0.08 * d0, "{d0} -> {d}");
            }
        }
        assert!(
            SensorNoiseConfig {
                label_flip: 1.5,
                ..SensorNoiseConfig::default()
            }
            .validate()
            .is_err()
        );
    }
}
