//! The floor plan: a footprint split recursively into rectangular rooms on a decimetre grid,
//! each room typed by its size and shape, and the building's boxes (walls with door gaps,
//! floors, ceilings) made from it.

use glam::{Vec2, Vec3};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use super::dm;
use super::doors::DOOR_DM;
use crate::catalog::RoomType;
use crate::house::{Box3, Part, Room, StructureKind, StructurePart};

/// Wall thickness, decimetres.
const WALL_DM: i32 = 1;
/// Narrowest room side, decimetres.
pub(super) const MIN_SIDE_DM: i32 = 26;

/// A rectangle of the plan, decimetres.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Rect {
    pub(super) x0: i32,
    pub(super) y0: i32,
    pub(super) x1: i32,
    pub(super) y1: i32,
}

impl Rect {
    pub(super) fn area(&self) -> i32 {
        (self.x1 - self.x0) * (self.y1 - self.y0)
    }
}

/// A footprint split into rooms, with every wall line (outer walls and splits).
#[derive(Debug, Clone)]
pub(super) struct FloorPlan {
    pub(super) footprint: Rect,
    /// The rooms, in the order they become [`crate::House::rooms`].
    pub(super) rooms: Vec<Rect>,
    pub(super) walls: Vec<WallLine>,
}

/// A straight wall on a grid line: `x = at` when `vertical`, else `y = at`, from `lo` to `hi`.
#[derive(Debug, Clone)]
pub(super) struct WallLine {
    pub(super) vertical: bool,
    pub(super) at: i32,
    pub(super) lo: i32,
    pub(super) hi: i32,
    /// Door gaps `[start, start + DOOR_DM)` along the line.
    pub(super) gaps: Vec<i32>,
}

impl WallLine {
    fn new(vertical: bool, at: i32, lo: i32, hi: i32) -> Self {
        Self {
            vertical,
            at,
            lo,
            hi,
            gaps: Vec::new(),
        }
    }
}

/// Splits a footprint into about `room_count` rooms (fewer when no room is wide enough to
/// split again), the largest first.
pub(super) fn split_plan(room_count: usize, rng: &mut ChaCha8Rng) -> FloorPlan {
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
        WallLine::new(false, 0, 0, w),
        WallLine::new(false, h, 0, w),
        WallLine::new(true, 0, 0, h),
        WallLine::new(true, w, 0, h),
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
            WallLine::new(vertical, cut, r.y0, r.y1)
        } else {
            WallLine::new(vertical, cut, r.x0, r.x1)
        });
        leaves[index] = a;
        leaves.push(b);
    }
    FloorPlan {
        footprint,
        rooms: leaves,
        walls,
    }
}

/// The largest room is the living room, the smallest a bathroom, a long narrow room a
/// hallway; the rest follow a household's usual priorities by size.
pub(super) fn room_types(leaves: &[Rect], rng: &mut ChaCha8Rng) -> Vec<RoomType> {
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

/// The rooms of a plan with their types; each floor ends at the wall faces, half a wall in
/// from the grid lines.
pub(super) fn rooms(rects: &[Rect], types: &[RoomType]) -> Vec<Room> {
    rects
        .iter()
        .zip(types)
        .enumerate()
        .map(|(id, (r, &room_type))| Room {
            id: id as u32,
            room_type,
            min: Vec2::new(dm(r.x0) + 0.05, dm(r.y0) + 0.05),
            max: Vec2::new(dm(r.x1) - 0.05, dm(r.y1) - 0.05),
        })
        .collect()
}

/// Wall pieces between gaps (with lintels over them), and each room's floor and ceiling slab.
pub(super) fn structure(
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

#[cfg(test)]
mod tests {
    use rand::SeedableRng;

    use super::*;

    /// Plans for several seeds and every room count a config allows, with the count asked for.
    fn requested_plans() -> Vec<(usize, FloorPlan)> {
        let mut out = Vec::new();
        for seed in 0..12 {
            for rooms in 4..=16 {
                let mut rng = ChaCha8Rng::seed_from_u64(seed * 100 + rooms as u64);
                out.push((rooms, split_plan(rooms, &mut rng)));
            }
        }
        out
    }

    fn plans() -> Vec<FloorPlan> {
        requested_plans()
            .into_iter()
            .map(|(_, plan)| plan)
            .collect()
    }

    #[test]
    fn rooms_tile_the_footprint_without_overlapping() {
        for FloorPlan {
            footprint, rooms, ..
        } in plans()
        {
            let total: i32 = rooms.iter().map(Rect::area).sum();
            assert_eq!(total, footprint.area(), "{rooms:?}");
            for (i, a) in rooms.iter().enumerate() {
                assert!(
                    a.x0 >= footprint.x0
                        && a.y0 >= footprint.y0
                        && a.x1 <= footprint.x1
                        && a.y1 <= footprint.y1,
                    "{a:?} leaves {footprint:?}"
                );
                for b in &rooms[i + 1..] {
                    let overlap = a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
                    assert!(!overlap, "{a:?} overlaps {b:?}");
                }
            }
        }
    }

    #[test]
    fn plans_split_until_the_room_count_or_no_room_is_wide_enough() {
        for (requested, FloorPlan { rooms, walls, .. }) in requested_plans() {
            assert!(rooms.len() <= requested);
            if rooms.len() < requested {
                assert!(
                    rooms
                        .iter()
                        .all(|r| (r.x1 - r.x0).max(r.y1 - r.y0) < 2 * MIN_SIDE_DM),
                    "{} of {requested} rooms though one could still be split: {rooms:?}",
                    rooms.len()
                );
            }
            // Four outer walls and one per split.
            assert_eq!(walls.len(), 4 + rooms.len() - 1);
            for r in &rooms {
                assert!(
                    (r.x1 - r.x0).min(r.y1 - r.y0) >= MIN_SIDE_DM,
                    "{r:?} is narrower than {MIN_SIDE_DM} dm"
                );
            }
        }
    }

    #[test]
    fn every_room_edge_lies_on_a_wall_line() {
        for FloorPlan { rooms, walls, .. } in plans() {
            for r in &rooms {
                let edges = [
                    (false, r.y0, r.x0, r.x1),
                    (false, r.y1, r.x0, r.x1),
                    (true, r.x0, r.y0, r.y1),
                    (true, r.x1, r.y0, r.y1),
                ];
                for (vertical, at, lo, hi) in edges {
                    assert!(
                        walls.iter().any(|w| w.vertical == vertical
                            && w.at == at
                            && w.lo <= lo
                            && hi <= w.hi),
                        "{r:?}: no wall under its edge {vertical} {at} {lo}..{hi}"
                    );
                }
            }
        }
    }

    #[test]
    fn room_types_follow_size_and_shape() {
        for (seed, FloorPlan { rooms, .. }) in plans().into_iter().enumerate() {
            let mut rng = ChaCha8Rng::seed_from_u64(seed as u64);
            let types = room_types(&rooms, &mut rng);
            assert_eq!(types.len(), rooms.len());
            let count = |t: RoomType| types.iter().filter(|&&x| x == t).count();
            assert_eq!(count(RoomType::LivingRoom), 1, "{types:?}");
            assert_eq!(count(RoomType::Kitchen), 1, "{types:?}");
            assert!(count(RoomType::Bathroom) >= 1, "{types:?}");
            assert!(count(RoomType::Hallway) <= 1, "{types:?}");
            let largest = rooms.iter().map(Rect::area).max().unwrap_or_default();
            let smallest = rooms.iter().map(Rect::area).min().unwrap_or_default();
            for (r, t) in rooms.iter().zip(&types) {
                let (a, b) = (r.x1 - r.x0, r.y1 - r.y0);
                match t {
                    RoomType::LivingRoom => assert_eq!(r.area(), largest),
                    RoomType::Hallway => assert!(a.max(b) >= 2 * a.min(b), "{r:?}"),
                    _ => {}
                }
            }
            let smallest_type = rooms
                .iter()
                .zip(&types)
                .filter(|(r, _)| r.area() == smallest)
                .map(|(_, t)| *t);
            assert!(
                smallest_type.clone().any(|t| t == RoomType::Bathroom),
                "the smallest room is a {:?}",
                smallest_type.collect::<Vec<_>>()
            );
        }
    }

    #[test]
    fn structure_has_a_floor_and_a_ceiling_per_room_and_walls_up_to_the_ceiling() {
        let FloorPlan {
            rooms: rects,
            walls,
            ..
        } = &plans()[20];
        let rooms = rooms(rects, &vec![RoomType::Bedroom; rects.len()]);
        let parts = structure(&rooms, walls, [200, 200, 200], 2.6);
        let of = |kind| parts.iter().filter(move |p| p.kind == kind);
        assert_eq!(of(StructureKind::Floor).count(), rooms.len());
        assert_eq!(of(StructureKind::Ceiling).count(), rooms.len());
        // No door gaps yet: one piece per wall line, floor to ceiling.
        assert_eq!(of(StructureKind::Wall).count(), walls.len());
        for wall in of(StructureKind::Wall) {
            let b = wall.part.bounds;
            assert_eq!((b.min.z, b.max.z), (0.0, 2.6));
            assert!((b.size().x.min(b.size().y) - dm(WALL_DM)).abs() < 1e-4);
        }
        for (room, floor) in rooms.iter().zip(of(StructureKind::Floor)) {
            let b = floor.part.bounds;
            assert!(b.min.truncate().abs_diff_eq(room.min - 0.05, 1e-4));
            assert!(b.max.truncate().abs_diff_eq(room.max + 0.05, 1e-4));
            assert_eq!(b.max.z, 0.0);
        }
    }
}
