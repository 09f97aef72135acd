//! What produced a results file, kept next to it (`episodes.jsonl` has `episodes.run.json`, a
//! shard's file its own): a rerun resumes the file only when it is the same run, so results of
//! two settings never end up in one table, and shards on a shared volume never race. The
//! fingerprint holds the build ([`build_version`]: crate version and git commit) and a hash of
//! the whole question set ([`crate::question_set_hash`], before sharding, so every shard of a
//! run has the same one), so a resume after a code or generator change is refused too.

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
    /// The build that ran the episodes, [`build_version`] (`0.1.0+1a2b3c4d5e6f`); `None` in a
    /// fingerprint written before builds were recorded.
    #[serde(default)]
    pub build: Option<String>,
    /// The hash of the dataset's whole question set ([`crate::question_set_hash`]); `None` in
    /// a fingerprint written before question sets were recorded.
    #[serde(default)]
    pub questions: Option<String>,
}

/// This build's version: the crate version and the git commit it was built from
/// (`0.1.0+1a2b3c4d5e6f`; `0.1.0+unknown` when built outside a git checkout). The commit
/// comes from `build.rs` (or `GRAPHEQA_GIT_COMMIT` set at build time); uncommitted edits on
/// it are not seen.
pub fn build_version() -> String {
    format!(
        "{}+{}",
        env!("CARGO_PKG_VERSION"),
        env!("GRAPHEQA_GIT_COMMIT")
    )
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
                let plain = |v: &Value| v.as_str().map_or_else(|| v.to_string(), str::to_owned);
                match key.as_str() {
                    "build" => format!("the build changed ({} → {})", plain(value), plain(now)),
                    "questions" => format!(
                        "the question set changed (hash {} → {})",
                        plain(value),
                        plain(now)
                    ),
                    _ => format!("{key}: {value} → {now}"),
                }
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
///
/// A fingerprint written before builds and question sets were recorded (no `build` or no
/// `questions`) is refused as another run's: nothing says which code or which questions made
/// those lines, so they are not mixed with this build's. Such files still read, merge and
/// report; only resuming them is refused.
pub fn claim(results: &Path, fingerprint: &RunFingerprint, new_run: bool) -> anyhow::Result<bool> {
    let previous = read(results)?;
    let has_lines = std::fs::metadata(results).is_ok_and(|m| m.len() > 0);
    let how = "rerun with the same settings to resume, choose another --out, or pass --new-run \
               to delete these results and start over";
    if !new_run {
        match &previous {
            Some(previous) if previous == fingerprint => return Ok(false),
            Some(previous) if previous.build.is_none() || previous.questions.is_none() => {
                anyhow::bail!(
                    "{} holds the results of a run that predates build and question-set \
                     fingerprints ({} records no build or no question hash), so nothing says \
                     which code or questions made them; {how}",
                    results.display(),
                    path_of(results).display()
                )
            }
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
            build: Some("0.1.0+aaaaaaaaaaaa".into()),
            questions: Some("00000000000000aa".into()),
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
    fn a_resume_after_the_question_set_changed_is_refused_naming_it() {
        let dir = tempfile::tempdir().unwrap();
        let results = dir.path().join("episodes.jsonl");
        claim(&results, &run("full"), false).unwrap();
        std::fs::write(&results, "{}\n").unwrap();
        let changed = RunFingerprint {
            questions: Some("00000000000000bb".into()),
            ..run("full")
        };
        let error = claim(&results, &changed, false).unwrap_err().to_string();
        assert!(
            error.contains("the question set changed (hash 00000000000000aa → 00000000000000bb)"),
            "{error}"
        );
        assert!(
            !error.contains("build"),
            "only what changed is named: {error}"
        );
        assert!(results.exists(), "a refusal deletes nothing");
        assert!(
            !claim(&results, &run("full"), false).unwrap(),
            "unchanged: resumed"
        );
    }

    #[test]
    fn a_resume_after_the_build_changed_is_refused_naming_it() {
        let dir = tempfile::tempdir().unwrap();
        let results = dir.path().join("episodes.jsonl");
        claim(&results, &run("full"), false).unwrap();
        std::fs::write(&results, "{}\n").unwrap();
        let rebuilt = RunFingerprint {
            build: Some("0.1.0+bbbbbbbbbbbb".into()),
            ..run("full")
        };
        let error = claim(&results, &rebuilt, false).unwrap_err().to_string();
        assert!(
            error.contains("the build changed (0.1.0+aaaaaaaaaaaa → 0.1.0+bbbbbbbbbbbb)"),
            "{error}"
        );
        assert!(
            !claim(&results, &run("full"), false).unwrap(),
            "unchanged: resumed"
        );
    }

    #[test]
    fn a_fingerprint_from_before_builds_and_question_sets_reads_but_does_not_resume() {
        let dir = tempfile::tempdir().unwrap();
        let results = dir.path().join("episodes.jsonl");
        // A fingerprint as written before the build and the question hash were recorded.
        let mut old = serde_json::to_value(run("full")).unwrap();
        let fields = old.as_object_mut().unwrap();
        fields.remove("build");
        fields.remove("questions");
        std::fs::write(path_of(&results), serde_json::to_vec(&old).unwrap()).unwrap();
        std::fs::write(&results, "{}\n").unwrap();
        let read_back = read(&results).unwrap().unwrap();
        assert_eq!((read_back.build, read_back.questions), (None, None));
        let error = claim(&results, &run("full"), false)
            .unwrap_err()
            .to_string();
        assert!(
            error.contains("predates build and question-set fingerprints"),
            "{error}"
        );
        assert!(
            claim(&results, &run("full"), true).unwrap(),
            "--new-run starts over"
        );
    }

    #[test]
    fn the_build_version_is_the_crate_version_and_a_commit() {
        let version = build_version();
        let (crate_version, commit) = version.split_once('+').unwrap();
        assert_eq!(crate_version, env!("CARGO_PKG_VERSION"));
        assert!(
            commit == "unknown" || commit.chars().all(|c| c.is_ascii_hexdigit()),
            "{version}"
        );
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
