//! `docs/configuration.md` is the reference generated from the config types: this fails when
//! it is stale, naming the command that regenerates it.

#![allow(clippy::unwrap_used, reason = "test")]

use grapheqa_stack::reference;

#[test]
fn docs_configuration_md_is_generated_and_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/configuration.md");
    let generated = reference::markdown();
    if std::env::var_os("GRAPHEQA_UPDATE_REFERENCE").is_some() {
        std::fs::write(path, &generated).unwrap();
    }
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == generated,
        "docs/configuration.md is stale: regenerate it with `{}`",
        reference::REGENERATE
    );
}

#[test]
fn the_reference_holds_every_service_and_the_shared_tables_once() {
    let text = reference::markdown();
    for key in [
        "`server.max_message_bytes`",
        "`client.token`",
        "`server.addr`",
        "`mapping.server.*`",
        "`orchestrator.clients.mapping.*`",
        "`planner.openai.model`",
        "`planner.judge.openai.*`",
        "`planner.judge.anthropic.*`",
        "`sessions.max_sessions`",
        "`memory.sessions.*`",
        "`onnx.execution_providers`",
        "`memory.siglip.*`",
        "`perception.*`",
        "`orchestrator.external_environments.client.*`",
        "`world.half_extent_m`",
    ] {
        assert!(text.contains(key), "{key} missing");
    }
    assert!(!text.contains("`mapping.server.max_message_bytes`"));
    assert!(!text.contains("`mapping.server.addr`"));
    assert!(text.contains("`{ addr = \"0.0.0.0:50051\" }`"));
    assert!(!text.contains("`orchestrator.clients.mapping.token`"));
    assert!(!text.contains("`planner.judge.openai.model`"));
    assert!(!text.contains("`perception.execution_providers`"));
    assert!(!text.contains("`memory.siglip.intra_threads`"));
    assert!(!text.contains("`orchestrator.external_environments.client.token`"));
    assert!(text.contains("it does not inherit `[client]`"));
    assert!(!text.contains("`mapping.world.half_extent_m`"));
}

fn fixture(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
}

/// Issue 29: an old-style file (the README's examples at d562f49) loads in every service, with
/// one warning per moved key naming the new key, and keeps its meaning.
#[test]
fn an_old_style_file_loads_with_a_warning_per_moved_key_and_keeps_its_meaning() {
    use grapheqa_runtime::config::load_reporting;
    use grapheqa_runtime::security::SecretSource;
    use std::path::PathBuf;

    let env = |name: &str| SecretSource::Env(name.into());
    let old = fixture("grapheqa-d562f49.toml");
    let orchestrator =
        load_reporting::<grapheqa_orchestrator::OrchestratorConfig>(Some(&old)).unwrap();
    assert_moved(
        &orchestrator.deprecations,
        &[
            ("orchestrator.client", "client"),
            ("orchestrator.client.token_env", "client.token"),
            (
                "orchestrator.clients.mapping.token_env",
                "orchestrator.clients.mapping.token",
            ),
            ("memory.top_k", "orchestrator.episode.top_k"),
            (
                "sim.look_around_frames",
                "orchestrator.episode.look_around_frames",
            ),
        ],
    );
    // K and the look-around are the episode's now: what the file's memory and sim keys gave
    // the episodes the orchestrator runs.
    assert_eq!(orchestrator.config.episode.top_k, 2);
    assert_eq!(orchestrator.config.episode.look_around_frames, 12);
    let clients = &orchestrator.config.clients;
    // What `[orchestrator.client]` meant: every service without its own table.
    for own in [&clients.memory, &clients.planner, &clients.environment] {
        assert_eq!(own.ca_path, Some(PathBuf::from("certs/ca.pem")));
        assert_eq!(own.token, Some(env("GRAPHEQA_TOKEN")));
    }
    // `[orchestrator.clients.mapping]` replaced it whole, and still does.
    assert_eq!(clients.mapping.ca_path, None);
    assert_eq!(clients.mapping.token, Some(env("GRAPHEQA_MAPPING_TOKEN")));
    assert_eq!(orchestrator.config.record_retention.max_episodes, 5000);

    let mapping = load_reporting::<grapheqa_mapping::MappingConfig>(Some(&old)).unwrap();
    assert_moved(
        &mapping.deprecations,
        &[
            ("mapping.world", "world"),
            ("mapping.tsdf.min_depth_m", "mapping.depth_range_m[0]"),
            (
                "mapping.scene_graph.object_max_depth_m",
                "mapping.depth_range_m[1]",
            ),
            (
                "mapping.occupancy.obstacle_min_height_m",
                "mapping.occupancy.obstacle_height_range_m[0]",
            ),
            (
                "mapping.occupancy.obstacle_max_height_m",
                "mapping.occupancy.obstacle_height_range_m[1]",
            ),
            (
                "mapping.frontiers.max_agent_distance_m",
                "mapping.frontiers.agent_distance_range_m[1]",
            ),
            (
                "mapping.scene_graph.object_max_height_m",
                "mapping.scene_graph.object_height_range_m[1]",
            ),
            (
                "mapping.scene_graph.room_clearance_min_m",
                "mapping.scene_graph.room_clearance_sweep_m[0]",
            ),
            (
                "mapping.scene_graph.room_clearance_step_m",
                "mapping.scene_graph.room_clearance_sweep_m[2]",
            ),
        ],
    );
    let m = &mapping.config;
    assert_eq!(m.world.half_extent_m, 200.0);
    // Each pair: the file's bound, the other one's default.
    assert_eq!(m.depth_range_m, [0.2, 6.0]);
    assert_eq!(m.occupancy.obstacle_height_range_m, [0.1, 1.8]);
    assert_eq!(m.frontiers.agent_distance_range_m, [1.0, 8.0]);
    assert_eq!(m.scene_graph.object_height_range_m, [-0.3, 2.5]);
    assert_eq!(m.scene_graph.room_clearance_sweep_m, [0.6, 1.2, 0.2]);
    assert_eq!(mapping.config.server.max_message_bytes, 16 * 1024 * 1024);
    let memory = load_reporting::<grapheqa_memory::MemoryConfig>(Some(&old)).unwrap();
    assert_eq!(memory.config.scorer, grapheqa_memory::ScorerKind::Siglip);
    let sessions = memory.config.sessions;
    assert_eq!((sessions.max_sessions, sessions.idle_expiry_s), (128, 900));
    assert_eq!(sessions.max_sessions_per_client, None);
    assert_moved(
        &memory.deprecations,
        &[
            ("memory.max_sessions", "memory.sessions.max_sessions"),
            ("memory.idle_expiry_s", "memory.sessions.idle_expiry_s"),
            ("memory.top_k", "orchestrator.episode.top_k"),
            ("memory.world", "world"),
        ],
    );
    assert_eq!(memory.config.world.half_extent_m, 200.0);
    let planner = load_reporting::<grapheqa_planner::PlannerConfig>(Some(&old)).unwrap();
    assert_eq!(planner.config.openai.model, "gpt-4o");
    assert_eq!(planner.config.http.backoff_range_ms, [500, 20_000]);
    assert_eq!(planner.config.heuristic.confidences, [0.2, 0.6, 0.95]);
    assert_eq!(
        planner.config.judge.openeqa_prompts_dir,
        Some(PathBuf::from("open-eqa/prompts"))
    );
    // Read from the environment as before, and the version it sent.
    use grapheqa_planner::{EnvHeader, HeaderSetting};
    let headers = &planner.config.http.headers;
    assert_eq!(
        headers["api-key"],
        HeaderSetting::Env(EnvHeader {
            env: "AZURE_OPENAI_API_KEY".into()
        })
    );
    assert_eq!(
        headers["anthropic-version"],
        HeaderSetting::Text("2023-06-01".into())
    );
    assert_moved(
        &planner.deprecations,
        &[
            ("planner.http.header_envs", "planner.http.headers"),
            (
                "planner.judge.prompt_file",
                "planner.judge.openeqa_prompts_dir",
            ),
            (
                "planner.judge.prompt_extra_answers_file",
                "planner.judge.openeqa_prompts_dir",
            ),
            (
                "planner.anthropic.api_version",
                "planner.http.headers.\"anthropic-version\"",
            ),
            (
                "planner.heuristic.unseen_confidence",
                "planner.heuristic.confidences[0]",
            ),
            (
                "planner.heuristic.distant_confidence",
                "planner.heuristic.confidences[1]",
            ),
            (
                "planner.heuristic.verified_confidence",
                "planner.heuristic.confidences[2]",
            ),
            (
                "planner.http.backoff_initial_ms",
                "planner.http.backoff_range_ms[0]",
            ),
            (
                "planner.http.backoff_max_ms",
                "planner.http.backoff_range_ms[1]",
            ),
        ],
    );
    // The judge's block now inherits the planner's: the file's planner keys are the defaults,
    // so nothing it meant changes.
    assert_eq!(
        planner.config.judge.openai.base_url,
        "https://api.openai.com/v1"
    );
    assert_eq!(planner.config.judge.openai.model, "gpt-4o");
    assert!(planner.inherited.is_empty(), "{:?}", planner.inherited);
    let perception = load_reporting::<grapheqa_perception::PerceptionConfig>(Some(&old)).unwrap();
    assert_eq!(perception.config.classes.len(), 4);
    let sim = load_reporting::<grapheqa_sim::SimConfig>(Some(&old)).unwrap();
    let sessions = sim.config.sessions;
    assert_eq!(
        (sessions.max_sessions, sessions.max_sessions_per_client),
        (32, Some(4))
    );
    assert_eq!(sessions.idle_expiry_s, 1800);
    assert_eq!(sim.config.house.room_count_range, [5, 7]);
    assert_eq!(sim.config.camera.resolution, [320, 480]);
    assert_moved(
        &sim.deprecations,
        &[
            ("sim.house.min_rooms", "sim.house.room_count_range[0]"),
            ("sim.house.max_rooms", "sim.house.room_count_range[1]"),
            ("sim.camera.width", "sim.camera.resolution[0]"),
            ("sim.max_sessions", "sim.sessions.max_sessions"),
            (
                "sim.max_sessions_per_client",
                "sim.sessions.max_sessions_per_client",
            ),
            (
                "sim.look_around_frames",
                "orchestrator.episode.look_around_frames",
            ),
        ],
    );
    // One file for the whole stack loads too, its cross-service check included.
    grapheqa_stack::StackConfig::load(Some(&old)).unwrap();
}

/// `deprecations` names each of `moved` (old, new), in any order, and nothing else.
fn assert_moved(deprecations: &[grapheqa_runtime::config::Deprecation], moved: &[(&str, &str)]) {
    let mut got: Vec<(&str, &str)> = deprecations
        .iter()
        .map(|d| (d.old.as_str(), d.new.as_str()))
        .collect();
    let mut want = moved.to_vec();
    got.sort_unstable();
    want.sort_unstable();
    assert_eq!(got, want);
}

/// The episode's K must fit in what memory keeps, which neither service alone can check.
#[test]
fn an_episode_k_above_memorys_pixel_budget_is_refused_naming_both_keys() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("grapheqa.toml");
    std::fs::write(
        &path,
        "[orchestrator.episode]\ntop_k = 6\n[memory.buffer]\npixel_budget_frames = 4\n",
    )
    .unwrap();
    let error = grapheqa_stack::StackConfig::load(Some(&path))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("orchestrator.episode.top_k") && error.contains("pixel_budget_frames"),
        "{error}"
    );
}

/// A pair checks its order, naming the key, wherever its bounds came from.
#[test]
fn a_pair_out_of_order_is_refused_naming_it() {
    use grapheqa_runtime::config::load_reporting;

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("grapheqa.toml");
    for (toml, key) in [
        // An old file's lower bound above the default upper one.
        (
            "[mapping.tsdf]\nmin_depth_m = 7.0\n",
            "mapping.depth_range_m",
        ),
        (
            "[mapping.frontiers]\nagent_distance_range_m = [3.0, 2.0]\n",
            "mapping.frontiers.agent_distance_range_m",
        ),
        (
            "[mapping.scene_graph]\nroom_clearance_sweep_m = [1.2, 0.5, 0.1]\n",
            "room_clearance_sweep_m",
        ),
    ] {
        std::fs::write(&path, toml).unwrap();
        let error = load_reporting::<grapheqa_mapping::MappingConfig>(Some(&path))
            .unwrap_err()
            .to_string();
        assert!(error.contains(key), "{toml}: {error}");
    }
    std::fs::write(&path, "[sim.house]\nroom_count_range = [8, 5]\n").unwrap();
    let error = load_reporting::<grapheqa_sim::SimConfig>(Some(&path))
        .unwrap_err()
        .to_string();
    assert!(error.contains("sim.house.room_count_range"), "{error}");
    std::fs::write(&path, "[planner.http]\nbackoff_max_ms = 100\n").unwrap();
    let error = load_reporting::<grapheqa_planner::PlannerConfig>(Some(&path))
        .unwrap_err()
        .to_string();
    assert!(error.contains("planner.http.backoff_range_ms"), "{error}");
    // One old bound beside the new pair is a conflict.
    std::fs::write(
        &path,
        "[mapping]\ndepth_range_m = [0.1, 4.0]\n[mapping.tsdf]\nmax_depth_m = 5.0\n",
    )
    .unwrap();
    let error = load_reporting::<grapheqa_mapping::MappingConfig>(Some(&path))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("`mapping.tsdf.max_depth_m`") && error.contains("depth_range_m[1]"),
        "{error}"
    );
}

/// The objects stage's old far bound is refused, naming both keys, where it is not the far bound
/// of the map's one depth range (the file's or the default), since the map would then see
/// other depths than the file meant.
#[test]
fn an_old_object_max_depth_other_than_the_far_bound_is_refused_naming_both() {
    use grapheqa_runtime::config::load_reporting;

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("grapheqa.toml");
    for toml in [
        "[mapping.scene_graph]\nobject_max_depth_m = 5.0\n",
        "[mapping.tsdf]\nmax_depth_m = 4.0\n[mapping.scene_graph]\nobject_max_depth_m = 6.0\n",
    ] {
        std::fs::write(&path, toml).unwrap();
        let error = load_reporting::<grapheqa_mapping::MappingConfig>(Some(&path))
            .unwrap_err()
            .to_string();
        assert!(
            error.contains("mapping.scene_graph.object_max_depth_m")
                && error.contains("mapping.depth_range_m")
                && error.contains("one depth range"),
            "{toml}: {error}"
        );
    }
    // Another service does not read it.
    load_reporting::<grapheqa_sim::SimConfig>(Some(&path)).unwrap();
}

/// A file that sets a moved key and its new one is refused, naming both, by the service that
/// reads it.
#[test]
fn an_old_key_beside_its_new_one_is_a_conflict() {
    use grapheqa_runtime::config::{ConfigError, load_reporting};

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("grapheqa.toml");
    std::fs::write(
        &path,
        "[memory]\nmax_sessions = 3\n[memory.sessions]\nmax_sessions = 4\n",
    )
    .unwrap();
    let error = load_reporting::<grapheqa_memory::MemoryConfig>(Some(&path)).unwrap_err();
    assert!(
        matches!(&error, ConfigError::Conflict { old, new }
            if old == "memory.max_sessions" && new == "memory.sessions.max_sessions"),
        "{error}"
    );
}

/// The new shape: `[server]` and `[client]` once, each service's table over them.
#[test]
fn a_new_style_file_gives_each_service_the_shared_tables_under_its_own() {
    use grapheqa_runtime::{config::load_reporting, security::SecretSource};
    use std::path::PathBuf;

    let new = fixture("grapheqa-shared.toml");
    let mapping = load_reporting::<grapheqa_mapping::MappingConfig>(Some(&new))
        .unwrap()
        .config;
    let planner = load_reporting::<grapheqa_planner::PlannerConfig>(Some(&new))
        .unwrap()
        .config;
    assert_eq!(mapping.server.addr, "0.0.0.0:50051".parse().unwrap());
    assert_eq!(planner.server.addr, "0.0.0.0:50053".parse().unwrap());
    let tokens = |c: &grapheqa_runtime::ServerConfig| c.auth.clone().unwrap().tokens;
    let file = |path: &str| SecretSource::File(path.into());
    assert_eq!(tokens(&mapping.server), [file("/etc/grapheqa/tokens")]);
    assert_eq!(
        tokens(&planner.server),
        [file("/etc/grapheqa/planner-tokens")]
    );
    assert_eq!(
        mapping.server.tls.unwrap().identity,
        [
            PathBuf::from("certs/server.pem"),
            PathBuf::from("certs/server.key")
        ]
    );
    // `[sessions]` under each service's own table and its defaults.
    let memory = load_reporting::<grapheqa_memory::MemoryConfig>(Some(&new))
        .unwrap()
        .config;
    let sim = load_reporting::<grapheqa_sim::SimConfig>(Some(&new))
        .unwrap()
        .config;
    for (sessions, max) in [
        (mapping.sessions.settings(), 64),
        (memory.sessions, 100),
        (sim.sessions, 64),
    ] {
        assert_eq!(sessions.max_sessions, max);
        assert_eq!(sessions.max_sessions_per_client, Some(8));
        assert_eq!(sessions.idle_expiry_s, 600);
    }
    // One `[world]` for both services that refuse frames outside it.
    assert_eq!(mapping.world.half_extent_m, 50.0);
    assert_eq!(memory.world.half_extent_m, 50.0);
    // `[onnx]` under memory's SigLIP table and the perception service's own.
    use grapheqa_memory::ExecutionProviderKind::{Cpu, Cuda};
    let ort = Some(PathBuf::from("/opt/onnxruntime/libonnxruntime.so"));
    assert_eq!(memory.siglip.ort_dylib_path, ort);
    assert_eq!(memory.siglip.execution_providers, [Cuda, Cpu]);
    let perception = load_reporting::<grapheqa_perception::PerceptionConfig>(Some(&new))
        .unwrap()
        .config;
    assert_eq!(perception.ort_dylib_path, ort);
    assert_eq!(perception.execution_providers, [Cpu]);
    assert_eq!(perception.intra_threads, 0);
    let orchestrator =
        load_reporting::<grapheqa_orchestrator::OrchestratorConfig>(Some(&new)).unwrap();
    assert!(orchestrator.deprecations.is_empty());
    let clients = &orchestrator.config.clients;
    let env = |name: &str| Some(SecretSource::Env(name.into()));
    assert_eq!(clients.memory.token, env("GRAPHEQA_TOKEN"));
    assert_eq!(clients.planner.token, env("GRAPHEQA_PLANNER_TOKEN"));
    assert_eq!(clients.planner.ca_path, Some(PathBuf::from("certs/ca.pem")));
    // An address a request names is the client's choice: it never gets the shared token.
    assert_eq!(
        orchestrator.config.external_environments.client,
        grapheqa_runtime::security::ClientSecurity::default()
    );
}

/// `grapheqa config`'s text: every service's table resolved, a new-style file that means what
/// the old one did (it loads again with no warning and prints the same), the old file's
/// warnings once each.
#[test]
fn the_effective_configuration_of_an_old_file_is_a_new_file_that_means_the_same() {
    let old = fixture("grapheqa-d562f49.toml");
    let effective = grapheqa_stack::StackConfig::effective(Some(&old)).unwrap();
    let top_k: Vec<&String> = effective
        .warnings
        .iter()
        .filter(|w| w.contains("`memory.top_k`"))
        .collect();
    assert_eq!(top_k.len(), 1, "{:?}", effective.warnings);
    assert!(
        effective
            .warnings
            .iter()
            .any(|w| w.contains("`orchestrator.client`"))
    );
    assert!(effective.toml.contains("[world]"), "{}", effective.toml);
    assert!(
        effective.toml.contains("depth_range_m = [0.2, 6.0]"),
        "{}",
        effective.toml
    );
    assert!(effective.toml.contains("[perception]"));

    let dir = tempfile::tempdir().unwrap();
    let new = dir.path().join("grapheqa.toml");
    std::fs::write(&new, &effective.toml).unwrap();
    let again = grapheqa_stack::StackConfig::effective(Some(&new)).unwrap();
    assert!(again.warnings.is_empty(), "{:?}", again.warnings);
    assert_eq!(again.toml, effective.toml);
}
