//! Doors: which rooms share a wall long enough for a door, a seeded spanning tree over those
//! adjacencies (plus a few extra doors) so every room is reachable, and the door objects and
//! openings placed in the walls.

use glam::Vec2;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use super::plan::{Rect, WallLine};
use super::{dm, place_parts};
use crate::catalog::Category;
use crate::furniture;
use crate::house::{House, Object, Opening};

/// Door opening width, decimetres.
pub(super) const DOOR_DM: i32 = 9;

/// Two rooms sharing a wall stretch long enough for a door.
#[derive(Debug, Clone, Copy)]
pub(super) struct Adjacency {
    /// The room on the lower-coordinate side of the wall first.
    pub(super) rooms: [usize; 2],
    pub(super) vertical: bool,
    pub(super) at: i32,
    pub(super) lo: i32,
    pub(super) hi: i32,
}

pub(super) fn adjacencies(leaves: &[Rect]) -> Vec<Adjacency> {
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
pub(super) struct DoorSite {
    pub(super) adjacency: Adjacency,
    pub(super) start: i32,
    pub(super) on_tree: bool,
}

/// Joins every room: a seeded spanning tree over adjacencies plus a few extra doors.
pub(super) fn connect(
    leaves: &[Rect],
    walls: &mut [WallLine],
    rng: &mut ChaCha8Rng,
) -> Vec<DoorSite> {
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

/// Where a door's swing must stay clear, per room.
#[derive(Debug, Clone, Copy)]
pub(super) struct KeepOut {
    pub(super) room: u32,
    pub(super) min: Vec2,
    pub(super) max: Vec2,
}

/// Records openings and adds door objects (tree doors open, so every room stays reachable);
/// returns the floor areas by each opening that furniture must leave clear.
pub(super) fn place_doors(
    house: &mut House,
    sites: &[DoorSite],
    rng: &mut ChaCha8Rng,
) -> Vec<KeepOut> {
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

#[cfg(test)]
mod tests {
    use rand::SeedableRng;

    use super::*;
    use crate::generate::plan::split_plan;
    use crate::generate::{overlap, sample_houses};
    use crate::house::{Box3, ObjectState, StructureKind};

    /// Plans with their door sites, for several seeds and room counts.
    fn sited_plans() -> Vec<(Vec<Rect>, Vec<WallLine>, Vec<DoorSite>)> {
        let mut out = Vec::new();
        for seed in 0..12 {
            for rooms in 4..=16 {
                let mut rng = ChaCha8Rng::seed_from_u64(seed * 100 + rooms as u64);
                let plan = split_plan(rooms, &mut rng);
                let (leaves, mut walls) = (plan.rooms, plan.walls);
                let sites = connect(&leaves, &mut walls, &mut rng);
                out.push((leaves, walls, sites));
            }
        }
        out
    }

    #[test]
    fn adjacencies_are_exactly_the_shared_walls_long_enough_for_a_door() {
        for (leaves, _, _) in sited_plans() {
            let found = adjacencies(&leaves);
            // Reference: every ordered pair whose edges touch along a long enough stretch.
            let mut expected = 0;
            for (i, a) in leaves.iter().enumerate() {
                for (j, b) in leaves.iter().enumerate() {
                    let vertical = a.x1 == b.x0 && a.y0.max(b.y0) + DOOR_DM + 8 <= a.y1.min(b.y1);
                    let horizontal = a.y1 == b.y0 && a.x0.max(b.x0) + DOOR_DM + 8 <= a.x1.min(b.x1);
                    if vertical || horizontal {
                        expected += 1;
                        assert!(
                            found
                                .iter()
                                .any(|f| f.rooms == [i, j] && f.vertical == vertical),
                            "rooms {i} and {j} share a wall but have no adjacency"
                        );
                    }
                }
            }
            assert_eq!(found.len(), expected);
            for f in &found {
                let [a, b] = f.rooms.map(|r| leaves[r]);
                let (a_hi, b_lo, a_span, b_span) = if f.vertical {
                    (a.x1, b.x0, (a.y0, a.y1), (b.y0, b.y1))
                } else {
                    (a.y1, b.y0, (a.x0, a.x1), (b.x0, b.x1))
                };
                assert_eq!((a_hi, b_lo), (f.at, f.at), "{f:?}");
                for (lo, hi) in [a_span, b_span] {
                    assert!(lo <= f.lo && f.hi <= hi, "{f:?} leaves a room's side");
                }
            }
        }
    }

    /// The representative of `i`'s set in a union-find forest.
    fn root(parent: &[usize], mut i: usize) -> usize {
        while parent[i] != i {
            i = parent[i];
        }
        i
    }

    #[test]
    fn tree_doors_join_every_room_and_every_door_has_its_gap() {
        for (leaves, walls, sites) in sited_plans() {
            // Union-find over the tree doors.
            let mut parent: Vec<usize> = (0..leaves.len()).collect();
            let tree: Vec<&DoorSite> = sites.iter().filter(|s| s.on_tree).collect();
            assert_eq!(tree.len(), leaves.len() - 1, "{leaves:?}");
            for site in &tree {
                let [a, b] = site.adjacency.rooms;
                let (ra, rb) = (root(&parent, a), root(&parent, b));
                assert_ne!(ra, rb, "the tree has a cycle");
                parent[ra] = rb;
            }
            for site in &sites {
                let a = site.adjacency;
                assert!(
                    a.lo + 4 <= site.start && site.start + DOOR_DM <= a.hi - 4,
                    "{site:?}: the gap leaves the shared stretch"
                );
                let holding = walls
                    .iter()
                    .filter(|w| w.vertical == a.vertical && w.at == a.at)
                    .filter(|w| w.gaps.contains(&site.start))
                    .count();
                assert_eq!(holding, 1, "{site:?}");
            }
            let gaps: usize = walls.iter().map(|w| w.gaps.len()).sum();
            assert_eq!(gaps, sites.len());
        }
    }

    /// The wall an opening is cut through: whether it is vertical (runs along y).
    fn is_vertical(o: &Opening) -> bool {
        o.max.x - o.min.x < o.max.y - o.min.y
    }

    #[test]
    fn openings_sit_on_the_wall_their_two_rooms_share() {
        for house in sample_houses() {
            for o in &house.openings {
                let [a, b] = o.rooms.map(|r| &house.rooms[r as usize]);
                let (across, along) = if is_vertical(o) {
                    (
                        (a.max.x, o.min.x, o.max.x, b.min.x),
                        (o.min.y, o.max.y, a, b),
                    )
                } else {
                    (
                        (a.max.y, o.min.y, o.max.y, b.min.y),
                        (o.min.x, o.max.x, a, b),
                    )
                };
                let (a_face, o_lo, o_hi, b_face) = across;
                assert!(
                    (a_face - o_lo).abs() < 1e-4 && (o_hi - b_face).abs() < 1e-4,
                    "seed {}: {o:?} is not between rooms {:?}",
                    house.seed,
                    o.rooms
                );
                let (lo, hi, a, b) = along;
                assert!((hi - lo - dm(DOOR_DM)).abs() < 1e-4);
                let side = |r: &crate::house::Room| {
                    if is_vertical(o) {
                        (r.min.y, r.max.y)
                    } else {
                        (r.min.x, r.max.x)
                    }
                };
                for (r_lo, r_hi) in [side(a), side(b)] {
                    assert!(r_lo <= lo && hi <= r_hi, "seed {}: {o:?}", house.seed);
                }
            }
        }
    }

    #[test]
    fn each_opening_is_a_gap_in_the_wall_with_a_lintel_over_it() {
        for house in sample_houses() {
            let walls: Vec<&Box3> = house
                .structure
                .iter()
                .filter(|s| s.kind == StructureKind::Wall)
                .map(|s| &s.part.bounds)
                .collect();
            for o in &house.openings {
                let gap = Box3 {
                    min: o.min.extend(0.0),
                    max: o.max.extend(2.1),
                };
                assert!(
                    !walls.iter().any(|w| overlap(w, &gap, 1e-4)),
                    "seed {}: a wall blocks {o:?}",
                    house.seed
                );
                let lintel = walls.iter().any(|w| {
                    (w.min.z - 2.1).abs() < 1e-4
                        && w.min.truncate().cmple(o.min + 1e-4).all()
                        && w.max.truncate().cmpge(o.max - 1e-4).all()
                });
                assert!(lintel, "seed {}: no lintel over {o:?}", house.seed);
            }
        }
    }

    #[test]
    fn every_room_is_reachable_through_open_doorways() {
        for house in sample_houses() {
            let passable = |o: &&Opening| {
                o.door.is_none_or(|id| {
                    house.object(id).and_then(|d| d.state) == Some(ObjectState::Open)
                })
            };
            let mut reached = vec![false; house.rooms.len()];
            reached[0] = true;
            let mut changed = true;
            while changed {
                changed = false;
                for o in house.openings.iter().filter(passable) {
                    let [a, b] = o.rooms.map(|r| r as usize);
                    if reached[a] != reached[b] {
                        reached[a] = true;
                        reached[b] = true;
                        changed = true;
                    }
                }
            }
            assert!(
                reached.iter().all(|&r| r),
                "seed {}: {reached:?}",
                house.seed
            );
        }
    }

    #[test]
    fn door_objects_hang_in_their_opening() {
        for house in sample_houses() {
            let mut doors = 0;
            for o in &house.openings {
                let Some(id) = o.door else { continue };
                doors += 1;
                let door = house.object(id).unwrap();
                assert_eq!(door.category, Category::Door);
                assert_eq!(door.room, o.rooms[0]);
                let b = door.bounds();
                let c = b.centre().truncate();
                match door.state {
                    // Closed: the panel fills the gap in the wall.
                    Some(ObjectState::Closed) => {
                        assert!(c.cmpge(o.min).all() && c.cmple(o.max).all(), "{door:?}");
                    }
                    // Open: swung into one of the two rooms.
                    Some(ObjectState::Open) => {
                        let [a, b] = o.rooms.map(|r| &house.rooms[r as usize]);
                        assert!(a.contains(c) || b.contains(c), "{door:?}");
                    }
                    other => panic!("a door in state {other:?}"),
                }
                assert!(b.max.z < 2.1, "the door reaches the lintel: {b:?}");
            }
            assert_eq!(
                doors,
                house
                    .objects
                    .iter()
                    .filter(|o| o.category == Category::Door)
                    .count()
            );
        }
    }
}
