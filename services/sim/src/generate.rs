//! Seeded house generation: a floor plan by recursive splitting, doors along a spanning tree of
//! room adjacencies, then furniture by room-type priors and support relations.
//!
//! The plan is laid out in integer decimetres so adjacency tests are exact, and only
//! arithmetic (no transcendental functions) touches the seeded values, so a seed gives the same
//! house on every machine.

use glam::{Vec2, Vec3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::catalog::{Category, RoomType};
use crate::freespace::FreeSpace;
use crate::furniture::{self, Surface, Template, Variant};
use crate::house::{
    AGENT_RADIUS_M, Box3, House, Object, Opening, Part, Room, StructureKind, StructurePart,
};

/// Parameters of house generation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HouseConfig {
    /// Fewest rooms (at least 4).
    pub min_rooms: usize,
    /// Most rooms.
    pub max_rooms: usize,
    /// Floor-to-ceiling height, metres.
    pub wall_height_m: f32,
}

impl Default for HouseConfig {
    fn default() -> Self {
        Self {
            min_rooms: 4,
            max_rooms: 10,
            wall_height_m: 2.6,
        }
    }
}

impl HouseConfig {
    /// Houses with exactly `rooms` rooms (as long as the plan can be split that far).
    pub fn with_rooms(rooms: usize) -> Self {
        Self {
            min_rooms: rooms,
            max_rooms: rooms,
            ..Self::default()
        }
    }
}

/// Wall thickness, decimetres.
const WALL_DM: i32 = 1;
/// Narrowest room side, decimetres.
const MIN_SIDE_DM: i32 = 26;
/// Door opening width, decimetres.
const DOOR_DM: i32 = 9;
/// Attempts at furnishing before giving up on keeping every room reachable.
const FURNISH_ATTEMPTS: u64 = 12;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Rect {
    x0: i32,
    y0: i32,
    x1: i32,
    y1: i32,
}

impl Rect {
    fn area(&self) -> i32 {
        (self.x1 - self.x0) * (self.y1 - self.y0)
    }
}

/// A straight wall on a grid line: `x = at` when `vertical`, else `y = at`, from `lo` to `hi`.
#[derive(Debug, Clone)]
struct WallLine {
    vertical: bool,
    at: i32,
    lo: i32,
    hi: i32,
    /// Door gaps `[start, start + DOOR_DM)` along the line.
    gaps: Vec<i32>,
}

/// Two rooms sharing a wall stretch long enough for a door.
#[derive(Debug, Clone, Copy)]
struct Adjacency {
    /// The room on the lower-coordinate side of the wall first.
    rooms: [usize; 2],
    vertical: bool,
    at: i32,
    lo: i32,
    hi: i32,
}

fn dm(v: i32) -> f32 {
    v as f32 / 10.0
}

impl House {
    /// The house for `seed` with the default [`HouseConfig`].
    pub fn generate(seed: u64) -> House {
        Self::generate_with(seed, &HouseConfig::default())
    }

    /// The house for `seed` with `config`.
    pub fn generate_with(seed: u64, config: &HouseConfig) -> House {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let min_rooms = config.min_rooms.max(4);
        let room_count = rng.random_range(min_rooms..=config.max_rooms.max(min_rooms));
        let (footprint, leaves, mut walls) = split_plan(room_count, &mut rng);
        let types = room_types(&leaves, &mut rng);
        let rooms: Vec<Room> = leaves
            .iter()
            .zip(&types)
            .enumerate()
            .map(|(id, (r, &room_type))| Room {
                id: id as u32,
                room_type,
                min: Vec2::new(dm(r.x0) + 0.05, dm(r.y0) + 0.05),
                max: Vec2::new(dm(r.x1) - 0.05, dm(r.y1) - 0.05),
            })
            .collect();
        let doors = connect(&leaves, &mut walls, &mut rng);
        let wall_rgb = [
            [232, 228, 218],
            [226, 220, 200],
            [214, 226, 214],
            [214, 222, 234],
        ][rng.random_range(0..4)];
        let structure = structure(&rooms, &walls, wall_rgb, config.wall_height_m);
        let mut house = House {
            seed,
            wall_height_m: config.wall_height_m,
            rooms,
            openings: Vec::new(),
            structure,
            objects: Vec::new(),
        };
        let door_plan = place_doors(&mut house, &doors, &mut rng);
        let bare = house.clone();
        for attempt in 0..FURNISH_ATTEMPTS {
            house = bare.clone();
            let mut furnish_rng = ChaCha8Rng::seed_from_u64(seed ^ ((attempt + 1) << 40));
            for room in 0..house.rooms.len() {
                Furnisher::new(
                    &mut house,
                    room as u32,
                    &door_plan,
                    footprint,
                    &mut furnish_rng,
                )
                .furnish();
            }
            if FreeSpace::new(&house, AGENT_RADIUS_M).all_rooms_reachable() {
                break;
            }
        }
        house
    }
}

/// Splits a footprint into about `room_count` rooms; returns the footprint, the rooms and every
/// wall line (outer walls and splits).
fn split_plan(room_count: usize, rng: &mut ChaCha8Rng) -> (Rect, Vec<Rect>, Vec<WallLine>) {
    let area_dm2: i32 = (0..room_count).map(|_| rng.random_range(1100..1900)).sum();
    let aspect = rng.random_range(1.0..1.5_f32);
    let w = ((area_dm2 as f32 * aspect).sqrt()) as i32;
    let h = area_dm2 / w;
    let footprint = Rect {
        x0: 0,
        y0: 0,
        x1: w,
        y1: h,
    };
    let mut walls = vec![
        WallLine {
            vertical: false,
            at: 0,
            lo: 0,
            hi: w,
            gaps: Vec::new(),
        },
        WallLine {
            vertical: false,
            at: h,
            lo: 0,
            hi: w,
            gaps: Vec::new(),
        },
        WallLine {
            vertical: true,
            at: 0,
            lo: 0,
            hi: h,
            gaps: Vec::new(),
        },
        WallLine {
            vertical: true,
            at: w,
            lo: 0,
            hi: h,
            gaps: Vec::new(),
        },
    ];
    let mut leaves = vec![footprint];
    while leaves.len() < room_count {
        let splittable = |r: &Rect| (r.x1 - r.x0).max(r.y1 - r.y0) >= 2 * MIN_SIDE_DM;
        let Some((index, _)) = leaves
            .iter()
            .enumerate()
            .filter(|(_, r)| splittable(r))
            .max_by_key(|(i, r)| (r.area(), usize::MAX - i))
        else {
            break;
        };
        let r = leaves[index];
        let vertical = r.x1 - r.x0 >= r.y1 - r.y0;
        let (lo, hi) = if vertical { (r.x0, r.x1) } else { (r.y0, r.y1) };
        let len = hi - lo;
        let cut_min = lo + MIN_SIDE_DM.max(len * 35 / 100);
        let cut_max = hi - MIN_SIDE_DM.max(len * 35 / 100);
        let cut = if cut_max > cut_min {
            rng.random_range(cut_min..=cut_max)
        } else {
            lo + len / 2
        };
        let (a, b) = if vertical {
            (Rect { x1: cut, ..r }, Rect { x0: cut, ..r })
        } else {
            (Rect { y1: cut, ..r }, Rect { y0: cut, ..r })
        };
        walls.push(if vertical {
            WallLine {
                vertical,
                at: cut,
                lo: r.y0,
                hi: r.y1,
                gaps: Vec::new(),
            }
        } else {
            WallLine {
                vertical,
                at: cut,
                lo: r.x0,
                hi: r.x1,
                gaps: Vec::new(),
            }
        });
        leaves[index] = a;
        leaves.push(b);
    }
    (footprint, leaves, walls)
}

/// The largest room is the living room, the smallest a bathroom, a long narrow room a
/// hallway; the rest follow a household's usual priorities by size.
fn room_types(leaves: &[Rect], rng: &mut ChaCha8Rng) -> Vec<RoomType> {
    let mut order: Vec<usize> = (0..leaves.len()).collect();
    order.sort_by_key(|&i| (-leaves[i].area(), i));
    let mut types = vec![RoomType::Bedroom; leaves.len()];
    let mut rest = vec![RoomType::Kitchen, RoomType::Bedroom];
    let mut extras = vec![
        RoomType::DiningRoom,
        RoomType::Office,
        RoomType::Bedroom,
        RoomType::LaundryRoom,
        RoomType::Bathroom,
        RoomType::DiningRoom,
    ];
    // A seeded Fisher-Yates shuffle of the optional rooms.
    for i in (1..extras.len()).rev() {
        extras.swap(i, rng.random_range(0..=i));
    }
    rest.extend(extras);
    let smallest = order[order.len() - 1];
    types[order[0]] = RoomType::LivingRoom;
    types[smallest] = RoomType::Bathroom;
    let mut hallway_done = false;
    let mut next = rest.into_iter();
    for &i in &order[1..order.len() - 1] {
        let r = leaves[i];
        let (a, b) = (r.x1 - r.x0, r.y1 - r.y0);
        if !hallway_done && a.max(b) >= 2 * a.min(b) {
            types[i] = RoomType::Hallway;
            hallway_done = true;
        } else {
            types[i] = next.next().unwrap_or(RoomType::Bedroom);
        }
    }
    types
}

fn adjacencies(leaves: &[Rect]) -> Vec<Adjacency> {
    let mut out = Vec::new();
    for i in 0..leaves.len() {
        for j in i + 1..leaves.len() {
            let (a, b) = (leaves[i], leaves[j]);
            // `rooms` is ordered so the first room is on the lower-coordinate side.
            let shared = if a.x1 == b.x0 || b.x1 == a.x0 {
                let (at, rooms) = if a.x1 == b.x0 {
                    (a.x1, [i, j])
                } else {
                    (a.x0, [j, i])
                };
                Some((true, at, rooms, a.y0.max(b.y0), a.y1.min(b.y1)))
            } else if a.y1 == b.y0 || b.y1 == a.y0 {
                let (at, rooms) = if a.y1 == b.y0 {
                    (a.y1, [i, j])
                } else {
                    (a.y0, [j, i])
                };
                Some((false, at, rooms, a.x0.max(b.x0), a.x1.min(b.x1)))
            } else {
                None
            };
            if let Some((vertical, at, rooms, lo, hi)) = shared
                && hi - lo >= DOOR_DM + 8
            {
                out.push(Adjacency {
                    rooms,
                    vertical,
                    at,
                    lo,
                    hi,
                });
            }
        }
    }
    out
}

/// A door to place: the opening, and whether it is on the spanning tree (kept passable).
#[derive(Debug, Clone, Copy)]
struct DoorSite {
    adjacency: Adjacency,
    start: i32,
    on_tree: bool,
}

/// Joins every room: a seeded spanning tree over adjacencies plus a few extra doors.
fn connect(leaves: &[Rect], walls: &mut [WallLine], rng: &mut ChaCha8Rng) -> Vec<DoorSite> {
    let adjacencies = adjacencies(leaves);
    let mut in_tree = vec![false; leaves.len()];
    let root = (0..leaves.len())
        .max_by_key(|&i| (leaves[i].area(), usize::MAX - i))
        .unwrap_or(0);
    in_tree[root] = true;
    let mut chosen = vec![false; adjacencies.len()];
    loop {
        let frontier: Vec<usize> = (0..adjacencies.len())
            .filter(|&k| {
                let [a, b] = adjacencies[k].rooms;
                in_tree[a] != in_tree[b]
            })
            .collect();
        if frontier.is_empty() {
            break;
        }
        let k = frontier[rng.random_range(0..frontier.len())];
        chosen[k] = true;
        let [a, b] = adjacencies[k].rooms;
        in_tree[a] = true;
        in_tree[b] = true;
    }
    let mut sites = Vec::new();
    for (k, adjacency) in adjacencies.iter().enumerate() {
        let on_tree = chosen[k];
        if !on_tree && !rng.random_bool(0.25) {
            continue;
        }
        let start = rng.random_range(adjacency.lo + 4..=adjacency.hi - 4 - DOOR_DM);
        if let Some(wall) = walls.iter_mut().find(|w| {
            w.vertical == adjacency.vertical
                && w.at == adjacency.at
                && w.lo <= adjacency.lo
                && adjacency.hi <= w.hi
        }) {
            wall.gaps.push(start);
            sites.push(DoorSite {
                adjacency: *adjacency,
                start,
                on_tree,
            });
        }
    }
    sites
}

/// Wall pieces between gaps (with lintels over them), and each room's floor and ceiling slab.
fn structure(
    rooms: &[Room],
    walls: &[WallLine],
    wall_rgb: [u8; 3],
    wall_height_m: f32,
) -> Vec<StructurePart> {
    let mut out = Vec::new();
    let mut wall = |lo: i32, hi: i32, line: &WallLine, z0: f32| {
        let (a, b) = (dm(line.at) - 0.05, dm(line.at) + 0.05);
        let (min, max) = if line.vertical {
            (
                Vec3::new(a, dm(lo), z0),
                Vec3::new(b, dm(hi), wall_height_m),
            )
        } else {
            (
                Vec3::new(dm(lo), a, z0),
                Vec3::new(dm(hi), b, wall_height_m),
            )
        };
        out.push(StructurePart {
            kind: StructureKind::Wall,
            part: Part {
                bounds: Box3 { min, max },
                rgb: wall_rgb,
                emissive: false,
            },
        });
    };
    for line in walls {
        let mut gaps = line.gaps.clone();
        gaps.sort_unstable();
        let mut from = line.lo - WALL_DM / 2 - (WALL_DM % 2);
        for &g in &gaps {
            wall(from, g, line, 0.0);
            wall(g, g + DOOR_DM, line, 2.1);
            from = g + DOOR_DM;
        }
        wall(from, line.hi + WALL_DM, line, 0.0);
    }
    for room in rooms {
        let floor = match room.room_type {
            RoomType::Kitchen | RoomType::Bathroom | RoomType::LaundryRoom => [196, 196, 188],
            RoomType::Hallway => [150, 116, 84],
            _ => [166, 124, 84],
        };
        let (lo, hi) = (room.min - 0.05, room.max + 0.05);
        for (kind, z0, z1, rgb) in [
            (StructureKind::Floor, -0.1, 0.0, floor),
            (
                StructureKind::Ceiling,
                wall_height_m,
                wall_height_m + 0.1,
                [246, 246, 244],
            ),
        ] {
            out.push(StructurePart {
                kind,
                part: Part {
                    bounds: Box3 {
                        min: lo.extend(z0),
                        max: hi.extend(z1),
                    },
                    rgb,
                    emissive: false,
                },
            });
        }
    }
    out
}

/// Where a door's swing must stay clear, per room.
#[derive(Debug, Clone, Copy)]
struct KeepOut {
    room: u32,
    min: Vec2,
    max: Vec2,
}

/// Records openings and adds door objects (tree doors open, so every room stays reachable);
/// returns the floor areas by each opening that furniture must leave clear.
fn place_doors(house: &mut House, sites: &[DoorSite], rng: &mut ChaCha8Rng) -> Vec<KeepOut> {
    let mut keep_out = Vec::new();
    for site in sites {
        let a = site.adjacency;
        let (s, e) = (dm(site.start), dm(site.start + DOOR_DM));
        let (c0, c1) = (dm(a.at) - 0.05, dm(a.at) + 0.05);
        let (min, max) = if a.vertical {
            (Vec2::new(c0, s), Vec2::new(c1, e))
        } else {
            (Vec2::new(s, c0), Vec2::new(e, c1))
        };
        let rooms = [a.rooms[0] as u32, a.rooms[1] as u32];
        for room in rooms {
            let side = if a.vertical {
                Vec2::new(1.2, 0.3)
            } else {
                Vec2::new(0.3, 1.2)
            };
            keep_out.push(KeepOut {
                room,
                min: min - side,
                max: max + side,
            });
        }
        let door = if rng.random_bool(if site.on_tree { 0.5 } else { 0.7 }) {
            let open = site.on_tree || rng.random_bool(0.4);
            let palette = Category::Door.colours();
            let colour = palette[rng.random_range(0..palette.len())];
            let template = furniture::door(colour, open, 0.9, 0.1);
            // Template frame: wall along x, +y into the room that receives the swing.
            let swing_into_second = rng.random_bool(0.5);
            let centre = (min + max) * 0.5;
            let quadrant = match (a.vertical, swing_into_second) {
                // rooms[1] is on the +x (vertical wall) or +y (horizontal wall) side.
                (true, true) => 3,
                (true, false) => 1,
                (false, true) => 0,
                (false, false) => 2,
            };
            let parts = place_parts(&template.parts, centre, quadrant, 0.0);
            let id = house.objects.len() as u32 + 1;
            house.objects.push(Object {
                id,
                category: Category::Door,
                colour,
                state: template.state,
                room: rooms[0],
                support: None,
                parts,
            });
            Some(id)
        } else {
            None
        };
        house.openings.push(Opening {
            rooms,
            min,
            max,
            door,
        });
    }
    keep_out
}

/// Rotates a template-frame point by `quadrant` quarter turns about +z.
fn rotate(v: Vec2, quadrant: u8) -> Vec2 {
    match quadrant % 4 {
        0 => v,
        1 => Vec2::new(-v.y, v.x),
        2 => -v,
        _ => Vec2::new(v.y, -v.x),
    }
}

/// Template parts moved to `origin` (floor plane), turned by `quadrant`, raised by `base_z`.
fn place_parts(parts: &[Part], origin: Vec2, quadrant: u8, base_z: f32) -> Vec<Part> {
    parts
        .iter()
        .map(|p| {
            let a = rotate(p.bounds.min.truncate(), quadrant) + origin;
            let b = rotate(p.bounds.max.truncate(), quadrant) + origin;
            Part {
                bounds: Box3::from_corners(
                    a.extend(p.bounds.min.z + base_z),
                    b.extend(p.bounds.max.z + base_z),
                ),
                ..*p
            }
        })
        .collect()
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
struct Placed {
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
struct Furnisher<'a> {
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
                let c = b.center().truncate();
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

    fn chance(&mut self, p: f64) -> bool {
        self.rng.random_bool(p)
    }

    fn count(&mut self, lo: usize, hi: usize) -> usize {
        self.rng.random_range(lo..=hi)
    }

    fn template(&mut self, category: Category, small: bool) -> Template {
        furniture::template(category, Variant { small }, self.rng)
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
    fn against_wall(&mut self, template: &Template, base_z: f32, gap_m: f32) -> Option<Placed> {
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
    fn near_centre(&mut self, template: &Template, spread_m: f32) -> Option<Placed> {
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
    fn on(&mut self, parent: &Placed, template: &Template) -> Option<Placed> {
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
    fn beside(&mut self, anchor: &Placed, template: &Template, side: f32) -> Option<Placed> {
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
    fn in_front(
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
    fn above(&mut self, anchor: &Placed, template: &Template, base_z: f32) -> Option<Placed> {
        let local = template.bounds();
        let origin = anchor.origin + anchor.front() * (anchor.local.min.y - local.min.y);
        self.try_at(template, origin, anchor.quadrant, base_z, None)
    }

    /// Chairs around a table, each facing it; up to `n`.
    fn chairs_around(&mut self, table: &Placed, n: usize) {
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
            let chair = self.template(Category::Chair, false);
            let origin = table.origin + rotate(offset, table.quadrant);
            let _ = self.try_at(&chair, origin, (table.quadrant + turn) % 4, 0.0, None);
        }
    }

    /// Some of `category`, each against a random wall.
    fn some(&mut self, category: Category, lo: usize, hi: usize) {
        for _ in 0..self.count(lo, hi) {
            let t = self.template(category, false);
            let _ = self.against_wall(&t, 0.0, 0.02);
        }
    }

    /// Some of `category` on `parent`.
    fn some_on(&mut self, parent: &Placed, category: Category, lo: usize, hi: usize, small: bool) {
        for _ in 0..self.count(lo, hi) {
            let t = self.template(category, small);
            let _ = self.on(parent, &t);
        }
    }

    /// Some of `category` hanging on the walls at `base_z`.
    fn hang(&mut self, category: Category, lo: usize, hi: usize, base_z: f32) {
        for _ in 0..self.count(lo, hi) {
            let t = self.template(category, false);
            let _ = self.against_wall(&t, base_z, 0.0);
        }
    }

    /// Windows in the room's outside walls.
    fn windows(&mut self) {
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
                let t = self.template(Category::Window, false);
                // Set into the wall so only its face shows.
                let _ = self.against(side, &t, 0.9, 0.0);
            }
        }
    }

    fn furnish(mut self) {
        self.windows();
        let room_type = self.house.rooms[self.room as usize].room_type;
        match room_type {
            RoomType::LivingRoom => self.living_room(),
            RoomType::Kitchen => self.kitchen(),
            RoomType::DiningRoom => self.dining_room(),
            RoomType::Bedroom => self.bedroom(),
            RoomType::Bathroom => self.bathroom(),
            RoomType::Office => self.office(),
            RoomType::LaundryRoom => self.laundry_room(),
            RoomType::Hallway => self.hallway(),
        }
    }

    fn living_room(&mut self) {
        let couch_t = self.template(Category::Couch, false);
        if let Some(couch) = self.against_wall(&couch_t, 0.0, 0.02) {
            let n = self.count(1, 3);
            self.some_on(&couch, Category::Cushion, n, n, false);
            if self.chance(0.5) {
                let t = self.template(Category::Picture, false);
                let _ = self.above(&couch, &t, 1.3);
            }
            let table_t = self.template(Category::CoffeeTable, false);
            if self.chance(0.7) {
                let rug = self.template(Category::Rug, false);
                let _ = self.in_front(&couch, &rug, 0.1, false);
            }
            if self.chance(0.85)
                && let Some(table) = self.in_front(&couch, &table_t, 0.45, false)
            {
                self.some_on(&table, Category::Cup, 0, 1, false);
                self.some_on(&table, Category::Book, 0, 1, false);
            }
            if self.chance(0.7) {
                let lamp = self.template(Category::Lamp, false);
                let side = if self.chance(0.5) { -1.0 } else { 1.0 };
                let _ = self.beside(&couch, &lamp, side);
            }
        }
        let stand_t = self.template(Category::TvStand, false);
        if self.chance(0.9)
            && let Some(stand) = self.against_wall(&stand_t, 0.0, 0.02)
        {
            let tv = self.template(Category::Tv, false);
            let _ = self.on(&stand, &tv);
        }
        self.some(Category::Plant, 0, 2);
        if self.chance(0.5) {
            let t = self.template(Category::Shelf, false);
            if let Some(shelf) = self.against_wall(&t, 0.0, 0.02) {
                self.some_on(&shelf, Category::Book, 2, 7, false);
                self.some_on(&shelf, Category::Vase, 0, 1, false);
            }
        }
        self.some(Category::Chair, 0, 1);
        self.hang(Category::Picture, 0, 2, 1.3);
        if self.chance(0.4) {
            self.hang(Category::Clock, 1, 1, 1.9);
        }
    }

    fn kitchen(&mut self) {
        let fridge = self.template(Category::Refrigerator, false);
        let _ = self.against_wall(&fridge, 0.0, 0.02);
        let stove_t = self.template(Category::Stove, false);
        if let Some(stove) = self.against_wall(&stove_t, 0.0, 0.02) {
            if self.chance(0.6) {
                let pan = self.template(Category::Pan, false);
                let _ = self.on(&stove, &pan);
            }
            if self.chance(0.4) {
                let kettle = self.template(Category::Kettle, false);
                let _ = self.on(&stove, &kettle);
            }
        }
        let sink = self.template(Category::Sink, false);
        let _ = self.against_wall(&sink, 0.0, 0.02);
        for _ in 0..self.count(1, 2) {
            let t = self.template(Category::Counter, false);
            if let Some(counter) = self.against_wall(&t, 0.0, 0.02) {
                if self.chance(0.6) {
                    let m = self.template(Category::Microwave, false);
                    let _ = self.on(&counter, &m);
                }
                if self.chance(0.3) {
                    let k = self.template(Category::Kettle, false);
                    let _ = self.on(&counter, &k);
                }
                self.some_on(&counter, Category::Cup, 0, 2, false);
                self.some_on(&counter, Category::Bottle, 0, 2, false);
            }
        }
        if self.chance(0.5) {
            self.some(Category::Oven, 1, 1);
        }
        self.some(Category::Cabinet, 0, 2);
        if self.chance(0.7) {
            self.some(Category::TrashCan, 1, 1);
        }
        if self.chance(0.35) {
            let t = self.template(Category::Table, false);
            if let Some(table) = self.near_centre(&t, 0.3) {
                let n = self.count(2, 4);
                self.chairs_around(&table, n);
            }
        }
        if self.chance(0.3) {
            self.hang(Category::Clock, 1, 1, 1.9);
        }
    }

    fn dining_room(&mut self) {
        let t = self.template(Category::Table, false);
        if let Some(table) = self.near_centre(&t, 0.3) {
            let n = self.count(2, 6);
            self.chairs_around(&table, n);
            self.some_on(&table, Category::Cup, 0, 3, false);
            self.some_on(&table, Category::Bottle, 0, 1, false);
            if self.chance(0.5) {
                let vase = self.template(Category::Vase, false);
                let _ = self.on(&table, &vase);
            }
        }
        if self.chance(0.5) {
            let t = self.template(Category::Cabinet, false);
            if let Some(cabinet) = self.against_wall(&t, 0.0, 0.02) {
                self.some_on(&cabinet, Category::Vase, 0, 1, false);
            }
        }
        self.some(Category::Plant, 0, 2);
        self.hang(Category::Picture, 0, 2, 1.3);
        if self.chance(0.3) {
            self.some(Category::Lamp, 1, 1);
        }
    }

    fn bedroom(&mut self) {
        let bed_t = self.template(Category::Bed, false);
        if let Some(bed) = self.against_wall(&bed_t, 0.0, 0.02) {
            let n = self.count(1, 2);
            self.some_on(&bed, Category::Pillow, n, n, false);
            let sides: &[f32] = if self.chance(0.5) {
                &[-1.0, 1.0]
            } else {
                &[1.0]
            };
            for &side in sides {
                let t = self.template(Category::Nightstand, false);
                if let Some(stand) = self.beside(&bed, &t, side)
                    && self.chance(0.7)
                {
                    let lamp = self.template(Category::Lamp, true);
                    let _ = self.on(&stand, &lamp);
                }
            }
            if self.chance(0.4) {
                let rug = self.template(Category::Rug, false);
                let _ = self.in_front(&bed, &rug, 0.05, false);
            }
        }
        if self.chance(0.6) {
            self.some(Category::Wardrobe, 1, 1);
        }
        if self.chance(0.5) {
            let t = self.template(Category::Dresser, false);
            if let Some(dresser) = self.against_wall(&t, 0.0, 0.02) {
                self.some_on(&dresser, Category::Vase, 0, 1, false);
                self.some_on(&dresser, Category::Book, 0, 2, false);
                if self.chance(0.5) {
                    let m = self.template(Category::Mirror, false);
                    let _ = self.above(&dresser, &m, 1.1);
                }
            }
        }
        if self.chance(0.3) {
            self.some(Category::Backpack, 1, 1);
        }
        if self.chance(0.3) {
            self.some(Category::Chair, 1, 1);
        }
        if self.chance(0.3) {
            self.some(Category::Plant, 1, 1);
        }
        self.hang(Category::Picture, 0, 2, 1.3);
        if self.chance(0.3) {
            self.hang(Category::Clock, 1, 1, 1.9);
        }
    }

    fn bathroom(&mut self) {
        self.some(Category::Toilet, 1, 1);
        let sink_t = self.template(Category::Sink, false);
        if let Some(sink) = self.against_wall(&sink_t, 0.0, 0.02)
            && self.chance(0.9)
        {
            let m = self.template(Category::Mirror, false);
            let _ = self.above(&sink, &m, 1.15);
        }
        if self.chance(0.7) {
            self.some(Category::Bathtub, 1, 1);
        }
        self.hang(Category::Towel, 1, 2, 0.9);
        if self.chance(0.6) {
            self.some(Category::TrashCan, 1, 1);
        }
        if self.chance(0.3) {
            self.some(Category::Cabinet, 1, 1);
        }
        if self.chance(0.3) {
            let rug = self.template(Category::Rug, false);
            let _ = self.near_centre(&rug, 0.2);
        }
    }

    fn office(&mut self) {
        let desk_t = self.template(Category::Desk, false);
        if let Some(desk) = self.against_wall(&desk_t, 0.0, 0.02) {
            let chair = self.template(Category::OfficeChair, false);
            let _ = self.in_front(&desk, &chair, 0.05, true);
            let screen = if self.chance(0.6) {
                Category::Laptop
            } else {
                Category::Monitor
            };
            let t = self.template(screen, false);
            let _ = self.on(&desk, &t);
            if self.chance(0.5) {
                let lamp = self.template(Category::Lamp, true);
                let _ = self.on(&desk, &lamp);
            }
            self.some_on(&desk, Category::Book, 0, 2, false);
            self.some_on(&desk, Category::Cup, 0, 1, false);
        }
        if self.chance(0.7) {
            let t = self.template(Category::Shelf, false);
            if let Some(shelf) = self.against_wall(&t, 0.0, 0.02) {
                self.some_on(&shelf, Category::Book, 3, 9, false);
            }
        }
        if self.chance(0.5) {
            self.some(Category::Plant, 1, 1);
        }
        if self.chance(0.5) {
            self.some(Category::TrashCan, 1, 1);
        }
        if self.chance(0.4) {
            self.some(Category::Backpack, 1, 1);
        }
        self.hang(Category::Picture, 0, 1, 1.3);
        if self.chance(0.3) {
            self.hang(Category::Clock, 1, 1, 1.9);
        }
    }

    fn laundry_room(&mut self) {
        self.some(Category::WashingMachine, 1, 1);
        if self.chance(0.7) {
            self.some(Category::ClothesDryer, 1, 1);
        }
        if self.chance(0.8) {
            self.some(Category::LaundryBasket, 1, 1);
        }
        if self.chance(0.6) {
            let t = self.template(Category::Shelf, false);
            if let Some(shelf) = self.against_wall(&t, 0.0, 0.02) {
                self.some_on(&shelf, Category::Towel, 1, 4, true);
                self.some_on(&shelf, Category::Bottle, 0, 2, false);
            }
        }
        if self.chance(0.4) {
            self.some(Category::Cabinet, 1, 1);
        }
        if self.chance(0.3) {
            self.some(Category::TrashCan, 1, 1);
        }
    }

    fn hallway(&mut self) {
        if self.chance(0.5) {
            self.some(Category::Plant, 1, 1);
        }
        if self.chance(0.5) {
            self.some(Category::CoatRack, 1, 1);
        }
        if self.chance(0.4) {
            self.some(Category::Bench, 1, 1);
        }
        if self.chance(0.4) {
            self.some(Category::ShoeRack, 1, 1);
        }
        if self.chance(0.4) {
            let rug = self.template(Category::Rug, false);
            let _ = self.near_centre(&rug, 0.2);
        }
        if self.chance(0.3) {
            self.hang(Category::Mirror, 1, 1, 1.1);
        }
        self.hang(Category::Picture, 0, 2, 1.3);
        if self.chance(0.3) {
            self.some(Category::Lamp, 1, 1);
        }
    }
}
