//! `grapheqa health <url>`: a gRPC health check that fits probes and scripts.

use std::{process::ExitCode, time::Duration};

use anyhow::Context as _;
use clap::Args;
use grapheqa_cli::client::ClientArgs;
use grapheqa_runtime::security::ClientSecurity;
use tonic_health::pb::{
    HealthCheckRequest, health_check_response::ServingStatus, health_client::HealthClient,
};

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
    let endpoint = ClientSecurity::from(&args.client)
        .endpoint(&args.url)?
        .connect_timeout(timeout)
        .timeout(timeout);
    let target = if args.service.is_empty() {
        args.url.clone()
    } else {
        format!("{} at {}", args.service, args.url)
    };
    let channel = match endpoint.connect().await {
        Ok(channel) => channel,
        Err(error) => {
            eprintln!("{target}: not reachable: {error}");
            return Ok(ExitCode::FAILURE);
        }
    };
    let request = HealthCheckRequest {
        service: args.service.clone(),
    };
    match HealthClient::new(channel).check(request).await {
        Ok(response) if response.get_ref().status() == ServingStatus::Serving => {
            eprintln!("{target}: SERVING");
            Ok(ExitCode::SUCCESS)
        }
        Ok(response) => {
            eprintln!("{target}: {}", response.get_ref().status().as_str_name());
            Ok(ExitCode::FAILURE)
        }
        Err(status) => {
            eprintln!(
                "{target}: health check failed: {:?}: {}",
                status.code(),
                status.message()
            );
            Ok(ExitCode::FAILURE)
        }
    }
}
