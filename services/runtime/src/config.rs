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

use crate::security::{ClientSecurity, ServerAuth, ServerTls};

pub mod reference;

/// A service's configuration type.
pub trait ServiceConfig: Serialize + DeserializeOwned + Default + schemars::JsonSchema {
    /// The TOML table and the environment prefix of this service, lower case: `"mapping"`.
    const SECTION: &'static str;

    /// The tables of this config that inherit the file's top-level `[client]` key by key (the
    /// callers' per-service overrides), as dotted paths inside the section.
    const CLIENT_TABLES: &'static [&'static str] = &[];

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
/// table overrides it. The listen address is per service, so it is not here.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SharedServer {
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
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SharedTables {
    /// `[server]`: TLS, auth and the message limit of every server.
    #[serde(default)]
    pub server: Option<SharedServer>,
    /// `[client]`: how every caller reaches the services (TLS roots, client certificate,
    /// token, compression); `[orchestrator.clients.<service>]` overrides it key by key.
    #[serde(default)]
    pub client: Option<ClientSecurity>,
}

impl SharedTables {
    /// Both tables at their defaults, for the reference.
    pub fn reference_defaults() -> Self {
        Self {
            server: Some(SharedServer {
                max_message_bytes: default_max_message_bytes(),
                tls: None,
                auth: None,
            }),
            client: Some(ClientSecurity::default()),
        }
    }
}

/// The first-level keys of the shared top-level table `shared` (`server` or `client`), which
/// the reference lists once under it rather than under every table that inherits it.
pub(crate) fn shared_table_keys(shared: &str) -> Vec<String> {
    let schema = match shared {
        "server" => schemars::schema_for!(SharedServer),
        "client" => schemars::schema_for!(ClientSecurity),
        _ => return Vec::new(),
    };
    schema
        .as_object()
        .and_then(|o| o.get("properties"))
        .and_then(serde_json::Value::as_object)
        .map(|p| p.keys().cloned().collect())
        .unwrap_or_default()
}

/// A key of an old-style file that moved: it still works for one release, with a warning.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Deprecation {
    /// The old dotted key, as the file has it: `orchestrator.client`.
    pub old: String,
    /// Where it lives now: `client`.
    pub new: String,
}

impl std::fmt::Display for Deprecation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "configuration key `{}` is deprecated and will be removed in the next release: \
             use `{}`",
            self.old, self.new
        )
    }
}

/// Keys that moved, old → new. Each old key keeps working for one release; a file that sets
/// both is an error naming both.
pub const MOVED_KEYS: &[(&str, &str)] = &[
    // One [client] for every caller instead of the orchestrator's own copy.
    ("orchestrator.client", "client"),
];

fn get_path<'a>(dict: &'a Dict, path: &str) -> Option<&'a Value> {
    let mut parts = path.split('.');
    let mut value = dict.get(parts.next()?)?;
    for part in parts {
        value = value.as_dict()?.get(part)?;
    }
    Some(value)
}

fn remove_path(dict: &mut Dict, path: &str) -> Option<Value> {
    match path.split_once('.') {
        None => dict.remove(path),
        Some((head, rest)) => match dict.get_mut(head)? {
            Value::Dict(_, inner) => remove_path(inner, rest),
            _ => None,
        },
    }
}

fn insert_path(dict: &mut Dict, path: &str, value: Value) {
    match path.split_once('.') {
        None => {
            dict.insert(path.to_owned(), value);
        }
        Some((head, rest)) => {
            let entry = dict
                .entry(head.to_owned())
                .or_insert_with(|| Value::from(Dict::new()));
            if !matches!(entry, Value::Dict(..)) {
                *entry = Value::from(Dict::new());
            }
            if let Value::Dict(_, inner) = entry {
                insert_path(inner, rest, value);
            }
        }
    }
}

/// Moves the old keys of `tables` (a whole file) to their new places, returning what moved.
/// Meaning is kept: `[orchestrator.clients.<service>]` tables of a file that still has
/// `[orchestrator.client]` replaced it whole, so they get its unset keys' defaults rather than
/// inheriting the moved table.
pub fn migrate(tables: &mut Dict) -> Result<Vec<Deprecation>, ConfigError> {
    let mut moved = Vec::new();
    for &(old, new) in MOVED_KEYS {
        if get_path(tables, old).is_none() {
            continue;
        }
        if get_path(tables, new).is_some() {
            return Err(ConfigError::Conflict {
                old: old.into(),
                new: new.into(),
            });
        }
        if old == "orchestrator.client"
            && let Some(Value::Dict(_, clients)) = get_path(tables, "orchestrator.clients")
        {
            let defaults = match Value::serialize(ClientSecurity::default()) {
                Ok(Value::Dict(_, defaults)) => defaults,
                _ => Dict::new(),
            };
            let mut filled = clients.clone();
            for own in filled.values_mut() {
                if let Value::Dict(_, own) = own {
                    for (key, value) in &defaults {
                        own.entry(key.clone()).or_insert_with(|| value.clone());
                    }
                }
            }
            insert_path(tables, "orchestrator.clients", Value::from(filled));
        }
        if let Some(value) = remove_path(tables, old) {
            insert_path(tables, new, value);
        }
        moved.push(Deprecation {
            old: old.into(),
            new: new.into(),
        });
    }
    Ok(moved)
}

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

/// The environment's `GRAPHEQA_<TABLE>__...` settings of a shared table, as a dict.
fn env_table(table: &str) -> Result<Dict, ConfigError> {
    let data = Env::prefixed(&env_prefix(table))
        .split("__")
        .data()
        .map_err(load_error)?;
    Ok(data.into_values().next().unwrap_or_default())
}

/// A configuration and the deprecated keys its file used.
#[derive(Debug)]
pub struct Loaded<C> {
    pub config: C,
    /// The moved keys of this section that the file still uses, one per key.
    pub deprecations: Vec<Deprecation>,
}

/// Loads `C` from its defaults, the file's shared `[server]` (and `[client]`, for
/// [`ServiceConfig::CLIENT_TABLES`]), the environment's `GRAPHEQA_SERVER__`/`GRAPHEQA_CLIENT__`,
/// its own table of `file` and its own environment variables, each overriding the one before
/// key by key; logs a warning per deprecated key (see [`load_reporting`]).
pub fn load<C: ServiceConfig>(file: Option<&Path>) -> Result<C, ConfigError> {
    let loaded = load_reporting::<C>(file)?;
    for deprecation in &loaded.deprecations {
        tracing::warn!(old = %deprecation.old, new = %deprecation.new, "{deprecation}");
    }
    Ok(loaded.config)
}

/// As [`load`], returning the deprecated keys of `C`'s section instead of logging them.
pub fn load_reporting<C: ServiceConfig>(file: Option<&Path>) -> Result<Loaded<C>, ConfigError> {
    let (mut tables, file_metadata) = match file {
        Some(path) => {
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
            (tables, toml.metadata())
        }
        None => (Dict::new(), Metadata::named("no file")),
    };
    let prefix = format!("{}.", C::SECTION);
    let deprecations = migrate(&mut tables)?
        .into_iter()
        .filter(|d| d.old.starts_with(&prefix))
        .collect();

    // The shared tables, checked on their own so an unknown key is named as `server.<key>`.
    let shared_file = ["server", "client"]
        .into_iter()
        .filter_map(|t| tables.get(t).map(|v| (t.to_owned(), v.clone())))
        .collect::<Dict>();
    let shared_env = ["server", "client"]
        .into_iter()
        .map(|t| Ok((t.to_owned(), Value::from(env_table(t)?))))
        .collect::<Result<Dict, ConfigError>>()?;
    let env_metadata =
        Metadata::named("environment variables GRAPHEQA_SERVER__*, GRAPHEQA_CLIENT__*");
    let shared: SharedTables = Figment::from(Layer {
        metadata: file_metadata.clone(),
        dict: shared_file.clone(),
    })
    .merge(Layer {
        metadata: env_metadata.clone(),
        dict: shared_env.clone(),
    })
    .extract()
    .map_err(load_error)?;
    if let Some(server) = &shared.server {
        ServerConfig::check_message_limit("server", server.max_message_bytes)?;
    }

    // Into the section's own shape: `[server]` at `server`, `[client]` at each client table.
    let inherited = |shared: &Dict| {
        let mut dict = Dict::new();
        if let Some(server) = shared.get("server") {
            dict.insert("server".into(), server.clone());
        }
        if let Some(client) = shared.get("client") {
            for at in C::CLIENT_TABLES {
                insert_path(&mut dict, at, client.clone());
            }
        }
        dict
    };
    let section = match tables.get(C::SECTION) {
        Some(Value::Dict(_, dict)) => dict.clone(),
        _ => Dict::new(),
    };
    let config: C = Figment::from(Serialized::defaults(C::default()))
        .merge(Layer {
            metadata: file_metadata.clone(),
            dict: inherited(&shared_file),
        })
        .merge(Layer {
            metadata: env_metadata,
            dict: inherited(&shared_env),
        })
        .merge(Layer {
            metadata: file_metadata,
            dict: section,
        })
        .merge(Env::prefixed(&env_prefix(C::SECTION)).split("__"))
        .extract()
        .map_err(load_error)?;
    config.validate()?;
    Ok(Loaded {
        config,
        deprecations,
    })
}

#[cfg(test)]
#[allow(
    clippy::result_large_err,
    reason = "figment::Jail closures return figment::Error"
)]
mod tests {
    use super::*;
    use crate::security::ClientSecurity;

    #[derive(Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
    #[serde(deny_unknown_fields)]
    struct DemoConfig {
        #[schemars(extend("x-inherits" = "server"))]
        server: ServerConfig,
        voxel_size_m: f64,
        labels: Vec<String>,
        #[serde(default)]
        upstream: DemoUpstream,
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
            }
        }
    }

    impl ServiceConfig for DemoConfig {
        const SECTION: &'static str = "demo";
        const CLIENT_TABLES: &'static [&'static str] = &["upstream.a", "upstream.b"];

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

    #[test]
    fn services_inherit_server_key_by_key_and_their_own_table_wins() {
        let config = load_in_jail(
            "[server]\nmax_message_bytes = 33554432\n[server.auth]\ntoken_env = \"T\"\n\
             [server.tls]\ncert_path = \"c.pem\"\nkey_path = \"k.pem\"\n\
             [demo.server.auth]\ntokens_file = \"tokens\"\n[demo.server.tls]\nkey_path = \"own.pem\"\n",
            &[],
        )
        .unwrap();
        assert_eq!(config.server.addr, "0.0.0.0:50099".parse().unwrap());
        assert_eq!(config.server.max_message_bytes, 32 * 1024 * 1024);
        let auth = config.server.auth.unwrap();
        assert_eq!(auth.token_env.as_deref(), Some("T"));
        assert_eq!(auth.tokens_file, Some(PathBuf::from("tokens")));
        let tls = config.server.tls.unwrap();
        assert_eq!(
            (tls.cert_path, tls.key_path),
            (PathBuf::from("c.pem"), PathBuf::from("own.pem"))
        );
    }

    #[test]
    fn the_shared_server_table_has_no_address_and_its_limit_is_checked() {
        let error = load_in_jail("[server]\naddr = \"0.0.0.0:1\"\n", &[]).unwrap_err();
        assert!(error.contains("addr"), "{error}");
        let error = load_in_jail("[server]\nmax_message_bytes = 10\n", &[]).unwrap_err();
        assert!(error.contains("server.max_message_bytes"), "{error}");
    }

    #[test]
    fn client_tables_inherit_the_shared_client_and_override_it() {
        let config = load_in_jail(
            "[client]\nca_path = \"ca.pem\"\ntoken_env = \"ALL\"\ncompression = \"none\"\n\
             [demo.upstream.b]\ntoken_env = \"B\"\n",
            &[],
        )
        .unwrap();
        let (a, b) = (&config.upstream.a, &config.upstream.b);
        assert_eq!(a.ca_path, Some(PathBuf::from("ca.pem")));
        assert_eq!(a.token_env.as_deref(), Some("ALL"));
        assert_eq!(b.ca_path, Some(PathBuf::from("ca.pem")));
        assert_eq!(b.token_env.as_deref(), Some("B"));
        assert_eq!(b.compression, crate::security::Compression::None);
        // Without `[client]` every table is the default.
        let config = load_in_jail("", &[]).unwrap();
        assert_eq!(config.upstream, DemoUpstream::default());
    }

    #[test]
    fn env_sets_the_shared_tables_below_the_services_own() {
        let config = load_in_jail(
            "[demo.upstream.b]\ntoken_env = \"B\"\n",
            &[
                ("GRAPHEQA_SERVER__MAX_MESSAGE_BYTES", "33554432"),
                ("GRAPHEQA_SERVER__AUTH__TOKEN_ENV", "T"),
                ("GRAPHEQA_CLIENT__TOKEN_ENV", "ALL"),
                ("GRAPHEQA_DEMO__SERVER__MAX_MESSAGE_BYTES", "16777216"),
            ],
        )
        .unwrap();
        assert_eq!(config.server.max_message_bytes, 16 * 1024 * 1024);
        assert_eq!(
            config.server.auth.and_then(|a| a.token_env).as_deref(),
            Some("T")
        );
        assert_eq!(config.upstream.a.token_env.as_deref(), Some("ALL"));
        assert_eq!(config.upstream.b.token_env.as_deref(), Some("B"));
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
             [orchestrator.clients.mapping]\ntoken_env = \"M\"\n",
        );
        let moved = migrate(&mut old).unwrap();
        assert_eq!(
            moved,
            vec![Deprecation {
                old: "orchestrator.client".into(),
                new: "client".into()
            }]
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
        assert_eq!(mapping.token_env.as_deref(), Some("M"));

        let mut both =
            dict("[client]\ntoken_env = \"A\"\n[orchestrator.client]\ntoken_env = \"B\"\n");
        let error = migrate(&mut both).unwrap_err().to_string();
        assert!(
            error.contains("`orchestrator.client`") && error.contains("`client`"),
            "{error}"
        );
        // A file without old keys moves nothing.
        let mut new = dict("[client]\ntoken_env = \"A\"\n");
        assert!(migrate(&mut new).unwrap().is_empty());
    }

    #[test]
    fn the_reference_lists_shared_keys_once_and_only_addr_per_service() {
        let rows = reference::keys(DemoConfig::SECTION, &DemoConfig::default());
        let keys: Vec<&str> = rows.iter().map(|r| r.key.as_str()).collect();
        assert!(keys.contains(&"demo.server.addr"), "{keys:?}");
        assert!(keys.contains(&"demo.server.*"), "{keys:?}");
        assert!(!keys.contains(&"demo.server.max_message_bytes"), "{keys:?}");
        assert!(
            keys.contains(&"demo.upstream.a.*") && !keys.contains(&"demo.upstream.a.token_env"),
            "{keys:?}"
        );
        let voxel = rows.iter().find(|r| r.key == "demo.voxel_size_m").unwrap();
        assert_eq!(voxel.default.as_deref(), Some("0.1"));
        let shared = reference::keys("", &SharedTables::reference_defaults());
        let shared: Vec<&str> = shared.iter().map(|r| r.key.as_str()).collect();
        assert!(shared.contains(&"server.max_message_bytes"), "{shared:?}");
        assert!(shared.contains(&"server.auth.token_env"), "{shared:?}");
        assert!(shared.contains(&"client.compression"), "{shared:?}");
    }

    #[test]
    fn missing_file_is_an_error() {
        let error = load::<DemoConfig>(Some(Path::new("/nonexistent/grapheqa.toml"))).unwrap_err();
        assert!(matches!(error, ConfigError::FileNotFound(_)), "{error}");
    }
}
