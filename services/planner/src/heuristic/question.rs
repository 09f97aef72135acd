//! Question stage: what is asked. The question's kind, its object phrase and colour, the
//! real options and the numbers they name, and whole-word phrase matching.

use grapheqa_core::vocabulary::{PALETTE, is_colour_word, number_value};

/// Whether the word sequence of `phrase` occurs in `text`.
pub(crate) fn mentions(text: &[String], phrase: &str) -> bool {
    let phrase: Vec<&str> = phrase.split(' ').filter(|w| !w.is_empty()).collect();
    !phrase.is_empty()
        && text
            .windows(phrase.len())
            .any(|window| window.iter().zip(&phrase).all(|(a, b)| a == b))
}

/// Where `phrase` first occurs in `text`, in words.
pub(super) fn first_mention(text: &[String], phrase: &str) -> usize {
    let phrase: Vec<&str> = phrase.split(' ').collect();
    text.windows(phrase.len())
        .position(|window| window.iter().zip(&phrase).all(|(a, b)| a == b))
        .unwrap_or(usize::MAX)
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    Counting,
    Existence,
    Location,
    Colour,
    State,
    Identification,
}

/// The kind of question, from its wording and its options.
pub(crate) fn classify(question: &str, choices: &[String]) -> Kind {
    let q = question.to_lowercase();
    let yes_no = !choices.is_empty()
        && choices.iter().all(|c| {
            let c = c.trim().to_lowercase();
            c.starts_with("yes") || c.starts_with("no") || c.contains("do not choose")
        });
    if q.contains("how many") {
        Kind::Counting
    } else if q.contains("what color") || q.contains("what colour") || q.contains("which color") {
        Kind::Colour
    } else if q.starts_with("where")
        || q.contains("which room")
        || q.contains("what room")
        || places(choices)
    {
        Kind::Location
    } else if [
        "is there",
        "are there",
        "do you see",
        "does the house have",
        "can you find",
    ]
    .iter()
    .any(|p| q.contains(p))
    {
        Kind::Existence
    } else if yes_no
        || [
            " on?",
            " off?",
            " open?",
            " closed?",
            "turned on",
            "switched on",
        ]
        .iter()
        .any(|p| q.contains(p))
    {
        Kind::State
    } else {
        Kind::Identification
    }
}

/// A choice that is a real option, not HM-EQA's padding.
pub(crate) fn usable(choice: &str) -> bool {
    !grapheqa_core::vocabulary::is_padding_choice(choice)
}

/// The number an option names, in digits or words ("None" is 0).
pub(crate) fn number_of(choice: &str) -> Option<usize> {
    choice.split(|c: char| !c.is_alphanumeric()).find_map(|w| {
        w.parse()
            .ok()
            .or_else(|| number_value(w))
            .or_else(|| w.eq_ignore_ascii_case("none").then_some(0))
    })
}

/// Whether the options are places ("In the bathroom", "Next to the TV"), as in HM-EQA's
/// "Where did I leave …" and "Did you see the … anywhere?".
fn places(choices: &[String]) -> bool {
    const PREPOSITIONS: [&str; 8] = [
        "in the", "on the", "by the", "next to", "above", "under", "between", "it is",
    ];
    let usable: Vec<String> = choices
        .iter()
        .filter(|c| usable(c))
        .map(|c| c.trim().to_lowercase())
        .collect();
    usable.len() >= 2
        && usable
            .iter()
            .all(|c| PREPOSITIONS.iter().any(|p| c.starts_with(p)))
}

/// The question's object phrase, without colour words: the words after the first determiner up
/// to a preposition or verb ("Is there a tv stand in the living room?" → "tv stand", "Where is
/// the white towel?" → "towel"). It names the target even before the graph holds the label.
pub(crate) fn object_phrase(question: &[String]) -> Option<String> {
    const DETERMINERS: [&str; 5] = ["a", "an", "the", "many", "any"];
    const ENDS: [&str; 20] = [
        "in", "on", "at", "of", "by", "near", "next", "between", "are", "is", "there", "turned",
        "switched", "open", "closed", "located", "with", "under", "above", "inside",
    ];
    let start = question
        .iter()
        .position(|w| DETERMINERS.contains(&w.as_str()))?
        + 1;
    let phrase: Vec<&str> = question[start..]
        .iter()
        .map(String::as_str)
        .take_while(|w| !ENDS.contains(w))
        .filter(|w| !is_colour_word(w))
        .collect();
    (!phrase.is_empty()).then(|| phrase.join(" "))
}

/// The colour a question qualifies its object with ("the white towel"), longest name first.
pub(super) fn question_colour(question: &[String]) -> Option<&'static str> {
    PALETTE
        .iter()
        .map(|(name, _)| *name)
        .filter(|name| mentions(question, name))
        .max_by_key(|name| name.len())
}

#[cfg(test)]
mod tests {
    use grapheqa_core::vocabulary::normal_words;

    use super::*;

    #[test]
    fn phrases_are_matched_as_whole_normalised_words() {
        assert!(mentions(
            &normal_words("How many chairs are at the dining table?"),
            "dining table"
        ));
        assert!(!mentions(&normal_words("a tablet"), "table"));
    }

    #[test]
    fn questions_are_classified() {
        let yn = vec!["Yes".to_string(), "No".to_string()];
        assert_eq!(classify("How many chairs are there?", &[]), Kind::Counting);
        assert_eq!(classify("Is there a piano?", &yn), Kind::Existence);
        assert_eq!(classify("Where is the kettle?", &[]), Kind::Location);
        assert_eq!(classify("What color is the couch?", &[]), Kind::Colour);
        assert_eq!(classify("Is the tv on?", &yn), Kind::State);
        assert_eq!(
            classify("What is next to the bed?", &[]),
            Kind::Identification
        );
    }

    #[test]
    fn numbers_are_read_from_digits_and_words() {
        assert_eq!(number_of("3"), Some(3));
        assert_eq!(number_of("Two chairs"), Some(2));
        assert_eq!(number_of("None"), Some(0));
        assert_eq!(number_of("many"), None);
    }

    #[test]
    fn object_phrases_name_the_target_without_colours() {
        let phrase = |q: &str| object_phrase(&normal_words(q));
        assert_eq!(
            phrase("Is there a tv stand in the living room?").as_deref(),
            Some("tv stand")
        );
        assert_eq!(
            phrase("How many towels are there in the bathroom?").as_deref(),
            Some("towel")
        );
        assert_eq!(
            phrase("Where is the white towel?").as_deref(),
            Some("towel")
        );
        assert_eq!(
            phrase("Is the lamp in the dining room turned on?").as_deref(),
            Some("lamp")
        );
        assert_eq!(
            question_colour(&normal_words("Where is the dark blue pillow?")),
            Some("dark blue")
        );
    }
}
