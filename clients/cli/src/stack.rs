//! Every service in this process, each on its own loopback port and still talking gRPC: the
//! embedded default behind `grapheqa ask`, `grapheqa demo` and the end-to-end tests. The same
//! servers run one per container in production.

use std::path::Path;

use grapheqa_mapping::MappingConfig;
use grapheqa_memory::MemoryConfig;
use grapheqa_orchestrator::{OrchestratorConfig, ServiceUrls};
use grapheqa_perception::PerceptionConfig;
use grapheqa_planner::PlannerConfig;
use grapheqa_runtime::{
    LoopbackServer, ServeError, ServiceSet,
    security::{ClientSecurity, Compression},
};
use grapheqa_sim::SimConfig;
use tokio::{sync::watch, task::JoinHandle};

use crate::services;

/// The configuration of every service, each from its own table of one file.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct StackConfig {
    pub mapping: MappingConfig,
    pub memory: MemoryConfig,
    pub planner: PlannerConfig,
    pub sim: SimConfig,
    pub orchestrator: OrchestratorConfig,
    /// The perception service, started only when set (`grapheqa ask --perception`): its
    /// config needs a model and a class list, which the other services' users do not have.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub perception: Option<PerceptionConfig>,
}

impl StackConfig {
    pub fn load(file: Option<&Path>) -> anyhow::Result<Self> {
        Ok(Self {
            mapping: services::load(file)?,
            memory: services::load(file)?,
            planner: services::load(file)?,
            sim: services::load(file)?,
            orchestrator: services::load(file)?,
            perception: None,
        })
    }
}

/// Running services and their loopback URLs.
#[derive(Debug)]
pub struct LocalStack {
    /// Where the orchestrator is, e.g. `http://127.0.0.1:41234`.
    pub orchestrator_url: String,
    /// Where the orchestrator finds the others.
    pub urls: ServiceUrls,
    shutdown: watch::Sender<bool>,
    servers: Vec<JoinHandle<Result<(), ServeError>>>,
}

impl LocalStack {
    /// Starts the simulator, mapping, memory, planner (and perception, when configured) on
    /// ports the OS picks on 127.0.0.1, then the orchestrator pointed at them. Listen addresses, TLS and auth settings in
    /// `config` are ignored.
    pub async fn start(mut config: StackConfig) -> anyhow::Result<Self> {
        // Loopback inside one process: TLS and tokens protect nothing here, so they are off.
        for server in [
            &mut config.mapping.server,
            &mut config.memory.server,
            &mut config.planner.server,
            &mut config.sim.server,
            &mut config.orchestrator.server,
        ]
        .into_iter()
        .chain(config.perception.as_mut().map(|p| &mut p.server))
        {
            server.tls = None;
            server.auth = None;
        }
        // On loopback gzip only costs CPU (see `grapheqa map wire`).
        for client in config.orchestrator.clients.all_mut() {
            *client = ClientSecurity {
                compression: Compression::None,
                ..ClientSecurity::default()
            };
        }
        let (shutdown, stopped) = watch::channel(false);
        let mut servers = Vec::new();
        let mut start = async |set: ServiceSet| -> anyhow::Result<String> {
            let mut stopped = stopped.clone();
            let server = LoopbackServer::spawn(set, async move {
                let _ = stopped.wait_for(|stop| *stop).await;
            })
            .await?;
            let url = server.url();
            servers.push(server.task);
            Ok(url)
        };
        let urls = ServiceUrls {
            environment: start(services::sim(&config.sim)?).await?,
            mapping: start(services::mapping(&config.mapping)?).await?,
            memory: start(services::memory(&config.memory)?).await?,
            planner: start(services::planner(&config.planner)?).await?,
            perception: match &config.perception {
                Some(perception) => Some(start(services::perception(perception)?).await?),
                None => None,
            },
        };
        config.orchestrator.services = urls.clone();
        let orchestrator_url = start(services::orchestrator(&config.orchestrator)?).await?;
        Ok(Self {
            orchestrator_url,
            urls,
            shutdown,
            servers,
        })
    }

    /// Stops every server and waits for them to drain.
    pub async fn stop(self) -> anyhow::Result<()> {
        let _ = self.shutdown.send(true);
        for server in self.servers {
            server.await??;
        }
        Ok(())
    }
}
