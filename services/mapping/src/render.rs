//! Stage 6: a top-down PNG of one map for people: occupancy (unexplored dark, free light,
//! navigable lighter, occupied black), frontiers as red discs labelled with their id number,
//! the trajectory in blue and the agent as an orange disc with a heading tick.

use std::io::Cursor;

use glam::{IVec2, Vec2};
use image::{ImageFormat, Rgb, RgbImage};

use crate::occupancy::{CellState, OccupancyGrid};
use crate::session::MapSession;

/// Scale when a request leaves it at 0, pixels per metre (a 10-room house fits in ~600 px).
pub(crate) const DEFAULT_PIXELS_PER_M: f32 = 20.0;

/// Largest image side, pixels; a huge `pixels_per_m` is clamped to this.
pub(crate) const MAX_SIDE_PX: u32 = 4096;

/// A rendered PNG.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct TopDown {
    pub png: Vec<u8>,
    pub width: u32,
    pub height: u32,
}

/// The image's width and height, pixels, and its scale, pixels per metre: `pixels_per_m`,
/// clamped so the larger side is at most [`MAX_SIDE_PX`].
pub(crate) fn image_size(grid: &OccupancyGrid, pixels_per_m: f32) -> (u32, u32, f32) {
    let cell_size_m = grid.cell_size_m();
    let extent_m = Vec2::new(grid.width() as f32, grid.height() as f32) * cell_size_m;
    let largest_m = extent_m.max_element().max(cell_size_m);
    let scale = pixels_per_m.min(MAX_SIDE_PX as f32 / largest_m).max(1.0);
    let width = ((extent_m.x * scale).ceil() as u32).max(1);
    let height = ((extent_m.y * scale).ceil() as u32).max(1);
    (width, height, scale)
}

/// Renders `session` at `pixels_per_m`, north (+y) up.
pub(crate) fn render_top_down(
    session: &MapSession,
    pixels_per_m: f32,
) -> Result<TopDown, image::ImageError> {
    let grid = session.occupancy();
    let (width, height, scale) = image_size(grid, pixels_per_m);
    let origin_m = grid.origin_m();
    let to_pixel = |p: Vec2| {
        let q = (p - origin_m) * scale;
        IVec2::new(q.x as i32, height as i32 - 1 - q.y as i32)
    };
    let mut image = RgbImage::from_pixel(width, height, Rgb([60, 60, 60]));
    for (py, row) in (0..height).map(|py| (py, height - 1 - py)) {
        for px in 0..width {
            let p = Vec2::new(px as f32 + 0.5, row as f32 + 0.5) / scale + origin_m;
            let Some(cell) = grid.cell_at(p) else {
                continue;
            };
            let colour = match grid.state(cell) {
                CellState::Unexplored => continue,
                CellState::Occupied => Rgb([0, 0, 0]),
                CellState::Free if grid.is_navigable(cell) => Rgb([235, 245, 235]),
                CellState::Free => Rgb([190, 190, 190]),
            };
            image.put_pixel(px, py, colour);
        }
    }
    let radius_px = (0.12 * scale).max(2.0) as i32;
    for pair in session.trajectory().windows(2) {
        draw_line(
            &mut image,
            to_pixel(pair[0].position_m),
            to_pixel(pair[1].position_m),
            Rgb([40, 90, 220]),
        );
    }
    for frontier in session.frontiers().frontiers() {
        let centre = to_pixel(frontier.position_m);
        draw_disc(&mut image, centre, radius_px, Rgb([220, 30, 30]));
        let digits_scale = (radius_px / 3).max(1);
        draw_number(
            &mut image,
            centre + IVec2::new(radius_px + 2, -radius_px),
            frontier.id.0,
            digits_scale,
            Rgb([160, 0, 0]),
        );
    }
    if let Some(agent) = session.agent_pose() {
        let centre = to_pixel(agent.position_m);
        draw_disc(&mut image, centre, radius_px + 1, Rgb([250, 140, 0]));
        let heading = Vec2::from_angle(agent.yaw_rad) * (0.4 * scale).max(6.0);
        let tip = centre + IVec2::new(heading.x as i32, -heading.y as i32);
        draw_line(&mut image, centre, tip, Rgb([250, 140, 0]));
    }
    let mut png = Vec::new();
    image.write_to(&mut Cursor::new(&mut png), ImageFormat::Png)?;
    Ok(TopDown { png, width, height })
}

fn put(image: &mut RgbImage, p: IVec2, colour: Rgb<u8>) {
    if p.x >= 0 && p.y >= 0 && (p.x as u32) < image.width() && (p.y as u32) < image.height() {
        image.put_pixel(p.x as u32, p.y as u32, colour);
    }
}

fn draw_disc(image: &mut RgbImage, centre: IVec2, radius: i32, colour: Rgb<u8>) {
    for y in -radius..=radius {
        for x in -radius..=radius {
            if x * x + y * y <= radius * radius {
                put(image, centre + IVec2::new(x, y), colour);
            }
        }
    }
}

fn draw_line(image: &mut RgbImage, from: IVec2, to: IVec2, colour: Rgb<u8>) {
    let steps = (to - from).abs().max_element().max(1);
    for s in 0..=steps {
        let p = from.as_vec2() + (to - from).as_vec2() * (s as f32 / steps as f32);
        put(image, p.round().as_ivec2(), colour);
    }
}

/// 3x5 bitmaps of the digits, one row per 3 bits, top row first.
const DIGITS: [[u8; 5]; 10] = [
    [0b111, 0b101, 0b101, 0b101, 0b111],
    [0b010, 0b110, 0b010, 0b010, 0b111],
    [0b111, 0b001, 0b111, 0b100, 0b111],
    [0b111, 0b001, 0b111, 0b001, 0b111],
    [0b101, 0b101, 0b111, 0b001, 0b001],
    [0b111, 0b100, 0b111, 0b001, 0b111],
    [0b111, 0b100, 0b111, 0b101, 0b111],
    [0b111, 0b001, 0b010, 0b010, 0b010],
    [0b111, 0b101, 0b111, 0b101, 0b111],
    [0b111, 0b101, 0b111, 0b001, 0b111],
];

fn draw_number(image: &mut RgbImage, top_left: IVec2, number: u32, scale: i32, colour: Rgb<u8>) {
    for (index, digit) in number.to_string().bytes().enumerate() {
        let bitmap = DIGITS[usize::from(digit - b'0')];
        let left = top_left.x + index as i32 * 4 * scale;
        for (row, bits) in bitmap.iter().enumerate() {
            for column in 0..3 {
                if bits & (0b100 >> column) == 0 {
                    continue;
                }
                for dy in 0..scale {
                    for dx in 0..scale {
                        put(
                            image,
                            IVec2::new(
                                left + column * scale + dx,
                                top_left.y + row as i32 * scale + dy,
                            ),
                            colour,
                        );
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MappingConfig;
    use crate::test_scene::{spin, two_rooms};

    #[test]
    fn the_top_down_view_shows_the_map_frontiers_and_agent() {
        let mut session = MapSession::new("s", &MappingConfig::default()).unwrap();
        spin(&mut session, &two_rooms(), 1.5, 2.0, 8, 0);
        assert!(!session.frontiers().frontiers().is_empty());
        let top_down = render_top_down(&session, 40.0).unwrap();
        let image = image::load_from_memory(&top_down.png).unwrap().to_rgb8();
        assert_eq!(
            (image.width(), image.height()),
            (top_down.width, top_down.height)
        );
        let count = |colour: [u8; 3]| image.pixels().filter(|p| p.0 == colour).count();
        assert!(count([0, 0, 0]) > 1000, "walls");
        assert!(count([235, 245, 235]) > 10_000, "navigable floor");
        assert!(count([220, 30, 30]) > 20, "frontiers");
        assert!(count([250, 140, 0]) > 20, "agent");
        if let Ok(path) = std::env::var("GRAPHEQA_TOP_DOWN_PNG") {
            std::fs::write(path, &top_down.png).unwrap();
        }
    }
}
