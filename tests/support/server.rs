//! One service set on a loopback port, started and drained the way the binaries do it.

use std::time::Duration;

use grapheqa_runtime::{LoopbackServer, ServeError, ServiceSet};
use tokio::sync::oneshot;
use tonic::transport::Channel;

/// A server running on `127.0.0.1` on a port the OS picked.
#[derive(Debug)]
pub struct TestServer {
    pub addr: std::net::SocketAddr,
    shutdown: Option<oneshot::Sender<()>>,
    server: LoopbackServer,
}

impl TestServer {
    /// Starts `services` through the same [`grapheqa_runtime::serve`] the binaries use.
    #[allow(clippy::expect_used, reason = "a test without its server cannot go on")]
    pub async fn start(services: ServiceSet) -> Self {
        let (shutdown, stopped) = oneshot::channel::<()>();
        let server = LoopbackServer::spawn(services, async move {
            let _ = stopped.await;
        })
        .await
        .expect("serve on a loopback port");
        Self {
            addr: server.addr,
            shutdown: Some(shutdown),
            server,
        }
    }

    /// `http://127.0.0.1:<port>`.
    pub fn url(&self) -> String {
        self.server.url()
    }

    /// A channel to the server.
    #[allow(clippy::expect_used, reason = "a test without its server cannot go on")]
    pub async fn channel(&self) -> Channel {
        Channel::from_shared(self.url())
            .expect("valid url")
            .connect_timeout(Duration::from_secs(5))
            .connect()
            .await
            .expect("connect to test server")
    }

    /// Signals shutdown and waits for the server to drain and return.
    #[allow(
        clippy::expect_used,
        reason = "a server that does not stop fails the test"
    )]
    pub async fn stop(mut self) -> Result<(), ServeError> {
        if let Some(shutdown) = self.shutdown.take() {
            let _ = shutdown.send(());
        }
        tokio::time::timeout(Duration::from_secs(10), &mut self.server.task)
            .await
            .expect("server stops within 10 s")
            .expect("server task does not panic")
    }
}
