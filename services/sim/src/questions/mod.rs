//! A synthetic HM-EQA: per house, multiple-choice questions in HM-EQA's five categories with
//! answers taken from the ground truth, asked only about what the renderer shows from the
//! coverage route's viewpoints.

mod census;

use std::collections::{BTreeMap, BTreeSet};
use std::ops::RangeInclusive;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::camera::{BasePose, CameraConfig};
use crate::catalog::{Category, ColourName, RoomType};
use crate::dataset::{EqaQuestion, PADDING_CHOICE, StartPose, format_question};
use crate::environment::blocked_reason;
use crate::generate::HouseConfig;
use crate::house::{AGENT_RADIUS_M, House, Object, ObjectState};
use crate::render::Renderer;

pub use census::Census;

/// Question generation parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct QuestionConfig {
    /// Questions per house (fewer when the house offers fewer).
    pub per_house: usize,
    /// Camera of the visibility pass (small: it only decides what is seen).
    pub visibility_camera: CameraConfig,
    /// Pixels an object must cover in at least one visibility frame to be asked about.
    pub min_visible_pixels: u32,
}

impl Default for QuestionConfig {
    fn default() -> Self {
        Self {
            per_house: 10,
            visibility_camera: CameraConfig {
                resolution: [128, 96],
                ..CameraConfig::default()
            },
            min_visible_pixels: 12,
        }
    }
}

/// One house's questions and start pose.
#[derive(Debug, Clone, PartialEq)]
pub struct HouseQuestions {
    pub questions: Vec<EqaQuestion>,
    pub start: StartPose,
}

/// Colours closer than this in sRGB are near: offered as each other's distractors (blue and
/// dark blue, white and silver), still distinct names of the scene graph's palette.
const NEAR_COLOUR_DISTANCE: f32 = 105.0;

/// The colours near `c`, in palette order.
fn near_colours(c: ColourName) -> impl Iterator<Item = ColourName> {
    let distance = |a: [u8; 3], b: [u8; 3]| {
        (0..3)
            .map(|i| (f32::from(a[i]) - f32::from(b[i])).powi(2))
            .sum::<f32>()
            .sqrt()
    };
    ColourName::ALL
        .iter()
        .copied()
        .filter(move |&o| o != c && distance(o.rgb(), c.rgb()) < NEAR_COLOUR_DISTANCE)
}

/// Colours a person might confuse, so a colour does not tell two objects apart.
fn confusable(a: ColourName, b: ColourName) -> bool {
    a == b || near_colours(a).any(|n| n == b)
}

/// Categories whose colour is worth asking (not fixed by the category, not scenery).
fn colour_askable(category: Category) -> bool {
    category.colours().len() > 1 && !matches!(category, Category::Plant | Category::Door)
}

/// Categories counted in count questions.
const COUNTABLE: &[Category] = &[
    Category::Chair,
    Category::Pillow,
    Category::Cushion,
    Category::Cup,
    Category::Bottle,
    Category::Plant,
    Category::Picture,
    Category::Towel,
    Category::Nightstand,
    Category::Lamp,
    Category::Window,
];

/// Whether a person could take one category's name for the other's ("table" for a coffee
/// table, "tv" for a tv stand, "chair" for an office chair).
fn kin(a: Category, b: Category) -> bool {
    let (a, b) = (a.label(), b.label());
    a == b
        || b.ends_with(&format!(" {a}"))
        || b.starts_with(&format!("{a} "))
        || a.ends_with(&format!(" {b}"))
        || a.starts_with(&format!("{b} "))
}

/// Number words as HM-EQA writes them.
pub(crate) const NUMBER_WORDS: [&str; 11] = [
    "None", "One", "Two", "Three", "Four", "Five", "Six", "Seven", "Eight", "Nine", "Ten",
];

/// First letter upper case ("dark blue" -> "Dark blue").
fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_uppercase().collect::<String>() + c.as_str())
        .unwrap_or_default()
}

/// Which object ids are seen well enough from the coverage route's viewpoints: the most
/// pixels each covers in any one frame.
pub(crate) fn visible_pixels(house: &House, camera: &CameraConfig) -> BTreeMap<u32, u32> {
    let Ok(renderer) = Renderer::new(house, camera.clone()) else {
        return BTreeMap::new();
    };
    let route = house.coverage_route();
    // The in-place turns: consecutive poses at one spot.
    let views: Vec<BasePose> = route
        .windows(2)
        .filter(|w| w[0].position() == w[1].position())
        .map(|w| w[1])
        .collect();
    let mut best = BTreeMap::new();
    for pose in views {
        let frame = renderer.render(pose);
        let mut counts: BTreeMap<u32, u32> = BTreeMap::new();
        for &id in &frame.instance_ids {
            *counts.entry(id).or_default() += 1;
        }
        for (id, n) in counts {
            let e = best.entry(id).or_insert(0);
            *e = (*e).max(n);
        }
    }
    best
}

/// The largest count asked; the census decides which counts up to it each question offers.
const MAX_COUNT: usize = 3;

/// HM-EQA's five categories, as its `label` column spells them, in the order the generator
/// draws from them.
const LABELS: [&str; 5] = ["identification", "count", "existence", "state", "location"];

/// A question a storey could ask, with its answer, before any is kept: what the census counts
/// over reference houses and the generator draws from. Its distractors come from the census.
pub(crate) struct Draft {
    label: &'static str,
    question: String,
    answer: String,
    /// Answers this house rules out as distractors: the room types holding another object the
    /// name could be taken for ("In the kitchen" for the red chair beside a blue one there).
    taken: Vec<String>,
}

impl Draft {
    fn new(label: &'static str, question: String, answer: impl Into<String>) -> Self {
        Self {
            label,
            question,
            answer: answer.into(),
            taken: Vec::new(),
        }
    }
}

/// Every question `house` could ask about what the coverage route's views show well enough
/// (`config`'s visibility pass), in a fixed order.
pub(crate) fn drafts(house: &House, config: &QuestionConfig) -> Vec<Draft> {
    let visible = visible_pixels(house, &config.visibility_camera)
        .into_iter()
        .filter(|&(_, n)| n >= config.min_visible_pixels)
        .map(|(id, _)| id)
        .collect();
    let asker = Asker { house, visible };
    let mut out = asker.identification();
    out.extend(asker.count());
    out.extend(asker.existence());
    out.extend(asker.state());
    out.extend(asker.location());
    out
}

struct Asker<'a> {
    house: &'a House,
    visible: BTreeSet<u32>,
}

/// `n` of `items` in random order (all of them when there are fewer).
fn pick<T>(rng: &mut ChaCha8Rng, mut items: Vec<T>, n: usize) -> Vec<T> {
    let mut out = Vec::new();
    while out.len() < n && !items.is_empty() {
        out.push(items.swap_remove(rng.random_range(0..items.len())));
    }
    out
}

fn article(category: Category) -> &'static str {
    if category.label().starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

fn yes_no(yes: bool) -> &'static str {
    if yes { "Yes" } else { "No" }
}

impl Asker<'_> {
    fn room_type_unique(&self, t: RoomType) -> bool {
        self.house.rooms_of(t).count() == 1
    }

    fn room_type(&self, o: &Object) -> RoomType {
        self.house.rooms[o.room as usize].room_type
    }

    /// "the couch" (unique in the house) or "the lamp in the bedroom" (unique there, and the
    /// only bedroom), else nothing: every question names exactly one object.
    fn refer(&self, o: &Object) -> Option<String> {
        let same = |p: &&Object| kin(p.category, o.category);
        if self.house.objects.iter().filter(same).count() == 1 {
            return Some(format!("the {}", o.category));
        }
        let t = self.room_type(o);
        let in_room = self.house.objects_in(o.room).filter(same).count();
        (self.room_type_unique(t) && in_room == 1).then(|| format!("the {} in the {t}", o.category))
    }

    fn seen(&self, o: &Object) -> bool {
        self.visible.contains(&o.id)
    }

    /// The colour of a named object, and what rests on a support when everything on it is
    /// one category and seen.
    fn identification(&self) -> Vec<Draft> {
        let mut out = Vec::new();
        for o in &self.house.objects {
            if !self.seen(o) || !colour_askable(o.category) {
                continue;
            }
            if let Some(name) = self.refer(o) {
                let answer = capitalised(o.colour.label());
                out.push(Draft::new(
                    "identification",
                    format!("What color is {name}?"),
                    answer,
                ));
            }
        }
        for support in &self.house.objects {
            let on: Vec<&Object> = self
                .house
                .objects
                .iter()
                .filter(|o| o.support == Some(support.id))
                .collect();
            let kinds: BTreeSet<Category> = on.iter().map(|o| o.category).collect();
            if kinds.len() != 1 || !on.iter().all(|o| self.seen(o)) || !self.seen(support) {
                continue;
            }
            let (Some(name), Some(&kind)) = (self.refer(support), kinds.iter().next()) else {
                continue;
            };
            let answer = capitalised(&format!("{} {kind}", article(kind)));
            out.push(Draft::new(
                "identification",
                format!("What is on {name}?"),
                answer,
            ));
        }
        out
    }

    /// Counts up to [`MAX_COUNT`] of what the room type may hold (zero included), when every
    /// one is seen and nothing of a kindred name is there.
    fn count(&self) -> Vec<Draft> {
        let mut out = Vec::new();
        for room in &self.house.rooms {
            if !self.room_type_unique(room.room_type) {
                continue;
            }
            for &category in COUNTABLE {
                let here: Vec<&Object> = self
                    .house
                    .objects_in(room.id)
                    .filter(|o| o.category == category)
                    .collect();
                let n = here.len();
                let kin_here = self
                    .house
                    .objects_in(room.id)
                    .any(|o| o.category != category && kin(o.category, category));
                let plausible =
                    category == Category::Window || room.room_type.contents().contains(&category);
                if n > MAX_COUNT || kin_here || !plausible || !here.iter().all(|o| self.seen(o)) {
                    continue;
                }
                let question = format!(
                    "How many {} are there in the {}?",
                    category.plural(),
                    room.room_type
                );
                out.push(Draft::new("count", question, NUMBER_WORDS[n]));
            }
        }
        out
    }

    /// Whether a room holds something its type may or may not hold (staples left out).
    fn existence(&self) -> Vec<Draft> {
        let mut out = Vec::new();
        for room in &self.house.rooms {
            if !self.room_type_unique(room.room_type) {
                continue;
            }
            let here: BTreeSet<Category> =
                self.house.objects_in(room.id).map(|o| o.category).collect();
            for &category in room.room_type.contents() {
                if room.room_type.staples().contains(&category) {
                    continue;
                }
                let present = here.contains(&category);
                // "Is there a table?" beside a coffee table has no clear answer.
                if !present && here.iter().any(|&c| kin(c, category)) {
                    continue;
                }
                let seen = self
                    .house
                    .objects_in(room.id)
                    .any(|o| o.category == category && self.seen(o));
                if present && !seen {
                    continue;
                }
                let question = format!(
                    "Is there {} {category} in the {}?",
                    article(category),
                    room.room_type
                );
                out.push(Draft::new("existence", question, yes_no(present)));
            }
        }
        out
    }

    /// Whether a named lamp, appliance or door is on or open.
    fn state(&self) -> Vec<Draft> {
        let mut out = Vec::new();
        for o in &self.house.objects {
            let Some(state) = o.state else { continue };
            if !self.seen(o) {
                continue;
            }
            let name = if o.category == Category::Door {
                let Some(opening) = self.house.openings.iter().find(|p| p.door == Some(o.id))
                else {
                    continue;
                };
                let [a, b] = opening
                    .rooms
                    .map(|r| self.house.rooms[r as usize].room_type);
                let same_pair = self
                    .house
                    .openings
                    .iter()
                    .filter(|p| p.door.is_some())
                    .filter(|p| {
                        let t = p.rooms.map(|r| self.house.rooms[r as usize].room_type);
                        t == [a, b] || t == [b, a]
                    })
                    .count();
                if a == b
                    || same_pair != 1
                    || !self.room_type_unique(a)
                    || !self.room_type_unique(b)
                {
                    continue;
                }
                format!("the door between the {a} and the {b}")
            } else {
                let Some(name) = self.refer(o) else { continue };
                name
            };
            let question = match state {
                ObjectState::On | ObjectState::Off => format!("Is {name} turned on?"),
                ObjectState::Open | ObjectState::Closed => format!("Is {name} open?"),
            };
            let yes = matches!(state, ObjectState::On | ObjectState::Open);
            out.push(Draft::new("state", question, yes_no(yes)));
        }
        out
    }

    /// The room type of an object named by its category, or by its colour when that tells it
    /// from every other of its kind.
    fn location(&self) -> Vec<Draft> {
        let mut out = Vec::new();
        for o in &self.house.objects {
            if !self.seen(o) || matches!(o.category, Category::Door | Category::Window) {
                continue;
            }
            let same_kind = |p: &&Object| kin(p.category, o.category);
            let name = if self.house.objects.iter().filter(same_kind).count() == 1 {
                format!("the {}", o.category)
            } else if self
                .house
                .objects
                .iter()
                .filter(|p| kin(p.category, o.category) && p.colour == o.colour)
                .count()
                == 1
                && self
                    .house
                    .objects
                    .iter()
                    .filter(same_kind)
                    .all(|p| p.id == o.id || !confusable(p.colour, o.colour))
            {
                format!("the {} {}", o.colour, o.category)
            } else {
                continue;
            };
            let here = self.room_type(o);
            let taken: BTreeSet<String> = self
                .house
                .objects
                .iter()
                .filter(same_kind)
                .map(|p| self.room_type(p))
                .filter(|&t| t != here)
                .map(|t| format!("In the {t}"))
                .collect();
            out.push(Draft {
                taken: taken.into_iter().collect(),
                ..Draft::new(
                    "location",
                    format!("Where is {name}?"),
                    format!("In the {here}"),
                )
            });
        }
        out
    }
}

/// Lays out a question as HM-EQA does: padded to four choices, the answer at a random
/// position.
fn finish(
    house: &House,
    rng: &mut ChaCha8Rng,
    draft: Draft,
    wrong: Vec<String>,
) -> Option<EqaQuestion> {
    let mut choices: Vec<String> = vec![draft.answer.clone()];
    choices.extend(wrong);
    while choices.len() < 4 {
        choices.push(PADDING_CHOICE.into());
    }
    for i in (1..choices.len()).rev() {
        choices.swap(i, rng.random_range(0..=i));
    }
    let index = choices.iter().position(|c| *c == draft.answer)?;
    Some(EqaQuestion {
        scene: house.scene_name(),
        floor: house.floor,
        question_formatted: format_question(&draft.question, &choices),
        question: draft.question,
        choices,
        answer: char::from(b'A' + index as u8).to_string(),
        label: draft.label.into(),
    })
}

/// Storeys generated at once by [`storey_questions`]: enough to keep every core busy, few
/// enough that a thousand-house range never holds many houses.
const STOREYS_AT_ONCE: usize = 16;

/// Every storey of each seed's building, seed by seed and the ground floor first, with its
/// questions: the one enumeration of the synthetic benchmark, so `grapheqa sim questions`, the
/// `synth:` datasets and `grapheqa demo` ask the same questions in the same order. The
/// census of houses built with `house` is taken once for all of them; the storeys are made
/// [`STOREYS_AT_ONCE`] at a time on every core (each is seeded by its own house, so the
/// result does not depend on the threads).
pub fn storey_questions(
    seeds: RangeInclusive<u64>,
    house: &HouseConfig,
    config: &QuestionConfig,
) -> impl Iterator<Item = (House, HouseQuestions)> + use<> {
    let census = Census::of(house, config);
    let (house, config) = (house.clone(), config.clone());
    let floors = house.floors;
    let storeys: Vec<(u64, u32)> = seeds
        .flat_map(|seed| (0..floors).map(move |floor| (seed, floor)))
        .collect();
    let chunks: Vec<Vec<(u64, u32)>> = storeys.chunks(STOREYS_AT_ONCE).map(<[_]>::to_vec).collect();
    chunks.into_iter().flat_map(move |chunk| {
        chunk
            .into_par_iter()
            .map(|(seed, floor)| {
                let storey = House::generate_storey(seed, floor, &house);
                let questions = generate_questions(&storey, &census, &config);
                (storey, questions)
            })
            .collect::<Vec<_>>()
    })
}

/// Questions for `house`, deterministically from the house seed: of its [`drafts`], each kept
/// with the chance the `census` of houses built like this one gives its answer, so that every
/// option of every wording is right equally often, and offered with the census's distractors;
/// then drawn round-robin, first up to a fifth of the questions from each category, the rest
/// from location and identification (HM-EQA's largest categories are location and existence;
/// existence, state and count run out first here).
pub fn generate_questions(
    house: &House,
    census: &Census,
    config: &QuestionConfig,
) -> HouseQuestions {
    // Each storey draws its own questions (the ground floor's are those of the house).
    let mut rng = ChaCha8Rng::seed_from_u64(house.seed ^ 0x5EED ^ (u64::from(house.floor) << 32));
    let mut pools: [Vec<(Draft, Vec<String>)>; LABELS.len()] = Default::default();
    for draft in drafts(house, config) {
        let Some((keep, options)) = census.balance(&draft) else {
            continue;
        };
        if rng.random::<f64>() >= keep {
            continue;
        }
        let others = options
            .into_iter()
            .filter(|o| *o != draft.answer)
            .map(str::to_owned)
            .collect();
        let wrong = pick(&mut rng, others, 3);
        if let Some(pool) = LABELS.iter().position(|l| *l == draft.label) {
            pools[pool].push((draft, wrong));
        }
    }
    for pool in &mut pools {
        for i in (1..pool.len()).rev() {
            pool.swap(i, rng.random_range(0..=i));
        }
    }
    let share = config.per_house.div_ceil(LABELS.len());
    let fillers = ["location", "identification"];
    let mut drawn = Vec::new();
    for round in 0.. {
        let before = drawn.len();
        for (label, pool) in LABELS.iter().zip(&mut pools) {
            if drawn.len() < config.per_house && (round < share || fillers.contains(label)) {
                drawn.extend(pool.pop());
            }
        }
        if drawn.len() == before {
            break;
        }
    }
    let questions = drawn
        .into_iter()
        .filter_map(|(draft, wrong)| finish(house, &mut rng, draft, wrong))
        .collect();
    let yaw = rng.random_range(0..4) as f32 * std::f32::consts::FRAC_PI_2;
    let start = playable_start(house, yaw).unwrap_or_else(|| {
        // No pose of the route is playable (no room has free floor): the house's origin, as
        // before; `every_start_of_a_thousand_houses_passes_the_environments_check` guards
        // that generated houses never get here.
        start_pose(house, BasePose::new(0.0, 0.0, yaw))
    });
    HouseQuestions { questions, start }
}

/// The start row of `house` at `pose` (its yaw wrapped), on this storey's floor.
fn start_pose(house: &House, pose: BasePose) -> StartPose {
    let mut start = StartPose::from_base_pose(
        format!("{}_{}", house.scene_name(), house.floor),
        BasePose::new(pose.x, pose.y, crate::freespace::wrap_angle(pose.yaw_rad)),
    );
    // Habitat's y is up: the start stands on this storey's floor.
    start.init_y = f64::from(house.floor_z_m);
    start
}

/// How far, metres, a start may be moved off a route pose the environment refuses.
const START_NUDGES_M: [f32; 3] = [0.01, 0.02, 0.05];

/// The start of `house`'s questions, facing `yaw_rad`: the coverage route's first pose, or
/// the nearest point a few centimetres off it ([`START_NUDGES_M`], eight directions), or else
/// the same for the route's next poses — the first that the environment's own check
/// ([`blocked_reason`], at the default agent radius) accepts as the episode sends it. The
/// route's cells are free by a hair (0.18000007 m from a wall for a 0.18 m radius), and the
/// start row's micrometre rounding (`StartPose::base_pose`) moved 2–7 % of them into the
/// radius, which made every episode of those houses fail when the first pose was taken
/// unchecked; some houses' routes never leave that one cell (house 64). On `house`'s storey
/// (the route never leaves it) and clear of walls, stairs and furniture; `None` when no
/// candidate passes.
pub(crate) fn playable_start(house: &House, yaw_rad: f32) -> Option<StartPose> {
    let directions = (0..8).map(|k| {
        let angle = k as f32 * std::f32::consts::FRAC_PI_4;
        glam::Vec2::new(angle.cos(), angle.sin())
    });
    let offsets: Vec<glam::Vec2> = std::iter::once(glam::Vec2::ZERO)
        .chain(
            START_NUDGES_M
                .iter()
                .flat_map(|&r| directions.clone().map(move |d| d * r)),
        )
        .collect();
    house
        .coverage_route()
        .into_iter()
        .flat_map(|p| {
            offsets
                .iter()
                .map(move |o| BasePose::new(p.x + o.x, p.y + o.y, yaw_rad))
        })
        .map(|pose| start_pose(house, pose))
        .find(|start| blocked_reason(house, start.base_pose().position(), AGENT_RADIUS_M).is_none())
}

#[cfg(test)]
mod tests;
