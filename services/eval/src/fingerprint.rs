//! What produced a results file, kept next to it (`episodes.jsonl` has `episodes.run.json`, a
//! shard's file its own): a rerun resumes the file only when it is the same run, so results of
//! two settings never end up in one table, and shards on a shared volume never race.

use std::path::{Path, PathBuf};

use anyhow::Context as _;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// The settings that decide an episode's outcome.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RunFingerprint {
    /// The dataset spec (`synth:0..49`, `hm-eqa:DIR`, ...).
    pub dataset: String,
    /// The multiple-choice file given to an open-vocabulary dataset.
    pub choices: Option<String>,
    /// The planner backend and its model, as recorded on every line.
    pub planner: String,
    pub variant: String,
    /// T_max when overridden; otherwise the configuration's (inside `config`).
    pub max_steps: Option<u32>,
    /// `in-process`, or the deployed orchestrator's URL.
    pub orchestrator: String,
    /// The external environment every episode ran in (`--environment`, e.g. a Habitat
    /// bridge); none: the orchestrator's own.
    #[serde(default)]
    pub environment: Option<String>,
    /// The effective configuration of every service: a stable hash of it as JSON, hex.
    pub config: String,
}

impl RunFingerprint {
    /// The hex hash of `config` as JSON, for [`Self::config`].
    pub fn config_hash(config: &impl Serialize) -> anyhow::Result<String> {
        let json = serde_json::to_vec(config).context("serialising the configuration")?;
        Ok(format!("{:016x}", grapheqa_core::stable_hash(&[&json])))
    }

    /// The fields where `self` and `other` differ, as `name: old → new`.
    fn differences(&self, other: &Self) -> anyhow::Result<Vec<String>> {
        let (Value::Object(old), Value::Object(new)) =
            (serde_json::to_value(self)?, serde_json::to_value(other)?)
        else {
            anyhow::bail!("a fingerprint is a JSON object");
        };
        Ok(old
            .iter()
            .filter(|(key, value)| new.get(*key) != Some(value))
            .map(|(key, value)| {
                let now = new.get(key).unwrap_or(&Value::Null);
                format!("{key}: {value} → {now}")
            })
            .collect())
    }
}

/// Where the fingerprint of the results file `results` is kept.
pub fn path_of(results: &Path) -> PathBuf {
    let stem = results
        .file_name()
        .and_then(|n| n.to_str())
        .map_or("episodes", |n| n.strip_suffix(".jsonl").unwrap_or(n));
    results.with_file_name(format!("{stem}.run.json"))
}

/// The fingerprint kept for `results`, if any.
pub fn read(results: &Path) -> anyhow::Result<Option<RunFingerprint>> {
    let path = path_of(results);
    match std::fs::read(&path) {
        Ok(json) => Ok(Some(serde_json::from_slice(&json).with_context(|| {
            format!("{}: not a run fingerprint", path.display())
        })?)),
        Err(error) if error.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(error) => Err(error).context(format!("reading {}", path.display())),
    }
}

/// Writes `fingerprint` next to `results`.
pub fn write(results: &Path, fingerprint: &RunFingerprint) -> anyhow::Result<()> {
    let path = path_of(results);
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent)
            .with_context(|| format!("creating {}", parent.display()))?;
    }
    std::fs::write(&path, serde_json::to_vec_pretty(fingerprint)?)
        .with_context(|| format!("writing {}", path.display()))
}

/// Claims the results file `results` for the run `fingerprint`. A new file, or one the same
/// run started, is taken as is (a rerun resumes it); one holding another run's lines is
/// refused, unless `new_run`, which deletes it first. True when a file was deleted.
pub fn claim(results: &Path, fingerprint: &RunFingerprint, new_run: bool) -> anyhow::Result<bool> {
    let previous = read(results)?;
    let has_lines = std::fs::metadata(results).is_ok_and(|m| m.len() > 0);
    let how = "rerun with the same settings to resume, choose another --out, or pass --new-run \
               to delete these results and start over";
    if !new_run {
        match &previous {
            Some(previous) if previous == fingerprint => return Ok(false),
            Some(previous) => anyhow::bail!(
                "{} holds the results of another run ({}); {how}",
                results.display(),
                previous.differences(fingerprint)?.join(", ")
            ),
            None if has_lines => anyhow::bail!(
                "{} holds results without a run fingerprint ({}), so nothing says how they \
                 were made; {how}",
                results.display(),
                path_of(results).display()
            ),
            None => {}
        }
    }
    let deleted = results.exists();
    if deleted {
        std::fs::remove_file(results).with_context(|| format!("deleting {}", results.display()))?;
    }
    write(results, fingerprint)?;
    Ok(deleted)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    pub(crate) fn run(variant: &str) -> RunFingerprint {
        RunFingerprint {
            dataset: "synth:0..9".into(),
            choices: None,
            planner: "heuristic".into(),
            variant: variant.into(),
            max_steps: None,
            orchestrator: "in-process".into(),
            environment: None,
            config: "0123456789abcdef".into(),
        }
    }

    #[test]
    fn the_same_run_resumes_and_another_is_refused_unless_it_starts_anew() {
        let dir = tempfile::tempdir().unwrap();
        let results = dir.path().join("results").join("episodes.jsonl");
        assert!(!claim(&results, &run("full"), false).unwrap());
        assert!(dir.path().join("results/episodes.run.json").exists());
        std::fs::write(&results, "{}\n").unwrap();
        // The same run again: resumed, nothing deleted.
        assert!(!claim(&results, &run("full"), false).unwrap());
        assert!(results.exists());

        let error = claim(&results, &run("vis"), false).unwrap_err().to_string();
        assert!(error.contains(r#"variant: "full" → "vis""#), "{error}");
        assert!(error.contains("--new-run"), "{error}");
        assert!(results.exists(), "a refusal deletes nothing");

        assert!(claim(&results, &run("vis"), true).unwrap());
        assert!(!results.exists());
        assert!(!claim(&results, &run("vis"), false).unwrap());
        assert!(claim(&results, &run("full"), false).is_err());
    }

    #[test]
    fn results_without_a_fingerprint_are_not_resumed_blindly() {
        let dir = tempfile::tempdir().unwrap();
        let shard = dir.path().join("episodes.shard-0-of-2.jsonl");
        std::fs::write(&shard, "{}\n").unwrap();
        let error = claim(&shard, &run("full"), false).unwrap_err().to_string();
        assert!(error.contains("without a run fingerprint"), "{error}");
        assert!(error.contains("episodes.shard-0-of-2.run.json"), "{error}");
    }

    #[test]
    fn the_configuration_hash_follows_the_configuration() {
        let a = RunFingerprint::config_hash(&serde_json::json!({"max_steps": 20})).unwrap();
        let b = RunFingerprint::config_hash(&serde_json::json!({"max_steps": 5})).unwrap();
        assert_eq!(a.len(), 16);
        assert_ne!(a, b);
    }
}
