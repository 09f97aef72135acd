//! The images `TopK` returns: each frame encoded on its own, or one composite strip with a
//! labelled band over each frame ("Image 1" … "Image K+1", the current view last), which is
//! how the reference shows memory to the planner. The labels use a built-in 5×7 bitmap font,
//! so no font file or text-rendering crate is needed.

use std::io::Cursor;

use grapheqa_proto::v1::EncodedImage;
use image::{
    ImageEncoder, Rgb, RgbImage, codecs::jpeg::JpegEncoder, codecs::png::PngEncoder, imageops,
};

use crate::{ImageFormat, MemoryError};

/// Glyph cell of the bitmap font, pixels before scaling.
const GLYPH_WIDTH: u32 = 5;
const GLYPH_HEIGHT: u32 = 7;
/// White gap between tiles, pixels.
pub const TILE_GAP_PX: u32 = 4;

/// The label band over each tile: font scale and padding for a tile `height` pixels tall.
fn font_scale(height: u32) -> u32 {
    (height / 120).clamp(1, 6)
}

fn band_height(scale: u32) -> u32 {
    GLYPH_HEIGHT * scale + 4 * scale
}

/// Rows of a 5×7 glyph, bit 4 is the leftmost pixel. Only what "Image N" needs.
fn glyph(c: char) -> Option<[u8; 7]> {
    Some(match c {
        'I' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'm' => [0x00, 0x00, 0x1A, 0x15, 0x15, 0x15, 0x15],
        'a' => [0x00, 0x00, 0x0E, 0x01, 0x0F, 0x11, 0x0F],
        'g' => [0x00, 0x0F, 0x11, 0x11, 0x0F, 0x01, 0x0E],
        'e' => [0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E],
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        ' ' => [0; 7],
        _ => return None,
    })
}

/// Draws `text` in black with its top-left corner at (`x`, `y`), each font pixel `scale`×`scale`.
/// Characters outside the font are skipped (a blank cell).
fn draw_text(image: &mut RgbImage, text: &str, x: u32, y: u32, scale: u32) {
    for (i, c) in text.chars().enumerate() {
        let rows = glyph(c).unwrap_or([0; 7]);
        let left = x + i as u32 * (GLYPH_WIDTH + 1) * scale;
        for (row, bits) in rows.iter().enumerate() {
            for col in 0..GLYPH_WIDTH {
                if bits & (1 << (GLYPH_WIDTH - 1 - col)) == 0 {
                    continue;
                }
                for dy in 0..scale {
                    for dx in 0..scale {
                        let (px, py) = (left + col * scale + dx, y + row as u32 * scale + dy);
                        if px < image.width() && py < image.height() {
                            image.put_pixel(px, py, Rgb([0, 0, 0]));
                        }
                    }
                }
            }
        }
    }
}

/// One strip: the images scaled to the first one's height, left to right, each under a white
/// band labelled "Image 1", "Image 2", …
pub fn compose(images: &[&RgbImage]) -> RgbImage {
    let Some(first) = images.first() else {
        return RgbImage::new(1, 1);
    };
    let tile_height = first.height();
    let scale = font_scale(tile_height);
    let band = band_height(scale);
    let tiles: Vec<RgbImage> = images
        .iter()
        .map(|img| {
            if img.height() == tile_height {
                (*img).clone()
            } else {
                let width = (u64::from(img.width()) * u64::from(tile_height)
                    / u64::from(img.height()))
                .max(1) as u32;
                imageops::resize(*img, width, tile_height, imageops::FilterType::Triangle)
            }
        })
        .collect();
    let width =
        tiles.iter().map(RgbImage::width).sum::<u32>() + TILE_GAP_PX * (tiles.len() as u32 - 1);
    let mut strip = RgbImage::from_pixel(width, band + tile_height, Rgb([255, 255, 255]));
    let mut x = 0;
    for (i, tile) in tiles.iter().enumerate() {
        imageops::replace(&mut strip, tile, i64::from(x), i64::from(band));
        draw_text(
            &mut strip,
            &format!("Image {}", i + 1),
            x + 2 * scale,
            2 * scale,
            scale,
        );
        x += tile.width() + TILE_GAP_PX;
    }
    strip
}

/// Encodes `image` as PNG or JPEG (`quality` 1–100).
pub fn encode(
    image: &RgbImage,
    format: ImageFormat,
    quality: u8,
) -> Result<EncodedImage, MemoryError> {
    let mut bytes = Vec::new();
    let (width, height) = image.dimensions();
    let mime_type = match format {
        ImageFormat::Png => {
            PngEncoder::new(Cursor::new(&mut bytes))
                .write_image(
                    image.as_raw(),
                    width,
                    height,
                    image::ExtendedColorType::Rgb8,
                )
                .map_err(|e| MemoryError::Encode(e.to_string()))?;
            "image/png"
        }
        ImageFormat::Jpeg => {
            JpegEncoder::new_with_quality(Cursor::new(&mut bytes), quality)
                .write_image(
                    image.as_raw(),
                    width,
                    height,
                    image::ExtendedColorType::Rgb8,
                )
                .map_err(|e| MemoryError::Encode(e.to_string()))?;
            "image/jpeg"
        }
    };
    Ok(EncodedImage {
        mime_type: mime_type.into(),
        data: bytes.into(),
        width,
        height,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strip_layout_is_tiles_under_labelled_bands() {
        let red = RgbImage::from_pixel(320, 240, Rgb([200, 0, 0]));
        let green = RgbImage::from_pixel(160, 120, Rgb([0, 200, 0]));
        let blue = RgbImage::from_pixel(320, 240, Rgb([0, 0, 200]));
        let strip = compose(&[&red, &green, &blue]);
        let scale = font_scale(240);
        let band = band_height(scale);
        // The green tile is scaled to the first tile's height: 320 px wide.
        assert_eq!(strip.dimensions(), (320 * 3 + 2 * TILE_GAP_PX, band + 240));
        assert_eq!(strip.get_pixel(10, band + 10), &Rgb([200, 0, 0]));
        assert_eq!(strip.get_pixel(324 + 10, band + 200), &Rgb([0, 200, 0]));
        assert_eq!(strip.get_pixel(648 + 300, band + 100), &Rgb([0, 0, 200]));
        assert_eq!(
            strip.get_pixel(321, band + 10),
            &Rgb([255, 255, 255]),
            "gap"
        );
    }

    /// Reads a label back from the band by matching glyph bitmaps, so the test checks what a
    /// person sees, not how it was drawn.
    fn read_label(strip: &RgbImage, x: u32, scale: u32, chars: usize) -> String {
        (0..chars)
            .map(|i| {
                let left = x + 2 * scale + i as u32 * (GLYPH_WIDTH + 1) * scale;
                let mut rows = [0u8; 7];
                for (row, bits) in rows.iter_mut().enumerate() {
                    for col in 0..GLYPH_WIDTH {
                        let p = strip.get_pixel(left + col * scale, 2 * scale + row as u32 * scale);
                        if p.0 == [0, 0, 0] {
                            *bits |= 1 << (GLYPH_WIDTH - 1 - col);
                        }
                    }
                }
                "Image0123456789 "
                    .chars()
                    .find(|&c| glyph(c) == Some(rows))
                    .unwrap_or('?')
            })
            .collect()
    }

    #[test]
    fn bands_read_image_1_to_k_plus_1() {
        let tile = RgbImage::from_pixel(200, 480, Rgb([50, 50, 50]));
        let strip = compose(&[&tile, &tile, &tile]);
        let scale = font_scale(480);
        assert_eq!(scale, 4);
        for (i, x) in [0, 204, 408].into_iter().enumerate() {
            assert_eq!(read_label(&strip, x, scale, 7), format!("Image {}", i + 1));
        }
    }

    #[test]
    fn encodes_png_and_jpeg_that_decode_to_the_same_size() {
        let img = RgbImage::from_pixel(33, 17, Rgb([10, 120, 230]));
        for (format, mime) in [
            (ImageFormat::Png, "image/png"),
            (ImageFormat::Jpeg, "image/jpeg"),
        ] {
            let encoded = encode(&img, format, 90).unwrap();
            assert_eq!(encoded.mime_type, mime);
            let decoded = image::load_from_memory(&encoded.data).unwrap();
            assert_eq!((decoded.width(), decoded.height()), (33, 17));
        }
        let png = encode(&img, ImageFormat::Png, 90).unwrap();
        assert_eq!(image::load_from_memory(&png.data).unwrap().to_rgb8(), img);
    }
}
