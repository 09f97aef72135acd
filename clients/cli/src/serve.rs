//! `grapheqa serve <service>`: one service on one port, as in a container.

use std::{net::SocketAddr, path::PathBuf, process::ExitCode};

use clap::{
    Args, ValueEnum,
    builder::{PossibleValue, PossibleValuesParser, TypedValueParser as _},
};
use grapheqa_runtime::LogFormat;
use grapheqa_stack::{Service, wiring::load_service};

/// Serve one service with gRPC health and reflection until Ctrl-C or SIGTERM.
///
/// On SIGTERM the server reports NOT_SERVING, drains in-flight requests and exits 0.
#[derive(Debug, Args)]
pub(crate) struct ServeArgs {
    /// The service to serve.
    #[arg(value_parser = service_parser())]
    service: Service,
    /// Listen address; overrides `[<service>.server] addr` of the config file.
    #[arg(long)]
    addr: Option<SocketAddr>,
    /// TOML config file; the service reads its own table (`[mapping]`, ...). Environment
    /// variables `GRAPHEQA_<SERVICE>__<KEY>` override it.
    #[arg(long, env = "GRAPHEQA_CONFIG")]
    config: Option<PathBuf>,
    /// Log line format on stderr.
    #[arg(long, value_enum, default_value_t = LogFormatArg::Text)]
    log_format: LogFormatArg,
}

/// The services by name, each with its description in `--help`.
fn service_parser() -> impl clap::builder::TypedValueParser<Value = Service> {
    PossibleValuesParser::new(
        Service::ALL.map(|service| PossibleValue::new(service.name()).help(service.description())),
    )
    .try_map(|name| name.parse::<Service>())
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum LogFormatArg {
    Text,
    Json,
}

pub(crate) async fn run(args: ServeArgs) -> anyhow::Result<ExitCode> {
    let service_name = format!("grapheqa-{}", args.service.name());
    let _telemetry = grapheqa_runtime::init_tracing(
        &service_name,
        match args.log_format {
            LogFormatArg::Text => LogFormat::Text,
            LogFormatArg::Json => LogFormat::Json,
        },
    );
    let (server, services) = load_service(args.service, args.config.as_deref())?;
    let addr = args.addr.unwrap_or(server.addr);
    let listener = grapheqa_runtime::bind(addr).await?;
    grapheqa_runtime::serve(listener, services, grapheqa_runtime::shutdown_signal()).await?;
    Ok(ExitCode::SUCCESS)
}
