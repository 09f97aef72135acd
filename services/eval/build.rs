//! Records the git commit this crate is built from as `GRAPHEQA_GIT_COMMIT` (12 hex digits, or
//! `unknown` when git or the repository is absent, e.g. a source tarball), for the build
//! version in run fingerprints. Cheap: one `git rev-parse`, rerun when HEAD or its ref moves.
//! A dirty work tree is not detected: the commit names the last commit, not the edits on it.

use std::{
    path::{Path, PathBuf},
    process::Command,
};

/// `git ARGS` in this crate's directory, trimmed; `None` when git fails.
fn git(args: &[&str]) -> Option<String> {
    let output = Command::new("git").args(args).output().ok()?;
    output
        .status
        .success()
        .then(|| String::from_utf8_lossy(&output.stdout).trim().to_owned())
        .filter(|s| !s.is_empty())
}

/// Asks cargo to rerun this script when `path` changes; a path that does not exist is left
/// out (cargo would rerun on every build).
fn watch(path: &Path) {
    if path.exists() {
        println!("cargo:rerun-if-changed={}", path.display());
    }
}

fn main() {
    println!("cargo:rerun-if-env-changed=GRAPHEQA_GIT_COMMIT");
    let commit = git(&["rev-parse", "--short=12", "HEAD"]);
    // Rerun when HEAD moves (a checkout) or the branch it names moves (a commit).
    if let Some(dir) = git(&["rev-parse", "--absolute-git-dir"]).map(PathBuf::from) {
        watch(&dir.join("HEAD"));
        if let (Some(reference), Some(common)) = (
            git(&["symbolic-ref", "-q", "HEAD"]),
            git(&["rev-parse", "--git-common-dir"]).map(PathBuf::from),
        ) {
            let common = if common.is_absolute() {
                common
            } else {
                std::env::current_dir().unwrap_or_default().join(common)
            };
            watch(&common.join(reference));
            watch(&common.join("packed-refs"));
        }
    }
    let commit = std::env::var("GRAPHEQA_GIT_COMMIT")
        .ok()
        .filter(|s| !s.is_empty())
        .or(commit)
        .unwrap_or_else(|| "unknown".to_owned());
    println!("cargo:rustc-env=GRAPHEQA_GIT_COMMIT={commit}");
}
