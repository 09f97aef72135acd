//! `grapheqa serve <service>`: one service on one port, as in a container.

use std::{net::SocketAddr, path::PathBuf, process::ExitCode};

use anyhow::Context as _;
use clap::{Args, ValueEnum};
use grapheqa_mapping::{MappingConfig, server::MappingGrpc};
use grapheqa_memory::{MemoryConfig, server::MemoryGrpc};
use grapheqa_orchestrator::{OrchestratorConfig, server::OrchestratorGrpc};
use grapheqa_planner::{PlannerConfig, server::PlannerGrpc};
use grapheqa_runtime::{LogFormat, ServerConfig, ServiceConfig, ServiceSet, config};
use grapheqa_sim::{SimConfig, server::SimGrpc};

/// Serve one service with gRPC health and reflection until Ctrl-C or SIGTERM.
///
/// Services whose issue has not landed yet answer every RPC with UNIMPLEMENTED (and a message
/// naming the issue), while health and reflection work: today that is every service.
#[derive(Debug, Args)]
pub(crate) struct ServeArgs {
    /// The service to serve.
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

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Service {
    /// grapheqa.v1.MappingService (default port 50051)
    Mapping,
    /// grapheqa.v1.MemoryService (default port 50052)
    Memory,
    /// grapheqa.v1.PlannerService (default port 50053)
    Planner,
    /// grapheqa.v1.OrchestratorService (default port 50050)
    Orchestrator,
    /// grapheqa.v1.EnvironmentService, the built-in simulator (default port 50054)
    Sim,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum LogFormatArg {
    Text,
    Json,
}

pub(crate) async fn run(args: ServeArgs) -> anyhow::Result<ExitCode> {
    grapheqa_runtime::init_tracing(match args.log_format {
        LogFormatArg::Text => LogFormat::Text,
        LogFormatArg::Json => LogFormat::Json,
    });
    let file = args.config.as_deref();
    let (server, services) = match args.service {
        Service::Mapping => {
            let config: MappingConfig = load(file)?;
            let set = services(&config.server).add_service(MappingGrpc::server(&config));
            (config.server, set)
        }
        Service::Memory => {
            let config: MemoryConfig = load(file)?;
            let set = services(&config.server).add_service(MemoryGrpc::server(&config)?);
            (config.server, set)
        }
        Service::Planner => {
            let config: PlannerConfig = load(file)?;
            let planner = PlannerGrpc::server(&config).context("building the planner")?;
            let set = services(&config.server).add_service(planner);
            (config.server, set)
        }
        Service::Orchestrator => {
            let config: OrchestratorConfig = load(file)?;
            let set = services(&config.server).add_service(OrchestratorGrpc::server(&config)?);
            (config.server, set)
        }
        Service::Sim => {
            let config: SimConfig = load(file)?;
            let set = services(&config.server).add_service(SimGrpc::server(&config));
            (config.server, set)
        }
    };
    let addr = args.addr.unwrap_or(server.addr);
    let listener = grapheqa_runtime::bind(addr).await?;
    grapheqa_runtime::serve(listener, services, grapheqa_runtime::shutdown_signal()).await?;
    Ok(ExitCode::SUCCESS)
}

fn load<C: ServiceConfig>(file: Option<&std::path::Path>) -> anyhow::Result<C> {
    config::load(file).with_context(|| format!("loading the [{}] configuration", C::SECTION))
}

fn services(server: &ServerConfig) -> ServiceSet {
    ServiceSet::with_max_message_bytes(server.max_message_bytes)
}
