//! `--rerun` of `grapheqa ask`, `demo` and `eval`: Rerun recordings of episode records, made
//! by the Python package's converter (`python -m grapheqa rerun EPISODE_DIR -o FILE.rrd`) once
//! the record is written. The Rust `rerun` crate is not built in: see docs/rerun.md for why.

use std::{
    path::{Path, PathBuf},
    process::Command,
};

use anyhow::Context as _;

/// What to install when the converter is missing.
const INSTALL: &str =
    "pip install ./clients/python rerun-sdk==0.46.1 (or: pip install 'grapheqa[rerun]')";

/// The Python interpreter: `GRAPHEQA_PYTHON`, else `python3`.
fn python() -> PathBuf {
    std::env::var_os("GRAPHEQA_PYTHON").map_or_else(|| PathBuf::from("python3"), PathBuf::from)
}

/// Converts the record directory `episode` into the recording `out`; a missing converter is
/// named with what to install.
pub fn record(episode: &Path, out: &Path) -> anyhow::Result<()> {
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)
            .with_context(|| format!("--rerun: creating {}", parent.display()))?;
    }
    let python = python();
    let output = Command::new(&python)
        .args(["-m", "grapheqa", "rerun"])
        .arg(episode)
        .arg("-o")
        .arg(out)
        .output()
        .with_context(|| {
            format!(
                "--rerun: running {} (install Python 3 and {INSTALL})",
                python.display()
            )
        })?;
    if !output.status.success() {
        let stderr = String::from_utf8_lossy(&output.stderr);
        // No package, one without the converter (older), or no Rerun SDK.
        let missing = [
            "No module named grapheqa",
            "invalid choice: 'rerun'",
            "Rerun SDK",
        ]
        .iter()
        .any(|m| stderr.contains(m));
        anyhow::bail!(
            "--rerun: converting {} failed{}: {}",
            episode.display(),
            if missing {
                format!(" ({INSTALL})")
            } else {
                String::new()
            },
            stderr.trim()
        );
    }
    Ok(())
}

/// Converts every episode record under `records` into `out_dir/<episode id>.rrd`; returns the
/// recordings written.
pub fn record_all(records: &Path, out_dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let mut episodes: Vec<PathBuf> = std::fs::read_dir(records)
        .with_context(|| format!("--rerun: reading {}", records.display()))?
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.join("request.json").is_file())
        .collect();
    episodes.sort();
    let mut written = Vec::new();
    for episode in &episodes {
        let name = episode.file_name().unwrap_or_default();
        let out = out_dir.join(name).with_extension("rrd");
        record(episode, &out)?;
        written.push(out);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

    use super::*;

    #[test]
    fn only_directories_holding_an_episode_record_are_converted() {
        let dir = tempfile::tempdir().unwrap();
        // A directory without request.json is not an episode record: nothing to convert, so
        // no converter is needed.
        std::fs::create_dir_all(dir.path().join("records/not-an-episode")).unwrap();
        let written = record_all(&dir.path().join("records"), &dir.path().join("rrd")).unwrap();
        assert!(written.is_empty());
        let missing = record_all(&dir.path().join("nothing"), dir.path()).unwrap_err();
        assert!(
            missing.to_string().contains("--rerun: reading"),
            "{missing}"
        );
    }
}
