//! The word tables every stage reads: singular forms, synonyms with one canonical word per
//! concept, number words, colour names with their sRGB, and which objects say which room.
//!
//! Canonical words are the labels the simulator and the scene graph emit ("couch", "tv",
//! "gray"), so a synthetic graph's labels are already in normal form and a question about a
//! "sofa" meets the graph's "couch". [`normalise`] is the one label rule: lower case, singular,
//! synonyms merged, words joined by single spaces.

/// Plurals the suffix rules of [`singular`] would get wrong, and words they must leave be.
const IRREGULAR: &[(&str, &str)] = &[
    ("shelves", "shelf"),
    ("knives", "knife"),
    ("leaves", "leaf"),
    ("loaves", "loaf"),
    ("people", "person"),
    ("children", "child"),
    ("feet", "foot"),
    ("teeth", "tooth"),
    ("mice", "mouse"),
    ("clothes", "clothes"),
    ("stairs", "stairs"),
    ("glasses", "glasses"),
    ("blinds", "blinds"),
    ("series", "series"),
];

/// The singular of a lower-case word: "chairs" → "chair", "boxes" → "box", "bodies" → "body",
/// "tvs" → "tv"; words ending in "ss", "us" or "is" are kept ("glass", "bus", "tennis").
pub fn singular(word: &str) -> String {
    if let Some((_, one)) = IRREGULAR.iter().find(|(many, _)| *many == word) {
        return (*one).to_owned();
    }
    if let Some(stem) = word.strip_suffix("ies").filter(|stem| stem.len() > 1) {
        return format!("{stem}y");
    }
    if ["ches", "shes", "xes", "sses"]
        .iter()
        .any(|es| word.ends_with(es))
    {
        return word[..word.len() - 2].to_owned();
    }
    if word.len() > 2
        && word.ends_with('s')
        && !["ss", "us", "is"].iter().any(|k| word.ends_with(k))
    {
        return word[..word.len() - 1].to_owned();
    }
    word.to_owned()
}

/// Synonym groups, canonical word first: the simulator's label where it has one. A group
/// holds words for one concept only (a pillow is not a cushion: the simulator has both).
const SYNONYMS: &[&[&str]] = &[
    &["couch", "sofa", "settee", "loveseat"],
    &["tv", "television", "telly"],
    &["refrigerator", "fridge"],
    &["rug", "carpet"],
    &["trash", "trashcan", "wastebasket", "garbage", "bin"],
    &["cabinet", "cupboard"],
    &["sink", "basin", "washbasin"],
    &["picture", "painting", "artwork", "photo", "poster"],
    &["plant", "houseplant"],
    &["curtain", "drape"],
    &["stove", "cooktop", "hob"],
    &["bathtub", "tub", "bath"],
    &["faucet", "tap"],
    &["counter", "countertop"],
    &["clothes", "clothing", "garment"],
    &["nightstand", "bedside"],
    &["lamp", "lampshade"],
    &["toilet", "wc"],
    &["hallway", "corridor"],
    &["bathroom", "restroom", "washroom"],
    &["gray", "grey"],
    &["color", "colour"],
];

/// The canonical word for a singular lower-case `word` (itself when it has no synonym).
pub fn canonical(word: &str) -> &str {
    SYNONYMS
        .iter()
        .find(|group| group.contains(&word))
        .map_or(word, |group| group[0])
}

/// One word in normal form: lower case, singular, canonical ("Sofas" → "couch").
pub fn normalise_word(word: &str) -> String {
    canonical(&singular(&word.to_lowercase())).to_owned()
}

/// The normalised words of `text`, split at every character that is not a letter or digit.
pub fn normal_words(text: &str) -> Vec<String> {
    text.split(|c: char| !c.is_alphanumeric())
        .filter(|w| !w.is_empty())
        .map(normalise_word)
        .collect()
}

/// A label in normal form: "Dining Tables" → "dining table", "Sofas" → "couch".
pub fn normalise(label: &str) -> String {
    normal_words(label).join(" ")
}

/// Whether a multiple-choice option is HM-EQA's padding ("(Do not choose this option)"),
/// which pads every question to four choices and is never a real answer.
pub fn is_padding_choice(choice: &str) -> bool {
    choice.to_lowercase().contains("do not choose")
}

/// Number words up to twenty; a word's index is its value ("two" is 2).
pub const NUMBER_WORDS: [&str; 21] = [
    "zero",
    "one",
    "two",
    "three",
    "four",
    "five",
    "six",
    "seven",
    "eight",
    "nine",
    "ten",
    "eleven",
    "twelve",
    "thirteen",
    "fourteen",
    "fifteen",
    "sixteen",
    "seventeen",
    "eighteen",
    "nineteen",
    "twenty",
];

/// The value of a number word, in any case ("Two" → 2).
pub fn number_value(word: &str) -> Option<usize> {
    NUMBER_WORDS
        .iter()
        .position(|n| word.eq_ignore_ascii_case(n))
}

/// Colour names a person would use and their sRGB: the scene graph names an object's mean
/// colour by the nearest entry, and the planner matches colour options through them.
pub const PALETTE: [(&str, [u8; 3]); 17] = [
    ("white", [236, 236, 232]),
    ("black", [34, 34, 36]),
    ("gray", [128, 128, 130]),
    ("silver", [192, 196, 202]),
    ("brown", [134, 86, 48]),
    ("dark brown", [78, 50, 30]),
    ("beige", [214, 196, 160]),
    ("red", [186, 40, 40]),
    ("orange", [232, 128, 36]),
    ("yellow", [232, 200, 48]),
    ("green", [60, 156, 64]),
    ("dark green", [34, 92, 44]),
    ("blue", [44, 84, 196]),
    ("dark blue", [28, 38, 104]),
    ("light blue", [150, 192, 232]),
    ("pink", [232, 150, 184]),
    ("purple", [118, 58, 150]),
];

/// The [`PALETTE`] name nearest to `rgb` (squared sRGB distance; the first on a tie).
pub fn nearest_colour_name(rgb: [u8; 3]) -> &'static str {
    let distance = |p: [u8; 3]| -> i32 {
        (0..3)
            .map(|c| (i32::from(rgb[c]) - i32::from(p[c])).pow(2))
            .sum()
    };
    PALETTE
        .iter()
        .min_by_key(|(_, p)| distance(*p))
        .map_or("gray", |(name, _)| name)
}

/// The sRGB of a [`PALETTE`] name in normal form.
pub fn colour_rgb(name: &str) -> Option<[u8; 3]> {
    PALETTE
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, rgb)| *rgb)
}

/// Whether `word` is a word of a [`PALETTE`] name ("dark" of "dark blue").
pub fn is_colour_word(word: &str) -> bool {
    PALETTE
        .iter()
        .any(|(name, _)| name.split(' ').any(|w| w == word))
}

/// Which objects each room type typically holds, in normal form, each with how strongly it
/// alone says what the room is: 3 defining (a bed), 2 strong, 1 weak, 0 typical but telling
/// nothing by itself (a lamp). The planner reads the membership (frontier choice, room types),
/// the scene graph's offline room label the weights.
pub const ROOM_PRIORS: &[(&str, &[(&str, u32)])] = &[
    (
        "kitchen",
        &[
            ("stove", 3),
            ("oven", 2),
            ("refrigerator", 3),
            ("microwave", 2),
            ("sink", 0),
            ("kettle", 1),
            ("pan", 1),
            ("pot", 0),
            ("toaster", 0),
            ("dishwasher", 0),
            ("counter", 1),
            ("cabinet", 0),
            ("cup", 0),
            ("bottle", 0),
            ("plate", 0),
            ("bowl", 0),
        ],
    ),
    (
        "bathroom",
        &[
            ("toilet", 3),
            ("bathtub", 3),
            ("shower", 3),
            ("sink", 0),
            ("towel", 1),
            ("mirror", 0),
            ("toothbrush", 0),
            ("soap", 0),
        ],
    ),
    (
        "bedroom",
        &[
            ("bed", 3),
            ("pillow", 0),
            ("nightstand", 2),
            ("wardrobe", 1),
            ("dresser", 1),
            ("lamp", 0),
            ("blanket", 0),
        ],
    ),
    (
        "living room",
        &[
            ("couch", 3),
            ("armchair", 0),
            ("tv", 2),
            ("tv stand", 2),
            ("coffee table", 2),
            ("cushion", 0),
            ("rug", 0),
            ("fireplace", 0),
            ("plant", 0),
            ("lamp", 0),
            ("picture", 0),
        ],
    ),
    (
        "dining room",
        &[
            ("dining table", 0),
            ("chair", 0),
            ("table", 2),
            ("plate", 0),
            ("vase", 0),
            ("bowl", 0),
        ],
    ),
    (
        "office",
        &[
            ("desk", 3),
            ("laptop", 1),
            ("computer", 0),
            ("monitor", 1),
            ("keyboard", 0),
            ("office chair", 2),
            ("printer", 0),
            ("book", 0),
            ("shelf", 0),
        ],
    ),
    (
        "study room",
        &[
            ("desk", 0),
            ("book", 0),
            ("bookshelf", 0),
            ("shelf", 0),
            ("lamp", 0),
            ("laptop", 0),
        ],
    ),
    (
        "garage",
        &[
            ("car", 0),
            ("bicycle", 0),
            ("tool", 0),
            ("toolbox", 0),
            ("box", 0),
        ],
    ),
    (
        "workshop",
        &[("workbench", 0), ("tool", 0), ("toolbox", 0), ("drill", 0)],
    ),
    (
        "closet",
        &[("clothes", 0), ("shoe", 0), ("hanger", 0), ("box", 0)],
    ),
    ("lobby", &[("bench", 0), ("coat rack", 0), ("door", 0)]),
    (
        "hallway",
        &[
            ("coat rack", 2),
            ("shoe rack", 2),
            ("bench", 0),
            ("umbrella stand", 0),
        ],
    ),
    ("staircase", &[("stairs", 0), ("railing", 0)]),
    (
        "patio",
        &[("grill", 0), ("umbrella", 0), ("outdoor chair", 0)],
    ),
    ("porch", &[("bench", 0), ("door", 0)]),
    ("laboratory", &[("microscope", 0), ("lab bench", 0)]),
    (
        "laundry room",
        &[
            ("washing machine", 3),
            ("dryer", 0),
            ("clothes dryer", 3),
            ("basket", 0),
            ("laundry basket", 1),
            ("ironing board", 0),
            ("towel", 0),
        ],
    ),
];

/// The room types whose prior holds the normalised object `label`, in [`ROOM_PRIORS`] order.
pub fn room_types_of(label: &str) -> impl Iterator<Item = &'static str> + '_ {
    ROOM_PRIORS
        .iter()
        .filter(move |(_, objects)| objects.iter().any(|(o, _)| *o == label))
        .map(|(room, _)| *room)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every word the tables hold.
    fn table_words() -> impl Iterator<Item = &'static str> {
        let synonyms = SYNONYMS.iter().flat_map(|g| g.iter().copied());
        let priors = ROOM_PRIORS
            .iter()
            .flat_map(|(room, objects)| std::iter::once(*room).chain(objects.iter().map(|o| o.0)));
        let colours = PALETTE.iter().map(|(name, _)| *name);
        synonyms
            .chain(priors)
            .chain(colours)
            .chain(IRREGULAR.iter().map(|(_, one)| *one))
            .chain(NUMBER_WORDS)
    }

    #[test]
    fn singular_forms_are_idempotent() {
        let plurals = IRREGULAR.iter().map(|(many, _)| *many);
        for word in table_words().chain(plurals).flat_map(|w| w.split(' ')) {
            let one = singular(word);
            assert_eq!(singular(&one), one, "{word}");
        }
        for (many, one) in [
            ("chairs", "chair"),
            ("boxes", "box"),
            ("bodies", "body"),
            ("couches", "couch"),
            ("dishes", "dish"),
            ("shelves", "shelf"),
            ("tvs", "tv"),
            ("glass", "glass"),
            ("glasses", "glasses"),
            ("bus", "bus"),
            ("stairs", "stairs"),
        ] {
            assert_eq!(singular(many), one, "{many}");
        }
    }

    #[test]
    fn every_synonym_maps_to_a_canonical_word_that_maps_to_itself() {
        let mut seen = std::collections::BTreeSet::new();
        for group in SYNONYMS {
            let head = group[0];
            assert_eq!(canonical(head), head);
            for word in *group {
                assert!(seen.insert(*word), "{word} is in two groups");
                assert_eq!(singular(word), *word, "{word} is not singular");
                assert_eq!(canonical(word), head, "{word}");
                assert_eq!(canonical(canonical(word)), canonical(word));
            }
        }
        assert_eq!(normalise("Sofas"), "couch");
        assert_eq!(normalise("Dining  Tables"), "dining table");
        assert_eq!(normalise("TVs"), "tv");
        assert_eq!(normalise("garbage cans"), "trash can");
    }

    #[test]
    fn the_tables_are_in_normal_form() {
        for word in table_words().filter(|w| !SYNONYMS.iter().any(|g| g[1..].contains(w))) {
            assert_eq!(normalise(word), word, "{word}");
        }
        let rooms: Vec<&str> = ROOM_PRIORS.iter().map(|(room, _)| *room).collect();
        let mut unique = rooms.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), rooms.len(), "a room type listed twice");
        for (room, objects) in ROOM_PRIORS {
            assert!(!objects.is_empty(), "{room}");
            assert!(objects.iter().all(|(_, w)| *w <= 3), "{room}");
        }
    }

    #[test]
    fn numbers_and_colours() {
        assert_eq!(number_value("Two"), Some(2));
        assert_eq!(number_value("twenty"), Some(20));
        assert_eq!(number_value("many"), None);
        for (name, rgb) in PALETTE {
            assert_eq!(nearest_colour_name(rgb), name);
            assert_eq!(colour_rgb(name), Some(rgb));
            assert_eq!(normalise(name), name);
        }
        assert_eq!(nearest_colour_name([250, 250, 250]), "white");
        assert_eq!(nearest_colour_name([140, 90, 50]), "brown");
        assert_eq!(colour_rgb(&normalise("Grey")), colour_rgb("gray"));
        assert!(is_colour_word("dark") && is_colour_word("blue") && !is_colour_word("towel"));
        assert_eq!(
            room_types_of("lamp").collect::<Vec<_>>(),
            ["bedroom", "living room", "study room"]
        );
    }
}
