//! Argument groups and value parsers shared by several commands: the storey flags of the
//! simulator houses, the camera's image size, seed ranges, and how to reach a server.

use std::{ops::RangeInclusive, path::PathBuf};

use clap::Args;
use grapheqa_runtime::security::{ClientSecurity, SecretSource};
use grapheqa_sim::{CameraConfig, HouseConfig};

/// `--floor-z` and `--floors`: the `[sim.house]` storey keys as flags, shared by the commands
/// that build simulator houses (`ask`, `demo`, `eval` on `synth:` datasets, `map build`,
/// `map eval`, `sim questions`).
#[derive(Debug, Clone, Default, Args)]
pub(crate) struct StoreyArgs {
    /// Height of the simulator houses' ground floor in the world, metres (`[sim.house]
    /// floor_z_m`); e.g. 1.3 or -0.6, as Habitat scenes have.
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) floor_z: Option<f32>,
    /// Storeys of the simulator houses, 1-3 (`[sim.house] floors`); questions are asked on
    /// every storey.
    #[arg(long)]
    pub(crate) floors: Option<u32>,
}

impl StoreyArgs {
    /// `house` with the flags given, checked as `[sim.house]` is.
    pub(crate) fn apply(&self, house: &mut HouseConfig) -> anyhow::Result<()> {
        if let Some(z) = self.floor_z {
            house.floor_z_m = z;
        }
        if let Some(floors) = self.floors {
            house.floors = floors;
        }
        house
            .validate()
            .map_err(|e| anyhow::anyhow!("--floor-z/--floors: {e}"))
    }

    /// The default house settings, with exactly `rooms` rooms when given, and these flags.
    pub(crate) fn config_with_rooms(&self, rooms: Option<usize>) -> anyhow::Result<HouseConfig> {
        let mut house = rooms.map_or_else(HouseConfig::default, HouseConfig::with_rooms);
        self.apply(&mut house)?;
        Ok(house)
    }
}

/// `--width` and `--height` of the rendered frames; the rest of the camera is the paper's.
#[derive(Debug, Clone, Args)]
pub(crate) struct CameraArgs {
    /// Image width, pixels.
    #[arg(long, default_value_t = 640)]
    pub(crate) width: u32,
    /// Image height, pixels.
    #[arg(long, default_value_t = 480)]
    pub(crate) height: u32,
}

impl CameraArgs {
    pub(crate) fn camera(&self) -> CameraConfig {
        CameraConfig {
            resolution: [self.width, self.height],
            ..CameraConfig::default()
        }
    }
}

/// `--seeds A..B`, both ends included, as `synth:` datasets take them.
pub(crate) fn seeds(text: &str) -> Result<RangeInclusive<u64>, String> {
    grapheqa_eval::datasets::seed_range(text)
        .ok_or_else(|| "expected A..B with A <= B (both included)".to_owned())
}

/// How the command reaches the server (all optional: plaintext, no token).
#[derive(Debug, Clone, Default, Args)]
pub(crate) struct ClientArgs {
    /// PEM CA of the server's certificate; use with an https:// URL.
    #[arg(long, env = "GRAPHEQA_CA")]
    pub(crate) ca: Option<PathBuf>,
    /// PEM client certificate for servers that require mutual TLS (with --key).
    #[arg(long, requires = "key")]
    pub(crate) cert: Option<PathBuf>,
    /// PEM private key of --cert.
    #[arg(long, requires = "cert")]
    pub(crate) key: Option<PathBuf>,
    /// Server name to verify instead of the URL's host.
    #[arg(long)]
    pub(crate) domain: Option<String>,
    /// Environment variable holding the bearer token (the token itself never goes on the
    /// command line, where other users could read it).
    #[arg(long)]
    pub(crate) token_env: Option<String>,
}

impl From<&ClientArgs> for ClientSecurity {
    fn from(args: &ClientArgs) -> Self {
        Self {
            ca_path: args.ca.clone(),
            identity: args.cert.iter().chain(&args.key).cloned().collect(),
            domain: args.domain.clone(),
            token: args.token_env.clone().map(SecretSource::Env),
            ..Self::default()
        }
    }
}
