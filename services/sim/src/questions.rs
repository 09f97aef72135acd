//! A synthetic HM-EQA: per house, multiple-choice questions in HM-EQA's five categories with
//! answers taken from the ground truth, asked only about what the renderer shows from the
//! coverage route's viewpoints.

use std::collections::{BTreeMap, BTreeSet};

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::camera::{BasePose, CameraConfig};
use crate::catalog::{Category, ColourName, RoomType};
use crate::dataset::{EqaQuestion, PADDING_CHOICE, StartPose, format_question};
use crate::house::{House, Object, ObjectState};
use crate::render::Renderer;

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
                width: 128,
                height: 96,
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

/// Colours a person might confuse, never offered as each other's distractors.
const COLOUR_FAMILIES: &[&[ColourName]] = &[
    &[ColourName::White, ColourName::Beige, ColourName::Silver],
    &[ColourName::Gray, ColourName::Silver],
    &[ColourName::Brown, ColourName::DarkBrown, ColourName::Orange],
    &[
        ColourName::Blue,
        ColourName::DarkBlue,
        ColourName::LightBlue,
        ColourName::Purple,
    ],
    &[ColourName::Green, ColourName::DarkGreen],
    &[ColourName::Red, ColourName::Pink, ColourName::Orange],
    &[
        ColourName::Black,
        ColourName::DarkBlue,
        ColourName::DarkBrown,
    ],
];

fn confusable(a: ColourName, b: ColourName) -> bool {
    a == b
        || COLOUR_FAMILIES
            .iter()
            .any(|f| f.contains(&a) && f.contains(&b))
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

struct Asker<'a> {
    house: &'a House,
    visible: BTreeSet<u32>,
    rng: ChaCha8Rng,
}

/// A question before its choices are shuffled: the right answer and the wrong ones.
struct Draft {
    label: &'static str,
    question: String,
    answer: String,
    wrong: Vec<String>,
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
        }
    }

    fn identification(&mut self) -> Vec<Draft> {
        let mut out = Vec::new();
        for o in &self.house.objects {
            if !self.seen(o) || !colour_askable(o.category) {
                continue;
            }
            if let Some(name) = self.refer(o) {
                let wrong: Vec<String> = ColourName::ALL
                    .iter()
                    .filter(|&&c| !confusable(c, o.colour))
                    .map(|c| capitalised(c.label()))
                    .collect();
                out.push(Draft {
                    label: "identification",
                    question: format!("What color is {name}?"),
                    answer: capitalised(o.colour.label()),
                    wrong,
                });
            }
        }
        // What rests on a support, when everything on it is one category and seen.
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
            let Some(name) = self.refer(support) else {
                continue;
            };
            let Some(&kind) = kinds.iter().next() else {
                continue;
            };
            let wrong = [
                Category::Cup,
                Category::Bottle,
                Category::Book,
                Category::Vase,
                Category::Laptop,
                Category::Lamp,
                Category::Kettle,
                Category::Pan,
                Category::Microwave,
                Category::Pillow,
                Category::Cushion,
                Category::Tv,
                Category::Towel,
            ]
            .into_iter()
            .filter(|&c| c != kind)
            .map(|c| capitalised(&format!("a {c}")))
            .collect();
            out.push(Draft {
                label: "identification",
                question: format!("What is on {name}?"),
                answer: capitalised(&format!("a {kind}")),
                wrong,
            });
        }
        out
    }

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
                if n == 0 || n > 6 || kin_here || !here.iter().all(|o| self.seen(o)) {
                    continue;
                }
                let wrong = [n + 1, n + 2, n.saturating_sub(1), n + 3]
                    .into_iter()
                    .filter(|&k| k != n && (k > 0 || n > 1))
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
                });
            }
        }
        out
    }

    fn existence(&mut self) -> Vec<Draft> {
        let mut out = Vec::new();
        let in_house: BTreeSet<Category> = self
            .house
            .objects
            .iter()
            .filter(|o| !matches!(o.category, Category::Door | Category::Window))
            .map(|o| o.category)
            .collect();
        for room in &self.house.rooms {
            if !self.room_type_unique(room.room_type) {
                continue;
            }
            let here: BTreeSet<Category> =
                self.house.objects_in(room.id).map(|o| o.category).collect();
            for &category in &in_house {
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
                    if category.label().starts_with(['a', 'e', 'i', 'o', 'u']) {
                        "an"
                    } else {
                        "a"
                    },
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
            out.push(self.yes_no("state", question, yes));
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
            let wrong = RoomType::ALL
                .iter()
                .filter(|&&t| t != here)
                .filter(|&&t| {
                    // Never offer a room type that also has one of these.
                    !self
                        .house
                        .objects
                        .iter()
                        .any(|p| kin(p.category, o.category) && self.room_type(p) == t)
                })
                .map(|t| format!("In the {t}"))
                .collect();
            out.push(Draft {
                label: "location",
                question: format!("Where is {name}?"),
                answer: format!("In the {here}"),
                wrong,
            });
        }
        out
    }

    /// Lays out a draft as HM-EQA does: yes/no questions padded to four choices, the rest
    /// with three distractors, the answer at a random position.
    fn finish(&mut self, draft: Draft) -> Option<EqaQuestion> {
        let mut choices: Vec<String> = vec![draft.answer.clone()];
        let mut wrong = draft.wrong;
        wrong.sort();
        wrong.dedup();
        wrong.retain(|w| *w != draft.answer);
        let want = if wrong.len() == 1 { 1 } else { 3 };
        if wrong.len() < want {
            return None;
        }
        for _ in 0..want {
            let i = self.rng.random_range(0..wrong.len());
            choices.push(wrong.swap_remove(i));
        }
        while choices.len() < 4 {
            choices.push(PADDING_CHOICE.into());
        }
        for i in (1..choices.len()).rev() {
            choices.swap(i, self.rng.random_range(0..=i));
        }
        let index = choices.iter().position(|c| *c == draft.answer)?;
        Some(EqaQuestion {
            scene: self.house.scene_name(),
            floor: 0,
            question_formatted: format_question(&draft.question, &choices),
            question: draft.question,
            choices,
            answer: char::from(b'A' + index as u8).to_string(),
            label: draft.label.into(),
        })
    }
}

/// Questions for `house`: candidates of each category, then drawn round-robin across the five
/// categories so each is represented, deterministically from the house seed.
pub fn generate_questions(house: &House, config: &QuestionConfig) -> HouseQuestions {
    let visible = visible_pixels(house, &config.visibility_camera)
        .into_iter()
        .filter(|&(_, n)| n >= config.min_visible_pixels)
        .map(|(id, _)| id)
        .collect();
    let mut asker = Asker {
        house,
        visible,
        rng: ChaCha8Rng::seed_from_u64(house.seed ^ 0x5EED),
    };
    let mut pools = [
        asker.identification(),
        asker.count(),
        asker.existence(),
        asker.state(),
        asker.location(),
    ];
    for pool in &mut pools {
        for i in (1..pool.len()).rev() {
            pool.swap(i, asker.rng.random_range(0..=i));
        }
    }
    let mut questions: Vec<EqaQuestion> = Vec::new();
    let mut asked = BTreeSet::new();
    'fill: while questions.len() < config.per_house {
        let mut any = false;
        for pool in &mut pools {
            if questions.len() >= config.per_house {
                break 'fill;
            }
            while let Some(draft) = pool.pop() {
                if asked.contains(&draft.question) {
                    continue;
                }
                let text = draft.question.clone();
                if let Some(q) = asker.finish(draft) {
                    asked.insert(text);
                    questions.push(q);
                    any = true;
                    break;
                }
            }
        }
        if !any {
            break;
        }
    }
    let route = house.coverage_route();
    let start = route
        .first()
        .copied()
        .unwrap_or(BasePose::new(0.0, 0.0, 0.0));
    let yaw = asker.rng.random_range(0..4) as f32 * std::f32::consts::FRAC_PI_2;
    HouseQuestions {
        questions,
        start: StartPose::from_base_pose(
            format!("{}_0", house.scene_name()),
            BasePose::new(start.x, start.y, crate::freespace::wrap_angle(yaw)),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::{read_questions, read_start_poses, write_questions, write_start_poses};

    /// Resolves a name as the questions use them, independently of the generator: it must
    /// pick out exactly one object.
    fn resolve<'h>(house: &'h House, name: &str) -> &'h Object {
        let name = name.strip_prefix("the ").unwrap();
        let room_type = |s: &str| RoomType::from_label(s).unwrap();
        let matches: Vec<&Object> = if let Some(rest) = name.strip_prefix("door between the ") {
            let (a, b) = rest.split_once(" and the ").unwrap();
            let (a, b) = (room_type(a), room_type(b));
            house
                .openings
                .iter()
                .filter(|o| {
                    let t = o.rooms.map(|r| house.rooms[r as usize].room_type);
                    t == [a, b] || t == [b, a]
                })
                .filter_map(|o| o.door.and_then(|d| house.object(d)))
                .collect()
        } else if let Some((cat, room)) = name.split_once(" in the ") {
            let cat = Category::from_label(cat).unwrap();
            house
                .objects
                .iter()
                .filter(|o| {
                    o.category == cat && house.rooms[o.room as usize].room_type == room_type(room)
                })
                .collect()
        } else if let Some(cat) = Category::from_label(name) {
            house.objects.iter().filter(|o| o.category == cat).collect()
        } else {
            let (colour, cat) = ColourName::ALL
                .iter()
                .find_map(|c| {
                    name.strip_prefix(c.label())
                        .and_then(|r| r.strip_prefix(' '))
                        .and_then(Category::from_label)
                        .map(|cat| (*c, cat))
                })
                .unwrap();
            house
                .objects
                .iter()
                .filter(|o| o.category == cat && o.colour == colour)
                .collect()
        };
        assert_eq!(matches.len(), 1, "{name:?} names {} objects", matches.len());
        matches[0]
    }

    /// The answer a question's text implies, computed from the house.
    fn derive(house: &House, q: &EqaQuestion) -> String {
        let text = q.question.as_str();
        let yes = |b: bool| if b { "Yes" } else { "No" }.to_owned();
        if let Some(name) = text
            .strip_prefix("What color is ")
            .and_then(|t| t.strip_suffix('?'))
        {
            return capitalised(resolve(house, name).colour.label());
        }
        if let Some(name) = text
            .strip_prefix("What is on ")
            .and_then(|t| t.strip_suffix('?'))
        {
            let support = resolve(house, name);
            let kinds: BTreeSet<Category> = house
                .objects
                .iter()
                .filter(|o| o.support == Some(support.id))
                .map(|o| o.category)
                .collect();
            assert_eq!(kinds.len(), 1);
            return capitalised(&format!("a {}", kinds.iter().next().unwrap()));
        }
        if let Some(rest) = text.strip_prefix("How many ") {
            let (plural, room) = rest
                .strip_suffix('?')
                .unwrap()
                .split_once(" are there in the ")
                .unwrap();
            let cat = *Category::ALL.iter().find(|c| c.plural() == plural).unwrap();
            let rooms: Vec<_> = house
                .rooms_of(RoomType::from_label(room).unwrap())
                .collect();
            assert_eq!(rooms.len(), 1);
            let n = house
                .objects_in(rooms[0].id)
                .filter(|o| o.category == cat)
                .count();
            return NUMBER_WORDS[n].to_owned();
        }
        if let Some(rest) = text.strip_prefix("Is there ") {
            let rest = rest.strip_suffix('?').unwrap();
            let rest = rest
                .strip_prefix("an ")
                .or_else(|| rest.strip_prefix("a "))
                .unwrap();
            let (cat, room) = rest.split_once(" in the ").unwrap();
            let cat = Category::from_label(cat).unwrap();
            let rooms: Vec<_> = house
                .rooms_of(RoomType::from_label(room).unwrap())
                .collect();
            assert_eq!(rooms.len(), 1);
            return yes(house.objects_in(rooms[0].id).any(|o| o.category == cat));
        }
        if let Some(name) = text
            .strip_prefix("Is ")
            .and_then(|t| t.strip_suffix(" turned on?"))
        {
            return yes(resolve(house, name).state == Some(ObjectState::On));
        }
        if let Some(name) = text
            .strip_prefix("Is ")
            .and_then(|t| t.strip_suffix(" open?"))
        {
            return yes(resolve(house, name).state == Some(ObjectState::Open));
        }
        if let Some(name) = text
            .strip_prefix("Where is ")
            .and_then(|t| t.strip_suffix('?'))
        {
            let o = resolve(house, name);
            return format!("In the {}", house.rooms[o.room as usize].room_type);
        }
        panic!("unknown question form: {text}");
    }

    #[test]
    fn every_answer_is_re_derived_from_the_house() {
        let mut labels = BTreeSet::new();
        for seed in 0..4 {
            let house = House::generate(seed);
            let generated = generate_questions(&house, &QuestionConfig::default());
            assert!(
                generated.questions.len() >= 8,
                "seed {seed}: {}",
                generated.questions.len()
            );
            for q in &generated.questions {
                assert_eq!(q.choices.len(), 4, "{q:?}");
                let real = q.choices.iter().filter(|c| *c != PADDING_CHOICE).count();
                assert!((2..=4).contains(&real), "{q:?}");
                let distinct: BTreeSet<_> =
                    q.choices.iter().filter(|c| *c != PADDING_CHOICE).collect();
                assert_eq!(distinct.len(), real, "{q:?}");
                assert_eq!(q.answer_text(), Some(derive(&house, q).as_str()), "{q:?}");
                // The HM-EQA categories, as its `label` column spells them.
                let kinds = ["identification", "count", "existence", "state", "location"];
                assert!(kinds.contains(&q.label.as_str()));
                labels.insert(q.label.clone());
            }
            let start = generated.start.base_pose();
            assert!(house.is_free(start.x, start.y));
        }
        assert_eq!(labels.len(), 5, "{labels:?}");
    }

    #[test]
    fn questions_are_deterministic_and_round_trip_through_the_hm_eqa_loader() {
        let house = House::generate(9);
        let a = generate_questions(&house, &QuestionConfig::default());
        assert_eq!(
            a,
            generate_questions(&House::generate(9), &QuestionConfig::default())
        );
        let csv = write_questions(&a.questions);
        assert_eq!(read_questions(&csv).unwrap(), a.questions);
        let poses = write_start_poses(std::slice::from_ref(&a.start));
        assert_eq!(read_start_poses(&poses).unwrap(), vec![a.start.clone()]);
        assert_eq!(a.questions[0].scene_floor(), a.start.scene_floor);
    }

    /// The files `grapheqa sim questions --seeds 3..3` wrote before the house generator was
    /// split into stages: a change to houses, visibility or wording shows here.
    #[test]
    fn the_questions_of_seed_3_are_pinned() {
        let generated = generate_questions(&House::generate(3), &QuestionConfig::default());
        let questions = write_questions(&generated.questions);
        let poses = write_start_poses(&[generated.start]);
        let fnv1a = crate::generate::fnv1a;
        assert_eq!(fnv1a(questions.as_bytes()), 0x1239_0f8f_9a58_3649);
        assert_eq!(fnv1a(poses.as_bytes()), 0x268c_40cc_9467_2606);
    }

    #[test]
    fn questions_ask_only_about_objects_the_renderer_shows() {
        let house = House::generate(2);
        let config = QuestionConfig::default();
        let seen = visible_pixels(&house, &config.visibility_camera);
        let generated = generate_questions(&house, &config);
        for q in generated
            .questions
            .iter()
            .filter(|q| q.label != "existence" && q.label != "count")
        {
            let name = q
                .question
                .trim_end_matches('?')
                .trim_end_matches(" turned on")
                .trim_end_matches(" open")
                .split_once(" the ")
                .map(|(_, n)| format!("the {n}"))
                .unwrap();
            let o = resolve(&house, &name);
            assert!(
                seen.get(&o.id).copied().unwrap_or(0) >= config.min_visible_pixels,
                "{q:?}"
            );
        }
    }
}
