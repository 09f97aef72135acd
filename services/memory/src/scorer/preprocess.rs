//! SigLIP's image preprocessing, as `transformers`' `SiglipImageProcessor` does it: RGB,
//! resize to the model's square side with PIL's bicubic resampling, rescale by 1/255,
//! normalise with mean = std = 0.5, channels first.
//!
//! The resize is PIL's algorithm (`libImaging/Resample.c`), not `image`'s: PIL puts pixel
//! centres at +0.5, widens the kernel by the shrink factor, uses 22-bit fixed-point weights
//! and rounds to 8 bits between its horizontal and vertical passes. `image`'s Catmull-Rom
//! differs by up to 20 grey levels on detailed images, far outside parity with the processor.

use image::RgbImage;

/// Bicubic kernel with a = -0.5, support 2 (PIL's `bicubic_filter`).
fn bicubic(x: f64) -> f64 {
    const A: f64 = -0.5;
    let x = x.abs();
    if x < 1.0 {
        ((A + 2.0) * x - (A + 3.0)) * x * x + 1.0
    } else if x < 2.0 {
        (((x - 5.0) * x + 8.0) * x - 4.0) * A
    } else {
        0.0
    }
}

const PRECISION_BITS: u32 = 32 - 8 - 2;

/// For each output index: the first input index and fixed-point weights (PIL's
/// `precompute_coeffs` + `normalize_coeffs_8bpc`).
fn coefficients(in_size: u32, out_size: u32) -> Vec<(usize, Vec<i32>)> {
    let scale = f64::from(in_size) / f64::from(out_size);
    let filter_scale = scale.max(1.0);
    let support = 2.0 * filter_scale;
    (0..out_size)
        .map(|xx| {
            let center = (f64::from(xx) + 0.5) * scale;
            let xmin = ((center - support + 0.5) as i64).max(0) as usize;
            let xmax = ((center + support + 0.5) as i64).min(i64::from(in_size)) as usize;
            let weights: Vec<f64> = (xmin..xmax)
                .map(|x| bicubic((x as f64 - center + 0.5) / filter_scale))
                .collect();
            let total: f64 = weights.iter().sum();
            let fixed = weights
                .iter()
                .map(|w| {
                    let w = if total == 0.0 { *w } else { w / total };
                    let rounding = if w < 0.0 { -0.5 } else { 0.5 };
                    (w * f64::from(1u32 << PRECISION_BITS) + rounding) as i32
                })
                .collect();
            (xmin, fixed)
        })
        .collect()
}

fn clip8(acc: i64) -> u8 {
    (acc >> PRECISION_BITS).clamp(0, 255) as u8
}

/// PIL's `Image.resize(size, Image.BICUBIC)` for RGB images.
pub fn resize_bicubic_like_pil(rgb: &RgbImage, width: u32, height: u32) -> RgbImage {
    let (in_w, in_h) = rgb.dimensions();
    let half = 1i64 << (PRECISION_BITS - 1);
    // Horizontal pass first, rounded to 8 bits, as PIL does.
    let horizontal = if in_w == width {
        rgb.clone()
    } else {
        let coeffs = coefficients(in_w, width);
        RgbImage::from_fn(width, in_h, |x, y| {
            let (start, weights) = &coeffs[x as usize];
            let mut acc = [half; 3];
            for (i, w) in weights.iter().enumerate() {
                let p = rgb.get_pixel((start + i) as u32, y).0;
                for c in 0..3 {
                    acc[c] += i64::from(p[c]) * i64::from(*w);
                }
            }
            image::Rgb(acc.map(clip8))
        })
    };
    if in_h == height {
        return horizontal;
    }
    let coeffs = coefficients(in_h, height);
    RgbImage::from_fn(width, height, |x, y| {
        let (start, weights) = &coeffs[y as usize];
        let mut acc = [half; 3];
        for (i, w) in weights.iter().enumerate() {
            let p = horizontal.get_pixel(x, (start + i) as u32).0;
            for c in 0..3 {
                acc[c] += i64::from(p[c]) * i64::from(*w);
            }
        }
        image::Rgb(acc.map(clip8))
    })
}

/// Appends the `3 × side × side` NCHW pixel tensor of `rgb` to `out`.
pub fn push_pixel_values(rgb: &RgbImage, side: u32, out: &mut Vec<f32>) {
    let resized;
    let image = if rgb.dimensions() == (side, side) {
        rgb
    } else {
        resized = resize_bicubic_like_pil(rgb, side, side);
        &resized
    };
    let plane = (side * side) as usize;
    let start = out.len();
    out.resize(start + 3 * plane, 0.0);
    for (i, pixel) in image.pixels().enumerate() {
        for (c, &value) in pixel.0.iter().enumerate() {
            // (v / 255 - mean) / std with mean = std = 0.5.
            out[start + c * plane + i] = (f32::from(value) / 255.0 - 0.5) / 0.5;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalises_to_minus_one_one_channels_first() {
        let mut rgb = RgbImage::from_pixel(2, 2, image::Rgb([0, 255, 51]));
        rgb.put_pixel(1, 0, image::Rgb([255, 0, 0]));
        let mut out = Vec::new();
        push_pixel_values(&rgb, 2, &mut out);
        assert_eq!(out.len(), 12);
        assert_eq!(&out[0..4], &[-1.0, 1.0, -1.0, -1.0], "red plane");
        assert_eq!(&out[4..8], &[1.0, -1.0, 1.0, 1.0], "green plane");
        assert!((out[8] - (51.0 / 127.5 - 1.0)).abs() < 1e-6);
    }

    #[test]
    fn resizing_keeps_flat_images_flat_and_weights_sum_to_one() {
        let flat = RgbImage::from_pixel(97, 61, image::Rgb([10, 128, 250]));
        let resized = resize_bicubic_like_pil(&flat, 224, 224);
        assert!(resized.pixels().all(|p| p.0 == [10, 128, 250]));
        for (in_size, out_size) in [(97, 224), (320, 224), (61, 224)] {
            for (_, weights) in coefficients(in_size, out_size) {
                let sum: i64 = weights.iter().map(|&w| i64::from(w)).sum();
                assert!((sum - (1 << PRECISION_BITS)).abs() <= weights.len() as i64);
            }
        }
    }
}
