//! How often the generator's rooms hold each category, counted over reference houses built
//! with the settings the simulator serves. Existence and location questions are kept with the
//! chance that makes their answers independent of the words they are asked in, so even a
//! prior that knew the recipes would only guess.
//!
//! Counting takes 200 houses, so the census of the configurations the project asks questions
//! in (the default house and its two-storey building, `--floors 2`) is committed as data
//! (`census/*.json`) and read back when the configuration matches; any other configuration is
//! counted. The test `the_committed_censuses_are_the_generators` recounts them and compares
//! the bytes; after a change to the generator, rewrite them with
//! `GRAPHEQA_BLESS=1 cargo test -p grapheqa-sim committed_censuses`.

use std::collections::BTreeMap;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::catalog::{Category, RoomType};
use crate::generate::HouseConfig;
use crate::house::House;

/// Reference houses counted: a room type seen in a third of them still has ~70 rooms, enough
/// to know a 50 % presence to ±6 points.
const REFERENCE_HOUSES: u64 = 200;

/// The first reference seed, far from the seeds benchmarks use.
const REFERENCE_SEED: u64 = 1 << 40;

/// Room types a location answer is drawn from hold the category at least this share as often
/// as the room type that holds it most (a chair in a bathroom is no fair answer).
const LOCATION_SHARE: f64 = 0.25;

/// Room and category counts of the reference houses.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Census {
    /// Rooms counted, per type.
    rooms: BTreeMap<RoomType, u32>,
    /// Per room type, the rooms that hold at least one object of a category.
    holding: BTreeMap<RoomType, BTreeMap<Category, u32>>,
}

/// The committed censuses: (configuration, its census as [`Census::to_json`] writes it, the
/// file's name under `census/`).
fn committed() -> [(HouseConfig, &'static str, &'static str); 2] {
    [
        (
            HouseConfig::default(),
            include_str!("census/default.json"),
            "default.json",
        ),
        (
            HouseConfig {
                floors: 2,
                ..HouseConfig::default()
            },
            include_str!("census/two_storeys.json"),
            "two_storeys.json",
        ),
    ]
}

impl Census {
    /// The census of houses generated with `config`: the committed one when `config` is one
    /// of theirs, else counted (200 houses, seconds).
    pub fn of(config: &HouseConfig) -> Self {
        committed()
            .into_iter()
            .find(|(c, _, _)| c == config)
            .and_then(|(_, json, _)| serde_json::from_str(json).ok())
            .unwrap_or_else(|| Self::count(config))
    }

    /// The census as committed: pretty JSON, keys in the vocabulary's order, a final newline.
    pub fn to_json(&self) -> String {
        let mut json = serde_json::to_string_pretty(self).unwrap_or_default();
        json.push('\n');
        json
    }

    /// Counts the reference houses of `config`.
    fn count(config: &HouseConfig) -> Self {
        let houses: Vec<House> = (REFERENCE_SEED..REFERENCE_SEED + REFERENCE_HOUSES)
            .into_par_iter()
            .map(|seed| House::generate_with(seed, config))
            .collect();
        let mut census = Self {
            rooms: BTreeMap::new(),
            holding: BTreeMap::new(),
        };
        for house in &houses {
            for room in &house.rooms {
                *census.rooms.entry(room.room_type).or_default() += 1;
                let mut held: Vec<Category> =
                    house.objects_in(room.id).map(|o| o.category).collect();
                held.sort();
                held.dedup();
                let holding = census.holding.entry(room.room_type).or_default();
                for category in held {
                    *holding.entry(category).or_default() += 1;
                }
            }
        }
        census
    }

    fn holding(&self, room_type: RoomType, category: Category) -> u32 {
        self.holding
            .get(&room_type)
            .and_then(|held| held.get(&category))
            .copied()
            .unwrap_or(0)
    }

    /// The share of rooms of `room_type` that hold a `category`.
    fn presence(&self, room_type: RoomType, category: Category) -> f64 {
        match self.rooms.get(&room_type) {
            Some(&n) if n > 0 => f64::from(self.holding(room_type, category)) / f64::from(n),
            _ => 0.0,
        }
    }

    /// The chance to keep an existence question about `category` in `room_type` whose answer
    /// is `present`, so that yes and no are equally likely for every pair (zero when the pair
    /// is always or never so).
    pub(super) fn keep_existence(
        &self,
        room_type: RoomType,
        category: Category,
        present: bool,
    ) -> f64 {
        let p = self.presence(room_type, category);
        if p <= 0.0 || p >= 1.0 {
            return 0.0;
        }
        let keep = if present {
            (1.0 - p) / p
        } else {
            p / (1.0 - p)
        };
        keep.min(1.0)
    }

    /// The room types a `category` is asked to be found in: those that hold it often enough.
    pub(super) fn location_types(&self, category: Category) -> Vec<RoomType> {
        let most = RoomType::ALL
            .iter()
            .map(|&t| self.holding(t, category))
            .max()
            .unwrap_or(0);
        RoomType::ALL
            .iter()
            .copied()
            .filter(|&t| {
                t.contents().contains(&category)
                    && most > 0
                    && f64::from(self.holding(t, category)) >= LOCATION_SHARE * f64::from(most)
            })
            .collect()
    }

    /// The chance to keep a location question whose answer is `room_type`, so that every room
    /// type of [`Self::location_types`] is the answer equally often for `category`.
    pub(super) fn keep_location(&self, room_type: RoomType, category: Category) -> f64 {
        let types = self.location_types(category);
        if !types.contains(&room_type) {
            return 0.0;
        }
        let least = types
            .iter()
            .map(|&t| self.holding(t, category))
            .min()
            .unwrap_or(0);
        f64::from(least) / f64::from(self.holding(room_type, category))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A change to the generator that moves a count fails here, not as shifted question
    /// balances far away; `GRAPHEQA_BLESS=1` rewrites the files from the recount instead.
    #[test]
    fn the_committed_censuses_are_the_generators() {
        let bless = std::env::var_os("GRAPHEQA_BLESS").is_some_and(|v| v == "1");
        for (config, json, file) in committed() {
            let counted = Census::count(&config).to_json();
            if bless {
                let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("src/questions/census")
                    .join(file);
                std::fs::write(&path, &counted).expect("writes the census");
            } else {
                assert!(
                    counted == json,
                    "census/{file} is not the census of {config:?}; if the generator changed \
                     on purpose, rewrite it with \
                     `GRAPHEQA_BLESS=1 cargo test -p grapheqa-sim committed_censuses`"
                );
            }
            assert_eq!(
                Census::of(&config),
                serde_json::from_str::<Census>(&counted).expect("reads back"),
                "{file}"
            );
        }
    }

    /// Only a matching configuration takes a committed census: four-room houses have no
    /// census of their own on disk, and theirs is not the default's.
    #[test]
    fn another_configuration_is_counted() {
        let four = Census::of(&HouseConfig::with_rooms(4));
        assert_ne!(four, Census::of(&HouseConfig::default()));
        assert_ne!(four.rooms, Census::of(&HouseConfig::default()).rooms);
    }
}
