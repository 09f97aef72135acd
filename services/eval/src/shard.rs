//! Deterministic slices of a benchmark, so n workers (processes, containers, an Indexed Job)
//! split it without talking to each other.

use std::{fmt, str::FromStr};

use crate::EpisodeSpec;

/// Worker `index` of `count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Shard {
    pub index: u32,
    pub count: u32,
}

impl FromStr for Shard {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let parsed = text
            .split_once('/')
            .and_then(|(i, n)| Some((i.trim().parse().ok()?, n.trim().parse().ok()?)));
        match parsed {
            Some((index, count)) if index < count => Ok(Self { index, count }),
            _ => Err(format!(
                "shard {text:?}: expected i/n with 0 <= i < n, e.g. 0/4"
            )),
        }
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl Shard {
    /// Every `count`-th episode from `index`: the datasets load in a fixed order, so shards
    /// are disjoint, cover the benchmark, and mix categories evenly.
    pub fn select(self, specs: Vec<EpisodeSpec>) -> Vec<EpisodeSpec> {
        specs
            .into_iter()
            .enumerate()
            .filter(|(i, _)| *i as u64 % u64::from(self.count) == u64::from(self.index))
            .map(|(_, spec)| spec)
            .collect()
    }

    /// The results file name of this shard.
    pub fn file_name(self) -> String {
        format!("episodes.shard-{}-of-{}.jsonl", self.index, self.count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(i: usize) -> EpisodeSpec {
        EpisodeSpec {
            id: format!("q{i}"),
            dataset: "synth".into(),
            category: "count".into(),
            question: "How many?".into(),
            choices: vec!["1".into(), "2".into()],
            answer_key: Some("A".into()),
            answer_text: Some("1".into()),
            extra_answers: Vec::new(),
            scene: crate::Scene::HouseSeed(i as u64 / 3),
            floor: 0,
            start_pose: None,
        }
    }

    #[test]
    fn shards_are_disjoint_and_cover_everything() {
        let all: Vec<EpisodeSpec> = (0..10).map(spec).collect();
        let mut seen = Vec::new();
        for index in 0..3 {
            let part = Shard { index, count: 3 }.select(all.clone());
            assert!((3..=4).contains(&part.len()), "{}", part.len());
            seen.extend(part);
        }
        seen.sort_by(|a, b| a.id.cmp(&b.id));
        let mut expected = all;
        expected.sort_by(|a, b| a.id.cmp(&b.id));
        assert_eq!(seen, expected);
    }

    #[test]
    fn shard_syntax() {
        assert_eq!("1/4".parse::<Shard>(), Ok(Shard { index: 1, count: 4 }));
        for bad in ["4/4", "1", "a/b", "1/0"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
    }
}
