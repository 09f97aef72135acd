//! Record retention: after each episode, the oldest finished records in `record_dir` are
//! deleted until the directory is within the configured count and byte budget, so an
//! orchestrator that runs for months next to a robot does not fill its disk.
//!
//! Only finished records are candidates: a running episode writes to `.<id>.partial/`, which
//! is skipped, and the record that has just finished is always kept. A directory without a
//! `result.json` is not a record and is never touched (the folder may hold other files).

use std::{
    fs, io,
    path::{Path, PathBuf},
    time::SystemTime,
};

use serde::{Deserialize, Serialize};

/// `[orchestrator.record_retention]`: how much of `record_dir` finished records may fill.
/// 0 means no bound; both 0 (the default) keeps every record, since records are the data of
/// an evaluation.
#[derive(
    Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(default, deny_unknown_fields)]
pub struct RecordRetention {
    /// Most finished records kept.
    pub max_episodes: usize,
    /// Most bytes all finished records may take together.
    pub max_bytes: u64,
}

impl RecordRetention {
    fn is_bounded(&self) -> bool {
        self.max_episodes > 0 || self.max_bytes > 0
    }

    fn exceeded(&self, count: usize, bytes: u64) -> bool {
        (self.max_episodes > 0 && count > self.max_episodes)
            || (self.max_bytes > 0 && bytes > self.max_bytes)
    }
}

/// One finished record.
struct Record {
    finished: SystemTime,
    path: PathBuf,
    bytes: u64,
}

/// Deletes the oldest finished records under `root` (by the time their `result.json` was
/// written) until `retention` holds, never `keep`; returns the deleted directories.
pub(crate) fn prune(
    root: &Path,
    retention: &RecordRetention,
    keep: &Path,
) -> io::Result<Vec<PathBuf>> {
    if !retention.is_bounded() {
        return Ok(Vec::new());
    }
    let mut records = Vec::new();
    for entry in fs::read_dir(root)? {
        let entry = entry?;
        let path = entry.path();
        let running = entry.file_name().to_string_lossy().starts_with('.');
        if running || !entry.file_type()?.is_dir() {
            continue;
        }
        // Gone meanwhile (another episode's prune) or not a record: not a candidate.
        let Ok(result) = fs::metadata(path.join("result.json")) else {
            continue;
        };
        // Sizes are walked only when a byte budget needs them: a count bound reads no tree.
        let bytes = if retention.max_bytes > 0 {
            tree_bytes(&path)?
        } else {
            0
        };
        records.push(Record {
            finished: result.modified()?,
            bytes,
            path,
        });
    }
    records.sort_by(|a, b| (a.finished, &a.path).cmp(&(b.finished, &b.path)));
    let mut count = records.len();
    let mut bytes: u64 = records.iter().map(|r| r.bytes).sum();
    let mut deleted = Vec::new();
    for record in records {
        if !retention.exceeded(count, bytes) {
            break;
        }
        if record.path == keep {
            continue;
        }
        match fs::remove_dir_all(&record.path) {
            Ok(()) => deleted.push(record.path),
            Err(error) if error.kind() == io::ErrorKind::NotFound => {}
            Err(error) => return Err(error),
        }
        count -= 1;
        bytes -= record.bytes;
    }
    Ok(deleted)
}

/// Bytes of the files under `path` (symbolic links are not followed).
fn tree_bytes(path: &Path) -> io::Result<u64> {
    let mut total = 0;
    for entry in fs::read_dir(path)? {
        let entry = entry?;
        let kind = entry.file_type()?;
        total += if kind.is_dir() {
            tree_bytes(&entry.path())?
        } else {
            entry.metadata()?.len()
        };
    }
    Ok(total)
}

#[cfg(test)]
mod tests {
    use std::time::Duration;

    use super::*;

    /// A finished record of `bytes` bytes whose result was written `age_s` seconds ago.
    fn record(root: &Path, id: &str, bytes: usize, age_s: u64) -> PathBuf {
        let path = root.join(id);
        fs::create_dir_all(path.join("steps/00")).unwrap();
        fs::write(path.join("steps/00/prompt.txt"), vec![b'x'; bytes]).unwrap();
        let result = fs::File::create(path.join("result.json")).unwrap();
        result
            .set_modified(SystemTime::now() - Duration::from_secs(age_s))
            .unwrap();
        path
    }

    fn names(root: &Path) -> Vec<String> {
        let mut names: Vec<_> = fs::read_dir(root)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn the_oldest_finished_records_go_first_and_nothing_else_is_touched() {
        let root = tempfile::tempdir().unwrap();
        let root = root.path();
        record(root, "ep-old", 10, 300);
        record(root, "ep-mid", 10, 200);
        let newest = record(root, "ep-new", 10, 0);
        fs::create_dir_all(root.join(".ep-running.partial")).unwrap();
        fs::create_dir_all(root.join("notes")).unwrap();
        let count = RecordRetention {
            max_episodes: 2,
            max_bytes: 0,
        };
        let deleted = prune(root, &count, &newest).unwrap();
        assert_eq!(deleted, vec![root.join("ep-old")]);
        assert_eq!(
            names(root),
            [".ep-running.partial", "ep-mid", "ep-new", "notes"]
        );
        // Within the bound, nothing more goes.
        assert!(prune(root, &count, &newest).unwrap().is_empty());
    }

    #[test]
    fn a_byte_budget_keeps_the_newest_records_that_fit_and_always_the_one_just_finished() {
        let root = tempfile::tempdir().unwrap();
        let root = root.path();
        record(root, "a", 1000, 30);
        record(root, "b", 1000, 20);
        let newest = record(root, "c", 5000, 10);
        let bytes = RecordRetention {
            max_episodes: 0,
            max_bytes: 2500,
        };
        prune(root, &bytes, &newest).unwrap();
        // c alone is over the budget, but it is the record just finished.
        assert_eq!(names(root), ["c"]);
        // Unbounded retention deletes nothing.
        record(root, "d", 1000, 40);
        assert!(
            prune(root, &RecordRetention::default(), &newest)
                .unwrap()
                .is_empty()
        );
        assert_eq!(names(root), ["c", "d"]);
    }
}
