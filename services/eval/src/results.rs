//! One JSON line per finished episode, appended, flushed and fsynced before the next, so a
//! killed run loses at most the episode in flight and a rerun skips what is done.

use std::{
    collections::{BTreeMap, BTreeSet, HashSet},
    fs::{File, OpenOptions},
    io::{self, BufRead, BufReader, Seek, SeekFrom, Write},
    path::{Path, PathBuf},
};

use serde::{Deserialize, Serialize};

use crate::fingerprint::{self, RunFingerprint};
use crate::shard::Shard;

/// How a finished episode stopped, recorded on its line as `stop`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stop {
    /// The planner was confident and stopped itself.
    Confident,
    /// It ran to the step budget (T_max), not confident.
    TMax,
    /// It stopped before T_max, not confident: nothing reachable was left to explore.
    UnconfidentBeforeTMax,
}

impl Stop {
    /// How an episode that took `planning_steps` of a budget of `t_max` stopped; `None` when
    /// it was not confident and the budget is unknown (a deployed orchestrator's own).
    pub fn of(confident: bool, planning_steps: u32, t_max: Option<u32>) -> Option<Self> {
        match (confident, t_max) {
            (true, _) => Some(Self::Confident),
            (false, Some(t_max)) if planning_steps >= t_max => Some(Self::TMax),
            (false, Some(_)) => Some(Self::UnconfidentBeforeTMax),
            (false, None) => None,
        }
    }
}

/// The record of one episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeLine {
    pub id: String,
    pub dataset: String,
    pub category: String,
    /// The storey the question is about and the episode starts on (HM-EQA's `floor`, the
    /// simulator's storey); `None` on lines written before it was recorded.
    #[serde(default)]
    pub floor: Option<u32>,
    /// The planner configuration's name (`heuristic`, `gpt-4o`, ...), for comparing runs.
    pub planner: String,
    /// `i/n` when the run was sharded.
    pub shard: Option<String>,
    pub question: String,
    pub answer_key: Option<String>,
    pub answer: String,
    pub confident: bool,
    /// Known for multiple choice with an answer key.
    pub success: Option<bool>,
    /// OpenEQA's LLM-Match mark, 1 (wrong) to 5 (right), for open-vocabulary episodes.
    #[serde(default)]
    pub llm_match_score: Option<u32>,
    /// Who gave the mark: the judge's model, or `string-match-judge-baseline` (not LLM-Match);
    /// `None` with a mark of 1 when the episode gave no answer to judge.
    #[serde(default)]
    pub judge_model: Option<String>,
    /// The rubric of the mark: "LLM-Match (our prompt)", "LLM-Match (OpenEQA's prompt)" or
    /// "string match (not LLM-Match)"; `None` on lines written before it was recorded (read
    /// as our prompt, the only one then) and when no judge was asked.
    #[serde(default)]
    pub judge_rubric: Option<String>,
    pub planning_steps: u32,
    pub trajectory_length_m: f64,
    pub prompt_tokens: u64,
    pub completion_tokens: u64,
    /// Total milliseconds and calls per pipeline stage.
    pub latency_ms: BTreeMap<String, (f64, u32)>,
    pub wall_ms: f64,
    /// Set when the episode failed: the stage and why.
    pub failure: Option<String>,
    /// Where the environment says the start pose came from (the dataset's start, an OpenEQA
    /// episode history's first pose, a seeded navigable point); `None` when it did not say.
    #[serde(default)]
    pub start_source: Option<String>,
    /// The question's [`crate::EpisodeSpec::question_hash`], so a report pairing two runs by
    /// id can tell they asked the same question; `None` on lines written before it was
    /// recorded.
    #[serde(default)]
    pub question_hash: Option<String>,
    /// How the episode stopped ([`Stop`]); `None` when it failed, on lines written before it
    /// was recorded, and when it was not confident under an unknown T_max. Read it through
    /// [`Self::stopped`].
    #[serde(default)]
    pub stop: Option<Stop>,
}

impl EpisodeLine {
    /// How the episode stopped: as recorded, else confident when the line says so (older
    /// lines); `None` for an unconfident line that does not say whether it reached T_max.
    pub fn stopped(&self) -> Option<Stop> {
        self.stop.or(self.confident.then_some(Stop::Confident))
    }
}

/// An append-only results file.
#[derive(Debug)]
pub struct ResultsFile {
    path: PathBuf,
    file: File,
    done: HashSet<String>,
}

/// Reads every complete line of a results file; a torn last line (a kill mid-write) is
/// ignored, and reported as the byte length of the intact prefix.
pub fn read_lines(path: &Path) -> io::Result<(Vec<EpisodeLine>, u64)> {
    let file = match File::open(path) {
        Ok(file) => file,
        Err(error) if error.kind() == io::ErrorKind::NotFound => return Ok((Vec::new(), 0)),
        Err(error) => return Err(error),
    };
    let mut reader = BufReader::new(file);
    let mut lines = Vec::new();
    let mut intact = 0u64;
    let mut buffer = String::new();
    loop {
        buffer.clear();
        let read = reader.read_line(&mut buffer)?;
        if read == 0 || !buffer.ends_with('\n') {
            break;
        }
        match serde_json::from_str::<EpisodeLine>(buffer.trim_end()) {
            Ok(line) => lines.push(line),
            Err(error) => {
                return Err(io::Error::new(
                    io::ErrorKind::InvalidData,
                    format!("{}: line {}: {error}", path.display(), lines.len() + 1),
                ));
            }
        }
        intact += read as u64;
    }
    Ok((lines, intact))
}

impl ResultsFile {
    /// Opens (or creates) `path`, dropping a torn last line so appends stay line-aligned.
    pub fn open(path: &Path) -> io::Result<Self> {
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)?;
        }
        let (lines, intact) = read_lines(path)?;
        let mut file = OpenOptions::new()
            .create(true)
            .read(true)
            .write(true)
            .truncate(false)
            .open(path)?;
        if file.metadata()?.len() != intact {
            file.set_len(intact)?;
            file.sync_all()?;
        }
        file.seek(SeekFrom::End(0))?;
        Ok(Self {
            path: path.to_owned(),
            file,
            done: lines.into_iter().map(|line| line.id).collect(),
        })
    }

    pub fn is_done(&self, id: &str) -> bool {
        self.done.contains(id)
    }

    /// Appends one line and makes it durable before returning.
    pub fn append(&mut self, line: &EpisodeLine) -> io::Result<()> {
        if !self.done.insert(line.id.clone()) {
            return Ok(());
        }
        let mut json = serde_json::to_vec(line).map_err(io::Error::other)?;
        json.push(b'\n');
        self.file.write_all(&json)?;
        self.file.sync_data()
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// Why shard files cannot be merged.
#[derive(Debug, thiserror::Error)]
pub enum MergeError {
    #[error(transparent)]
    Io(#[from] io::Error),
    #[error("no shard files (episodes.shard-I-of-N.jsonl) in {0}")]
    Nothing(String),
    #[error("shard files disagree on the shard count: {0:?}")]
    Counts(BTreeSet<u32>),
    #[error("shards missing: {0:?} of {1}")]
    Missing(Vec<u32>, u32),
    #[error("episode {id} appears in more than one shard ({first} and {second})")]
    Overlap {
        id: String,
        first: String,
        second: String,
    },
    /// The shards were not all made by one run (or say nothing of how they were made).
    #[error("shards of different runs cannot be merged: {0}")]
    Runs(String),
}

fn shard_of_file(path: &Path) -> Option<Shard> {
    let name = path.file_name()?.to_str()?;
    let middle = name
        .strip_prefix("episodes.shard-")?
        .strip_suffix(".jsonl")?;
    let (index, count) = middle.split_once("-of-")?;
    format!("{index}/{count}").parse().ok()
}

/// Joins `dir`'s shard files into `dir/episodes.jsonl`, refusing a missing shard, mixed shard
/// counts, or an episode in two shards. Returns the number of episodes.
pub fn merge(dir: &Path) -> Result<usize, MergeError> {
    let mut shards: Vec<(Shard, PathBuf)> = std::fs::read_dir(dir)?
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter_map(|path| shard_of_file(&path).map(|shard| (shard, path)))
        .collect();
    shards.sort();
    let Some((first, _)) = shards.first() else {
        return Err(MergeError::Nothing(dir.display().to_string()));
    };
    let counts: BTreeSet<u32> = shards.iter().map(|(s, _)| s.count).collect();
    if counts.len() > 1 {
        return Err(MergeError::Counts(counts));
    }
    let count = first.count;
    let present: BTreeSet<u32> = shards.iter().map(|(s, _)| s.index).collect();
    let missing: Vec<u32> = (0..count).filter(|i| !present.contains(i)).collect();
    if !missing.is_empty() {
        return Err(MergeError::Missing(missing, count));
    }
    let run = one_run(&shards)?;
    let mut owner: BTreeMap<String, String> = BTreeMap::new();
    let mut merged = Vec::new();
    for (shard, path) in &shards {
        let (lines, _) = read_lines(path)?;
        for line in lines {
            if let Some(first) = owner.insert(line.id.clone(), shard.to_string()) {
                return Err(MergeError::Overlap {
                    id: line.id,
                    first,
                    second: shard.to_string(),
                });
            }
            merged.push(line);
        }
    }
    let target = dir.join("episodes.jsonl");
    let temporary = dir.join(".episodes.jsonl.tmp");
    {
        let mut file = File::create(&temporary)?;
        for line in &merged {
            serde_json::to_writer(&mut file, line).map_err(io::Error::other)?;
            file.write_all(b"\n")?;
        }
        file.sync_all()?;
    }
    std::fs::rename(&temporary, &target)?;
    fingerprint::write(&target, &run).map_err(|e| MergeError::Runs(format!("{e:#}")))?;
    Ok(merged.len())
}

/// The run every shard was made by; refused when one has no fingerprint or another run's.
fn one_run(shards: &[(Shard, PathBuf)]) -> Result<RunFingerprint, MergeError> {
    let mut runs = Vec::new();
    for (shard, path) in shards {
        let run = fingerprint::read(path)
            .map_err(|e| MergeError::Runs(format!("{e:#}")))?
            .ok_or_else(|| {
                MergeError::Runs(format!(
                    "shard {shard} has no {}",
                    fingerprint::path_of(path).display()
                ))
            })?;
        runs.push((shard, run));
    }
    let (first_shard, first) = &runs[0];
    if let Some((shard, _)) = runs.iter().find(|(_, run)| run != first) {
        return Err(MergeError::Runs(format!(
            "shard {shard} was made by another run than shard {first_shard}"
        )));
    }
    Ok(first.clone())
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::fingerprint::tests::run;

    pub(crate) fn line(
        id: &str,
        category: &str,
        success: bool,
        steps: u32,
        length: f64,
    ) -> EpisodeLine {
        EpisodeLine {
            id: id.into(),
            dataset: "synth".into(),
            category: category.into(),
            floor: Some(0),
            planner: "heuristic".into(),
            shard: None,
            question: "q".into(),
            answer_key: Some("A".into()),
            answer: if success { "A".into() } else { "B".into() },
            confident: true,
            success: Some(success),
            llm_match_score: None,
            judge_model: None,
            judge_rubric: None,
            planning_steps: steps,
            trajectory_length_m: length,
            prompt_tokens: 100,
            completion_tokens: 10,
            latency_ms: BTreeMap::new(),
            wall_ms: 5.0,
            failure: None,
            start_source: None,
            question_hash: None,
            stop: None,
        }
    }

    #[test]
    fn a_stop_is_confident_at_t_max_or_unconfident_before_it_and_old_lines_still_read() {
        assert_eq!(Stop::of(true, 3, Some(20)), Some(Stop::Confident));
        assert_eq!(Stop::of(false, 20, Some(20)), Some(Stop::TMax));
        assert_eq!(
            Stop::of(false, 4, Some(20)),
            Some(Stop::UnconfidentBeforeTMax)
        );
        assert_eq!(Stop::of(false, 4, None), None);
        assert_eq!(
            serde_json::to_value(Stop::UnconfidentBeforeTMax).unwrap(),
            "unconfident_before_t_max"
        );
        // A line written before `stop` (and `question_hash`) were recorded.
        let mut old = serde_json::to_value(line("a", "count", true, 2, 3.0)).unwrap();
        let fields = old.as_object_mut().unwrap();
        fields.remove("stop");
        fields.remove("question_hash");
        let read: EpisodeLine = serde_json::from_value(old).unwrap();
        assert_eq!((read.stop, read.stopped()), (None, Some(Stop::Confident)));
        let unsure = EpisodeLine {
            confident: false,
            ..read
        };
        assert_eq!(unsure.stopped(), None);
    }

    #[test]
    fn a_torn_last_line_is_dropped_and_appends_resume() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("episodes.jsonl");
        let mut file = ResultsFile::open(&path).unwrap();
        file.append(&line("a", "count", true, 2, 3.0)).unwrap();
        file.append(&line("b", "count", false, 4, 1.0)).unwrap();
        drop(file);
        // A kill in the middle of writing the third line.
        let mut raw = OpenOptions::new().append(true).open(&path).unwrap();
        raw.write_all(br#"{"id":"c","data"#).unwrap();
        drop(raw);

        let mut resumed = ResultsFile::open(&path).unwrap();
        assert!(resumed.is_done("a") && resumed.is_done("b") && !resumed.is_done("c"));
        resumed.append(&line("c", "state", true, 1, 0.5)).unwrap();
        // Appending a finished episode again writes nothing.
        resumed.append(&line("a", "count", true, 2, 3.0)).unwrap();
        let (lines, _) = read_lines(&path).unwrap();
        let ids: Vec<_> = lines.iter().map(|l| l.id.as_str()).collect();
        assert_eq!(ids, ["a", "b", "c"]);
    }

    #[test]
    fn merge_refuses_missing_and_overlapping_shards() {
        let dir = tempfile::tempdir().unwrap();
        let write = |shard: &str, ids: &[&str]| {
            let shard: Shard = shard.parse().unwrap();
            let path = dir.path().join(shard.file_name());
            fingerprint::write(&path, &run("full")).unwrap();
            let mut file = ResultsFile::open(&path).unwrap();
            for id in ids {
                file.append(&line(id, "count", true, 1, 1.0)).unwrap();
            }
        };
        write("0/3", &["a", "d"]);
        write("2/3", &["c"]);
        assert!(matches!(merge(dir.path()), Err(MergeError::Missing(m, 3)) if m == vec![1]));
        write("1/3", &["b", "a"]);
        assert!(matches!(merge(dir.path()), Err(MergeError::Overlap { id, .. }) if id == "a"));
        std::fs::remove_file(dir.path().join("episodes.shard-1-of-3.jsonl")).unwrap();
        write("1/3", &["b"]);
        // A shard of another run is refused.
        let third = dir.path().join("episodes.shard-2-of-3.jsonl");
        fingerprint::write(&third, &run("vis")).unwrap();
        assert!(matches!(merge(dir.path()), Err(MergeError::Runs(m)) if m.contains("shard 2/3")));
        fingerprint::write(&third, &run("full")).unwrap();
        assert_eq!(merge(dir.path()).unwrap(), 4);
        let merged = dir.path().join("episodes.jsonl");
        let (lines, _) = read_lines(&merged).unwrap();
        assert_eq!(lines.len(), 4);
        // The merged file carries the shards' run, so a rerun into it resumes.
        assert_eq!(fingerprint::read(&merged).unwrap(), Some(run("full")));
    }
}
