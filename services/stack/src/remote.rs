//! Services deployed elsewhere, each reached through its gRPC client behind its trait: the
//! counterpart of [`crate::in_process`] for a deployment, so a caller holds an
//! `Arc<dyn Orchestrator>` (or planner, mapping service) the same way wherever it runs.
//! Connection errors name the service and its URL.

use std::{sync::Arc, time::Duration};

use anyhow::Context as _;
use grapheqa_proto::service;
use grapheqa_runtime::{
    client::{Connection, MappingClient, OrchestratorClient, PlannerClient},
    security::ClientSecurity,
};

async fn connect(what: &str, url: &str, security: &ClientSecurity) -> anyhow::Result<Connection> {
    Connection::connect(url, security)
        .await
        .with_context(|| format!("connecting to {what} at {url}"))
}

/// The orchestrator at `url`; each call gives up after `deadline`.
pub async fn orchestrator(
    url: &str,
    security: &ClientSecurity,
    deadline: Duration,
) -> anyhow::Result<Arc<dyn service::Orchestrator>> {
    let connection = connect("the orchestrator", url, security).await?;
    Ok(Arc::new(OrchestratorClient::new(&connection, deadline)))
}

/// The planner at `url` (`what` says what it is used as, for errors: "the judge (a planner)").
pub async fn planner(
    what: &str,
    url: &str,
    security: &ClientSecurity,
    deadline: Duration,
) -> anyhow::Result<Arc<dyn service::Planner>> {
    let connection = connect(what, url, security).await?;
    Ok(Arc::new(PlannerClient::new(&connection, deadline)))
}

/// The mapping service at `url`.
pub async fn mapping(
    url: &str,
    security: &ClientSecurity,
    deadline: Duration,
) -> anyhow::Result<Arc<dyn service::Mapping>> {
    let connection = connect("the mapping service", url, security).await?;
    Ok(Arc::new(MappingClient::new(&connection, deadline)))
}
