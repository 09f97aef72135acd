//! The services the orchestrator calls: gRPC clients with the project's message limits, the
//! configured deadlines and the client credentials, or services handed in whole. Mapping and
//! memory may have several replicas; each episode is placed on one of each (see
//! [`crate::placement`]).

use std::time::Duration;

use std::sync::Arc;

use grapheqa_proto::service::{Environment, Mapping, Memory, Planner};
use grapheqa_runtime::{
    client::{
        CallCredentials, CallDeadlines, Connection, EnvironmentClient, MappingClient, MemoryClient,
        PerceptionClient, PlannerClient,
    },
    security::ClientSecurity,
};
use tonic::transport::Channel;

use crate::{
    OrchestratorConfig, PerceptionMode,
    episode::{PerceptionRoute, Services},
    placement::{Placement, Pool},
};

/// A service URL that cannot be used (malformed, or an environment not allowed).
#[derive(Debug, thiserror::Error)]
#[error("{field}: {url:?}: {reason}")]
pub struct UrlError {
    pub field: String,
    pub url: String,
    pub reason: String,
}

/// The services episodes call: gRPC clients of mapping, memory and planner and of the default
/// environment (with their deadlines; the token and trace context go on every call, see
/// [`grapheqa_runtime::client`]), or services handed in whole (in-process libraries, fakes).
pub(crate) struct Upstream {
    planner: Arc<dyn Planner>,
    environment: Arc<dyn Environment>,
    /// The segmenter every episode routes frames through, if any.
    perception: Option<PerceptionRoute>,
    stateful: Stateful,
    /// How to reach an environment a request names by address; none for handed-in services.
    dialer: Option<Dialer>,
}

/// Where episodes' mapping and memory sessions go.
enum Stateful {
    /// Services handed in whole: every episode uses them.
    Fixed {
        mapping: Arc<dyn Mapping>,
        memory: Arc<dyn Memory>,
    },
    /// Replicas reached over gRPC: each episode is placed on one of each.
    Placed {
        mapping: Box<Pool<Arc<dyn Mapping>>>,
        memory: Box<Pool<Arc<dyn Memory>>>,
    },
}

/// What dialling a request's environment address needs: its own security settings, never the
/// configured services' credentials, and which addresses may be dialled.
#[derive(Clone)]
struct Dialer {
    security: ClientSecurity,
    credentials: CallCredentials,
    /// `None`: any address; otherwise only these.
    allowed: Option<Arc<[String]>>,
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
        reason: format!("not a usable service URL: {error}"),
    })?;
    if endpoint.uri().host().is_none() {
        return Err(UrlError {
            field: field.into(),
            url: url.into(),
            reason: "not a usable service URL: no host".into(),
        });
    }
    Ok(endpoint
        .connect_timeout(Duration::from_secs(10))
        .tcp_nodelay(true)
        .connect_lazy())
}

/// The bearer token of `security` as call credentials; `field` names the settings.
fn credentials(field: &str, security: &ClientSecurity) -> Result<CallCredentials, UrlError> {
    let bearer = security.bearer().map_err(|error| UrlError {
        field: field.into(),
        // Where the token was to come from (never the token).
        url: security
            .token
            .as_ref()
            .map_or_else(String::new, ToString::to_string),
        reason: format!("no bearer token: {error}"),
    })?;
    Ok(CallCredentials::new(bearer))
}

/// How a request's address is written for comparison with `allowed_addresses`.
fn normalized(address: &str) -> &str {
    address.trim().trim_end_matches('/')
}

impl Upstream {
    /// Clients of `config`'s services, each with its own security settings (its
    /// `[orchestrator.clients.<service>]` table over the shared `[client]`) and the
    /// configured deadlines; nothing is dialled until the first call.
    pub(crate) fn connect_lazy(config: &OrchestratorConfig) -> Result<Self, UrlError> {
        let (urls, clients) = (&config.services, &config.clients);
        let max_message_bytes = config.server.max_message_bytes;
        // Each service's settings (its table, already over `[client]`) and the key that names
        // them in errors.
        let settings = |name: &str, own: &ClientSecurity| {
            (format!("orchestrator.clients.{name}"), own.clone())
        };
        let connect = |name: &str, url: &str, own: &ClientSecurity| {
            let (key, security) = settings(name, own);
            let channel = lazy_channel(&format!("orchestrator.services.{name}"), url, &security)?;
            Ok::<_, UrlError>(
                Connection::new(channel, credentials(&key, &security)?, max_message_bytes)
                    .with_compression(security.compression),
            )
        };
        let seconds = Duration::from_secs_f64;
        let deadlines = &config.deadlines;
        let deadlines_of = CallDeadlines {
            unary: seconds(deadlines.rpc_s),
            stream: seconds(deadlines.frames_s),
        };
        // One pool per stateful service: a channel per replica, each client made the same way.
        macro_rules! pool {
            ($name:ident, $client:ident, $trait:ident) => {{
                let (key, security) = settings(stringify!($name), &clients.$name);
                let credentials = credentials(&key, &security)?;
                let compression = security.compression;
                let field = concat!("orchestrator.services.", stringify!($name));
                Pool::new(
                    field,
                    &urls.$name,
                    &security,
                    &config.placement,
                    Box::new(move |url, security| lazy_channel(field, url, security)),
                    Box::new(move |channel| -> Arc<dyn $trait> {
                        let connection =
                            Connection::new(channel, credentials.clone(), max_message_bytes)
                                .with_compression(compression);
                        Arc::new($client::new(&connection, deadlines_of.unary))
                    }),
                )?
            }};
        }
        let stateful = Stateful::Placed {
            mapping: Box::new(pool!(mapping, MappingClient, Mapping)),
            memory: Box::new(pool!(memory, MemoryClient, Memory)),
        };
        let planner = Arc::new(PlannerClient::new(
            &connect("planner", &urls.planner, &clients.planner)?,
            seconds(deadlines.planner_s),
        ));
        let environment = Arc::new(EnvironmentClient::new(
            &connect("environment", &urls.environment, &clients.environment)?,
            deadlines_of,
        ));
        let perception = match (config.perception_url(), config.effective_perception_mode()) {
            (Some(url), mode) if mode != PerceptionMode::Never => Some(PerceptionRoute {
                service: Arc::new(PerceptionClient::new(
                    &connect("perception", url, &clients.perception)?,
                    seconds(deadlines.rpc_s),
                )),
                mode,
            }),
            _ => None,
        };
        let external = &config.external_environments;
        // Client-named environments are off by default on an orchestrator that requires a token.
        let allowed = (config.server.auth.is_some() || !external.allowed_addresses.is_empty())
            .then(|| {
                external
                    .allowed_addresses
                    .iter()
                    .map(|a| normalized(a).to_owned())
                    .collect()
            });
        Ok(Self {
            planner,
            environment,
            perception,
            stateful,
            dialer: Some(Dialer {
                credentials: credentials(
                    "orchestrator.external_environments.client",
                    &external.client,
                )?,
                security: external.client.clone(),
                allowed,
                deadlines: deadlines_of,
                max_message_bytes,
            }),
        })
    }

    /// `services` for every episode; a request naming an environment address is refused.
    pub(crate) fn fixed(services: Services) -> Self {
        Self {
            planner: services.planner,
            environment: services.environment,
            perception: services.perception,
            stateful: Stateful::Fixed {
                mapping: services.mapping,
                memory: services.memory,
            },
            dialer: None,
        }
    }

    /// The services of one episode: the configured ones, with the environment at `address`
    /// (a robot or a Habitat bridge) when it is not empty, and mapping and memory on the
    /// replicas chosen for it (held by the returned placement until it is dropped).
    pub(crate) async fn services(
        &self,
        address: &str,
    ) -> Result<(Services, Option<Placement>), UrlError> {
        let environment = self.environment(address)?;
        let (mapping, memory, placement) = match &self.stateful {
            Stateful::Fixed { mapping, memory } => (Arc::clone(mapping), Arc::clone(memory), None),
            Stateful::Placed { mapping, memory } => {
                let (mapping_lease, mapping) = mapping.place().await;
                let (memory_lease, memory) = memory.place().await;
                let placement = Placement {
                    mapping: mapping_lease,
                    memory: memory_lease,
                };
                (mapping, memory, Some(placement))
            }
        };
        let services = Services {
            mapping,
            memory,
            planner: Arc::clone(&self.planner),
            environment,
            perception: self.perception.clone(),
        };
        Ok((services, placement))
    }

    /// The default environment, or a client of the one at `address` if it may be dialled.
    fn environment(&self, address: &str) -> Result<Arc<dyn Environment>, UrlError> {
        if address.is_empty() {
            return Ok(Arc::clone(&self.environment));
        }
        let Some(dialer) = &self.dialer else {
            return Err(UrlError {
                field: "environment.address".into(),
                url: address.into(),
                reason: "this orchestrator runs on the services it was given and dials none".into(),
            });
        };
        if let Some(allowed) = &dialer.allowed
            && !allowed.iter().any(|a| a == normalized(address))
        {
            return Err(UrlError {
                field: "environment.address".into(),
                url: address.into(),
                reason: if allowed.is_empty() {
                    "this orchestrator requires a token, so it dials no client-named environment \
                     unless orchestrator.external_environments.allowed_addresses lists it"
                        .into()
                } else {
                    "not in orchestrator.external_environments.allowed_addresses".into()
                },
            });
        }
        let channel = lazy_channel("environment.address", address, &dialer.security)?;
        let connection = Connection::new(
            channel,
            dialer.credentials.clone(),
            dialer.max_message_bytes,
        )
        .with_compression(dialer.security.compression);
        Ok(Arc::new(EnvironmentClient::new(
            &connection,
            dialer.deadlines,
        )))
    }
}

#[cfg(test)]
mod tests {
    use grapheqa_runtime::security::{SecretSource, ServerAuth};

    use super::*;

    #[tokio::test]
    async fn bad_urls_name_their_field() {
        let mut config = OrchestratorConfig::default();
        config.services.planner = "not a url".into();
        let error = Upstream::connect_lazy(&config).unwrap_err();
        assert_eq!(error.field, "orchestrator.services.planner");

        let upstream = Upstream::connect_lazy(&OrchestratorConfig::default()).unwrap();
        let error = upstream.environment("::::").err().unwrap();
        assert_eq!(error.field, "environment.address");
        assert!(upstream.environment("http://10.0.0.7:50054").is_ok());
    }

    #[tokio::test]
    async fn a_service_token_that_cannot_be_read_names_its_own_table() {
        let mut config = OrchestratorConfig::default();
        config.clients.memory = ClientSecurity {
            token: Some(SecretSource::Env("GRAPHEQA_TEST_UNSET_MEMORY_TOKEN".into())),
            ..ClientSecurity::default()
        };
        let error = Upstream::connect_lazy(&config).unwrap_err();
        assert_eq!(error.field, "orchestrator.clients.memory");
    }

    #[tokio::test]
    async fn client_named_environments_are_dialled_only_where_allowed() {
        let robot = "http://10.0.0.7:50054";
        // An orchestrator that requires a token dials none by default...
        let mut config = OrchestratorConfig::default();
        config.server.auth = Some(ServerAuth {
            tokens: vec![SecretSource::Env("GRAPHEQA_TOKEN".into())],
        });
        let error = Upstream::connect_lazy(&config)
            .unwrap()
            .environment(robot)
            .err()
            .unwrap();
        assert_eq!(error.field, "environment.address");
        assert!(error.reason.contains("allowed_addresses"), "{error}");
        // ...and only the listed ones once a list is set, open or not.
        config.external_environments.allowed_addresses = vec![format!("{robot}/")];
        let upstream = Upstream::connect_lazy(&config).unwrap();
        assert!(upstream.environment(robot).is_ok());
        let error = upstream.environment("http://10.0.0.8:50054").err().unwrap();
        assert!(error.reason.starts_with("not in"), "{error}");
        config.server.auth = None;
        let upstream = Upstream::connect_lazy(&config).unwrap();
        assert!(upstream.environment("http://10.0.0.8:50054").is_err());
    }
}
