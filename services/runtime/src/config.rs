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
    Figment,
    providers::{Env, Format, Serialized, Toml},
};
use serde::{Deserialize, Serialize, de::DeserializeOwned};

use crate::security::{ServerAuth, ServerTls};

/// A service's configuration type.
pub trait ServiceConfig: Serialize + DeserializeOwned + Default {
    /// The TOML table and the environment prefix of this service, lower case: `"mapping"`.
    const SECTION: &'static str;

    /// Checks values that parse but make no sense. Name the key in the error.
    fn validate(&self) -> Result<(), ConfigError> {
        Ok(())
    }
}

/// Settings every server has, in `[<section>.server]`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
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
        const MIN: usize = 4 * 1024 * 1024;
        if self.max_message_bytes < MIN {
            return Err(ConfigError::Invalid {
                key: format!("{section}.server.max_message_bytes"),
                message: format!(
                    "must be at least {MIN} bytes, got {}",
                    self.max_message_bytes
                ),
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
}

/// The environment variable prefix of a section: `mapping` → `GRAPHEQA_MAPPING__`.
pub fn env_prefix(section: &str) -> String {
    format!("GRAPHEQA_{}__", section.to_uppercase())
}

/// Loads `C` from its defaults, its table of `file` (when given) and the environment.
pub fn load<C: ServiceConfig>(file: Option<&Path>) -> Result<C, ConfigError> {
    let mut figment = Figment::from(Serialized::defaults(C::default()));
    if let Some(path) = file {
        if !path.is_file() {
            return Err(ConfigError::FileNotFound(path.to_owned()));
        }
        figment = figment.merge(Figment::from(Toml::file_exact(path)).focus(C::SECTION));
    }
    let config: C = figment
        .merge(Env::prefixed(&env_prefix(C::SECTION)).split("__"))
        .extract()
        .map_err(|error| ConfigError::Load(Box::new(error)))?;
    config.validate()?;
    Ok(config)
}

#[cfg(test)]
#[allow(
    clippy::result_large_err,
    reason = "figment::Jail closures return figment::Error"
)]
mod tests {
    use super::*;

    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct DemoConfig {
        server: ServerConfig,
        voxel_size_m: f64,
        labels: Vec<String>,
    }

    impl Default for DemoConfig {
        fn default() -> Self {
            Self {
                server: ServerConfig::on_port(50099),
                voxel_size_m: 0.1,
                labels: vec!["chair".into()],
            }
        }
    }

    impl ServiceConfig for DemoConfig {
        const SECTION: &'static str = "demo";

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
    fn missing_file_is_an_error() {
        let error = load::<DemoConfig>(Some(Path::new("/nonexistent/grapheqa.toml"))).unwrap_err();
        assert!(matches!(error, ConfigError::FileNotFound(_)), "{error}");
    }
}
