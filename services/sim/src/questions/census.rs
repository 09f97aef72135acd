//! How often each question the generator can ask has each answer, counted over reference
//! houses built with the settings the simulator serves. A question is kept with the chance that
//! makes every answer it offers right equally often *for its own words* ("How many cushions are
//! there in the living room?", "Where is the red bottle?"), after every filter that depends on
//! the rest of the house, so a guesser that learned each wording's answers on other houses
//! scores chance. Answers a wording rarely has are not offered: a living room almost always
//! holds cushions, so its cushion count offers one to three, and a question without two
//! answers common enough to balance is not asked.
//!
//! A census drawn from 400 storeys missed its shares by a third (a trash can in the kitchen 53
//! times against 60 in the bathroom; 60 against 45 in the next 400), which a guesser fitted on
//! other houses reads; so it counts 4,000 storeys, minutes of rendering. The censuses of the
//! configurations the project asks questions in (the default house and its two-storey
//! building, `--floors 2`, at any floor height, with the default visibility pass) are
//! committed as data (`census/*.json`) and read back when the configuration matches; any other
//! configuration is counted. Each file holds a hash of the questions of its first
//! [`PROBE_STOREYS`] reference storeys, which `the_committed_censuses_are_the_generators`
//! recomputes in seconds, so a change to the generator fails there; rewrite the files with
//! `GRAPHEQA_BLESS=1 cargo test --release -p grapheqa-sim committed_censuses`.

use std::collections::BTreeMap;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::{Draft, QuestionConfig, drafts};
use crate::generate::HouseConfig;
use crate::house::House;

/// Reference storeys counted.
const REFERENCE_STOREYS: u64 = 4000;

/// Reference storeys whose questions the committed file's `probe` hashes.
const PROBE_STOREYS: u64 = 40;

/// The first reference seed, far from the seeds benchmarks use.
const REFERENCE_SEED: u64 = 1 << 40;

/// Reference questions an answer needs to be offered: fewer, and the chance that balances it
/// is too noisy to hide it (at 150 its share is known to ±8 %).
const MIN_TALLY: u32 = 150;

/// Per question as worded, how often each answer it offers was right in the reference houses,
/// counting the reference questions that could offer them all (none ruled out as a
/// distractor by its house).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Census {
    /// The FNV-1a hash of the drafts of the first [`PROBE_STOREYS`] reference storeys.
    probe: String,
    questions: BTreeMap<String, BTreeMap<String, u32>>,
}

/// The committed censuses: (house configuration, its census as [`Census::to_json`] writes
/// it, the file's name under `census/`), all with the default [`QuestionConfig`].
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

/// The answers to offer for a wording whose answers were right `counts` times: the `k` most
/// common for the `k` (at least two) that keeps the most questions once each is kept as
/// often as the least common (`k` times its count; the larger `k` on a tie), each counted
/// at least [`MIN_TALLY`] times; none when no two are.
fn offered(counts: &BTreeMap<&str, u32>) -> Vec<String> {
    let mut by_count: Vec<(&str, u32)> = counts.iter().map(|(a, n)| (*a, *n)).collect();
    by_count.sort_by_key(|&(a, n)| (std::cmp::Reverse(n), a));
    let best = (2..=by_count.len())
        .filter(|&k| by_count[k - 1].1 >= MIN_TALLY)
        .max_by_key(|&k| (k as u64 * u64::from(by_count[k - 1].1), k));
    best.map(|k| by_count[..k].iter().map(|(a, _)| (*a).to_owned()).collect())
        .unwrap_or_default()
}

/// The drafts of the first `storeys` reference storeys of `house`, storey by storey (all the
/// storeys of a building, then the next building's).
fn reference_drafts(
    house: &HouseConfig,
    questions: &QuestionConfig,
    storeys: u64,
) -> Vec<Vec<Draft>> {
    let floors = u64::from(house.floors.max(1));
    (0..storeys)
        .into_par_iter()
        .map(|i| {
            let (seed, floor) = (REFERENCE_SEED + i / floors, (i % floors) as u32);
            drafts(&House::generate_storey(seed, floor, house), questions)
        })
        .collect()
}

/// The hash that stands for what the generator asks of some storeys: every draft's label,
/// words, answer and ruled-out answers.
fn probe(storeys: &[Vec<Draft>]) -> String {
    let mut text = String::new();
    for d in storeys.iter().flatten() {
        text += &format!(
            "{}\t{}\t{}\t{}\n",
            d.label,
            d.question,
            d.answer,
            d.taken.join("|")
        );
    }
    format!("{:016x}", crate::generate::fnv1a(text.as_bytes()))
}

impl Census {
    /// The census of storeys generated with `house` and asked with `questions`: the committed
    /// one when the configuration is one of theirs, else counted ([`REFERENCE_STOREYS`]
    /// storeys: about five minutes on two cores).
    pub fn of(house: &HouseConfig, questions: &QuestionConfig) -> Self {
        Self::committed(house, questions).unwrap_or_else(|| {
            tracing::info!(
                "counting the question census of this house configuration \
                 ({REFERENCE_STOREYS} storeys; the default's and --floors 2's are committed)"
            );
            Self::count(house, questions)
        })
    }

    /// The committed census of `house` and `questions`, if there is one. The ground floor's
    /// height moves every storey up or down and asks the same questions.
    fn committed(house: &HouseConfig, questions: &QuestionConfig) -> Option<Self> {
        let level = HouseConfig {
            floor_z_m: HouseConfig::default().floor_z_m,
            ..house.clone()
        };
        // How many questions a house asks does not change what it could ask.
        let asked = QuestionConfig {
            per_house: QuestionConfig::default().per_house,
            ..questions.clone()
        };
        committed()
            .into_iter()
            .filter(|_| asked == QuestionConfig::default())
            .find(|(c, _, _)| *c == level)
            .and_then(|(_, json, _)| serde_json::from_str(json).ok())
    }

    /// The census as committed: pretty JSON, keys sorted, a final newline.
    pub fn to_json(&self) -> String {
        let mut json = serde_json::to_string_pretty(self).unwrap_or_default();
        json.push('\n');
        json
    }

    /// Counts the drafts of the reference storeys: first which answers each wording offers,
    /// then how often each is right among the drafts that can offer them all.
    fn count(house: &HouseConfig, questions: &QuestionConfig) -> Self {
        let storeys = reference_drafts(house, questions, REFERENCE_STOREYS);
        let probe = probe(&storeys[..PROBE_STOREYS as usize]);
        let drafts: Vec<Draft> = storeys.into_iter().flatten().collect();
        let mut all: BTreeMap<&str, BTreeMap<&str, u32>> = BTreeMap::new();
        for d in &drafts {
            *all.entry(&d.question)
                .or_default()
                .entry(&d.answer)
                .or_default() += 1;
        }
        let options: BTreeMap<&str, Vec<String>> = all
            .iter()
            .map(|(q, counts)| (*q, offered(counts)))
            .filter(|(_, o)| !o.is_empty())
            .collect();
        let mut tallies: BTreeMap<String, BTreeMap<String, u32>> = options
            .iter()
            .map(|(q, o)| ((*q).to_owned(), o.iter().map(|a| (a.clone(), 0)).collect()))
            .collect();
        for d in &drafts {
            if let Some(answers) = tallies.get_mut(&d.question)
                && !d.taken.iter().any(|t| answers.contains_key(t))
                && let Some(n) = answers.get_mut(&d.answer)
            {
                *n += 1;
            }
        }
        tallies.retain(|_, answers| answers.values().all(|&n| n >= MIN_TALLY));
        Self {
            probe,
            questions: tallies,
        }
    }

    /// Whether to ask `draft`: the chance to keep it (the least common answer's count over
    /// its answer's) and the answers its wording offers; `None` when the wording is not
    /// balanced, its answer is not offered or its house rules an offered answer out.
    pub(super) fn balance(&self, draft: &Draft) -> Option<(f64, Vec<&str>)> {
        let answers = self.questions.get(&draft.question)?;
        let n = *answers.get(&draft.answer)?;
        if draft.taken.iter().any(|t| answers.contains_key(t)) {
            return None;
        }
        let least = answers.values().copied().min()?;
        let options = answers.keys().map(String::as_str).collect();
        Some((f64::from(least) / f64::from(n), options))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A change to the generator that moves what it asks fails here (the first storeys'
    /// drafts hash otherwise), not as shifted question balances far away;
    /// `GRAPHEQA_BLESS=1` recounts the files instead (minutes: use `--release`).
    #[test]
    fn the_committed_censuses_are_the_generators() {
        let bless = std::env::var_os("GRAPHEQA_BLESS").is_some_and(|v| v == "1");
        let questions = QuestionConfig::default();
        for (config, json, file) in committed() {
            if bless {
                let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("src/questions/census")
                    .join(file);
                let counted = Census::count(&config, &questions).to_json();
                std::fs::write(&path, &counted).expect("writes the census");
                continue;
            }
            let census: Census = serde_json::from_str(json).expect("reads the committed census");
            let probe = probe(&reference_drafts(&config, &questions, PROBE_STOREYS));
            assert!(
                census.probe == probe,
                "census/{file} was not counted by this generator (probe {probe}, file {}); if \
                 the generator changed on purpose, rewrite it with \
                 `GRAPHEQA_BLESS=1 cargo test --release -p grapheqa-sim committed_censuses`",
                census.probe
            );
            assert_eq!(census.to_json(), json, "{file} is as to_json writes it");
            assert_eq!(Census::committed(&config, &questions), Some(census));
        }
    }

    /// Only a matching configuration takes a committed census (four-room houses have none on
    /// disk), at any ground-floor height.
    #[test]
    fn only_a_matching_configuration_takes_a_committed_census() {
        let questions = QuestionConfig::default();
        let default = HouseConfig::default();
        assert!(Census::committed(&HouseConfig::with_rooms(4), &questions).is_none());
        let narrow = QuestionConfig {
            min_visible_pixels: 1,
            ..QuestionConfig::default()
        };
        assert!(Census::committed(&default, &narrow).is_none());
        let fewer = QuestionConfig {
            per_house: 3,
            ..QuestionConfig::default()
        };
        assert!(Census::committed(&default, &fewer).is_some());
        let raised = HouseConfig {
            floor_z_m: 1.3,
            ..default.clone()
        };
        assert_eq!(
            Census::committed(&raised, &questions),
            Census::committed(&default, &questions)
        );
        assert!(Census::committed(&default, &questions).is_some());
    }
}
