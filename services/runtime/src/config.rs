//! Typed service configuration.
//!
//! A service's settings come, each overriding the one before, from its `Default`, from its table
//! (`[mapping]`, `[planner]`, …) of an optional TOML file, and from environment variables
//! `GRAPHEQA_<SECTION>__<KEY>` with `__` between nested keys:
//! `GRAPHEQA_MAPPING__SERVER__ADDR=0.0.0.0:50051` sets `[mapping.server] addr`. One file can
//! therefore configure every service of an all-in-one run, or one service of a container.
//! Unknown keys are errors, never silently ignored.

use std::{
    net::SocketAddr,
    path::{Path, PathBuf},
};

use figment::{
    Figment, Metadata, Profile, Provider,
    providers::{Env, Format, Serialized, Toml},
    value::{Dict, Map, Value},
};
use serde::{Deserialize, Serialize, de::DeserializeOwned};

use grapheqa_core::{ExecutionProviderKind, WorldExtent};

use crate::security::{ClientSecurity, ServerAuth, ServerTls};

mod migrate;
pub mod reference;

pub use migrate::{Deprecation, FOLDED_KEYS, MOVED_KEYS, migrate};
use migrate::{get_path, insert_path};

/// A service's configuration type.
pub trait ServiceConfig: Serialize + DeserializeOwned + Default + schemars::JsonSchema {
    /// The TOML table and the environment prefix of this service, lower case: `"mapping"`.
    const SECTION: &'static str;

    /// The tables of this config that inherit another table key by key, as `(from, at)`: `from`
    /// is a shared top-level table of the file (`server`, `client`) or a table of this section
    /// (`planner.openai`), `at` the dotted path inside the section that inherits it. Each key
    /// the table at `at` leaves unset comes from `from`, then from `at`'s default. Mark the
    /// field at `at` with `#[schemars(extend("x-inherits" = "<from>"))]` so the reference lists
    /// `from`'s keys once.
    const INHERITS: &'static [(&'static str, &'static str)] = &[("server", "server")];

    /// Whether the table at `at` (one of [`Self::INHERITS`]) is in use with these settings (a
    /// judge's model block only when the judge runs on that backend): the keys it newly
    /// inherits from a table of its own section are reported ([`Inherited`]) only then.
    fn uses_table(&self, _at: &str) -> bool {
        true
    }

    /// Checks values that parse but make no sense. Name the key in the error.
    fn validate(&self) -> Result<(), ConfigError> {
        Ok(())
    }
}

/// Settings every server has, in `[<section>.server]`; each key the table leaves unset comes
/// from the file's top-level `[server]` ([`SharedServer`]), then from the defaults.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ServerConfig {
    /// Address to listen on.
    pub addr: SocketAddr,
    /// Largest gRPC message accepted or sent, bytes (default 16 MiB).
    pub max_message_bytes: usize,
    /// `[<section>.server.tls]`: serve TLS (mutual with `client_ca_path`); unset is plaintext.
    pub tls: Option<ServerTls>,
    /// `[<section>.server.auth]`: require a bearer token on every RPC but health; unset is open.
    pub auth: Option<ServerAuth>,
}

impl ServerConfig {
    /// Listens on all interfaces at `port`, with the default message limit.
    pub fn on_port(port: u16) -> Self {
        Self {
            addr: SocketAddr::from(([0, 0, 0, 0], port)),
            max_message_bytes: grapheqa_proto::MAX_MESSAGE_BYTES,
            tls: None,
            auth: None,
        }
    }

    /// Rejects limits below tonic's 4 MiB default, which would refuse ordinary frames.
    pub fn validate(&self, section: &str) -> Result<(), ConfigError> {
        Self::check_message_limit(&format!("{section}.server"), self.max_message_bytes)
    }

    /// Refuses a `max_message_bytes` below 4 MiB in `table`.
    fn check_message_limit(table: &str, bytes: usize) -> Result<(), ConfigError> {
        const MIN: usize = 4 * 1024 * 1024;
        if bytes < MIN {
            return Err(ConfigError::Invalid {
                key: format!("{table}.max_message_bytes"),
                message: format!("must be at least {MIN} bytes, got {bytes}"),
            });
        }
        Ok(())
    }
}

/// Why a configuration could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error("config file {}: not found", .0.display())]
    FileNotFound(PathBuf),
    /// A syntax error, an unknown key or a value of the wrong type; the message names the key
    /// and where the value came from (file or environment variable).
    #[error("configuration: {0}")]
    Load(Box<figment::Error>),
    #[error("configuration key `{key}`: {message}")]
    Invalid { key: String, message: String },
    /// An old-style key and the key it moved to are both set.
    #[error(
        "configuration keys `{old}` and `{new}` are both set: `{old}` is the deprecated name of \
         `{new}`; keep only `{new}`"
    )]
    Conflict { old: String, new: String },
}

/// The environment variable prefix of a section: `mapping` → `GRAPHEQA_MAPPING__`.
pub fn env_prefix(section: &str) -> String {
    format!("GRAPHEQA_{}__", section.to_uppercase())
}

/// `[server]`: what every service's `[<service>.server]` inherits, key by key; a service's own
/// table overrides it. Each service has its own default listen address; `addr` here replaces
/// them all, for the one-service-per-process layout (`grapheqa serve <service>` in its own
/// container), where `GRAPHEQA_SERVER__ADDR` gives every container the same port.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SharedServer {
    /// Address every service listens on; unset, each its own (mapping `0.0.0.0:50051`, memory
    /// `:50052`, planner `:50053`, sim `:50054`, orchestrator `:50050`, perception `:50055`).
    /// `grapheqa serve --addr` overrides both.
    #[serde(default)]
    pub addr: Option<SocketAddr>,
    /// Largest gRPC message accepted or sent, bytes (default 16 MiB).
    #[serde(default = "default_max_message_bytes")]
    pub max_message_bytes: usize,
    /// `[server.tls]`: serve TLS (mutual with `client_ca_path`); unset is plaintext.
    #[serde(default)]
    pub tls: Option<ServerTls>,
    /// `[server.auth]`: require a bearer token on every RPC but health; unset is open.
    #[serde(default)]
    pub auth: Option<ServerAuth>,
}

fn default_max_message_bytes() -> usize {
    grapheqa_proto::MAX_MESSAGE_BYTES
}

/// The file's top-level tables that services inherit.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SharedTables {
    /// `[server]`: TLS, auth and the message limit of every server.
    #[serde(default)]
    pub server: Option<SharedServer>,
    /// `[client]`: how every caller reaches the services (TLS roots, client certificate,
    /// token, compression); `[orchestrator.clients.<service>]` overrides it key by key.
    #[serde(default)]
    pub client: Option<ClientSecurity>,
    /// `[sessions]`: the session limits of every stateful service (mapping, memory, sim);
    /// `[<service>.sessions]` overrides it key by key, and a key set in neither is the
    /// service's own default.
    #[serde(default)]
    pub sessions: Option<SharedSessions>,
    /// `[onnx]`: ONNX Runtime for every model (memory's SigLIP scorer, the perception
    /// service's segmenter); `[memory.siglip]` and `[perception]` override it key by key.
    #[serde(default)]
    pub onnx: Option<SharedOnnx>,
    /// `[world]`: frames whose camera or agent is outside `±half_extent_m` on any axis, and
    /// path targets outside it, are refused, by mapping and memory alike.
    #[serde(default)]
    pub world: Option<WorldExtent>,
}

/// `[onnx]`: the ONNX Runtime settings that `[memory.siglip]` and `[perception]` inherit, key
/// by key. One process loads one library: the first model's `ort_dylib_path` is every
/// model's there.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SharedOnnx {
    /// `libonnxruntime.so`; when unset, `ORT_DYLIB_PATH` is used.
    #[serde(default)]
    pub ort_dylib_path: Option<PathBuf>,
    /// ONNX Runtime intra-op threads; 0 lets ONNX Runtime choose.
    #[serde(default)]
    pub intra_threads: usize,
    /// Execution providers in order of preference (`"cuda"`, `"tensorrt"`, `"cpu"`). A GPU
    /// provider needs a library that has it (the `onnxruntime-gpu` wheel's); asked for one the
    /// library lacks, the service refuses to start. ONNX Runtime runs on the CPU
    /// what a GPU provider does not take.
    #[serde(default = "cpu_only")]
    pub execution_providers: Vec<ExecutionProviderKind>,
}

fn cpu_only() -> Vec<ExecutionProviderKind> {
    vec![ExecutionProviderKind::Cpu]
}

impl Default for SharedOnnx {
    fn default() -> Self {
        Self {
            ort_dylib_path: None,
            intra_threads: 0,
            execution_providers: cpu_only(),
        }
    }
}

/// `[sessions]`: what `[mapping.sessions]`, `[memory.sessions]` and `[sim.sessions]` inherit,
/// key by key. Unset keys leave each service its own default.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SharedSessions {
    /// Sessions each service holds at once; unset, each its own (mapping 64, memory 256, sim
    /// 64).
    #[serde(default)]
    pub max_sessions: Option<usize>,
    /// Sessions one client (bearer token) may hold in each service, so one cannot lock the
    /// others out; unset, all of `max_sessions`. Without auth every caller is the same client.
    #[serde(default)]
    pub max_sessions_per_client: Option<usize>,
    /// A session untouched this long is deleted, seconds; unset, each service's own (1800).
    #[serde(default)]
    pub idle_expiry_s: Option<u64>,
}

impl SharedTables {
    /// The shared tables at their defaults, for the reference.
    pub fn reference_defaults() -> Self {
        Self {
            server: Some(SharedServer {
                addr: None,
                max_message_bytes: default_max_message_bytes(),
                tls: None,
                auth: None,
            }),
            client: Some(ClientSecurity::default()),
            sessions: Some(SharedSessions::default()),
            onnx: Some(SharedOnnx::default()),
            world: Some(WorldExtent::default()),
        }
    }

    /// Checks values that parse but make no sense, naming the key.
    fn validate(&self) -> Result<(), ConfigError> {
        if let Some(server) = &self.server {
            ServerConfig::check_message_limit("server", server.max_message_bytes)?;
        }
        if self
            .onnx
            .as_ref()
            .is_some_and(|o| o.execution_providers.is_empty())
        {
            return Err(ConfigError::Invalid {
                key: "onnx.execution_providers".into(),
                message: "is empty; use [\"cpu\"] to run on the CPU".into(),
            });
        }
        if let Some(Err(message)) = self.world.as_ref().map(WorldExtent::validate) {
            return Err(ConfigError::Invalid {
                key: "world.half_extent_m".into(),
                message,
            });
        }
        if let Some(sessions) = &self.sessions {
            for (key, value) in [
                ("max_sessions", sessions.max_sessions),
                ("max_sessions_per_client", sessions.max_sessions_per_client),
            ] {
                if value == Some(0) {
                    return Err(ConfigError::Invalid {
                        key: format!("sessions.{key}"),
                        message: "must be at least 1".into(),
                    });
                }
            }
        }
        Ok(())
    }
}

/// The shared top-level tables, as they are named in the file and in the environment
/// (`GRAPHEQA_SERVER__...`).
pub const SHARED_TABLES: &[&str] = &["server", "client", "sessions", "onnx", "world"];

/// One layer of already-read settings, with the metadata (file or environment) its errors name.
struct Layer {
    metadata: Metadata,
    dict: Dict,
}

impl Provider for Layer {
    fn metadata(&self) -> Metadata {
        self.metadata.clone()
    }

    fn data(&self) -> Result<Map<Profile, Dict>, figment::Error> {
        Ok(Profile::Default.collect(self.dict.clone()))
    }
}

fn load_error(error: figment::Error) -> ConfigError {
    ConfigError::Load(Box::new(error))
}

/// The environment's `GRAPHEQA_<TABLE>__...` settings of a table, as a dict.
fn env_table(table: &str) -> Result<Dict, ConfigError> {
    let data = Env::prefixed(&env_prefix(table))
        .split("__")
        .data()
        .map_err(load_error)?;
    Ok(data.into_values().next().unwrap_or_default())
}

/// A key that inherits another table's value in this release where the previous one gave it
/// its own default: reported so that an old file's meaning does not change silently (the
/// judge's model block over the planner's). Goes with the deprecated keys, next release.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Inherited {
    /// The inheriting key: `planner.judge.openai.base_url`.
    pub key: String,
    /// Where its value comes from: `planner.openai.base_url`.
    pub from: String,
    /// The inherited value, as TOML writes it.
    pub value: String,
    /// The key's own default, which the previous release used.
    pub default: String,
}

impl std::fmt::Display for Inherited {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "configuration key `{}` now inherits `{}` ({}); before this release it was its own \
             default ({}): set `{}` to keep that",
            self.key, self.from, self.value, self.default, self.key
        )
    }
}

/// A configuration, the deprecated keys its file used and the keys that newly inherit.
#[derive(Debug)]
pub struct Loaded<C> {
    pub config: C,
    /// The moved keys of this section that the file still uses, one per key.
    pub deprecations: Vec<Deprecation>,
    /// The keys of this section whose value is inherited where it used to be a default.
    pub inherited: Vec<Inherited>,
}

/// Loads `C` from its defaults, the file's shared tables ([`ServiceConfig::INHERITS`]), the
/// environment's `GRAPHEQA_SERVER__`/`GRAPHEQA_CLIENT__`, its own table of `file` and its own
/// environment variables, each overriding the one before key by key; logs a warning per
/// deprecated or newly inherited key (see [`load_reporting`]).
pub fn load<C: ServiceConfig>(file: Option<&Path>) -> Result<C, ConfigError> {
    let loaded = load_reporting::<C>(file)?;
    for deprecation in &loaded.deprecations {
        tracing::warn!(old = %deprecation.old, new = %deprecation.new, "{deprecation}");
    }
    for inherited in &loaded.inherited {
        tracing::warn!(key = %inherited.key, from = %inherited.from, "{inherited}");
    }
    Ok(loaded.config)
}

/// The file's top-level tables, or none without a file, and the metadata its errors name.
fn read_file(file: Option<&Path>) -> Result<(Dict, Metadata), ConfigError> {
    let Some(path) = file else {
        return Ok((Dict::new(), Metadata::named("no file")));
    };
    if !path.is_file() {
        return Err(ConfigError::FileNotFound(path.to_owned()));
    }
    let toml = Toml::file_exact(path);
    let tables = toml
        .data()
        .map_err(load_error)?
        .into_values()
        .next()
        .unwrap_or_default();
    Ok((tables, toml.metadata()))
}

/// What `C` inherits, in `C`'s own shape: each `(from, at)` of [`ServiceConfig::INHERITS`]
/// with `from` taken from `shared` (the top-level tables) or `section` (its own table), at
/// `at`.
fn inherited_tables<C: ServiceConfig>(shared: &Dict, section: &Dict) -> Dict {
    let own = format!("{}.", C::SECTION);
    let mut dict = Dict::new();
    for &(from, at) in C::INHERITS {
        let value = match from.strip_prefix(&own) {
            Some(inner) => get_path(section, inner),
            None => shared.get(from),
        };
        match (at, value) {
            (_, None) => {}
            // The section's own table inherits (`[perception]` over `[onnx]`).
            ("", Some(Value::Dict(_, keys))) => dict.extend(keys.clone()),
            (_, Some(value)) => insert_path(&mut dict, at, value.clone()),
        }
    }
    dict
}

/// Whether `value` is a secret source, `{ env = "VAR" }` or `{ file = "path" }`.
fn is_source(value: &Value) -> bool {
    matches!(value, Value::Dict(_, d) if !d.is_empty() && d.keys().all(|k| k == "env" || k == "file"))
}

/// Removes from `lower` each secret source that `upper`, a layer over it, sets: a source is
/// one value, which a layer replaces whole (a `{ file }` over an inherited `{ env }` is the
/// file), where tables are merged key by key.
fn drop_replaced(lower: &mut Dict, upper: &Dict) {
    for (key, value) in upper {
        if is_source(value) {
            lower.remove(key);
        } else if let (Value::Dict(_, upper), Some(Value::Dict(_, lower))) =
            (value, lower.get_mut(key))
        {
            drop_replaced(lower, upper);
        }
    }
}

/// Every leaf of `dict` as a dotted key below `prefix`, with its value.
fn leaves(dict: &Dict, prefix: &str, out: &mut Vec<(String, Value)>) {
    for (key, value) in dict {
        let key = format!("{prefix}.{key}");
        match value {
            Value::Dict(_, inner) => leaves(inner, &key, out),
            _ => out.push((key, value.clone())),
        }
    }
}

/// The keys of `C` that inherit, from a table of `C`'s own section, a value set in the file or
/// the environment where the previous release used the key's own default.
fn newly_inherited<C: ServiceConfig>(config: &C, set: &[&Dict]) -> Vec<Inherited> {
    let json = |value: &Value| serde_json::to_value(value).unwrap_or_default();
    let defaults = match Value::serialize(C::default()) {
        Ok(Value::Dict(_, defaults)) => defaults,
        _ => Dict::new(),
    };
    let own = format!("{}.", C::SECTION);
    let mut out = Vec::new();
    for &(from, at) in C::INHERITS {
        let Some(inner) = from.strip_prefix(&own) else {
            continue;
        };
        if !config.uses_table(at) {
            continue;
        }
        let mut values = Vec::new();
        for dict in set {
            if let Some(Value::Dict(_, table)) = get_path(dict, inner) {
                leaves(table, "", &mut values);
            }
        }
        for (leaf, value) in values {
            let target = format!("{at}{leaf}");
            let own_set = set.iter().any(|d| get_path(d, &target).is_some());
            let default = get_path(&defaults, &target).map(json);
            let key = format!("{own}{target}");
            if own_set
                || default.as_ref() == Some(&json(&value))
                || out.iter().any(|i: &Inherited| i.key == key)
            {
                continue;
            }
            out.push(Inherited {
                key,
                from: format!("{from}{leaf}"),
                value: reference::toml_value(&json(&value)),
                default: default.map_or_else(|| "unset".into(), |d| reference::toml_value(&d)),
            });
        }
    }
    out
}

/// As [`load`], returning the deprecated and newly inherited keys of `C`'s section instead of
/// logging them.
pub fn load_reporting<C: ServiceConfig>(file: Option<&Path>) -> Result<Loaded<C>, ConfigError> {
    let (mut tables, file_metadata) = read_file(file)?;
    let prefix = format!("{}.", C::SECTION);
    let defaults = match Value::serialize(C::default()) {
        Ok(own) => Dict::from([(C::SECTION.to_owned(), own)]),
        Err(_) => Dict::new(),
    };
    // This section's keys, and those of the shared tables it reads (`client.token_env`).
    let reads = |key: &str| {
        key.starts_with(&prefix)
            || C::INHERITS
                .iter()
                .any(|(from, _)| key.split('.').next() == Some(*from))
    };
    let deprecations = migrate(&mut tables, &defaults)?
        .into_iter()
        .filter(|d| reads(&d.old) || d.new.starts_with(&prefix))
        .collect();

    // The shared tables, checked on their own so an unknown key is named as `server.<key>`.
    let shared_file = SHARED_TABLES
        .iter()
        .filter_map(|&t| tables.get(t).map(|v| (t.to_owned(), v.clone())))
        .collect::<Dict>();
    let shared_env = SHARED_TABLES
        .iter()
        .map(|&t| Ok((t.to_owned(), Value::from(env_table(t)?))))
        .collect::<Result<Dict, ConfigError>>()?;
    let env_metadata = Metadata::named(format!(
        "environment variables {}",
        SHARED_TABLES
            .iter()
            .map(|t| format!("{}*", env_prefix(t)))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    let mut shared_below_env = shared_file.clone();
    drop_replaced(&mut shared_below_env, &shared_env);
    let shared: SharedTables = Figment::from(Layer {
        metadata: file_metadata.clone(),
        dict: shared_below_env,
    })
    .merge(Layer {
        metadata: env_metadata.clone(),
        dict: shared_env.clone(),
    })
    .extract()
    .map_err(load_error)?;
    shared.validate()?;

    let section_file = match tables.get(C::SECTION) {
        Some(Value::Dict(_, dict)) => dict.clone(),
        _ => Dict::new(),
    };
    let section_env = env_table(C::SECTION)?;
    // The layers, lowest first; the last is `section_env`, read from the environment.
    let mut layers = [
        inherited_tables::<C>(&shared_file, &section_file),
        inherited_tables::<C>(&shared_env, &section_env),
        section_file.clone(),
        section_env.clone(),
    ];
    for upper in 1..layers.len() {
        let (lower, rest) = layers.split_at_mut(upper);
        lower.iter_mut().for_each(|l| drop_replaced(l, &rest[0]));
    }
    let [inherited_file, inherited_env, own_file, _] = layers;
    let config: C = Figment::from(Serialized::defaults(C::default()))
        .merge(Layer {
            metadata: file_metadata.clone(),
            dict: inherited_file,
        })
        .merge(Layer {
            metadata: env_metadata,
            dict: inherited_env,
        })
        .merge(Layer {
            metadata: file_metadata,
            dict: own_file,
        })
        .merge(Env::prefixed(&env_prefix(C::SECTION)).split("__"))
        .extract()
        .map_err(load_error)?;
    config.validate()?;
    let inherited = newly_inherited(&config, &[&section_file, &section_env]);
    Ok(Loaded {
        config,
        deprecations,
        inherited,
    })
}

#[cfg(test)]
#[allow(
    clippy::result_large_err,
    reason = "figment::Jail closures return figment::Error"
)]
mod tests {
    use super::*;
    use crate::security::{ClientSecurity, SecretSource};

    #[derive(Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
    #[serde(deny_unknown_fields)]
    struct DemoConfig {
        #[schemars(extend("x-inherits" = "server"))]
        server: ServerConfig,
        voxel_size_m: f64,
        labels: Vec<String>,
        #[serde(default)]
        upstream: DemoUpstream,
        #[serde(default)]
        model: DemoModel,
        /// A second model block over the first.
        #[serde(default)]
        #[schemars(extend("x-inherits" = "demo.model"))]
        judge: DemoModel,
    }

    /// A model endpoint.
    #[derive(Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
    #[serde(deny_unknown_fields, default)]
    struct DemoModel {
        url: String,
        name: String,
    }

    impl Default for DemoModel {
        fn default() -> Self {
            Self {
                url: "https://api".into(),
                name: "m".into(),
            }
        }
    }

    /// Two callees, each inheriting `[client]`.
    #[derive(Debug, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
    #[serde(deny_unknown_fields, default)]
    struct DemoUpstream {
        /// The first callee.
        #[schemars(extend("x-inherits" = "client"))]
        a: ClientSecurity,
        /// The second callee.
        #[schemars(extend("x-inherits" = "client"))]
        b: ClientSecurity,
    }

    impl Default for DemoConfig {
        fn default() -> Self {
            Self {
                server: ServerConfig::on_port(50099),
                voxel_size_m: 0.1,
                labels: vec!["chair".into()],
                upstream: DemoUpstream::default(),
                model: DemoModel::default(),
                judge: DemoModel::default(),
            }
        }
    }

    impl ServiceConfig for DemoConfig {
        const SECTION: &'static str = "demo";
        const INHERITS: &'static [(&'static str, &'static str)] = &[
            ("server", "server"),
            ("client", "upstream.a"),
            ("client", "upstream.b"),
            ("demo.model", "judge"),
        ];

        fn uses_table(&self, at: &str) -> bool {
            at != "judge" || self.judge.name != "off"
        }

        fn validate(&self) -> Result<(), ConfigError> {
            self.server.validate(Self::SECTION)?;
            if self.voxel_size_m <= 0.0 {
                return Err(ConfigError::Invalid {
                    key: "demo.voxel_size_m".into(),
                    message: "must be positive".into(),
                });
            }
            Ok(())
        }
    }

    fn load_in_jail(file: &str, env: &[(&str, &str)]) -> Result<DemoConfig, String> {
        let mut out = Err(String::new());
        // The jail serialises tests that touch the process environment and restores it after.
        figment::Jail::expect_with(|jail| {
            jail.clear_env();
            jail.create_file("grapheqa.toml", file)?;
            for (key, value) in env {
                jail.set_env(key, value);
            }
            out = load::<DemoConfig>(Some(Path::new("grapheqa.toml"))).map_err(|e| e.to_string());
            Ok(())
        });
        out
    }

    #[test]
    fn defaults_without_file() {
        figment::Jail::expect_with(|jail| {
            jail.clear_env();
            assert_eq!(load::<DemoConfig>(None).unwrap(), DemoConfig::default());
            Ok(())
        });
    }

    #[test]
    fn file_overrides_defaults_and_other_sections_are_left_alone() {
        let config = load_in_jail(
            "[demo]\nvoxel_size_m = 0.05\n[demo.server]\naddr = \"127.0.0.1:6000\"\n\
             [other]\nanything = 1\n",
            &[],
        )
        .unwrap();
        assert_eq!(config.voxel_size_m, 0.05);
        assert_eq!(config.server.addr, "127.0.0.1:6000".parse().unwrap());
        // Keys the file does not set keep their defaults.
        assert_eq!(config.server.max_message_bytes, 16 * 1024 * 1024);
        assert_eq!(config.labels, vec!["chair".to_string()]);
    }

    #[test]
    fn env_overrides_file() {
        let config = load_in_jail(
            "[demo]\nvoxel_size_m = 0.05\n",
            &[
                ("GRAPHEQA_DEMO__VOXEL_SIZE_M", "0.08"),
                ("GRAPHEQA_DEMO__SERVER__ADDR", "127.0.0.1:7000"),
                ("GRAPHEQA_DEMO__LABELS", "[\"bed\", \"sink\"]"),
            ],
        )
        .unwrap();
        assert_eq!(config.voxel_size_m, 0.08);
        assert_eq!(config.server.addr, "127.0.0.1:7000".parse().unwrap());
        assert_eq!(config.labels, vec!["bed".to_string(), "sink".to_string()]);
    }

    #[test]
    fn unknown_key_is_named() {
        let error = load_in_jail("[demo]\nvoxl_size_m = 0.05\n", &[]).unwrap_err();
        assert!(error.contains("voxl_size_m"), "{error}");
    }

    #[test]
    fn wrong_type_names_key_and_source() {
        let error = load_in_jail("[demo]\nvoxel_size_m = \"fine\"\n", &[]).unwrap_err();
        assert!(error.contains("voxel_size_m"), "{error}");
        assert!(error.contains("grapheqa.toml"), "{error}");

        let error = load_in_jail("", &[("GRAPHEQA_DEMO__SERVER__ADDR", "nowhere")]).unwrap_err();
        assert!(error.to_lowercase().contains("server.addr"), "{error}");
        assert!(error.contains("GRAPHEQA_DEMO__"), "{error}");
    }

    #[test]
    fn syntax_error_names_line() {
        let error = load_in_jail("[demo]\nvoxel_size_m = = 1\n", &[]).unwrap_err();
        assert!(error.contains("line 2"), "{error}");
    }

    #[test]
    fn invalid_value_names_key() {
        let error = load_in_jail("[demo]\nvoxel_size_m = -1.0\n", &[]).unwrap_err();
        assert!(error.contains("demo.voxel_size_m"), "{error}");
        let error = load_in_jail("[demo.server]\nmax_message_bytes = 10\n", &[]).unwrap_err();
        assert!(error.contains("demo.server.max_message_bytes"), "{error}");
    }

    /// `[server] addr` (or `GRAPHEQA_SERVER__ADDR`) replaces every service's own default
    /// listen address; a service's own `addr` still wins, and without either the default stays.
    #[test]
    fn a_shared_addr_replaces_the_services_default_and_their_own_wins() {
        let shared = load_in_jail("[server]\naddr = \"0.0.0.0:8080\"\n", &[]).unwrap();
        assert_eq!(shared.server.addr, "0.0.0.0:8080".parse().unwrap());
        let env = load_in_jail("", &[("GRAPHEQA_SERVER__ADDR", "0.0.0.0:8081")]).unwrap();
        assert_eq!(env.server.addr, "0.0.0.0:8081".parse().unwrap());
        let own = load_in_jail(
            "[server]\naddr = \"0.0.0.0:8080\"\n[demo.server]\naddr = \"127.0.0.1:6000\"\n",
            &[],
        )
        .unwrap();
        assert_eq!(own.server.addr, "127.0.0.1:6000".parse().unwrap());
        let none = load_in_jail("", &[]).unwrap();
        assert_eq!(none.server.addr, "0.0.0.0:50099".parse().unwrap());
    }

    #[test]
    fn services_inherit_server_key_by_key_and_their_own_table_wins() {
        let config = load_in_jail(
            "[server]\nmax_message_bytes = 33554432\n[server.auth]\ntokens = [{ env = \"T\" }]\n\
             [server.tls]\nidentity = [\"c.pem\", \"k.pem\"]\n\
             [demo.server.auth]\ntokens = [{ file = \"tokens\" }]\n\
             [demo.server.tls]\nclient_ca_path = \"ca.pem\"\n",
            &[],
        )
        .unwrap();
        assert_eq!(config.server.addr, "0.0.0.0:50099".parse().unwrap());
        assert_eq!(config.server.max_message_bytes, 32 * 1024 * 1024);
        // A list is one value: the service's own replaces the shared one.
        let auth = config.server.auth.unwrap();
        assert_eq!(auth.tokens, vec![SecretSource::File("tokens".into())]);
        let tls = config.server.tls.unwrap();
        assert_eq!(
            (tls.identity, tls.client_ca_path),
            (
                vec![PathBuf::from("c.pem"), PathBuf::from("k.pem")],
                Some(PathBuf::from("ca.pem"))
            )
        );
    }

    /// An old file's halves, a service's over the shared table's, mean what they did: every
    /// token of both tables, and the shared certificate with the service's own key.
    #[test]
    fn old_security_keys_over_the_shared_ones_keep_their_meaning() {
        let config = load_in_jail(
            "[server.auth]\ntoken_env = \"T\"\n[server.tls]\ncert_path = \"c.pem\"\n\
             key_path = \"k.pem\"\n[demo.server.auth]\ntokens_file = \"tokens\"\n\
             [demo.server.tls]\nkey_path = \"own.pem\"\n",
            &[],
        )
        .unwrap();
        assert_eq!(
            config.server.auth.unwrap().tokens,
            vec![
                SecretSource::File("tokens".into()),
                SecretSource::Env("T".into())
            ]
        );
        assert_eq!(
            config.server.tls.unwrap().identity,
            vec![PathBuf::from("c.pem"), PathBuf::from("own.pem")]
        );
    }

    #[test]
    fn the_shared_server_tables_keys_are_checked() {
        let error = load_in_jail("[server]\naddr = \"nowhere\"\n", &[]).unwrap_err();
        assert!(error.contains("addr"), "{error}");
        let error = load_in_jail("[server]\nadr = \"0.0.0.0:1\"\n", &[]).unwrap_err();
        assert!(error.contains("adr"), "{error}");
        let error = load_in_jail("[server]\nmax_message_bytes = 10\n", &[]).unwrap_err();
        assert!(error.contains("server.max_message_bytes"), "{error}");
    }

    #[test]
    fn client_tables_inherit_the_shared_client_and_override_it() {
        let config = load_in_jail(
            "[client]\nca_path = \"ca.pem\"\ntoken = { env = \"ALL\" }\ncompression = \"none\"\n\
             [demo.upstream.b]\ntoken = { file = \"b\" }\n",
            &[],
        )
        .unwrap();
        let (a, b) = (&config.upstream.a, &config.upstream.b);
        assert_eq!(a.ca_path, Some(PathBuf::from("ca.pem")));
        assert_eq!(a.token, Some(SecretSource::Env("ALL".into())));
        assert_eq!(b.ca_path, Some(PathBuf::from("ca.pem")));
        // A source is one value: the table's file replaces the inherited variable.
        assert_eq!(b.token, Some(SecretSource::File("b".into())));
        assert_eq!(b.compression, crate::security::Compression::None);
        // Without `[client]` every table is the default.
        let config = load_in_jail("", &[]).unwrap();
        assert_eq!(config.upstream, DemoUpstream::default());
    }

    #[test]
    fn a_table_inherits_one_of_its_section_key_by_key_and_the_change_is_reported() {
        let loaded = |file: &str, env: &[(&str, &str)]| {
            let mut out = None;
            figment::Jail::expect_with(|jail| {
                jail.clear_env();
                jail.create_file("grapheqa.toml", file)?;
                for (key, value) in env {
                    jail.set_env(key, value);
                }
                out = Some(load_reporting::<DemoConfig>(Some(Path::new(
                    "grapheqa.toml",
                ))));
                Ok(())
            });
            out.unwrap().unwrap()
        };
        let both = loaded(
            "[demo.model]\nurl = \"http://local\"\nname = \"big\"\n[demo.judge]\nname = \"small\"\n",
            &[],
        );
        assert_eq!(
            both.config.judge,
            DemoModel {
                url: "http://local".into(),
                name: "small".into()
            }
        );
        // The judge's url used to be its own default: that change is named, once.
        assert_eq!(
            both.inherited,
            vec![Inherited {
                key: "demo.judge.url".into(),
                from: "demo.model.url".into(),
                value: "\"http://local\"".into(),
                default: "\"https://api\"".into(),
            }]
        );
        assert!(
            both.inherited[0]
                .to_string()
                .contains("set `demo.judge.url`")
        );
        // The environment's model block is inherited too, below the judge's own keys.
        let env = loaded(
            "[demo.judge]\nname = \"small\"\n",
            &[
                ("GRAPHEQA_DEMO__MODEL__URL", "http://env"),
                ("GRAPHEQA_DEMO__MODEL__NAME", "big"),
            ],
        );
        assert_eq!(env.config.judge.url, "http://env");
        assert_eq!(env.config.judge.name, "small");
        // A judge that sets its own keys, or is not in use, reports nothing.
        let own = loaded(
            "[demo.model]\nurl = \"http://local\"\n[demo.judge]\nurl = \"http://j\"\n",
            &[],
        );
        assert_eq!(own.config.judge.url, "http://j");
        assert!(own.inherited.is_empty());
        let off = loaded(
            "[demo.model]\nurl = \"http://local\"\n[demo.judge]\nname = \"off\"\n",
            &[],
        );
        assert!(off.inherited.is_empty());
    }

    #[test]
    fn env_sets_the_shared_tables_below_the_services_own() {
        let config = load_in_jail(
            "[demo.upstream.b]\ntoken = { file = \"b\" }\n",
            &[
                ("GRAPHEQA_SERVER__MAX_MESSAGE_BYTES", "33554432"),
                ("GRAPHEQA_SERVER__AUTH__TOKENS", "[{env=\"T\"}]"),
                ("GRAPHEQA_CLIENT__TOKEN__ENV", "ALL"),
                ("GRAPHEQA_DEMO__SERVER__MAX_MESSAGE_BYTES", "16777216"),
            ],
        )
        .unwrap();
        assert_eq!(config.server.max_message_bytes, 16 * 1024 * 1024);
        assert_eq!(
            config.server.auth.map(|a| a.tokens),
            Some(vec![SecretSource::Env("T".into())])
        );
        assert_eq!(
            config.upstream.a.token,
            Some(SecretSource::Env("ALL".into()))
        );
        assert_eq!(
            config.upstream.b.token,
            Some(SecretSource::File("b".into()))
        );
    }

    #[test]
    fn a_moved_key_keeps_its_meaning_with_a_warning_and_both_is_an_error() {
        let dict = |text: &str| -> Dict {
            Toml::string(text)
                .data()
                .unwrap()
                .into_values()
                .next()
                .unwrap()
        };
        let mut old = dict(
            "[orchestrator.client]\nca_path = \"ca.pem\"\n\
             [orchestrator.clients.mapping]\ndomain = \"m\"\n",
        );
        let moved = migrate(&mut old, &Dict::new()).unwrap();
        assert_eq!(
            moved,
            vec![Deprecation::moved("orchestrator.client", "client")]
        );
        assert!(moved[0].to_string().contains("use `client`"));
        assert!(get_path(&old, "orchestrator.client").is_none());
        assert!(get_path(&old, "client.ca_path").is_some());
        // The old per-service table replaced `[orchestrator.client]` whole: it still does
        // (its ca_path is set, to unset), rather than inheriting the moved table.
        let mapping: ClientSecurity = Figment::from(Serialized::defaults(Dict::new()))
            .merge(Layer {
                metadata: Metadata::named("test"),
                dict: match get_path(&old, "orchestrator.clients.mapping") {
                    Some(Value::Dict(_, d)) => d.clone(),
                    _ => Dict::new(),
                },
            })
            .extract()
            .unwrap();
        assert_eq!(mapping.ca_path, None);
        assert_eq!(mapping.domain.as_deref(), Some("m"));

        let mut both = dict("[client]\ndomain = \"a\"\n[orchestrator.client]\ndomain = \"b\"\n");
        let error = migrate(&mut both, &Dict::new()).unwrap_err().to_string();
        assert!(
            error.contains("`orchestrator.client`") && error.contains("`client`"),
            "{error}"
        );
        // A file without old keys moves nothing.
        let mut new = dict("[client]\ntoken = { env = \"A\" }\n");
        assert!(migrate(&mut new, &Dict::new()).unwrap().is_empty());
    }

    #[test]
    fn the_reference_lists_shared_keys_once_and_the_own_defaults_in_the_inherited_row() {
        let rows = reference::keys(DemoConfig::SECTION, &DemoConfig::default());
        let keys: Vec<&str> = rows.iter().map(|r| r.key.as_str()).collect();
        assert!(!keys.contains(&"demo.server.addr"), "{keys:?}");
        let server = rows.iter().find(|r| r.key == "demo.server.*").unwrap();
        assert_eq!(
            server.default.as_deref(),
            Some("{ addr = \"0.0.0.0:50099\" }")
        );
        assert!(!keys.contains(&"demo.server.max_message_bytes"), "{keys:?}");
        assert!(
            keys.contains(&"demo.upstream.a.*") && !keys.contains(&"demo.upstream.a.token"),
            "{keys:?}"
        );
        // A table over another of its section is one row.
        assert!(
            keys.contains(&"demo.judge.*") && !keys.contains(&"demo.judge.url"),
            "{keys:?}"
        );
        assert!(keys.contains(&"demo.model.url"), "{keys:?}");
        let voxel = rows.iter().find(|r| r.key == "demo.voxel_size_m").unwrap();
        assert_eq!(voxel.default.as_deref(), Some("0.1"));
        let shared = reference::keys("", &SharedTables::reference_defaults());
        let shared: Vec<&str> = shared.iter().map(|r| r.key.as_str()).collect();
        assert!(shared.contains(&"server.max_message_bytes"), "{shared:?}");
        assert!(shared.contains(&"server.addr"), "{shared:?}");
        assert!(shared.contains(&"server.auth.tokens"), "{shared:?}");
        assert!(shared.contains(&"client.compression"), "{shared:?}");
    }

    #[test]
    fn missing_file_is_an_error() {
        let error = load::<DemoConfig>(Some(Path::new("/nonexistent/grapheqa.toml"))).unwrap_err();
        assert!(matches!(error, ConfigError::FileNotFound(_)), "{error}");
    }
}
