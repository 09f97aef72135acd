//! Seeded house generation, one module per stage:
//!
//! 1. [`plan`]: a footprint split recursively into rooms, typed by size and shape, and the
//!    walls, floors and ceilings built from that plan;
//! 2. [`doors`]: doors along a seeded spanning tree of room adjacencies (plus a few extra), and
//!    the floor each door's swing keeps clear;
//! 3. [`furnish`]: placing object templates in a room (against a wall, on a surface, around a
//!    table), retried until every room stays reachable;
//! 4. [`recipes`]: what each room type gets (a kitchen's fridge, stove and sink, ...);
//! 5. [`stairs`]: in a building of several storeys, the flight and stairwell joining them,
//!    placed before furnishing so furniture keeps off them.
//!
//! The plan is laid out in integer decimetres so adjacency tests are exact, and only
//! arithmetic (no transcendental functions) touches the seeded values, so a seed gives the same
//! house on every machine.

mod doors;
mod furnish;
mod plan;
mod recipes;
mod stairs;

use glam::Vec2;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::house::{Box3, House, Part};

/// Parameters of house generation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct HouseConfig {
    /// Fewest and most rooms of a house, `[fewest, most]` (fewest at least 4, most at most 16);
    /// each seed draws its count between them. Default [4, 10].
    pub room_count_range: [usize; 2],
    /// Floor-to-ceiling height, metres.
    pub wall_height_m: f32,
    /// Height of the ground floor in the world, metres (Habitat scenes rarely have it at 0).
    /// Default 0.
    pub floor_z_m: f32,
    /// Storeys stacked from the ground floor up, 1-3; each is its own house plan. Default 1.
    pub floors: u32,
    /// Floor-to-floor height of stacked storeys, metres: the wall height plus the slab between
    /// storeys. Default 3.0.
    pub storey_height_m: f32,
}

impl Default for HouseConfig {
    fn default() -> Self {
        Self {
            room_count_range: [4, 10],
            wall_height_m: 2.6,
            floor_z_m: 0.0,
            floors: 1,
            storey_height_m: 3.0,
        }
    }
}

impl HouseConfig {
    /// Refuses storeys that cannot be built, naming the `house.` key.
    pub fn validate(&self) -> Result<(), crate::SimError> {
        let bad = |field: &str, reason: String| {
            Err(crate::SimError::Config {
                field: format!("house.{field}"),
                reason,
            })
        };
        if !(self.floor_z_m.is_finite() && self.floor_z_m.abs() <= MAX_FLOOR_Z_M) {
            return bad(
                "floor_z_m",
                format!("is {}, not within ±{MAX_FLOOR_Z_M} m", self.floor_z_m),
            );
        }
        if !(1..=MAX_FLOORS).contains(&self.floors) {
            return bad(
                "floors",
                format!("is {}, not 1..={MAX_FLOORS}", self.floors),
            );
        }
        // The storey's floor slab is 0.1 m below its floor and its ceiling slab 0.1 m above
        // its walls: both must fit between two floors.
        if !(self.wall_height_m.is_finite()
            && self.wall_height_m >= 2.0
            && self.storey_height_m >= self.wall_height_m + 0.2)
        {
            return bad(
                "storey_height_m",
                format!(
                    "is {}, not at least house.wall_height_m ({}, itself at least 2 m) + 0.2 m of slabs",
                    self.storey_height_m, self.wall_height_m
                ),
            );
        }
        Ok(())
    }

    /// Houses with exactly `rooms` rooms (as long as the plan can be split that far).
    pub fn with_rooms(rooms: usize) -> Self {
        Self {
            room_count_range: [rooms, rooms],
            ..Self::default()
        }
    }
}

/// Most storeys a building has.
pub(crate) const MAX_FLOORS: u32 = 3;
/// The ground floor is at most this far from world z = 0, metres.
const MAX_FLOOR_Z_M: f32 = 100.0;

/// Decimetres of the plan grid to metres.
fn dm(v: i32) -> f32 {
    v as f32 / 10.0
}

impl House {
    /// The house for `seed` with the default [`HouseConfig`].
    pub fn generate(seed: u64) -> House {
        Self::generate_with(seed, &HouseConfig::default())
    }

    /// The house for `seed` with `config`: its ground floor.
    pub fn generate_with(seed: u64, config: &HouseConfig) -> House {
        Self::generate_storey(seed, 0, config)
    }

    /// Storey `floor` of the building for `seed`, at `config.floor_z_m` plus `floor` storey
    /// heights. The ground floor is the house of the seed itself (so a one-storey building is
    /// the house it always was); each storey above has its own plan from a seed mixed with
    /// its index.
    /// A building of several storeys has stairs: see [`stairs`].
    pub fn generate_storey(seed: u64, floor: u32, config: &HouseConfig) -> House {
        let plan_seed = |floor: u32| {
            if floor == 0 {
                seed
            } else {
                seed ^ u64::from(floor).wrapping_mul(0x9E37_79B9_7F4A_7C15)
            }
        };
        let mut layout = Layout::of(plan_seed(floor), config);
        if config.floors > 1 {
            let storeys: Vec<Layout> = (0..config.floors)
                .map(|f| Layout::of(plan_seed(f), config))
                .collect();
            let bare: Vec<_> = storeys
                .iter()
                .map(|s| (&s.house, s.keep_out.as_slice()))
                .collect();
            if let Some(well) = stairs::stairwell(&bare) {
                stairs::build(
                    &mut layout.house,
                    &mut layout.keep_out,
                    &well,
                    floor,
                    config.floors,
                    config.storey_height_m,
                );
            }
        }
        let mut house = layout.furnished();
        house.seed = seed;
        house.floor = floor;
        house.raised(config.floor_z_m + floor as f32 * config.storey_height_m)
    }
}

/// A storey's plan before furnishing: rooms, walls, slabs and doors, and the floor each
/// doorway keeps clear.
struct Layout {
    house: House,
    keep_out: Vec<doors::KeepOut>,
    footprint: plan::Rect,
}

impl Layout {
    /// The plan for `seed` with its floor at z = 0.
    fn of(seed: u64, config: &HouseConfig) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let [fewest, most] = config.room_count_range;
        let min_rooms = fewest.max(4);
        let room_count = rng.random_range(min_rooms..=most.max(min_rooms));
        let mut floor_plan = plan::split_plan(room_count, &mut rng);
        let types = plan::room_types(&floor_plan.rooms, &mut rng);
        let rooms = plan::rooms(&floor_plan.rooms, &types);
        let doors = doors::connect(&floor_plan.rooms, &mut floor_plan.walls, &mut rng);
        let wall_rgb = [
            [232, 228, 218],
            [226, 220, 200],
            [214, 226, 214],
            [214, 222, 234],
        ][rng.random_range(0..4)];
        let structure = plan::structure(&rooms, &floor_plan.walls, wall_rgb, config.wall_height_m);
        let mut house = House {
            seed,
            floor: 0,
            floor_z_m: 0.0,
            wall_height_m: config.wall_height_m,
            rooms,
            openings: Vec::new(),
            structure,
            objects: Vec::new(),
        };
        let keep_out = doors::place_doors(&mut house, &doors, &mut rng);
        Self {
            house,
            keep_out,
            footprint: floor_plan.footprint,
        }
    }

    fn furnished(&self) -> House {
        furnish::furnish_house(&self.house, &self.keep_out, self.footprint)
    }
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

/// Houses the stage tests check their invariants on: default seeds and the extremes of the
/// room count.
#[cfg(test)]
fn sample_houses() -> Vec<House> {
    let mut houses: Vec<House> = (0..10).map(House::generate).collect();
    for (seed, rooms) in [(100, 4), (101, 4), (200, 10), (201, 10), (300, 16)] {
        houses.push(House::generate_with(seed, &HouseConfig::with_rooms(rooms)));
    }
    houses
}

/// Whether two boxes overlap by more than `tolerance` along every axis.
#[cfg(test)]
fn overlap(a: &Box3, b: &Box3, tolerance: f32) -> bool {
    (a.min + tolerance).cmplt(b.max).all() && (b.min + tolerance).cmplt(a.max).all()
}

/// FNV-1a, 64 bits: a fingerprint of generated output that stays the same across Rust
/// releases (std's `DefaultHasher` promises no such thing).
pub(crate) fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_seed_gives_the_same_house_and_json() {
        let a = House::generate(42);
        let b = House::generate(42);
        assert_eq!(a, b);
        assert_eq!(a.to_json(), b.to_json());
        assert_ne!(a, House::generate(43));
        assert_eq!(House::from_json(&a.to_json()).unwrap(), a);
    }

    /// Guards every stage at once: a refactor that moves one random draw, reorders a loop or
    /// changes a float operation changes these houses (and every figure measured on them).
    /// The values are the houses `grapheqa sim topdown --json` wrote before the generator was
    /// split into stages.
    #[test]
    fn the_houses_of_seed_3_and_of_seed_5_with_8_rooms_are_pinned() {
        let seed_3 = House::generate(3).to_json();
        assert_eq!(
            fnv1a(seed_3.as_bytes()),
            0x349b_4127_8fec_0c53,
            "seed 3 changed"
        );
        let seed_5 = House::generate_with(5, &HouseConfig::with_rooms(8)).to_json();
        assert_eq!(
            fnv1a(seed_5.as_bytes()),
            0x3a07_c80d_52c3_b5fc,
            "seed 5 changed"
        );
    }

    #[test]
    fn houses_follow_their_config_and_their_catalog() {
        for seed in 0..6 {
            let house = House::generate(seed);
            assert!((4..=10).contains(&house.rooms.len()), "seed {seed}");
            assert!(
                house.objects.len() > 25,
                "seed {seed}: {}",
                house.objects.len()
            );
            // Ids, rooms and parts are consistent (the loader checks them).
            assert_eq!(House::from_json(&house.to_json()).unwrap(), house);
            for o in &house.objects {
                assert!(o.category.colours().contains(&o.colour), "{o:?}");
            }
        }
        for rooms in [4, 7, 10] {
            let house = House::generate_with(11, &HouseConfig::with_rooms(rooms));
            assert_eq!(house.rooms.len(), rooms);
            assert_eq!(house.seed, 11);
        }
        let tall = HouseConfig {
            wall_height_m: 3.0,
            ..HouseConfig::default()
        };
        let house = House::generate_with(2, &tall);
        assert_eq!(house.wall_height_m, 3.0);
        let top = house.structure.iter().map(|s| s.part.bounds.max.z);
        assert!((top.fold(0.0, f32::max) - 3.1).abs() < 1e-5);
    }

    /// Issue 18: a building of several storeys has one flight on every storey but the top and
    /// a stairwell behind a railing on the top one, over the same footprint; both are
    /// obstacles the agent cannot stand on, every room stays reachable, and a one-storey
    /// building has no stairs.
    #[test]
    fn storeys_are_joined_by_stairs_that_are_obstacles() {
        use crate::freespace::FreeSpace;
        use crate::house::{AGENT_RADIUS_M, StructureKind};
        use crate::render::{Renderer, STAIRS_ID};
        use crate::{BasePose, CameraConfig};

        let stairs_of = |house: &House| -> Vec<Box3> {
            house
                .structure
                .iter()
                .filter(|s| s.kind == StructureKind::Stairs)
                .map(|s| s.part.bounds)
                .collect()
        };
        assert!(stairs_of(&House::generate(3)).is_empty());
        let mut with_stairs = 0;
        for floors in [2, 3] {
            let config = HouseConfig {
                floors,
                ..HouseConfig::default()
            };
            for seed in 0..8 {
                let storeys: Vec<House> = (0..floors)
                    .map(|f| House::generate_storey(seed, f, &config))
                    .collect();
                let parts: Vec<_> = storeys.iter().map(&stairs_of).collect();
                if parts[0].is_empty() {
                    assert!(
                        parts.iter().all(Vec::is_empty),
                        "seed {seed}: stairs without a flight"
                    );
                    continue;
                }
                with_stairs += 1;
                let footprint =
                    |boxes: &[Box3]| boxes.iter().skip(1).fold(boxes[0], |a, b| a.union(b));
                let flight = footprint(&parts[0]);
                for (f, (storey, parts)) in storeys.iter().zip(&parts).enumerate() {
                    assert!(!parts.is_empty(), "seed {seed} storey {f} has no stairs");
                    let here = footprint(parts);
                    // Railings are on the open sides only, so compare within the flight.
                    assert!(
                        here.min
                            .truncate()
                            .cmpge(flight.min.truncate() - 1e-4)
                            .all()
                            && here
                                .max
                                .truncate()
                                .cmple(flight.max.truncate() + 1e-4)
                                .all(),
                        "seed {seed} storey {f}: {here:?} outside the flight {flight:?}"
                    );
                    let centre = flight.centre();
                    assert!(
                        !storey.is_free(centre.x, centre.y),
                        "seed {seed} storey {f}"
                    );
                    assert!(
                        FreeSpace::new(storey, AGENT_RADIUS_M).all_rooms_reachable(),
                        "seed {seed} storey {f}: a room is cut off"
                    );
                    let top = parts.iter().map(|b| b.max.z).fold(f32::MIN, f32::max);
                    let expected = if f + 1 < floors as usize {
                        config.storey_height_m
                    } else {
                        1.0
                    };
                    assert!(
                        (top - storey.floor_z_m - expected).abs() < 1e-3,
                        "seed {seed} storey {f}: stairs reach {top}"
                    );
                }
                // Looking at the flight from the nearest free pose shows it labelled `stairs`.
                let ground = &storeys[0];
                let centre = flight.centre().truncate();
                let route = ground.coverage_route();
                let near = route
                    .iter()
                    .min_by(|a, b| {
                        a.position()
                            .distance(centre)
                            .total_cmp(&b.position().distance(centre))
                    })
                    .unwrap();
                let to = centre - near.position();
                let pose = BasePose::new(near.x, near.y, to.y.atan2(to.x));
                let frame = Renderer::new(ground, CameraConfig::default())
                    .unwrap()
                    .render(pose);
                assert_eq!(
                    frame.labels.get(&STAIRS_ID).map(String::as_str),
                    Some("stairs")
                );
                assert!(frame.instance_ids.contains(&STAIRS_ID), "seed {seed}");
            }
        }
        assert!(
            with_stairs >= 10,
            "only {with_stairs} of 16 buildings have stairs"
        );
    }
}
