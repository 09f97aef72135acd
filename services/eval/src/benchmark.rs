//! A benchmark run as `grapheqa eval` makes it, and as `grapheqa bench episodes` makes it
//! too, so both take one code path: the dataset's episodes ([`Benchmark::specs`]: with
//! OpenEQA choices, one shard), the results file claimed for this run and no other
//! ([`Benchmark::claim`]), then [`Benchmark::run`]: the orchestrator and judge where asked
//! (every library in this process, or a deployment through the gRPC clients), the
//! [`runner`], and OpenEQA's predictions file. Nothing here prints; the caller
//! reports each phase.

use std::{
    path::{Path, PathBuf},
    sync::Arc,
    time::Duration,
};

use anyhow::Context as _;
use grapheqa_planner::BackendKind;
use grapheqa_proto::{
    service::{Orchestrator, Planner},
    v1::Variant,
};
use grapheqa_runtime::security::ClientSecurity;
use grapheqa_sim::HouseConfig;
use grapheqa_stack::{InProcess, StackConfig, in_process, remote};
use indicatif::ProgressBar;

use crate::{
    EpisodeSpec, datasets,
    fingerprint::{self, RunFingerprint},
    judge::{self, Judge},
    predictions,
    results::{self, ResultsFile},
    runner::{self, RunStats},
    shard::Shard,
};

/// The name of a loop variant in result labels and run fingerprints, as `--variant` spells it.
pub fn variant_name(variant: Variant) -> &'static str {
    match variant {
        Variant::Unspecified | Variant::Full => "full",
        Variant::SceneGraphOnly => "sg",
        Variant::VisionOnly => "vis",
        Variant::NoEnrichment => "no-enrich",
        Variant::CurrentView => "curr-view",
        Variant::MapFirst => "map-first",
    }
}

/// The name recorded on every result line when none is given: the planner backend's, with
/// the variant appended unless it is the full method (`heuristic`, `heuristic-sg`).
pub fn default_label(backend: BackendKind, variant: Variant) -> String {
    let backend = format!("{backend:?}").to_lowercase();
    match variant_name(variant) {
        "full" => backend,
        name => format!("{backend}-{name}"),
    }
}

/// One benchmark run's settings (the configuration of the services aside).
#[derive(Debug, Clone)]
pub struct Benchmark {
    /// `synth:A..B`, `synth-open:A..B`, `hm-eqa:DIR` or `open-eqa:FILE.json`.
    pub dataset: String,
    /// OpenEQA only: the multiple-choice file (question_id to choices and answer).
    pub choices: Option<PathBuf>,
    pub shard: Option<Shard>,
    /// Name recorded on every result line ([`default_label`] when the user gives none).
    pub label: String,
    pub variant: Variant,
    /// Episodes in flight at once.
    pub workers: usize,
    /// Results directory: `episodes.jsonl` (a shard's own file) and `episodes/` records.
    pub out: PathBuf,
    /// Delete the results already in `out` (of any run) and start over.
    pub new_run: bool,
    /// T_max when overridden; otherwise the configuration's.
    pub max_steps: Option<u32>,
    /// A deployed orchestrator's URL; `None`: every service's library in this process.
    pub orchestrator: Option<String>,
    /// An external EnvironmentService every episode runs in (a Habitat bridge): the
    /// in-process stack's environment, or the one a deployed orchestrator is asked to dial.
    pub environment: Option<String>,
    /// The planner that grades open-vocabulary answers; `None`: the one in this process.
    pub judge: Option<String>,
    /// How to reach `orchestrator` and `judge`.
    pub security: ClientSecurity,
}

/// The questions of a run: this shard's episodes, and the hash of the dataset's whole
/// question set ([`crate::question_set_hash`], the same for every shard) for its fingerprint.
#[derive(Debug, Clone)]
pub struct Questions {
    pub specs: Vec<EpisodeSpec>,
    pub hash: String,
}

/// How a run ended, for the caller's summary.
#[derive(Debug, Clone)]
pub struct Finished {
    pub stats: RunStats,
    /// OpenEQA predictions written next to the results (`open-eqa:` datasets, unsharded).
    pub predictions: Option<usize>,
}

impl Benchmark {
    /// The results file of this run: `episodes.jsonl`, or the shard's own.
    pub fn results_path(&self) -> PathBuf {
        self.out.join(
            self.shard
                .map_or_else(|| "episodes.jsonl".to_owned(), Shard::file_name),
        )
    }

    /// Where the episode records of in-process runs go.
    pub fn records_dir(&self) -> PathBuf {
        self.out.join("episodes")
    }

    /// The episodes of the dataset (synthetic ones generated with `house`, the `[sim.house]`
    /// the simulator serves, which with a deployed orchestrator must match the deployed one),
    /// with the choices applied and only this shard's, and the hash of the whole set.
    pub fn questions(&self, house: &HouseConfig) -> anyhow::Result<Questions> {
        let mut specs = datasets::load(&self.dataset, house)?;
        if let Some(path) = &self.choices {
            specs = datasets::with_choices(specs, path)?;
        }
        let hash = crate::question_set_hash(&specs);
        if let Some(shard) = self.shard {
            specs = shard.select(specs);
        }
        Ok(Questions { specs, hash })
    }

    /// What decides this run's outcomes, kept next to its results file: the settings, this
    /// build and the question set (`questions`, [`Questions::hash`]).
    fn fingerprint(&self, config: &StackConfig, questions: &str) -> anyhow::Result<RunFingerprint> {
        Ok(RunFingerprint {
            dataset: self.dataset.clone(),
            choices: self.choices.as_ref().map(|p| p.display().to_string()),
            planner: self.label.clone(),
            variant: variant_name(self.variant).to_owned(),
            max_steps: self.max_steps,
            orchestrator: self
                .orchestrator
                .clone()
                .unwrap_or_else(|| "in-process".into()),
            environment: self.environment.clone(),
            config: RunFingerprint::config_hash(config)?,
            build: Some(fingerprint::build_version()),
            questions: Some(questions.to_owned()),
        })
    }

    /// Opens the results file for this run with `config` over `questions` (the hash of
    /// [`Self::questions`]) ([`fingerprint::claim`]: the same run resumes it, another, or the
    /// same settings with another build or question set, is refused unless `new_run`); true
    /// when previous results were deleted.
    pub fn claim(
        &self,
        config: &StackConfig,
        questions: &str,
    ) -> anyhow::Result<(ResultsFile, bool)> {
        let file = self.results_path();
        let run = self.fingerprint(config, questions)?;
        let deleted = fingerprint::claim(&file, &run, self.new_run)?;
        let results =
            ResultsFile::open(&file).with_context(|| format!("opening {}", file.display()))?;
        Ok((results, deleted))
    }

    /// The orchestrator to run on, and the planner in this process when there is one.
    async fn orchestrator(
        &self,
        config: &StackConfig,
    ) -> anyhow::Result<(Arc<dyn Orchestrator>, Option<Arc<dyn Planner>>)> {
        Ok(match &self.orchestrator {
            Some(url) => {
                let deadline = Duration::from_secs_f64(config.orchestrator.deadlines.rpc_s);
                (
                    remote::orchestrator(url, &self.security, deadline).await?,
                    None,
                )
            }
            None => {
                let mut config = config.clone();
                config.orchestrator.record_dir = self.records_dir();
                config.orchestrator.max_running_episodes = self.workers.max(1);
                // In-process, the stack itself runs on the named environment: its
                // orchestrator calls the services it was given and dials none.
                let stack = match &self.environment {
                    Some(url) => {
                        let environment =
                            in_process::remote_environment(url, &self.security, &config).await?;
                        InProcess::with_environment(&config, environment)?
                    }
                    None => InProcess::build(&config)?,
                };
                (stack.orchestrator, Some(stack.planner))
            }
        })
    }

    /// Runs `specs` not yet in `results` with the services of `config`, grading
    /// open-vocabulary answers by the judge: `--judge`'s planner, else the in-process
    /// planner, else one built here from `[planner]`. Then, unsharded, writes OpenEQA's
    /// predictions for an `open-eqa:` dataset (a shard holds part of the questions: `eval
    /// merge` writes the predictions of the whole).
    pub async fn run(
        &self,
        config: &StackConfig,
        specs: Vec<EpisodeSpec>,
        results: &mut ResultsFile,
        progress: &ProgressBar,
    ) -> anyhow::Result<Finished> {
        let (orchestrator, local_planner) = self.orchestrator(config).await?;
        let judge = match (&self.judge, local_planner) {
            _ if !specs.iter().any(judge::is_open_vocabulary) => None,
            (Some(url), _) => {
                let deadline = Duration::from_secs_f64(config.orchestrator.deadlines.planner_s);
                let what = "the judge (a planner)";
                Some(Judge::new(
                    remote::planner(what, url, &self.security, deadline).await?,
                ))
            }
            (None, Some(planner)) => Some(Judge::new(planner)),
            (None, None) => Some(Judge::new(in_process::planner(&config.planner)?)),
        };
        let options = runner::RunOptions {
            workers: self.workers,
            planner: self.label.clone(),
            shard: self.shard,
            // In-process, the configuration's T_max is the one the episodes run with, so it is
            // sent explicitly and every line can say whether it ran to T_max; a deployed
            // orchestrator keeps its own unless overridden.
            max_steps: self.max_steps.or(self
                .orchestrator
                .is_none()
                .then_some(config.orchestrator.episode.max_steps)),
            variant: Some(self.variant),
            // In-process, the stack runs on the environment already; a deployed orchestrator
            // is asked to dial it per episode.
            environment: self
                .environment
                .clone()
                .filter(|_| self.orchestrator.is_some()),
        };
        let stats = runner::run(specs, results, orchestrator, judge, options, progress).await?;
        let predictions = match self.shard {
            Some(_) => None,
            None => predictions::write_for_dataset(
                &self.out,
                &self.dataset,
                self.choices.as_deref(),
                &self.results_path(),
            )?,
        };
        Ok(Finished { stats, predictions })
    }
}

/// Joins `dir`'s shard files into `episodes.jsonl` ([`results::merge`]) and, for an
/// `open-eqa:` run, writes OpenEQA's predictions of the whole; returns the episodes merged and
/// the predictions written.
pub fn merge(dir: &Path) -> anyhow::Result<(usize, Option<usize>)> {
    let episodes = results::merge(dir)?;
    let merged = dir.join("episodes.jsonl");
    let predictions = match fingerprint::read(&merged)? {
        Some(run) => {
            let choices = run.choices.as_deref().map(Path::new);
            predictions::write_for_dataset(dir, &run.dataset, choices, &merged)?
        }
        None => None,
    };
    Ok((episodes, predictions))
}

/// Peak resident memory of this process, MiB, from /proc (Linux), for a run's summary.
pub fn peak_rss_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

    use super::*;

    fn benchmark(out: &Path) -> Benchmark {
        Benchmark {
            dataset: "synth:0..0".into(),
            choices: None,
            shard: None,
            label: "heuristic".into(),
            variant: Variant::Full,
            workers: 1,
            out: out.to_owned(),
            new_run: false,
            max_steps: Some(1),
            orchestrator: None,
            environment: None,
            judge: None,
            security: ClientSecurity::default(),
        }
    }

    #[test]
    fn labels_name_the_backend_and_any_variant_but_the_full_method() {
        assert_eq!(
            default_label(BackendKind::Heuristic, Variant::Full),
            "heuristic"
        );
        assert_eq!(
            default_label(BackendKind::Prior, Variant::NoEnrichment),
            "prior-no-enrich"
        );
        assert_eq!(variant_name(Variant::Unspecified), "full");
    }

    #[test]
    fn a_shard_has_its_own_results_file_and_only_its_episodes() {
        let dir = tempfile::tempdir().unwrap();
        let all = benchmark(dir.path());
        assert_eq!(all.results_path(), dir.path().join("episodes.jsonl"));
        let shard = Benchmark {
            shard: Some(Shard { index: 1, count: 3 }),
            ..benchmark(dir.path())
        };
        assert_eq!(
            shard.results_path(),
            dir.path().join("episodes.shard-1-of-3.jsonl")
        );
        let house = HouseConfig::default();
        let (every, part) = (
            all.questions(&house).unwrap(),
            shard.questions(&house).unwrap(),
        );
        assert_eq!(
            every.hash, part.hash,
            "a shard's run has the whole set's hash"
        );
        let (every, part) = (every.specs, part.specs);
        assert!(!part.is_empty() && part.len() < every.len());
        assert!(part.iter().all(|s| every.contains(s)));
    }

    #[test]
    fn a_claimed_run_is_resumed_by_itself_and_refused_to_another_configuration() {
        let dir = tempfile::tempdir().unwrap();
        let run = benchmark(dir.path());
        let config = StackConfig::default();
        assert!(!run.claim(&config, "q").unwrap().1);
        assert!(fingerprint::path_of(&run.results_path()).is_file());
        assert!(!run.claim(&config, "q").unwrap().1, "the same run resumes");
        let mut other = config.clone();
        other.planner.backend = BackendKind::Prior;
        assert!(
            run.claim(&other, "q").is_err(),
            "another configuration is refused"
        );
        let anew = Benchmark {
            new_run: true,
            ..benchmark(dir.path())
        };
        assert!(
            anew.claim(&other, "q").unwrap().1,
            "--new-run deletes the results"
        );
    }

    #[test]
    fn a_resume_over_a_changed_question_set_is_refused_and_an_unchanged_one_resumes() {
        let dir = tempfile::tempdir().unwrap();
        let run = benchmark(dir.path());
        let (config, house) = (StackConfig::default(), HouseConfig::default());
        let questions = run.questions(&house).unwrap();
        run.claim(&config, &questions.hash).unwrap();
        // The same questions generated again: the same hash, resumed.
        let again = run.questions(&house).unwrap();
        assert_eq!(again.hash, questions.hash);
        assert!(!run.claim(&config, &again.hash).unwrap().1);
        let written = fingerprint::read(&run.results_path()).unwrap().unwrap();
        assert_eq!(written.build, Some(fingerprint::build_version()));
        // One answer edited, as a generator change would: refused, naming the question set.
        let mut changed = questions.specs.clone();
        changed[0].answer_text = Some("something else".into());
        let hash = crate::question_set_hash(&changed);
        assert_ne!(hash, questions.hash);
        let error = run.claim(&config, &hash).unwrap_err().to_string();
        assert!(
            error.contains(&format!(
                "the question set changed (hash {} → {hash})",
                questions.hash
            )),
            "{error}"
        );
    }
}
