//! Seeded house generation, one module per stage:
//!
//! 1. [`plan`]: a footprint split recursively into rooms, typed by size and shape, and the
//!    walls, floors and ceilings built from that plan;
//! 2. [`doors`]: doors along a seeded spanning tree of room adjacencies (plus a few extra), and
//!    the floor each door's swing keeps clear;
//! 3. [`furnish`]: placing object templates in a room (against a wall, on a surface, around a
//!    table), retried until every room stays reachable;
//! 4. [`recipes`]: what each room type gets (a kitchen's fridge, stove and sink, ...).
//!
//! The plan is laid out in integer decimetres so adjacency tests are exact, and only
//! arithmetic (no transcendental functions) touches the seeded values, so a seed gives the same
//! house on every machine.

mod doors;
mod furnish;
mod plan;
mod recipes;

use glam::Vec2;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::house::{Box3, House, Part};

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
            min_rooms: 4,
            max_rooms: 10,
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
            min_rooms: rooms,
            max_rooms: rooms,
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
    pub fn generate_storey(seed: u64, floor: u32, config: &HouseConfig) -> House {
        let plan_seed = if floor == 0 {
            seed
        } else {
            seed ^ u64::from(floor).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        };
        let mut house = Self::generate_plan(plan_seed, config);
        house.seed = seed;
        house.floor = floor;
        house.raised(config.floor_z_m + floor as f32 * config.storey_height_m)
    }

    /// The house plan for `seed` with its floor at z = 0.
    fn generate_plan(seed: u64, config: &HouseConfig) -> House {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let min_rooms = config.min_rooms.max(4);
        let room_count = rng.random_range(min_rooms..=config.max_rooms.max(min_rooms));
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
        furnish::furnish_house(&house, &keep_out, floor_plan.footprint)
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
#[cfg(test)]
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
}
