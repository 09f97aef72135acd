//! Every service in this process, each on its own loopback port and still talking gRPC: the
//! embedded default behind `grapheqa ask`, `grapheqa demo` and the end-to-end tests. The same
//! servers run one per container in production.

use grapheqa_orchestrator::ServiceUrls;
use grapheqa_runtime::{
    LoopbackServer, ServeError, ServiceSet,
    security::{ClientSecurity, Compression},
};
use tokio::{sync::watch, task::JoinHandle};

use crate::{StackConfig, wiring};

/// Running services and their loopback URLs.
#[derive(Debug)]
pub struct LoopbackStack {
    /// Where the orchestrator is, e.g. `http://127.0.0.1:41234`.
    pub orchestrator_url: String,
    /// Where the orchestrator finds the others.
    pub urls: ServiceUrls,
    shutdown: watch::Sender<bool>,
    servers: Vec<JoinHandle<Result<(), ServeError>>>,
}

impl LoopbackStack {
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
        // On loopback gzip only costs CPU (see `grapheqa bench wire`).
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
            environment: start(wiring::sim(&config.sim)?).await?,
            mapping: start(wiring::mapping(&config.mapping)?).await?,
            memory: start(wiring::memory(&config.memory)?).await?,
            planner: start(wiring::planner(&config.planner)?).await?,
            perception: match &config.perception {
                Some(perception) => Some(start(wiring::perception(perception)?).await?),
                None => None,
            },
        };
        config.orchestrator.services = urls.clone();
        let orchestrator_url = start(wiring::orchestrator(&config.orchestrator)?).await?;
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
