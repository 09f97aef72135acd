#![allow(
    clippy::expect_used,
    reason = "test helpers fail the test on setup errors"
)]
//! Helpers for cross-service tests: start a real server on a loopback port and connect to it.

use std::{net::SocketAddr, time::Duration};

use grapheqa_runtime::{ServeError, ServiceSet};
use tokio::{sync::oneshot, task::JoinHandle};
use tonic::transport::Channel;

/// A server running on `127.0.0.1` on a port the OS picked.
#[derive(Debug)]
pub struct TestServer {
    pub addr: SocketAddr,
    shutdown: Option<oneshot::Sender<()>>,
    task: JoinHandle<Result<(), ServeError>>,
}

impl TestServer {
    /// Starts `services` through the same [`grapheqa_runtime::serve`] the binaries use.
    pub async fn start(services: ServiceSet) -> Self {
        let listener = grapheqa_runtime::bind(SocketAddr::from(([127, 0, 0, 1], 0)))
            .await
            .expect("bind a loopback port");
        let addr = listener.local_addr().expect("local address");
        let (shutdown, stopped) = oneshot::channel::<()>();
        let task = tokio::spawn(grapheqa_runtime::serve(listener, services, async move {
            let _ = stopped.await;
        }));
        Self {
            addr,
            shutdown: Some(shutdown),
            task,
        }
    }

    /// `http://127.0.0.1:<port>`.
    pub fn url(&self) -> String {
        format!("http://{}", self.addr)
    }

    /// A channel to the server.
    pub async fn channel(&self) -> Channel {
        Channel::from_shared(self.url())
            .expect("valid url")
            .connect_timeout(Duration::from_secs(5))
            .connect()
            .await
            .expect("connect to test server")
    }

    /// Signals shutdown and waits for the server to drain and return.
    pub async fn stop(mut self) -> Result<(), ServeError> {
        if let Some(shutdown) = self.shutdown.take() {
            let _ = shutdown.send(());
        }
        tokio::time::timeout(Duration::from_secs(10), &mut self.task)
            .await
            .expect("server stops within 10 s")
            .expect("server task does not panic")
    }
}
