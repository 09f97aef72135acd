//! Top-down PNG for people: occupancy (unexplored grey, free light, occupied black), rooms
//! tinted by id and named, objects as red squares with their label, frontiers as blue
//! diamonds with their id and lines to their linked objects, the agent as a green disc with a
//! heading tick, and its trajectory. Text uses a built-in 3x5 pixel font (upper case, digits).

use glam::Vec2;
use grapheqa_core::{CellState, FreeSpaceGrid};
use grapheqa_proto::v1::{self, SceneGraph};
use image::{ImageFormat, Rgb, RgbImage};

use crate::grid::NONE;
use crate::{SceneGraphError, ids};

/// Image pixels per grid cell (each way), so a render has 16 pixels per cell.
pub const PIXELS_PER_CELL: u32 = 4;

/// Renders the PNG. `room_of_cell` is the room id of every grid cell ([`NONE`] outside rooms).
pub(crate) fn render(
    grid: &FreeSpaceGrid,
    room_of_cell: &[u32],
    graph: &SceneGraph,
    trajectory_m: &[Vec2],
) -> Result<Vec<u8>, SceneGraphError> {
    let s = PIXELS_PER_CELL;
    let (w, h) = (grid.width as u32 * s, grid.height as u32 * s);
    if w == 0 || h == 0 {
        return Err(SceneGraphError::invalid("grid", "the grid is empty"));
    }
    let mut canvas = Canvas {
        image: RgbImage::new(w, h),
        grid,
    };
    for cell in 0..grid.cells.len() {
        let base = match grid.cells[cell] {
            CellState::Unexplored => [96, 96, 96],
            CellState::Occupied => [20, 20, 20],
            CellState::Free => match room_of_cell.get(cell) {
                Some(&room) if room != NONE => tint(room),
                _ => [235, 235, 235],
            },
        };
        let (x, y) = ((cell % grid.width) as u32, (cell / grid.width) as u32);
        for dy in 0..s {
            for dx in 0..s {
                canvas
                    .image
                    .put_pixel(x * s + dx, h - 1 - (y * s + dy), Rgb(base));
            }
        }
    }
    for pair in trajectory_m.windows(2) {
        canvas.line(pair[0], pair[1], [0, 140, 0]);
    }
    let xy = |v: Option<&v1::Vec3>| {
        let v = v.copied().unwrap_or_default();
        Vec2::new(v.x as f32, v.y as f32)
    };
    for room in &graph.rooms {
        let text = if room.label.is_empty() {
            room.id.clone()
        } else {
            room.label.clone()
        };
        canvas.text(xy(room.centroid.as_ref()), &text, [0, 0, 0]);
    }
    for f in &graph.frontiers {
        let p = xy(f.position.as_ref());
        for id in &f.object_ids {
            if let Some(o) = graph.objects.iter().find(|o| &o.id == id) {
                canvas.line(p, xy(o.centroid.as_ref()), [60, 110, 230]);
            }
        }
    }
    for o in &graph.objects {
        let p = xy(o.centroid.as_ref());
        canvas.square(p, 3, [210, 30, 30]);
        canvas.text(p + Vec2::new(0.15, 0.0), &o.label, [120, 0, 0]);
    }
    for f in &graph.frontiers {
        let p = xy(f.position.as_ref());
        canvas.diamond(p, 5, [30, 60, 220]);
        let number = ids::number(&f.id, "frontier_").unwrap_or_default();
        canvas.text(
            p + Vec2::new(0.2, 0.0),
            &format!("F{number}"),
            [20, 40, 160],
        );
    }
    if let Some(agent) = &graph.agent {
        let p = xy(agent.position.as_ref());
        canvas.disc(p, 5, [0, 170, 0]);
        let yaw = agent.yaw_rad as f32;
        canvas.line(p, p + Vec2::new(yaw.cos(), yaw.sin()) * 0.5, [0, 90, 0]);
    }
    let mut png = Vec::new();
    canvas
        .image
        .write_to(&mut std::io::Cursor::new(&mut png), ImageFormat::Png)
        .map_err(|e| SceneGraphError::invalid("topdown", e.to_string()))?;
    Ok(png)
}

/// A light colour per room id.
fn tint(room: u32) -> [u8; 3] {
    const PALETTE: [[u8; 3]; 8] = [
        [255, 224, 178],
        [200, 230, 201],
        [187, 222, 251],
        [248, 187, 208],
        [225, 190, 231],
        [255, 249, 196],
        [178, 235, 242],
        [215, 204, 200],
    ];
    PALETTE[room as usize % PALETTE.len()]
}

struct Canvas<'a> {
    image: RgbImage,
    grid: &'a FreeSpaceGrid,
}

impl Canvas<'_> {
    /// The pixel of a floor point (image rows go down, world y goes up).
    fn pixel(&self, p: Vec2) -> (i64, i64) {
        let local = (p - self.grid.origin_m) / self.grid.cell_size_m * PIXELS_PER_CELL as f32;
        (
            local.x.floor() as i64,
            i64::from(self.image.height()) - 1 - local.y.floor() as i64,
        )
    }

    fn put(&mut self, x: i64, y: i64, c: [u8; 3]) {
        if x >= 0
            && y >= 0
            && x < i64::from(self.image.width())
            && y < i64::from(self.image.height())
        {
            self.image.put_pixel(x as u32, y as u32, Rgb(c));
        }
    }

    fn line(&mut self, a: Vec2, b: Vec2, c: [u8; 3]) {
        let ((x0, y0), (x1, y1)) = (self.pixel(a), self.pixel(b));
        let steps = (x1 - x0).abs().max((y1 - y0).abs()).max(1);
        for i in 0..=steps {
            let t = i as f64 / steps as f64;
            let x = x0 as f64 + (x1 - x0) as f64 * t;
            let y = y0 as f64 + (y1 - y0) as f64 * t;
            self.put(x.round() as i64, y.round() as i64, c);
        }
    }

    fn square(&mut self, p: Vec2, r: i64, c: [u8; 3]) {
        let (x, y) = self.pixel(p);
        for dy in -r..=r {
            for dx in -r..=r {
                self.put(x + dx, y + dy, c);
            }
        }
    }

    fn diamond(&mut self, p: Vec2, r: i64, c: [u8; 3]) {
        let (x, y) = self.pixel(p);
        for dy in -r..=r {
            for dx in -r..=r {
                if dx.abs() + dy.abs() <= r {
                    self.put(x + dx, y + dy, c);
                }
            }
        }
    }

    fn disc(&mut self, p: Vec2, r: i64, c: [u8; 3]) {
        let (x, y) = self.pixel(p);
        for dy in -r..=r {
            for dx in -r..=r {
                if dx * dx + dy * dy <= r * r {
                    self.put(x + dx, y + dy, c);
                }
            }
        }
    }

    /// Upper-case text at 2x scale, its left edge at `p`, vertically centred.
    fn text(&mut self, p: Vec2, text: &str, c: [u8; 3]) {
        const SCALE: i64 = 2;
        let (x0, y0) = self.pixel(p);
        let y0 = y0 - 5 * SCALE / 2;
        for (i, ch) in text.chars().enumerate() {
            let rows = glyph(ch.to_ascii_uppercase());
            for (row, bits) in rows.iter().enumerate() {
                for col in 0..3 {
                    if bits & (4 >> col) != 0 {
                        for sy in 0..SCALE {
                            for sx in 0..SCALE {
                                self.put(
                                    x0 + (i as i64 * 4 + col) * SCALE + sx,
                                    y0 + row as i64 * SCALE + sy,
                                    c,
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}

/// A 3x5 glyph: five rows, three bits each (bit 2 is the left column).
fn glyph(ch: char) -> [u8; 5] {
    match ch {
        '0' => [7, 5, 5, 5, 7],
        '1' => [2, 6, 2, 2, 7],
        '2' => [7, 1, 7, 4, 7],
        '3' => [7, 1, 7, 1, 7],
        '4' => [5, 5, 7, 1, 1],
        '5' => [7, 4, 7, 1, 7],
        '6' => [7, 4, 7, 5, 7],
        '7' => [7, 1, 1, 1, 1],
        '8' => [7, 5, 7, 5, 7],
        '9' => [7, 5, 7, 1, 7],
        'A' => [2, 5, 7, 5, 5],
        'B' => [6, 5, 6, 5, 6],
        'C' => [3, 4, 4, 4, 3],
        'D' => [6, 5, 5, 5, 6],
        'E' => [7, 4, 6, 4, 7],
        'F' => [7, 4, 6, 4, 4],
        'G' => [3, 4, 5, 5, 3],
        'H' => [5, 5, 7, 5, 5],
        'I' => [7, 2, 2, 2, 7],
        'J' => [1, 1, 1, 5, 2],
        'K' => [5, 5, 6, 5, 5],
        'L' => [4, 4, 4, 4, 7],
        'M' => [5, 7, 7, 5, 5],
        'N' => [6, 5, 5, 5, 5],
        'O' => [2, 5, 5, 5, 2],
        'P' => [6, 5, 6, 4, 4],
        'Q' => [2, 5, 5, 6, 3],
        'R' => [6, 5, 6, 5, 5],
        'S' => [3, 4, 2, 1, 6],
        'T' => [7, 2, 2, 2, 2],
        'U' => [5, 5, 5, 5, 7],
        'V' => [5, 5, 5, 5, 2],
        'W' => [5, 5, 7, 7, 5],
        'X' => [5, 5, 2, 5, 5],
        'Y' => [5, 5, 2, 2, 2],
        'Z' => [7, 1, 2, 4, 7],
        '_' => [0, 0, 0, 0, 7],
        '-' => [0, 0, 7, 0, 0],
        _ => [0, 0, 0, 0, 0],
    }
}

#[cfg(test)]
mod tests {
    use crate::SceneGraphConfig;
    use crate::synthetic::{GridHouse, intrinsics};

    #[test]
    fn the_top_down_view_shows_rooms_objects_frontiers_and_the_agent() {
        let house = GridHouse::new(2, 1, 4.0, 0.1);
        let mut builder = house
            .build(SceneGraphConfig::default(), intrinsics(128, 96))
            .unwrap();
        let png = builder.render_topdown().unwrap().unwrap();
        let image = image::load_from_memory(&png).unwrap().to_rgb8();
        let s = super::PIXELS_PER_CELL;
        assert_eq!(
            (image.width(), image.height()),
            (house.grid.width as u32 * s, house.grid.height as u32 * s)
        );
        let count = |c: [u8; 3]| image.pixels().filter(|p| p.0 == c).count();
        // Two room tints, object squares, frontier diamonds, the agent disc.
        let tints = [super::tint(0), super::tint(1)];
        assert!(tints.iter().all(|&t| count(t) > 1000));
        assert!(count([210, 30, 30]) >= 6 * 49 / 2);
        assert!(count([30, 60, 220]) > 2 * 30);
        assert!(count([0, 170, 0]) > 40);
    }
}
