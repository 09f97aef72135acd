//! `grapheqa config`: the configuration in effect as TOML with the file's warnings on stderr,
//! and `--reference`, the text of docs/configuration.md.

#![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

use std::process::Command;

fn grapheqa(args: &[&str]) -> (String, String, bool) {
    let output = Command::new(env!("CARGO_BIN_EXE_grapheqa"))
        .args(args)
        .env_remove("GRAPHEQA_CONFIG")
        .output()
        .unwrap();
    (
        String::from_utf8(output.stdout).unwrap(),
        String::from_utf8(output.stderr).unwrap(),
        output.status.success(),
    )
}

#[test]
fn config_reference_prints_docs_configuration_md() {
    let (stdout, _, ok) = grapheqa(&["config", "--reference"]);
    assert!(ok);
    let committed = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/configuration.md");
    assert_eq!(stdout, std::fs::read_to_string(committed).unwrap());
}

#[test]
fn config_prints_the_effective_toml_and_names_moved_keys_on_stderr() {
    let old = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../services/stack/tests/fixtures/grapheqa-d562f49.toml"
    );
    let (stdout, stderr, ok) = grapheqa(&["config", "--config", old]);
    assert!(ok, "{stderr}");
    assert!(
        stderr.contains("use `orchestrator.episode.top_k`"),
        "{stderr}"
    );
    let tables: toml::Table = stdout.parse().unwrap();
    assert_eq!(
        tables["orchestrator"]["episode"]["look_around_frames"].as_integer(),
        Some(12)
    );
    assert_eq!(tables["world"]["half_extent_m"].as_float(), Some(200.0));
    assert!(tables.contains_key("perception"));
    // Without a file: the defaults, no warnings, no perception service.
    let (stdout, stderr, ok) = grapheqa(&["config"]);
    assert!(ok && stderr.is_empty(), "{stderr}");
    let tables: toml::Table = stdout.parse().unwrap();
    assert_eq!(
        tables["mapping"]["tsdf"]["voxel_size_m"].as_float(),
        Some(0.1)
    );
    assert!(!tables.contains_key("perception"));
}
