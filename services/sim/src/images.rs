//! A house drawn for people: the top-down floor plan (drawn by grapheqa-draw). Frames are
//! written in the project's frame-record format by `grapheqa_core::record`.

use crate::SimError;
use crate::catalog::Category;
use crate::house::{BODY_MAX_Z_M, House, StructureKind};
use glam::Vec2;
use grapheqa_draw::{
    Colour, DEFAULT_LONG_SIDE_PX, DrawError, Legend, MapFigure, MapView, Rect, Swatch,
};

/// The floor plan seen from above at `px_per_m`, or with its long side
/// [`DEFAULT_LONG_SIDE_PX`] when `None` (drawn by grapheqa-draw): room floors tinted
/// by type and named, walls dark, objects filled with their colour (tallest on top) and
/// labelled where a label fits, doors outlined, openings left open; a legend and a scale bar
/// beside the plan.
pub fn topdown_png(house: &House, px_per_m: Option<f32>) -> Result<Vec<u8>, SimError> {
    let draw_error = |e: DrawError| SimError::Image(e.to_string());
    let (lo, hi) = house.bounds_xy();
    let margin = 0.3;
    let (origin, extent) = (lo - margin, hi - lo + 2.0 * margin);
    let view = match px_per_m {
        Some(scale) => MapView::new(origin, extent, scale),
        None => MapView::fit(origin, extent, DEFAULT_LONG_SIDE_PX),
    }
    .map_err(draw_error)?;
    let mut legend = Legend::new()
        .entry(Swatch::Fill(ROOM_TINTS[0]), "room floor (tint by type)")
        .entry(Swatch::Fill(WALL), "wall");
    if house
        .structure
        .iter()
        .any(|s| s.kind == StructureKind::Stairs)
    {
        legend = legend.entry(Swatch::Fill(STAIRS), "stairs");
    }
    let legend = legend
        .entry(Swatch::Fill(WINDOW), "window")
        .entry(Swatch::Fill(DOOR_OUTLINE), "door (outlined)")
        .entry(Swatch::Square([150, 90, 40]), "object (its colour)");
    let mut figure = MapFigure::new(view, [255, 255, 255], &legend).map_err(draw_error)?;
    // World y grows up the page: `Rect::new` orders the corners.
    let rect = |min: Vec2, max: Vec2| {
        let (a, b) = (view.to_pixel(min), view.to_pixel(max));
        Rect::new(a.x, a.y, b.x, b.y)
    };
    for room in &house.rooms {
        let tint = ROOM_TINTS[room.room_type.label().len() % ROOM_TINTS.len()];
        figure.canvas.fill_rect(rect(room.min, room.max), tint);
    }
    for s in &house.structure {
        let colour = match s.kind {
            StructureKind::Wall => WALL,
            StructureKind::Stairs => STAIRS,
            StructureKind::Floor | StructureKind::Ceiling => continue,
        };
        if s.part.bounds.min.z < house.floor_z_m + BODY_MAX_Z_M {
            let b = s.part.bounds;
            figure
                .canvas
                .fill_rect(rect(b.min.truncate(), b.max.truncate()), colour);
        }
    }
    let mut objects: Vec<_> = house.objects.iter().collect();
    objects.sort_by(|a, b| {
        a.bounds()
            .max
            .z
            .total_cmp(&b.bounds().max.z)
            .then(a.id.cmp(&b.id))
    });
    for object in &objects {
        let b = object.bounds();
        let r = rect(b.min.truncate(), b.max.truncate());
        let rgb = match object.category {
            Category::Window => WINDOW,
            _ => object.colour.rgb(),
        };
        figure.canvas.fill_rect(r, rgb);
        if object.category == Category::Door {
            figure.canvas.stroke_rect(r, DOOR_OUTLINE, 1.0);
        }
    }
    // Room names first, then object names where they fit beside their object.
    let text_px = figure.text_px;
    for room in &house.rooms {
        let centre = view.to_pixel((room.min + room.max) / 2.0);
        figure
            .placer
            .place_centred(centre, room.room_type.label(), text_px * 1.2, [0, 0, 0])
            .map_err(draw_error)?;
    }
    for object in objects.iter().rev() {
        let b = object.bounds();
        let r = rect(b.min.truncate(), b.max.truncate());
        let centre = Vec2::new((r.x0 + r.x1) / 2.0, (r.y0 + r.y1) / 2.0);
        let clearance = r.width().max(r.height()) / 2.0;
        figure
            .placer
            .place(
                centre,
                object.category.label(),
                text_px * 0.85,
                clearance,
                [70, 40, 20],
            )
            .map_err(draw_error)?;
    }
    figure.png().map_err(draw_error)
}

const ROOM_TINTS: [Colour; 4] = [
    [236, 230, 214],
    [222, 232, 240],
    [228, 240, 224],
    [242, 228, 232],
];
const WALL: Colour = [60, 60, 64];
/// The flight of stairs and a stairwell's railing (houses of several storeys).
const STAIRS: Colour = [150, 110, 200];
const WINDOW: Colour = [120, 170, 230];
const DOOR_OUTLINE: Colour = [20, 20, 20];

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

    use super::*;

    #[test]
    fn the_floor_plan_names_every_room_without_overlapping_labels() {
        let house = House::generate(3);
        let png = topdown_png(&house, None).unwrap();
        let image = image::load_from_memory(&png).unwrap();
        assert!(
            image.width() > 1024,
            "the plan is 1024 px wide plus the legend"
        );
        let labels = grapheqa_draw::labels_of_png(&png).unwrap();
        for room in &house.rooms {
            assert!(
                labels.iter().any(|l| l.text == room.room_type.label()),
                "{:?}",
                room.room_type
            );
        }
        assert!(labels.len() > house.rooms.len(), "objects are named too");
        assert_eq!(grapheqa_draw::any_overlap(&labels), None);
        assert!(topdown_png(&house, Some(f32::NAN)).is_err());
    }
}
