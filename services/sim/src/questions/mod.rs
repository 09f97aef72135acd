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

/// How often an object of `category` is on or open, as the house generator draws states
/// (doors: 333 of 359 open over houses 100..199, most doors standing open on the room tree).
fn yes_share(category: Category) -> f64 {
    match category {
        Category::Refrigerator => 0.3,
        Category::Cabinet => 0.35,
        Category::Door => 333.0 / 359.0,
        _ => 0.5,
    }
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

/// The largest count asked: every count question offers `None`, `One`, `Two` and `Three`.
const MAX_COUNT: usize = 3;

/// How often each count is drawn, so that each is asked equally often: the inverse of how
/// often a house offers a count question with that answer (measured over houses 50..149:
/// always for none and one, 95 % for two, 39 % for three).
const COUNT_DRAW_WEIGHTS: [f64; MAX_COUNT + 1] = [1.0, 1.0, 1.05, 2.5];

struct Asker<'a> {
    house: &'a House,
    census: &'a Census,
    visible: BTreeSet<u32>,
    rng: ChaCha8Rng,
}

/// A question before its choices are shuffled: the right answer and the distractors offered.
struct Draft {
    label: &'static str,
    question: String,
    answer: String,
    wrong: Vec<String>,
    /// The value the draw balances over (0 yes / 1 no; the count), for pools drawn stratified.
    stratum: usize,
}

/// Yes and no drawn equally often.
const YES_NO: [f64; 2] = [1.0, 1.0];

/// One category's candidates. A stratified pool is drawn value first (yes or no, the count),
/// uniformly and whatever the house offers, so its answers carry no prior; a draw whose value
/// the house lacks is lost rather than retried, since a retry would favour common values.
struct Pool {
    drafts: Vec<Draft>,
    /// How often each stratum is drawn (empty: the pool is drawn in order).
    weights: &'static [f64],
    draws_left: usize,
}

impl Pool {
    fn plain(drafts: Vec<Draft>) -> Self {
        Self {
            drafts,
            weights: &[],
            draws_left: usize::MAX,
        }
    }

    fn stratified(drafts: Vec<Draft>, weights: &'static [f64], draws: usize) -> Self {
        Self {
            drafts,
            weights,
            draws_left: draws,
        }
    }

    fn open(&self) -> bool {
        self.draws_left > 0 && !self.drafts.is_empty()
    }

    /// The next candidate not asked yet, or none when this draw's value is missing.
    fn draw(&mut self, rng: &mut ChaCha8Rng, asked: &BTreeSet<String>) -> Option<Draft> {
        self.drafts.retain(|d| !asked.contains(&d.question));
        if !self.open() {
            return None;
        }
        self.draws_left -= 1;
        let stratum = if self.weights.is_empty() {
            0
        } else {
            let mut x = rng.random_range(0.0..self.weights.iter().sum::<f64>());
            self.weights
                .iter()
                .position(|&w| {
                    x -= w;
                    x < 0.0
                })
                .unwrap_or(self.weights.len() - 1)
        };
        let i = self.drafts.iter().rposition(|d| d.stratum == stratum)?;
        Some(self.drafts.remove(i))
    }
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

    fn yes_no(&self, label: &'static str, question: String, yes: bool) -> Draft {
        let (answer, wrong) = if yes { ("Yes", "No") } else { ("No", "Yes") };
        Draft {
            label,
            question,
            answer: answer.into(),
            wrong: vec![wrong.into()],
            stratum: usize::from(!yes),
        }
    }

    /// Up to three other colours this category comes in, a random subset: every colour of
    /// the category is drawn equally often, so given the options each is equally likely the
    /// answer. Near colours are offered whenever the category has them (blue and dark blue
    /// couches, white and silver fridges).
    fn colour_distractors(&mut self, category: Category, answer: ColourName) -> Vec<String> {
        let others = category
            .colours()
            .iter()
            .copied()
            .filter(|&c| c != answer)
            .collect();
        pick(&mut self.rng, others, 3)
            .into_iter()
            .map(|c| capitalised(c.label()))
            .collect()
    }

    fn identification(&mut self) -> Vec<Draft> {
        let mut out = Vec::new();
        for o in &self.house.objects {
            if !self.seen(o) || !colour_askable(o.category) {
                continue;
            }
            if let Some(name) = self.refer(o) {
                let wrong = self.colour_distractors(o.category, o.colour);
                out.push(Draft {
                    label: "identification",
                    question: format!("What color is {name}?"),
                    answer: capitalised(o.colour.label()),
                    wrong,
                    stratum: 0,
                });
            }
        }
        // What rests on a support, when everything on it is one category and seen; the
        // distractors are other things that rest on that kind of furniture.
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
            let others: Vec<Category> = Category::ALL
                .iter()
                .copied()
                .filter(|&c| c != kind && c.rests_on().contains(&support.category))
                .collect();
            if others.is_empty() {
                continue;
            }
            let wrong = pick(&mut self.rng, others, 3)
                .into_iter()
                .map(|c| capitalised(&format!("{} {c}", article(c))))
                .collect();
            out.push(Draft {
                label: "identification",
                question: format!("What is on {name}?"),
                answer: capitalised(&format!("{} {kind}", article(kind))),
                wrong,
                stratum: 0,
            });
        }
        out
    }

    /// Counts up to three of what the room type may hold (zero included), each offered with
    /// the other three values.
    fn count(&mut self) -> Vec<Draft> {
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
                let wrong = (0..=MAX_COUNT)
                    .filter(|&k| k != n)
                    .map(|k| NUMBER_WORDS[k].to_owned())
                    .collect();
                out.push(Draft {
                    label: "count",
                    question: format!(
                        "How many {} are there in the {}?",
                        category.plural(),
                        room.room_type
                    ),
                    answer: NUMBER_WORDS[n].into(),
                    wrong,
                    stratum: n,
                });
            }
        }
        out
    }

    /// Whether a room holds something its type may or may not hold (staples left out), kept
    /// with the chance that makes yes and no equally likely for that room type and category.
    fn existence(&mut self) -> Vec<Draft> {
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
                let keep = self
                    .census
                    .keep_existence(room.room_type, category, present);
                if self.rng.random::<f64>() >= keep {
                    continue;
                }
                let question = format!(
                    "Is there {} {category} in the {}?",
                    article(category),
                    room.room_type
                );
                out.push(self.yes_no("existence", question, present));
            }
        }
        out
    }

    fn state(&mut self) -> Vec<Draft> {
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
            // Kept with the chance that makes yes and no equally likely for the category.
            let p = yes_share(o.category);
            let keep = if yes { (1.0 - p) / p } else { p / (1.0 - p) };
            if self.rng.random::<f64>() < keep {
                out.push(self.yes_no("state", question, yes));
            }
        }
        out
    }

    fn location(&mut self) -> Vec<Draft> {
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
            // Every room type that often holds one is the answer equally often.
            if self.rng.random::<f64>() >= self.census.keep_location(here, o.category) {
                continue;
            }
            // Room types that often hold one of these but in this house do not.
            let others: Vec<RoomType> = self
                .census
                .location_types(o.category)
                .into_iter()
                .filter(|&t| t != here)
                .filter(|&t| {
                    !self
                        .house
                        .objects
                        .iter()
                        .any(|p| kin(p.category, o.category) && self.room_type(p) == t)
                })
                .collect();
            if others.len() < 2 {
                continue;
            }
            let wrong = pick(&mut self.rng, others, 3)
                .into_iter()
                .map(|t| format!("In the {t}"))
                .collect();
            out.push(Draft {
                label: "location",
                question: format!("Where is {name}?"),
                answer: format!("In the {here}"),
                wrong,
                stratum: 0,
            });
        }
        out
    }

    /// Lays out a draft as HM-EQA does: padded to four choices, the answer at a random
    /// position.
    fn finish(&mut self, draft: Draft) -> Option<EqaQuestion> {
        let mut choices: Vec<String> = vec![draft.answer.clone()];
        choices.extend(draft.wrong);
        while choices.len() < 4 {
            choices.push(PADDING_CHOICE.into());
        }
        for i in (1..choices.len()).rev() {
            choices.swap(i, self.rng.random_range(0..=i));
        }
        let index = choices.iter().position(|c| *c == draft.answer)?;
        Some(EqaQuestion {
            scene: self.house.scene_name(),
            floor: self.house.floor,
            question_formatted: format_question(&draft.question, &choices),
            question: draft.question,
            choices,
            answer: char::from(b'A' + index as u8).to_string(),
            label: draft.label.into(),
        })
    }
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
    let census = Census::of(house);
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

/// Questions for `house`: candidates of each category, then drawn round-robin across the five
/// categories so each is represented, deterministically from the house seed. Count, existence
/// and state are drawn stratified (see [`Pool`]), each with a share of the questions;
/// existence and location are balanced by the `census` of houses built like this one.
pub fn generate_questions(
    house: &House,
    census: &Census,
    config: &QuestionConfig,
) -> HouseQuestions {
    let visible = visible_pixels(house, &config.visibility_camera)
        .into_iter()
        .filter(|&(_, n)| n >= config.min_visible_pixels)
        .map(|(id, _)| id)
        .collect();
    let mut asker = Asker {
        house,
        census,
        visible,
        // Each storey draws its own questions (the ground floor's are those of the house).
        rng: ChaCha8Rng::seed_from_u64(house.seed ^ 0x5EED ^ (u64::from(house.floor) << 32)),
    };
    let share = config.per_house.div_ceil(5);
    let mut pools = [
        Pool::plain(asker.identification()),
        Pool::stratified(asker.count(), &COUNT_DRAW_WEIGHTS, share),
        Pool::stratified(asker.existence(), &YES_NO, share),
        Pool::stratified(asker.state(), &YES_NO, share),
        Pool::plain(asker.location()),
    ];
    for pool in &mut pools {
        for i in (1..pool.drafts.len()).rev() {
            pool.drafts.swap(i, asker.rng.random_range(0..=i));
        }
    }
    let mut questions: Vec<EqaQuestion> = Vec::new();
    let mut asked = BTreeSet::new();
    while questions.len() < config.per_house && pools.iter().any(Pool::open) {
        for pool in &mut pools {
            if questions.len() >= config.per_house {
                break;
            }
            let Some(draft) = pool.draw(&mut asker.rng, &asked) else {
                continue;
            };
            let text = draft.question.clone();
            if let Some(q) = asker.finish(draft) {
                asked.insert(text);
                questions.push(q);
            }
        }
    }
    let yaw = asker.rng.random_range(0..4) as f32 * std::f32::consts::FRAC_PI_2;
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
