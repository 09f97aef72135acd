//! The services the orchestrator calls: gRPC clients with the project's message limits, the
//! configured deadlines and the client credentials, or services handed in whole.

use std::time::Duration;

use std::sync::Arc;

use grapheqa_runtime::{
    client::{
        CallCredentials, CallDeadlines, Connection, EnvironmentClient, MappingClient, MemoryClient,
        PlannerClient,
    },
    security::ClientSecurity,
};
use tonic::transport::Channel;

use crate::{Deadlines, ServiceUrls, episode::Services};

/// A service URL that cannot be used.
#[derive(Debug, thiserror::Error)]
#[error("{field}: invalid service URL {url:?}: {reason}")]
pub struct UrlError {
    pub field: String,
    pub url: String,
    pub reason: String,
}

/// The services episodes call: gRPC clients of mapping, memory and planner and of the default
/// environment (with their deadlines; the token and trace context go on every call, see
/// [`grapheqa_runtime::client`]), or services handed in whole (in-process libraries, fakes).
/// Cloning is cheap (channels are shared).
#[derive(Clone)]
pub(crate) struct Upstream {
    services: Services,
    /// How to reach an environment a request names by address; none for handed-in services.
    dialer: Option<Dialer>,
}

/// What dialling a request's environment address needs.
#[derive(Clone)]
struct Dialer {
    security: ClientSecurity,
    credentials: CallCredentials,
    deadlines: CallDeadlines,
    max_message_bytes: usize,
}

impl std::fmt::Debug for Upstream {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut debug = f.debug_struct("Upstream");
        if let Some(dialer) = &self.dialer {
            debug
                .field("tls", &dialer.security.ca_path.is_some())
                .field("credentials", &dialer.credentials);
        }
        debug.finish_non_exhaustive()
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
    /// Clients for `urls` with `security` (TLS roots, client certificate, token) and
    /// `deadlines`; nothing is dialled until the first call.
    pub(crate) fn connect_lazy(
        urls: &ServiceUrls,
        security: &ClientSecurity,
        deadlines: &Deadlines,
        max_message_bytes: usize,
    ) -> Result<Self, UrlError> {
        let bearer = security.bearer().map_err(|error| UrlError {
            field: "orchestrator.client".into(),
            url: String::new(),
            reason: error.to_string(),
        })?;
        let credentials = CallCredentials::new(bearer);
        let connect = |field: &str, url: &str| {
            let channel = lazy_channel(field, url, security)?;
            Ok::<_, UrlError>(Connection::new(
                channel,
                credentials.clone(),
                max_message_bytes,
            ))
        };
        let seconds = Duration::from_secs_f64;
        let deadlines_of = CallDeadlines {
            unary: seconds(deadlines.rpc_s),
            stream: seconds(deadlines.frames_s),
        };
        let services = Services {
            mapping: Arc::new(MappingClient::new(
                &connect("orchestrator.services.mapping", &urls.mapping)?,
                deadlines_of.unary,
            )),
            memory: Arc::new(MemoryClient::new(
                &connect("orchestrator.services.memory", &urls.memory)?,
                deadlines_of.unary,
            )),
            planner: Arc::new(PlannerClient::new(
                &connect("orchestrator.services.planner", &urls.planner)?,
                seconds(deadlines.planner_s),
            )),
            environment: Arc::new(EnvironmentClient::new(
                &connect("orchestrator.services.environment", &urls.environment)?,
                deadlines_of,
            )),
        };
        Ok(Self {
            services,
            dialer: Some(Dialer {
                security: security.clone(),
                credentials,
                deadlines: deadlines_of,
                max_message_bytes,
            }),
        })
    }

    /// `services` for every episode; a request naming an environment address is refused.
    pub(crate) fn fixed(services: Services) -> Self {
        Self {
            services,
            dialer: None,
        }
    }

    /// The services of one episode: the configured ones, with the environment at `address`
    /// (a robot or a Habitat bridge) when it is not empty.
    pub(crate) fn services(&self, address: &str) -> Result<Services, UrlError> {
        let mut services = self.services.clone();
        if address.is_empty() {
            return Ok(services);
        }
        let Some(dialer) = &self.dialer else {
            return Err(UrlError {
                field: "environment.address".into(),
                url: address.into(),
                reason: "this orchestrator runs on the services it was given and dials none".into(),
            });
        };
        let channel = lazy_channel("environment.address", address, &dialer.security)?;
        let connection = Connection::new(
            channel,
            dialer.credentials.clone(),
            dialer.max_message_bytes,
        );
        services.environment = Arc::new(EnvironmentClient::new(&connection, dialer.deadlines));
        Ok(services)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn bad_urls_name_their_field() {
        let mut urls = crate::OrchestratorConfig::default().services;
        urls.planner = "not a url".into();
        let deadlines = crate::OrchestratorConfig::default().deadlines;
        let error = Upstream::connect_lazy(&urls, &ClientSecurity::default(), &deadlines, 1 << 24)
            .unwrap_err();
        assert_eq!(error.field, "orchestrator.services.planner");

        let upstream = Upstream::connect_lazy(
            &crate::OrchestratorConfig::default().services,
            &ClientSecurity::default(),
            &deadlines,
            1 << 24,
        )
        .unwrap();
        let error = upstream.services("::::").unwrap_err();
        assert_eq!(error.field, "environment.address");
        assert!(upstream.services("http://10.0.0.7:50054").is_ok());
    }
}
