//! Channels to the services the orchestrator calls, with the project's message limits and a
//! deadline on every request.

use std::time::Duration;

use grapheqa_proto::{
    MessageLimits,
    v1::{
        environment_service_client::EnvironmentServiceClient,
        mapping_service_client::MappingServiceClient, memory_service_client::MemoryServiceClient,
        planner_service_client::PlannerServiceClient,
    },
};
use grapheqa_runtime::security::{ClientSecurity, authorize};
use tonic::{Request, metadata::AsciiMetadataValue, transport::Channel};

use crate::ServiceUrls;

/// A service URL that cannot be used.
#[derive(Debug, thiserror::Error)]
#[error("{field}: invalid service URL {url:?}: {reason}")]
pub struct UrlError {
    pub field: String,
    pub url: String,
    pub reason: String,
}

/// Clients of mapping, memory and planner, and of the default environment. Cloning is cheap
/// (channels are shared), so each episode takes its own copy.
#[derive(Clone)]
pub struct Upstream {
    pub mapping: MappingServiceClient<Channel>,
    pub memory: MemoryServiceClient<Channel>,
    pub planner: PlannerServiceClient<Channel>,
    environment: EnvironmentServiceClient<Channel>,
    max_message_bytes: usize,
    security: ClientSecurity,
    bearer: Option<AsciiMetadataValue>,
}

impl std::fmt::Debug for Upstream {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // The bearer token stays out of logs.
        f.debug_struct("Upstream")
            .field("tls", &self.security.ca_path.is_some())
            .field("token", &self.bearer.is_some())
            .finish_non_exhaustive()
    }
}

/// A channel that connects on first use and reconnects after failures, so the orchestrator can
/// start before the services it calls.
fn lazy_channel(field: &str, url: &str, security: &ClientSecurity) -> Result<Channel, UrlError> {
    let endpoint = security.endpoint(url).map_err(|error| UrlError {
        field: field.into(),
        url: url.into(),
        reason: error.to_string(),
    })?;
    if endpoint.uri().host().is_none() {
        return Err(UrlError {
            field: field.into(),
            url: url.into(),
            reason: "no host".into(),
        });
    }
    Ok(endpoint
        .connect_timeout(Duration::from_secs(10))
        .tcp_nodelay(true)
        .connect_lazy())
}

impl Upstream {
    /// Clients for `urls` with `security` (TLS roots, client certificate, token); nothing is
    /// dialled until the first call.
    pub fn connect_lazy(
        urls: &ServiceUrls,
        security: &ClientSecurity,
        max_message_bytes: usize,
    ) -> Result<Self, UrlError> {
        let limits = max_message_bytes;
        let bearer = security.bearer().map_err(|error| UrlError {
            field: "orchestrator.client".into(),
            url: String::new(),
            reason: error.to_string(),
        })?;
        let lazy_channel = |field: &str, url: &str| lazy_channel(field, url, security);
        Ok(Self {
            mapping: MappingServiceClient::new(lazy_channel(
                "orchestrator.services.mapping",
                &urls.mapping,
            )?)
            .with_message_limits(limits),
            memory: MemoryServiceClient::new(lazy_channel(
                "orchestrator.services.memory",
                &urls.memory,
            )?)
            .with_message_limits(limits),
            planner: PlannerServiceClient::new(lazy_channel(
                "orchestrator.services.planner",
                &urls.planner,
            )?)
            .with_message_limits(limits),
            environment: EnvironmentServiceClient::new(lazy_channel(
                "orchestrator.services.environment",
                &urls.environment,
            )?)
            .with_message_limits(limits),
            max_message_bytes,
            security: security.clone(),
            bearer,
        })
    }

    /// The environment at `address` (a robot or a Habitat bridge), or the configured one when
    /// `address` is empty.
    pub fn environment(
        &self,
        address: &str,
    ) -> Result<EnvironmentServiceClient<Channel>, UrlError> {
        if address.is_empty() {
            return Ok(self.environment.clone());
        }
        let channel = lazy_channel("environment.address", address, &self.security)?;
        Ok(EnvironmentServiceClient::new(channel).with_message_limits(self.max_message_bytes))
    }
}

impl Upstream {
    /// `message` as a request that the server abandons after `deadline` (sent as
    /// `grpc-timeout`), with the bearer token and the current trace context, so the callee's
    /// spans join the episode's trace. Every outgoing call is built here.
    pub fn request<T>(&self, message: T, deadline: Duration) -> Request<T> {
        let mut request = Request::new(message);
        request.set_timeout(deadline);
        authorize(&mut request, self.bearer.as_ref());
        grapheqa_runtime::inject_trace_metadata(&mut request);
        request
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn bad_urls_name_their_field() {
        let mut urls = crate::OrchestratorConfig::default().services;
        urls.planner = "not a url".into();
        let error = Upstream::connect_lazy(&urls, &ClientSecurity::default(), 1 << 24).unwrap_err();
        assert_eq!(error.field, "orchestrator.services.planner");

        let upstream = Upstream::connect_lazy(
            &crate::OrchestratorConfig::default().services,
            &ClientSecurity::default(),
            1 << 24,
        )
        .unwrap();
        let error = upstream.environment("::::").unwrap_err();
        assert_eq!(error.field, "environment.address");
        assert!(upstream.environment("http://10.0.0.7:50054").is_ok());
    }
}
