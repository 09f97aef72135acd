//! SigLIP's image preprocessing, as `transformers`' `SiglipImageProcessor` does it: RGB,
//! resize to the model's square size with bicubic filtering (PIL's, a = -0.5, widened when
//! shrinking: image's Catmull-Rom is the same filter), back to 8 bits as PIL does, rescale by
//! 1/255, normalise with mean = std = 0.5, channels first.

use image::{RgbImage, imageops};

/// Appends the `3 × side × side` NCHW pixel tensor of `rgb` to `out`.
pub fn push_pixel_values(rgb: &RgbImage, side: u32, out: &mut Vec<f32>) {
    let resized;
    let image = if rgb.dimensions() == (side, side) {
        rgb
    } else {
        resized = imageops::resize(rgb, side, side, imageops::FilterType::CatmullRom);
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
}
