//! Task text: the words frames are scored against, derived from the question and its choices
//! (the reference hand-writes keywords per question), or taken from the client's keywords.
//!
//! Derivation: lower-case words; drop stop words (question words, pronouns, auxiliaries,
//! prepositions, yes/no, numbers and the "(Do not choose this option)" placeholder choices);
//! singularise plurals; keep the rest (objects, rooms, colours, states) in order, once each.
//! Singular forms and number words are the shared [`grapheqa_core::vocabulary`]'s; its
//! synonyms ("sofa" → "couch") are applied by the label-overlap scorer.

use std::collections::HashSet;

use grapheqa_core::vocabulary::{number_value, singular};

use crate::MemoryError;

/// What a frame is scored against.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Query {
    /// Query words, lower case, singular, in order of appearance, each once.
    pub keywords: Vec<String>,
    /// The text a vision-language model embeds: the keywords joined by spaces.
    pub text: String,
}

impl Query {
    /// Explicit keywords win; otherwise the words are derived from `question` and `choices`.
    pub fn from_task(
        question: &str,
        choices: &[String],
        keywords: &[String],
    ) -> Result<Self, MemoryError> {
        let explicit: Vec<&str> = keywords
            .iter()
            .map(|k| k.trim())
            .filter(|k| !k.is_empty())
            .collect();
        let keywords = if explicit.is_empty() {
            derive_keywords(question, choices)
        } else {
            let mut seen = HashSet::new();
            explicit
                .into_iter()
                .map(str::to_lowercase)
                .filter(|k| seen.insert(k.clone()))
                .collect()
        };
        if keywords.is_empty() {
            return Err(MemoryError::invalid(
                "task",
                "has no query words: keywords are empty and the question and choices hold only \
                 stop words (or nothing)",
            ));
        }
        let text = keywords.join(" ");
        Ok(Self { keywords, text })
    }
}

/// Words worth matching in `question` and the real `choices`, in order, each once.
pub(crate) fn derive_keywords(question: &str, choices: &[String]) -> Vec<String> {
    let mut seen = HashSet::new();
    std::iter::once(question)
        .chain(
            choices
                .iter()
                .map(String::as_str)
                .filter(|c| !c.to_lowercase().contains("do not choose")),
        )
        .flat_map(words)
        .filter(|w| !is_stop_word(w) && !w.chars().all(|c| c.is_ascii_digit()))
        .map(|w| singular(&w))
        .filter(|w| w.len() > 1 && !is_stop_word(w) && seen.insert(w.clone()))
        .collect()
}

fn words(text: &str) -> impl Iterator<Item = String> + '_ {
    text.split(|c: char| !c.is_alphanumeric() && c != '\'')
        .map(|w| w.trim_matches('\'').to_lowercase())
        .map(|w| w.strip_suffix("'s").map(str::to_owned).unwrap_or(w))
        .filter(|w| !w.is_empty())
}

/// Question words, pronouns, auxiliaries, prepositions, quantifiers and answers; number words
/// are the vocabulary's.
const STOP_WORDS: &[&str] = &[
    "a",
    "about",
    "above",
    "across",
    "after",
    "against",
    "all",
    "along",
    "also",
    "am",
    "an",
    "and",
    "any",
    "anything",
    "are",
    "around",
    "as",
    "at",
    "away",
    "back",
    "be",
    "been",
    "before",
    "behind",
    "being",
    "below",
    "beneath",
    "beside",
    "besides",
    "between",
    "both",
    "but",
    "by",
    "can",
    "could",
    "did",
    "do",
    "does",
    "doing",
    "done",
    "down",
    "during",
    "each",
    "either",
    "else",
    "enough",
    "etc",
    "ever",
    "every",
    "few",
    "for",
    "from",
    "front",
    "get",
    "go",
    "got",
    "had",
    "has",
    "have",
    "having",
    "he",
    "her",
    "here",
    "hers",
    "him",
    "his",
    "how",
    "i",
    "if",
    "in",
    "inside",
    "into",
    "is",
    "it",
    "its",
    "it's",
    "just",
    "kind",
    "least",
    "left",
    "less",
    "like",
    "look",
    "looks",
    "many",
    "may",
    "me",
    "might",
    "more",
    "most",
    "much",
    "must",
    "my",
    "near",
    "nearby",
    "nearest",
    "neither",
    "next",
    "no",
    "none",
    "nor",
    "not",
    "now",
    "of",
    "off",
    "often",
    "on",
    "one",
    "ones",
    "only",
    "onto",
    "or",
    "other",
    "our",
    "out",
    "outside",
    "over",
    "part",
    "please",
    "right",
    "same",
    "see",
    "seem",
    "seen",
    "shall",
    "she",
    "should",
    "side",
    "so",
    "some",
    "something",
    "somewhere",
    "still",
    "such",
    "than",
    "that",
    "the",
    "their",
    "them",
    "then",
    "there",
    "these",
    "they",
    "thing",
    "things",
    "this",
    "those",
    "through",
    "to",
    "too",
    "top",
    "toward",
    "towards",
    "type",
    "under",
    "underneath",
    "up",
    "upon",
    "us",
    "use",
    "used",
    "very",
    "was",
    "we",
    "were",
    "what",
    "when",
    "where",
    "whether",
    "which",
    "while",
    "who",
    "whom",
    "whose",
    "why",
    "will",
    "with",
    "within",
    "without",
    "would",
    "yes",
    "yet",
    "you",
    "your",
    "once",
    "twice",
    "option",
    "choose",
    "i'm",
    "i've",
    "isn't",
    "aren't",
    "don't",
    "doesn't",
    "can't",
    "there's",
    "what's",
    "let",
    "let's",
    "need",
    "want",
    "find",
    "tell",
    "know",
    "check",
    "color",
    "colour",
    "number",
    "located",
    "kept",
    "leave",
    "forgot",
    "forget",
    "remember",
    "placed",
    "place",
    "put",
    "hung",
    "moved",
    "move",
    "last",
    "week",
    "going",
    "grab",
    "trying",
    "try",
    "anywhere",
    "already",
    "house",
    "piece",
    "currently",
];

fn is_stop_word(word: &str) -> bool {
    STOP_WORDS.contains(&word) || number_value(word).is_some()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(v: &[&str]) -> Vec<String> {
        v.iter().map(|w| (*w).to_owned()).collect()
    }

    #[test]
    fn derives_objects_and_attributes_and_skips_placeholders() {
        let choices = s(&[
            "(Do not choose this option)",
            "Yes, it is on",
            "No, it is not on",
            "(Do not choose this option)",
        ]);
        let q = Query::from_task("Is the lamp next to the bed on?", &choices, &[]).unwrap();
        assert_eq!(q.keywords, s(&["lamp", "bed"]));
        assert_eq!(q.text, "lamp bed");

        let choices = s(&["Dark blue", "Black", "Gray", "White"]);
        let q = Query::from_task(
            "Which rug is at the shower in the bathroom, one in the bedroom?",
            &choices,
            &[],
        )
        .unwrap();
        assert_eq!(
            q.keywords,
            s(&[
                "rug", "shower", "bathroom", "bedroom", "dark", "blue", "black", "gray", "white"
            ])
        );
    }

    #[test]
    fn explicit_keywords_win_and_empty_task_is_refused() {
        let q =
            Query::from_task("Where is my handbag?", &[], &s(&[" Purse ", "purse", ""])).unwrap();
        assert_eq!(q.keywords, s(&["purse"]));
        let err = Query::from_task("Is it there?", &s(&["Yes", "No"]), &[]).unwrap_err();
        assert!(err.to_string().starts_with("task:"), "{err}");
        assert!(Query::from_task("", &[], &[]).is_err());
    }

    #[test]
    fn plurals_and_number_words_are_read_through_the_vocabulary() {
        let q = Query::from_task("How many shelves hold twelve boxes?", &[], &[]).unwrap();
        assert_eq!(q.keywords, s(&["shelf", "hold", "box"]));
    }

    /// Reads `questions.csv` of HM-EQA: scene,floor,question,choices,... with `choices` a Python
    /// list literal.
    fn hm_eqa_questions() -> Vec<(String, Vec<String>)> {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../../shared/datasets/hm-eqa/questions.csv"
        );
        let text = std::fs::read_to_string(path).unwrap_or_else(|e| {
            panic!("HM-EQA questions at {path} (shared/ beside the repo): {e}")
        });
        text.lines()
            .skip(1)
            .filter(|l| !l.trim().is_empty())
            .map(|line| {
                let fields = csv_fields(line);
                (
                    fields[2].clone(),
                    grapheqa_core::python_list::parse(&fields[3]).unwrap(),
                )
            })
            .collect()
    }

    fn csv_fields(line: &str) -> Vec<String> {
        let (mut fields, mut field, mut quoted) = (Vec::new(), String::new(), false);
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match c {
                '"' if quoted && chars.peek() == Some(&'"') => {
                    field.push('"');
                    chars.next();
                }
                '"' => quoted = !quoted,
                ',' if !quoted => fields.push(std::mem::take(&mut field)),
                _ => field.push(c),
            }
        }
        fields.push(field);
        fields
    }

    #[test]
    fn every_hm_eqa_question_gets_content_words() {
        let questions = hm_eqa_questions();
        assert_eq!(questions.len(), 500, "HM-EQA has 500 questions");
        let mut total = 0;
        for (question, choices) in &questions {
            assert!(choices.len() >= 2, "choices of {question:?}: {choices:?}");
            let q = Query::from_task(question, choices, &[])
                .unwrap_or_else(|e| panic!("{question:?} {choices:?}: {e}"));
            for w in &q.keywords {
                assert!(!is_stop_word(w), "{question:?} kept stop word {w:?}");
                assert!(
                    !w.chars().all(|c| c.is_ascii_digit()),
                    "{question:?} kept {w:?}"
                );
            }
            total += q.keywords.len();
        }
        // Short, focused queries: a few words per question, not the whole sentence.
        let mean = total as f32 / questions.len() as f32;
        assert!((2.0..10.0).contains(&mean), "mean query length {mean}");
    }

    #[test]
    fn hm_eqa_examples_keep_their_objects() {
        let questions = hm_eqa_questions();
        let find = |text: &str| {
            let (q, c) = questions
                .iter()
                .find(|(q, _)| q == text)
                .unwrap_or_else(|| panic!("{text:?} is in HM-EQA"));
            Query::from_task(q, c, &[]).unwrap().keywords
        };
        assert_eq!(
            find("Is the outdoor grill covered?"),
            s(&["outdoor", "grill", "covered"])
        );
        assert_eq!(
            find("Did I fold the blanket on the bed in the bedroom?"),
            s(&["fold", "blanket", "bed", "bedroom"])
        );
    }
}
