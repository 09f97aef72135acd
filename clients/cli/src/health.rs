//! `grapheqa health <url>`: a gRPC health check that fits probes and scripts.

use std::{process::ExitCode, time::Duration};

use anyhow::Context as _;
use clap::Args;
use grapheqa_runtime::{
    client::{HealthError, ServingStatus, check_health},
    security::ClientSecurity,
};

use crate::args::ClientArgs;

/// Ask a server's grpc.health.v1.Health whether it is serving. Exits 0 when it is, 1 otherwise.
#[derive(Debug, Args)]
pub(crate) struct HealthArgs {
    /// Server URL, e.g. http://127.0.0.1:50051 (containers set GRAPHEQA_HEALTH_URL to their own
    /// port, so the image's HEALTHCHECK needs no argument).
    #[arg(env = "GRAPHEQA_HEALTH_URL")]
    url: String,
    /// A service's full name (e.g. grapheqa.v1.MappingService); empty asks about the server.
    #[arg(long, default_value = "")]
    service: String,
    /// Give up after this many seconds.
    #[arg(long, default_value_t = 5.0)]
    timeout_s: f64,
    #[command(flatten)]
    client: ClientArgs,
}

pub(crate) async fn run(args: HealthArgs) -> anyhow::Result<ExitCode> {
    let timeout = Duration::try_from_secs_f64(args.timeout_s).context("--timeout-s")?;
    let target = if args.service.is_empty() {
        args.url.clone()
    } else {
        format!("{} at {}", args.service, args.url)
    };
    let security = ClientSecurity::from(&args.client);
    match check_health(&args.url, &security, &args.service, timeout).await {
        Ok(ServingStatus::Serving) => {
            eprintln!("{target}: SERVING");
            Ok(ExitCode::SUCCESS)
        }
        Ok(status) => {
            eprintln!("{target}: {}", status.as_str_name());
            Ok(ExitCode::FAILURE)
        }
        Err(HealthError::Security(error)) => Err(error.into()),
        Err(error) => {
            eprintln!("{target}: {error}");
            Ok(ExitCode::FAILURE)
        }
    }
}
