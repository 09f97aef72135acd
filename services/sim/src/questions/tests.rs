use super::*;
use crate::dataset::{read_questions, read_start_poses, write_questions, write_start_poses};
use crate::generate::HouseConfig;

/// The census of default houses (the committed one), read once for all tests.
fn census() -> &'static Census {
    static CENSUS: std::sync::OnceLock<Census> = std::sync::OnceLock::new();
    CENSUS.get_or_init(|| Census::of(&HouseConfig::default(), &QuestionConfig::default()))
}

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
        let generated = generate_questions(&house, census(), &QuestionConfig::default());
        assert!(
            generated.questions.len() >= 8,
            "seed {seed}: {}",
            generated.questions.len()
        );
        for q in &generated.questions {
            assert_eq!(q.choices.len(), 4, "{q:?}");
            let real = q.choices.iter().filter(|c| *c != PADDING_CHOICE).count();
            assert!((2..=4).contains(&real), "{q:?}");
            let distinct: BTreeSet<_> = q.choices.iter().filter(|c| *c != PADDING_CHOICE).collect();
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
    let a = generate_questions(&house, census(), &QuestionConfig::default());
    assert_eq!(
        a,
        generate_questions(&House::generate(9), census(), &QuestionConfig::default())
    );
    let csv = write_questions(&a.questions);
    assert_eq!(read_questions(&csv).unwrap(), a.questions);
    let poses = write_start_poses(std::slice::from_ref(&a.start));
    assert_eq!(read_start_poses(&poses).unwrap(), vec![a.start.clone()]);
    assert_eq!(a.questions[0].scene_floor(), a.start.scene_floor);
}

/// The files `grapheqa sim questions --seeds 3..3` writes since the questions were balanced
/// per wording against a fitted guesser: a change to houses, visibility, wording or draws shows
/// here.
#[test]
fn the_questions_of_seed_3_are_pinned() {
    let generated = generate_questions(&House::generate(3), census(), &QuestionConfig::default());
    let questions = write_questions(&generated.questions);
    let poses = write_start_poses(&[generated.start]);
    let fnv1a = crate::generate::fnv1a;
    assert_eq!(fnv1a(questions.as_bytes()), 0x12a3_7487_a384_0996);
    assert_eq!(fnv1a(poses.as_bytes()), 0xce26_1e38_16de_7682);
}

#[test]
fn questions_ask_only_about_objects_the_renderer_shows() {
    let house = House::generate(2);
    let config = QuestionConfig::default();
    let seen = visible_pixels(&house, &config.visibility_camera);
    let generated = generate_questions(&house, census(), &config);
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

type Generated = [(House, Vec<EqaQuestion>)];

fn of_label<'a>(houses: &'a Generated, label: &str) -> Vec<&'a EqaQuestion> {
    houses
        .iter()
        .flat_map(|(_, qs)| qs)
        .filter(|q| q.label == label)
        .collect()
}

/// How far a share of `n` draws may stray from `p` by chance: three standard errors (at
/// least 0.1).
fn tolerance(p: f64, n: usize) -> f64 {
    (3.0 * (p * (1.0 - p) / n as f64).sqrt()).max(0.1)
}

/// The share of `questions` for which `pred` holds.
fn share(questions: &[&EqaQuestion], pred: impl Fn(&EqaQuestion) -> bool) -> f64 {
    questions.iter().filter(|q| pred(q)).count() as f64 / questions.len() as f64
}

/// The answer's value as a count (`None` is 0).
fn count_of(choice: &str) -> usize {
    NUMBER_WORDS.iter().position(|w| *w == choice).unwrap()
}

/// The questions of houses 0..50 (one test: generating them is the slow part), checked for
/// every regularity a blind prior could use; the generator before the balancing failed the
/// existence and count checks (73 % "No", 76 % smallest count).
#[test]
fn the_questions_of_fifty_houses_give_a_blind_prior_nothing() {
    use rayon::prelude::*;
    let houses: Vec<(House, Vec<EqaQuestion>)> = (0..50u64)
        .into_par_iter()
        .map(|seed| {
            let house = House::generate(seed);
            let questions =
                generate_questions(&house, census(), &QuestionConfig::default()).questions;
            (house, questions)
        })
        .collect();
    answers_are_equally_likely_at_every_position(&houses);
    yes_no_answers_are_balanced_and_absent_targets_are_plausible_for_the_room(&houses);
    count_answers_are_uniform_over_their_rank_among_the_options(&houses);
    a_wording_offers_the_same_options_in_every_house(&houses);
    colour_options_are_colours_the_object_comes_in_near_ones_included(&houses);
}

fn answers_are_equally_likely_at_every_position(houses: &Generated) {
    for label in ["identification", "count", "existence", "state", "location"] {
        let questions = of_label(houses, label);
        assert!(questions.len() >= 40, "{label}: {}", questions.len());
        for letter in ["A", "B", "C", "D"] {
            let s = share(&questions, |q| q.answer == letter);
            assert!(
                (s - 0.25).abs() < tolerance(0.25, questions.len()),
                "{label}: answer {letter} {s:.2}"
            );
        }
    }
    // Every answer still re-derives from its house.
    for (house, questions) in houses {
        for q in questions {
            assert_eq!(q.answer_text(), Some(derive(house, q).as_str()), "{q:?}");
        }
    }
}

fn yes_no_answers_are_balanced_and_absent_targets_are_plausible_for_the_room(houses: &Generated) {
    // State per category too: lamps, doors and fridges are each asked yes and no alike.
    {
        let label = "state";
        let questions = of_label(houses, label);
        let mut by_object: BTreeMap<String, (usize, usize)> = BTreeMap::new();
        for q in &questions {
            let about = q.question.split_whitespace().nth(2).unwrap().to_owned();
            let e = by_object.entry(about).or_default();
            e.0 += 1;
            e.1 += usize::from(q.answer_text() == Some("Yes"));
        }
        for (about, (n, yes)) in by_object {
            assert!(
                n < 12 || (yes as f64 / n as f64 - 0.5).abs() < 0.25,
                "{label} {about}: {yes} of {n} yes"
            );
        }
    }
    for label in ["existence", "state"] {
        let questions = of_label(houses, label);
        let yes = share(&questions, |q| q.answer_text() == Some("Yes"));
        assert!(
            (yes - 0.5).abs() < tolerance(0.5, questions.len()),
            "{label}: Yes {yes:.2}"
        );
    }
    for q in of_label(houses, "existence") {
        let rest = q.question.strip_prefix("Is there ").unwrap();
        let (target, room) = rest.trim_end_matches('?').split_once(" in the ").unwrap();
        let target = target.split_once(' ').unwrap().1;
        let (cat, room) = (
            Category::from_label(target).unwrap(),
            RoomType::from_label(room).unwrap(),
        );
        assert!(room.contents().contains(&cat), "{q:?}");
        assert!(!room.staples().contains(&cat), "{q:?}");
    }
}

fn count_answers_are_uniform_over_their_rank_among_the_options(houses: &Generated) {
    let questions = of_label(houses, "count");
    // Rank of the right count among the offered ones (the smallest, second, ...): each rank
    // of the k offered is right a k-th of the time.
    let real = |q: &EqaQuestion| -> Vec<usize> {
        let mut counts: Vec<usize> = q
            .choices
            .iter()
            .filter(|c| *c != PADDING_CHOICE)
            .map(|c| count_of(c))
            .collect();
        counts.sort_unstable();
        counts
    };
    for rank in 0..4 {
        let expected: f64 = questions
            .iter()
            .map(|q| {
                if rank < real(q).len() {
                    1.0 / real(q).len() as f64
                } else {
                    0.0
                }
            })
            .sum::<f64>()
            / questions.len() as f64;
        let s = share(&questions, |q| {
            real(q)
                .iter()
                .position(|&n| n == count_of(q.answer_text().unwrap()))
                == Some(rank)
        });
        assert!(
            (s - expected).abs() < tolerance(expected, questions.len()),
            "rank {rank}: {s:.2} against {expected:.2}"
        );
    }
    assert!(questions.iter().any(|q| q.answer_text() == Some("None")));
}

/// What a question offers comes from its words alone (the census's answers for them), never
/// from the house: counts and yes/no questions offer the same options every time.
fn a_wording_offers_the_same_options_in_every_house(houses: &Generated) {
    let mut offered: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
    for (_, questions) in houses {
        for q in questions
            .iter()
            .filter(|q| q.label != "identification" && q.label != "location")
        {
            let options: BTreeSet<&str> = q
                .choices
                .iter()
                .map(String::as_str)
                .filter(|c| *c != PADDING_CHOICE)
                .collect();
            let first = offered
                .entry(&q.question)
                .or_insert_with(|| options.clone());
            assert_eq!(*first, options, "{}", q.question);
        }
    }
    assert!(offered.len() >= 20, "{}", offered.len());
}

fn colour_options_are_colours_the_object_comes_in_near_ones_included(houses: &Generated) {
    let questions: Vec<_> = of_label(houses, "identification")
        .into_iter()
        .filter(|q| q.question.starts_with("What color"))
        .collect();
    assert!(questions.len() >= 20, "{}", questions.len());
    let colour = |c: &str| ColourName::from_label(&c.to_lowercase()).unwrap();
    let mut near = 0;
    for q in &questions {
        let (house, _) = houses.iter().find(|(_, qs)| qs.contains(q)).unwrap();
        let name = q.question.strip_prefix("What color is ").unwrap();
        let category = resolve(house, name.trim_end_matches('?')).category;
        let offered: Vec<ColourName> = q
            .choices
            .iter()
            .filter(|c| *c != PADDING_CHOICE)
            .map(|c| colour(c))
            .collect();
        assert!(
            offered.iter().all(|c| category.colours().contains(c)),
            "{q:?}"
        );
        near += usize::from(offered.iter().any(|&a| {
            offered
                .iter()
                .any(|&b| a != b && near_colours(a).any(|n| n == b))
        }));
    }
    assert!(
        near * 2 > questions.len(),
        "{near} of {} offer near colours",
        questions.len()
    );
}

/// Issue 18: each storey of a taller house has its own questions, tagged with its floor like
/// HM-EQA's `floor` column, and a start pose on that floor (its height in `init_y`); a ground
/// floor raised to 1.3 m asks what it asked at 0.
#[test]
fn each_storey_asks_about_itself_from_its_own_floor() {
    let config = HouseConfig {
        floors: 2,
        floor_z_m: 1.3,
        ..HouseConfig::default()
    };
    // The same two-storey building (its stairs included) with its ground floor at 0.
    let at_zero = HouseConfig {
        floor_z_m: 0.0,
        ..config.clone()
    };
    let ground = generate_questions(
        &House::generate_storey(4, 0, &at_zero),
        census(),
        &QuestionConfig::default(),
    );
    let mut texts = Vec::new();
    for floor in 0..2 {
        let storey = House::generate_storey(4, floor, &config);
        assert_eq!(storey.floor, floor);
        assert!((storey.floor_z_m - (1.3 + 3.0 * floor as f32)).abs() < 1e-5);
        let asked = generate_questions(&storey, census(), &QuestionConfig::default());
        assert!(!asked.questions.is_empty());
        assert!(asked.questions.iter().all(|q| q.floor == floor));
        assert_eq!(asked.start.scene_floor, format!("sim-00004_{floor}"));
        assert_eq!(asked.questions[0].scene_floor(), asked.start.scene_floor);
        assert!((asked.start.init_y - f64::from(storey.floor_z_m)).abs() < 1e-5);
        let start = asked.start.base_pose();
        assert!(storey.is_free(start.x, start.y), "floor {floor}: {start:?}");
        // Objects a question names are objects of this storey.
        for q in asked.questions.iter().filter(|q| q.label == "location") {
            let name = q
                .question
                .trim_start_matches("Where is ")
                .trim_end_matches('?');
            resolve(&storey, name);
        }
        texts.push(write_questions(&asked.questions));
        if floor == 0 {
            assert_eq!(asked.questions, ground.questions);
        }
    }
    assert_ne!(
        texts[0], texts[1],
        "the upper storey repeats the ground floor's questions"
    );
}

/// Regression: 2–7 % of houses had a start the environment refused (the route's first cell
/// centre, 0.18000007 m from a wall, rounded to micrometres in the start row, is within the
/// 0.18 m radius), and every episode of such a house failed (houses 1002, 1013, 3033, ...).
/// The generator's start of 1,000 one-storey houses (1000–1999) and of both storeys of 50
/// two-storey ones (3000–3049), checked by the environment's own check as the episode would
/// send it: no episode or question is needed, `playable_start` is what `generate_questions`
/// emits. 1,200 storeys took 21–33 s in the test profile on the shared 2-core machine, so
/// the two-storey houses are 50, and the houses are spread over rayon.
#[test]
fn every_start_of_a_thousand_houses_passes_the_environments_check() {
    use crate::environment::blocked_reason;
    use rayon::prelude::*;
    let one = HouseConfig::default();
    let two = HouseConfig {
        floors: 2,
        ..HouseConfig::default()
    };
    let storeys: Vec<(u64, u32, &HouseConfig)> = (1000..2000)
        .map(|seed| (seed, 0, &one))
        .chain((3000..3050).flat_map(|seed| [(seed, 0, &two), (seed, 1, &two)]))
        .collect();
    let refused: Vec<String> = storeys
        .par_iter()
        .filter_map(|&(seed, floor, config)| {
            let house = House::generate_storey(seed, floor, config);
            let Some(start) = playable_start(&house, std::f32::consts::FRAC_PI_2) else {
                return Some(format!("house {seed} storey {floor}: no playable start"));
            };
            let pose = start.base_pose();
            let on_storey = start.scene_floor == format!("{}_{floor}", house.scene_name())
                && start.init_y == f64::from(house.floor_z_m);
            match blocked_reason(&house, pose.position(), AGENT_RADIUS_M) {
                Some(reason) => Some(format!(
                    "house {seed} storey {floor}: start ({}, {}) {reason}",
                    pose.x, pose.y
                )),
                None if !on_storey => Some(format!(
                    "house {seed} storey {floor}: start not on its storey ({start:?})"
                )),
                None => None,
            }
        })
        .collect();
    assert_eq!(storeys.len(), 1_100);
    assert!(
        refused.is_empty(),
        "{} refused: {refused:#?}",
        refused.len()
    );
}
