//! Furnishing: object templates placed in a room relative to its walls, its centre or objects
//! already placed (on a surface, beside, in front, above, chairs around a table), each kept
//! inside the room, clear of door swings and of everything except what it rests on. Which
//! objects a room type gets is in [`super::recipes`].

use glam::{Vec2, Vec3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::doors::KeepOut;
use super::plan::Rect;
use super::{dm, place_parts, rotate};
use crate::catalog::{Category, RoomType};
use crate::freespace::FreeSpace;
use crate::furniture::{self, Size, Surface, Template};
use crate::house::{AGENT_RADIUS_M, Box3, House, Object};

/// Attempts at furnishing before giving up on keeping every room reachable.
const FURNISH_ATTEMPTS: u64 = 12;

/// `bare` (rooms, structure, doors) with every room furnished. Furniture can cut a room off (a
/// wardrobe across a narrow passage), so each attempt reseeds and furnishes again until every
/// room is reachable; after the last attempt its house is kept as it is.
pub(super) fn furnish_house(bare: &House, keep_out: &[KeepOut], footprint: Rect) -> House {
    let mut house = furnished(bare, keep_out, footprint, 1);
    for attempt in 2..=FURNISH_ATTEMPTS {
        if FreeSpace::new(&house, AGENT_RADIUS_M).all_rooms_reachable() {
            break;
        }
        house = furnished(bare, keep_out, footprint, attempt);
    }
    house
}

/// `bare` with every room furnished from the seed of `attempt` (1-based).
fn furnished(bare: &House, keep_out: &[KeepOut], footprint: Rect, attempt: u64) -> House {
    let mut house = bare.clone();
    let mut rng = ChaCha8Rng::seed_from_u64(bare.seed ^ (attempt << 40));
    for room in 0..house.rooms.len() {
        Furnisher::new(&mut house, room as u32, keep_out, footprint, &mut rng).furnish();
    }
    house
}

/// A wall of a room, by the direction furniture against it faces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    South,
    East,
    North,
    West,
}

impl Side {
    const ALL: [Side; 4] = [Side::South, Side::East, Side::North, Side::West];

    /// The quadrant that turns a template's front (+y) away from this wall.
    fn quadrant(self) -> u8 {
        match self {
            Side::South => 0,
            Side::East => 1,
            Side::North => 2,
            Side::West => 3,
        }
    }
}

/// A placed object, for placing things relative to it.
#[derive(Debug, Clone)]
pub(super) struct Placed {
    id: u32,
    origin: Vec2,
    quadrant: u8,
    base_z: f32,
    local: Box3,
    surfaces: Vec<Surface>,
}

impl Placed {
    fn front(&self) -> Vec2 {
        rotate(Vec2::Y, self.quadrant)
    }

    fn along(&self) -> Vec2 {
        rotate(Vec2::X, self.quadrant)
    }
}

/// Furnishes one room.
pub(super) struct Furnisher<'a> {
    house: &'a mut House,
    room: u32,
    min: Vec2,
    max: Vec2,
    footprint: Rect,
    keep_out: Vec<Box3>,
    /// Boxes of objects already in the room, with their ids.
    occupied: Vec<(u32, Box3)>,
    rng: &'a mut ChaCha8Rng,
}

impl<'a> Furnisher<'a> {
    fn new(
        house: &'a mut House,
        room: u32,
        keep_out: &[KeepOut],
        footprint: Rect,
        rng: &'a mut ChaCha8Rng,
    ) -> Self {
        let r = &house.rooms[room as usize];
        let (min, max) = (r.min, r.max);
        let keep_out = keep_out
            .iter()
            .filter(|k| k.room == room)
            .map(|k| Box3 {
                min: k.min.extend(0.0),
                max: k.max.extend(1.0),
            })
            .collect();
        // Door panels swung into this room occupy it too.
        let occupied = house
            .objects
            .iter()
            .filter(|o| o.category == Category::Door)
            .map(|o| (o.id, o.bounds()))
            .filter(|(_, b)| {
                let c = b.centre().truncate();
                c.cmpge(min).all() && c.cmple(max).all()
            })
            .collect();
        Self {
            house,
            room,
            min,
            max,
            footprint,
            keep_out,
            occupied,
            rng,
        }
    }

    pub(super) fn room_type(&self) -> RoomType {
        self.house.rooms[self.room as usize].room_type
    }

    pub(super) fn chance(&mut self, p: f64) -> bool {
        self.rng.random_bool(p)
    }

    pub(super) fn count(&mut self, lo: usize, hi: usize) -> usize {
        self.rng.random_range(lo..=hi)
    }

    pub(super) fn template(&mut self, category: Category, size: Size) -> Template {
        furniture::template(category, size, self.rng)
    }

    /// Adds `template` at a pose if it fits: inside the room, clear of door swings (for
    /// floor-standing things) and of every other object except `support`.
    fn try_at(
        &mut self,
        template: &Template,
        origin: Vec2,
        quadrant: u8,
        base_z: f32,
        support: Option<u32>,
    ) -> Option<Placed> {
        let parts = place_parts(&template.parts, origin, quadrant, base_z);
        let bounds = parts
            .iter()
            .skip(1)
            .fold(parts[0].bounds, |b, p| b.union(&p.bounds));
        let eps = 0.01;
        if bounds.min.x < self.min.x - eps
            || bounds.min.y < self.min.y - eps
            || bounds.max.x > self.max.x + eps
            || bounds.max.y > self.max.y + eps
        {
            return None;
        }
        let grown = Box3 {
            min: bounds.min - Vec3::new(0.03, 0.03, 0.0),
            max: bounds.max + Vec3::new(0.03, 0.03, 0.0),
        };
        let overlaps = |b: &Box3| grown.min.cmplt(b.max).all() && grown.max.cmpgt(b.min).all();
        let is_rug = template.category == Category::Rug;
        if !is_rug && self.keep_out.iter().any(overlaps) && support.is_none() {
            return None;
        }
        if !is_rug
            && self
                .occupied
                .iter()
                .any(|(id, b)| Some(*id) != support && overlaps(b))
        {
            return None;
        }
        let id = self.house.objects.len() as u32 + 1;
        if !is_rug {
            self.occupied.push((id, bounds));
        }
        self.house.objects.push(Object {
            id,
            category: template.category,
            colour: template.colour,
            state: template.state,
            room: self.room,
            support,
            parts,
        });
        Some(Placed {
            id,
            origin,
            quadrant,
            base_z,
            local: template.bounds(),
            surfaces: template.surfaces.clone(),
        })
    }

    /// Against a random wall (back to the wall), `base_z` above the floor; a few tries.
    pub(super) fn against_wall(
        &mut self,
        template: &Template,
        base_z: f32,
        gap_m: f32,
    ) -> Option<Placed> {
        for _ in 0..30 {
            let side = Side::ALL[self.rng.random_range(0..4)];
            if let Some(placed) = self.against(side, template, base_z, gap_m) {
                return Some(placed);
            }
        }
        None
    }

    fn against(
        &mut self,
        side: Side,
        template: &Template,
        base_z: f32,
        gap_m: f32,
    ) -> Option<Placed> {
        let q = side.quadrant();
        let local = template.bounds();
        let a = rotate(local.min.truncate(), q);
        let b = rotate(local.max.truncate(), q);
        let (lo, hi) = (a.min(b), a.max(b));
        let (min, max) = (self.min, self.max);
        let along = |rng: &mut ChaCha8Rng, from: f32, to: f32| {
            if to > from {
                rng.random_range(from..to)
            } else {
                from
            }
        };
        let origin = match side {
            Side::South => Vec2::new(
                along(self.rng, min.x - lo.x, max.x - hi.x),
                min.y + gap_m - lo.y,
            ),
            Side::North => Vec2::new(
                along(self.rng, min.x - lo.x, max.x - hi.x),
                max.y - gap_m - hi.y,
            ),
            Side::West => Vec2::new(
                min.x + gap_m - lo.x,
                along(self.rng, min.y - lo.y, max.y - hi.y),
            ),
            Side::East => Vec2::new(
                max.x - gap_m - hi.x,
                along(self.rng, min.y - lo.y, max.y - hi.y),
            ),
        };
        self.try_at(template, origin, q, base_z, None)
    }

    /// Near the room's centre, turned a random quarter.
    pub(super) fn near_centre(&mut self, template: &Template, spread_m: f32) -> Option<Placed> {
        let centre = (self.min + self.max) * 0.5;
        for _ in 0..20 {
            let jitter = Vec2::new(
                self.rng.random_range(-spread_m..=spread_m),
                self.rng.random_range(-spread_m..=spread_m),
            );
            let q = self.rng.random_range(0..4u8);
            if let Some(p) = self.try_at(template, centre + jitter, q, 0.0, None) {
                return Some(p);
            }
        }
        None
    }

    /// On one of `parent`'s surfaces, same orientation, clear of what is already there.
    pub(super) fn on(&mut self, parent: &Placed, template: &Template) -> Option<Placed> {
        if parent.surfaces.is_empty() {
            return None;
        }
        let local = template.bounds();
        for _ in 0..12 {
            let s = parent.surfaces[self.rng.random_range(0..parent.surfaces.len())];
            let (lo, hi) = (s.min - local.min.truncate(), s.max - local.max.truncate());
            let pick = |rng: &mut ChaCha8Rng, a: f32, b: f32| {
                if b > a {
                    rng.random_range(a..=b)
                } else {
                    (a + b) * 0.5
                }
            };
            let p = Vec2::new(pick(self.rng, lo.x, hi.x), pick(self.rng, lo.y, hi.y));
            let origin = parent.origin + rotate(p, parent.quadrant);
            if let Some(placed) = self.try_at(
                template,
                origin,
                parent.quadrant,
                parent.base_z + s.z,
                Some(parent.id),
            ) {
                return Some(placed);
            }
        }
        None
    }

    /// Next to `anchor` along its wall (`side` = -1 left, +1 right), backs aligned.
    pub(super) fn beside(
        &mut self,
        anchor: &Placed,
        template: &Template,
        side: f32,
    ) -> Option<Placed> {
        let local = template.bounds();
        let offset = if side < 0.0 {
            anchor.local.min.x - 0.05 - local.max.x
        } else {
            anchor.local.max.x + 0.05 - local.min.x
        };
        let origin = anchor.origin
            + anchor.along() * offset
            + anchor.front() * (anchor.local.min.y - local.min.y);
        self.try_at(template, origin, anchor.quadrant, 0.0, None)
    }

    /// In front of `anchor` at `distance_m` from its front, facing it when `facing`.
    pub(super) fn in_front(
        &mut self,
        anchor: &Placed,
        template: &Template,
        distance_m: f32,
        facing: bool,
    ) -> Option<Placed> {
        let local = template.bounds();
        let (quadrant, reach) = if facing {
            ((anchor.quadrant + 2) % 4, local.max.y)
        } else {
            (anchor.quadrant, -local.min.y)
        };
        let origin = anchor.origin + anchor.front() * (anchor.local.max.y + distance_m + reach);
        self.try_at(template, origin, quadrant, 0.0, None)
    }

    /// Mounted on the wall straight above `anchor` (a mirror over a sink, a picture over a couch).
    pub(super) fn above(
        &mut self,
        anchor: &Placed,
        template: &Template,
        base_z: f32,
    ) -> Option<Placed> {
        let local = template.bounds();
        let origin = anchor.origin + anchor.front() * (anchor.local.min.y - local.min.y);
        self.try_at(template, origin, anchor.quadrant, base_z, None)
    }

    /// Chairs around a table, each facing it; up to `n`.
    pub(super) fn chairs_around(&mut self, table: &Placed, n: usize) {
        let (hw, hd) = (table.local.max.x, table.local.max.y);
        let mut seats = Vec::new();
        let per_side = if hw > 0.8 { 2 } else { 1 };
        for k in 0..per_side {
            let x = if per_side == 1 {
                0.0
            } else {
                -hw / 2.0 + k as f32 * hw
            };
            seats.push((Vec2::new(x, hd + 0.3), 2u8));
            seats.push((Vec2::new(x, -hd - 0.3), 0u8));
        }
        seats.push((Vec2::new(hw + 0.3, 0.0), 1));
        seats.push((Vec2::new(-hw - 0.3, 0.0), 3));
        for (i, (offset, turn)) in seats.into_iter().enumerate() {
            if i >= n {
                break;
            }
            let chair = self.template(Category::Chair, Size::Standard);
            let origin = table.origin + rotate(offset, table.quadrant);
            let _ = self.try_at(&chair, origin, (table.quadrant + turn) % 4, 0.0, None);
        }
    }

    /// Some of `category`, each against a random wall.
    pub(super) fn some(&mut self, category: Category, lo: usize, hi: usize) {
        for _ in 0..self.count(lo, hi) {
            let t = self.template(category, Size::Standard);
            let _ = self.against_wall(&t, 0.0, 0.02);
        }
    }

    /// Some of `category` on `parent`.
    pub(super) fn some_on(
        &mut self,
        parent: &Placed,
        category: Category,
        lo: usize,
        hi: usize,
        size: Size,
    ) {
        for _ in 0..self.count(lo, hi) {
            let t = self.template(category, size);
            let _ = self.on(parent, &t);
        }
    }

    /// Some of `category` hanging on the walls at `base_z`.
    pub(super) fn hang(&mut self, category: Category, lo: usize, hi: usize, base_z: f32) {
        for _ in 0..self.count(lo, hi) {
            let t = self.template(category, Size::Standard);
            let _ = self.against_wall(&t, base_z, 0.0);
        }
    }

    /// Windows in the room's outside walls.
    pub(super) fn windows(&mut self) {
        let outside = [
            (
                Side::South,
                dm(self.footprint.y0) + 0.05 >= self.min.y - 0.01,
            ),
            (
                Side::North,
                dm(self.footprint.y1) - 0.05 <= self.max.y + 0.01,
            ),
            (
                Side::West,
                dm(self.footprint.x0) + 0.05 >= self.min.x - 0.01,
            ),
            (
                Side::East,
                dm(self.footprint.x1) - 0.05 <= self.max.x + 0.01,
            ),
        ];
        for (side, is_outside) in outside {
            if is_outside && self.chance(0.6) {
                let t = self.template(Category::Window, Size::Standard);
                // Set into the wall so only its face shows.
                let _ = self.against(side, &t, 0.9, 0.0);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use glam::Vec2;

    use super::*;
    use crate::generate::{overlap, sample_houses};

    /// The floor by each opening that furniture must leave clear, rebuilt from the openings
    /// as [`super::super::doors::place_doors`] lays it out: per room, `(room, box)`.
    fn door_swings(house: &House) -> Vec<(u32, Box3)> {
        let mut out = Vec::new();
        for o in &house.openings {
            let vertical = o.max.x - o.min.x < o.max.y - o.min.y;
            let side = if vertical {
                Vec2::new(1.2, 0.3)
            } else {
                Vec2::new(0.3, 1.2)
            };
            for room in o.rooms {
                let min = (o.min - side).extend(0.0);
                let max = (o.max + side).extend(1.0);
                out.push((room, Box3 { min, max }));
            }
        }
        out
    }

    #[test]
    fn objects_stay_inside_their_room() {
        for house in sample_houses() {
            for o in house
                .objects
                .iter()
                .filter(|o| o.category != Category::Door)
            {
                let room = &house.rooms[o.room as usize];
                let b = o.bounds();
                assert!(
                    b.min.truncate().cmpge(room.min - 0.011).all()
                        && b.max.truncate().cmple(room.max + 0.011).all(),
                    "seed {}: {} {} at {b:?} leaves room {} {:?}..{:?}",
                    house.seed,
                    o.category,
                    o.id,
                    o.room,
                    room.min,
                    room.max
                );
            }
        }
    }

    #[test]
    fn nothing_overlaps_but_an_object_and_what_it_rests_on() {
        for house in sample_houses() {
            // Rugs lie under things on purpose; door panels are placed before any furniture.
            let solid: Vec<&Object> = house
                .objects
                .iter()
                .filter(|o| o.category != Category::Rug)
                .collect();
            for (i, a) in solid.iter().enumerate() {
                for b in &solid[i + 1..] {
                    let resting = a.support == Some(b.id) || b.support == Some(a.id);
                    let doors = a.category == Category::Door && b.category == Category::Door;
                    if resting || doors {
                        continue;
                    }
                    assert!(
                        !overlap(&a.bounds(), &b.bounds(), 1e-3),
                        "seed {}: {} {} overlaps {} {}",
                        house.seed,
                        a.category,
                        a.id,
                        b.category,
                        b.id
                    );
                }
            }
        }
    }

    #[test]
    fn door_swings_stay_clear_of_everything_not_on_a_surface() {
        for house in sample_houses() {
            let swings = door_swings(&house);
            for o in &house.objects {
                if o.support.is_some() || matches!(o.category, Category::Rug | Category::Door) {
                    continue;
                }
                for (room, swing) in &swings {
                    assert!(
                        *room != o.room || !overlap(&o.bounds(), swing, 1e-4),
                        "seed {}: {} {} stands in a door's swing",
                        house.seed,
                        o.category,
                        o.id
                    );
                }
            }
        }
    }

    #[test]
    fn supported_objects_rest_on_a_floor_object_of_their_room() {
        for house in sample_houses() {
            for o in &house.objects {
                let Some(parent_id) = o.support else { continue };
                let parent = house.object(parent_id).unwrap();
                assert!(parent_id < o.id, "placed before what it rests on");
                assert_eq!(parent.room, o.room);
                assert_eq!(parent.support, None, "{} {} is stacked", o.category, o.id);
                let (child, under) = (o.bounds(), parent.bounds());
                assert!(
                    child.min.z > under.min.z && child.min.z <= under.max.z + 1e-3,
                    "seed {}: {} {} floats over {} {parent_id}",
                    house.seed,
                    o.category,
                    o.id,
                    parent.category
                );
                assert_eq!(under.distance_xy(child.centre().truncate()), 0.0);
            }
        }
    }

    #[test]
    fn windows_are_set_in_outside_walls() {
        for house in sample_houses() {
            // The outer walls' inner faces, where the rooms that tile the footprint end.
            let lo = house.rooms.iter().fold(Vec2::MAX, |lo, r| lo.min(r.min));
            let hi = house.rooms.iter().fold(Vec2::MIN, |hi, r| hi.max(r.max));
            for w in house
                .objects
                .iter()
                .filter(|o| o.category == Category::Window)
            {
                let b = w.bounds();
                let touches = [
                    b.min.x - lo.x,
                    b.min.y - lo.y,
                    hi.x - b.max.x,
                    hi.y - b.max.y,
                ]
                .iter()
                .any(|d| d.abs() < 0.011);
                assert!(touches, "seed {}: window {} at {b:?}", house.seed, w.id);
            }
        }
    }

    #[test]
    fn furnishing_keeps_every_room_reachable() {
        for house in sample_houses() {
            assert!(
                FreeSpace::new(&house, AGENT_RADIUS_M).all_rooms_reachable(),
                "seed {}",
                house.seed
            );
        }
    }
}
