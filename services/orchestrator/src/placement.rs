//! Placement: which replica of a stateful service (mapping, memory) holds an episode's session.
//!
//! A session lives in one replica's memory, so every call of an episode must reach the replica
//! that opened it: neither a Kubernetes ClusterIP Service (it balances TCP connections, and
//! the orchestrator keeps one) nor per-request balancing would do. Each replica therefore gets
//! its own channel, and an episode is given one replica per service for its whole life.
//!
//! The choice is the replica with the fewest running episodes of this orchestrator, skipping
//! replicas that recently failed: it needs no coordination, evens out one orchestrator's load
//! exactly and, with several orchestrators behind one Service, keeps each one's share even (so
//! the sum is even too). Ties go round-robin, so sequential episodes alternate.
//!
//! `[orchestrator.services] mapping` (or `memory`) is either a comma-separated list of URLs,
//! one replica each, or a single URL whose host is a DNS name: every address it resolves to is
//! a replica (a headless Service lists its ready pods), and the name is resolved again when a
//! placement finds the last answer older than `resolve_interval_s`.

use std::{
    collections::HashMap,
    net::IpAddr,
    sync::{
        Arc, Mutex,
        atomic::{AtomicUsize, Ordering},
    },
    time::{Duration, Instant},
};

use grapheqa_proto::ErrorCode;
use grapheqa_runtime::security::ClientSecurity;
use serde::{Deserialize, Serialize};
use tonic::transport::Channel;

use crate::{EpisodeError, Stage, upstream::UrlError};

/// How long a DNS lookup may take before the previous answer is kept.
const RESOLVE_TIMEOUT: Duration = Duration::from_secs(5);

/// `[orchestrator.placement]`: how replicas of mapping and memory are found and avoided.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PlacementConfig {
    /// A service URL with a DNS name is resolved again when its last answer is this old,
    /// seconds, so replicas an autoscaler adds get new episodes (default 10).
    pub resolve_interval_s: f64,
    /// A replica whose episode failed with `UNAVAILABLE` gets no new episode for this long,
    /// seconds (default 30); when every replica is avoided the least busy one is tried anyway.
    pub avoid_failed_s: f64,
}

impl Default for PlacementConfig {
    fn default() -> Self {
        Self {
            resolve_interval_s: 10.0,
            avoid_failed_s: 30.0,
        }
    }
}

impl PlacementConfig {
    /// Checks the settings; on error returns the offending key and why.
    pub(crate) fn check(&self) -> Result<(), (&'static str, String)> {
        for (key, seconds) in [
            ("resolve_interval_s", self.resolve_interval_s),
            ("avoid_failed_s", self.avoid_failed_s),
        ] {
            if !(seconds.is_finite() && seconds >= 0.0) {
                return Err((
                    key,
                    format!("must be a finite number of seconds >= 0, got {seconds}"),
                ));
            }
        }
        Ok(())
    }
}

/// One replica as placement sees it: where it is, how many of this orchestrator's episodes
/// it holds, and until when new episodes avoid it.
#[derive(Debug)]
struct Replica {
    url: String,
    active: AtomicUsize,
    avoided_until: Mutex<Option<Instant>>,
}

impl Replica {
    fn new(url: String) -> Arc<Self> {
        Arc::new(Self {
            url,
            active: AtomicUsize::new(0),
            avoided_until: Mutex::new(None),
        })
    }

    fn avoided(&self, now: Instant) -> bool {
        self.avoided_until
            .lock()
            .is_ok_and(|until| until.is_some_and(|until| until > now))
    }
}

/// One episode's hold on a replica: counted while it lives, released when dropped.
#[derive(Debug)]
pub(crate) struct Lease {
    replica: Arc<Replica>,
    avoid_for: Duration,
}

impl Lease {
    fn new(replica: Arc<Replica>, avoid_for: Duration) -> Self {
        replica.active.fetch_add(1, Ordering::Relaxed);
        Self { replica, avoid_for }
    }

    pub(crate) fn url(&self) -> &str {
        &self.replica.url
    }

    /// New episodes avoid this replica for a while.
    fn avoid(&self) {
        if let Ok(mut until) = self.replica.avoided_until.lock() {
            *until = Some(Instant::now() + self.avoid_for);
        }
        tracing::warn!(replica = %self.replica.url, seconds = self.avoid_for.as_secs_f64(),
            "replica unavailable; new episodes avoid it");
    }
}

impl Drop for Lease {
    fn drop(&mut self) {
        self.replica.active.fetch_sub(1, Ordering::Relaxed);
    }
}

/// The replicas an episode was placed on; held until its sessions are freed.
#[derive(Debug)]
pub(crate) struct Placement {
    pub(crate) mapping: Lease,
    pub(crate) memory: Lease,
}

impl Placement {
    /// `{"mapping": URL, "memory": URL}`, as `result.json` records it.
    pub(crate) fn to_json(&self) -> serde_json::Value {
        serde_json::json!({"mapping": self.mapping.url(), "memory": self.memory.url()})
    }

    /// Marks the replica an episode's failure came from, when the replica itself was
    /// unreachable (a connect error or a broken connection is `UNAVAILABLE`); other errors
    /// are the episode's own.
    pub(crate) fn episode_failed(&self, error: &EpisodeError) {
        if error.error.code() != ErrorCode::Unavailable {
            return;
        }
        match error.stage {
            Stage::Mapping | Stage::Path => self.mapping.avoid(),
            Stage::Memory => self.memory.avoid(),
            Stage::Environment | Stage::Perception | Stage::Planner | Stage::Record => {}
        }
    }
}

/// Makes a service client for a replica's channel.
pub(crate) type MakeClient<C> = Box<dyn Fn(Channel) -> C + Send + Sync>;

/// Makes a lazily connected channel for a replica URL with the service's security settings.
pub(crate) type MakeChannel =
    Box<dyn Fn(&str, &ClientSecurity) -> Result<Channel, UrlError> + Send + Sync>;

/// Where a service's replicas come from.
enum Source {
    /// The configured URLs, one replica each.
    Listed,
    /// Every address `host` resolves to, on `port`, with the URL's scheme.
    Resolved {
        scheme: String,
        host: String,
        port: u16,
        /// The name itself, used while it does not resolve (its calls then fail `UNAVAILABLE`
        /// as an unresolvable name does).
        url: String,
    },
}

/// The replicas of one stateful service and their clients.
struct Replicas<C> {
    replicas: Vec<(Arc<Replica>, C)>,
    resolved_at: Option<Instant>,
    /// Where the next round-robin tie-break starts.
    next: usize,
}

/// The replicas of one stateful service, the clients reaching them and how new ones are made.
pub(crate) struct Pool<C> {
    source: Source,
    security: ClientSecurity,
    make_channel: MakeChannel,
    make_client: MakeClient<C>,
    state: tokio::sync::Mutex<Replicas<C>>,
    /// The first configured replica (the name itself for a resolved URL): the list is never
    /// empty, and this says so without a panic.
    fallback: (Arc<Replica>, C),
    resolve_interval: Duration,
    avoid_for: Duration,
}

impl<C> std::fmt::Debug for Pool<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Pool").finish_non_exhaustive()
    }
}

/// A host that names one machine: an IP literal, or `localhost` (whose IPv4 and IPv6
/// addresses are one server, not two replicas).
fn is_single_host(host: &str) -> bool {
    host.eq_ignore_ascii_case("localhost")
        || host.trim_matches(['[', ']']).parse::<IpAddr>().is_ok()
}

impl<C: Clone> Pool<C> {
    /// The replicas `urls` names (see the module doc); `field` names the setting in errors.
    pub(crate) fn new(
        field: &str,
        urls: &str,
        security: &ClientSecurity,
        config: &PlacementConfig,
        make_channel: MakeChannel,
        make_client: MakeClient<C>,
    ) -> Result<Self, UrlError> {
        let invalid = |url: &str, reason: String| UrlError {
            field: field.into(),
            url: url.into(),
            reason,
        };
        let listed: Vec<&str> = urls.split(',').map(str::trim).collect();
        if let Some(i) = listed.iter().position(|url| url.is_empty()) {
            return Err(invalid(
                urls,
                format!("entry {} of the comma-separated list is empty", i + 1),
            ));
        }
        let mut replicas = Vec::with_capacity(listed.len());
        for url in &listed {
            let channel = make_channel(url, security)?;
            replicas.push((Replica::new((*url).to_owned()), make_client(channel)));
        }
        let fallback = match replicas.first() {
            Some((replica, client)) => (Arc::clone(replica), client.clone()),
            None => return Err(invalid(urls, "no URL".into())),
        };
        let source = match listed.as_slice() {
            [url] => {
                let uri: tonic::codegen::http::Uri = url
                    .parse()
                    .map_err(|e| invalid(url, format!("not a usable service URL: {e}")))?;
                match uri.host() {
                    Some(host) if !is_single_host(host) => {
                        let scheme = uri.scheme_str().unwrap_or("http").to_owned();
                        let default_port = if scheme == "https" { 443 } else { 80 };
                        Source::Resolved {
                            port: uri.port_u16().unwrap_or(default_port),
                            host: host.to_owned(),
                            scheme,
                            url: (*url).to_owned(),
                        }
                    }
                    _ => Source::Listed,
                }
            }
            _ => Source::Listed,
        };
        // TLS verifies the name the operator wrote, not the addresses it resolves to.
        let mut security = security.clone();
        if let Source::Resolved { host, .. } = &source
            && security.domain.is_none()
        {
            security.domain = Some(host.clone());
        }
        Ok(Self {
            source,
            security,
            make_channel,
            make_client,
            fallback,
            state: tokio::sync::Mutex::new(Replicas {
                replicas,
                resolved_at: None,
                next: 0,
            }),
            resolve_interval: Duration::from_secs_f64(config.resolve_interval_s),
            avoid_for: Duration::from_secs_f64(config.avoid_failed_s),
        })
    }

    /// Places an episode: the least busy replica not recently failed (round-robin among
    /// equals), and its client.
    pub(crate) async fn place(&self) -> (Lease, C) {
        let mut state = self.state.lock().await;
        if let Source::Resolved { .. } = self.source
            && state
                .resolved_at
                .is_none_or(|at| at.elapsed() >= self.resolve_interval)
        {
            self.resolve(&mut state).await;
        }
        let now = Instant::now();
        let count = state.replicas.len();
        let start = state.next % count.max(1);
        state.next = state.next.wrapping_add(1);
        let chosen = (0..count)
            .map(|i| &state.replicas[(start + i) % count])
            .min_by_key(|(replica, _)| {
                (replica.avoided(now), replica.active.load(Ordering::Relaxed))
            })
            .unwrap_or(&self.fallback);
        (
            Lease::new(Arc::clone(&chosen.0), self.avoid_for),
            chosen.1.clone(),
        )
    }

    /// Looks the name up again; replicas still listed keep their channel and counts, new
    /// addresses get a channel, and a failed or empty answer keeps the previous list.
    async fn resolve(&self, state: &mut Replicas<C>) {
        let Source::Resolved {
            host, port, url, ..
        } = &self.source
        else {
            return;
        };
        state.resolved_at = Some(Instant::now());
        let lookup = tokio::time::timeout(
            RESOLVE_TIMEOUT,
            tokio::net::lookup_host((host.as_str(), *port)),
        )
        .await;
        let addresses: Vec<_> = match lookup {
            Ok(Ok(addresses)) => addresses.collect(),
            Ok(Err(error)) => {
                tracing::warn!(%url, %error, "cannot resolve the replicas; keeping the previous list");
                return;
            }
            Err(_) => {
                tracing::warn!(%url, "resolving the replicas timed out; keeping the previous list");
                return;
            }
        };
        self.merge(state, addresses);
    }

    /// Makes `addresses` the replicas: those already known keep their channel and counts
    /// (running episodes stay where they are), new ones get a channel; an empty or unusable
    /// answer keeps the previous list.
    fn merge(&self, state: &mut Replicas<C>, mut addresses: Vec<std::net::SocketAddr>) {
        let Source::Resolved { scheme, url, .. } = &self.source else {
            return;
        };
        addresses.sort_unstable();
        addresses.dedup();
        let mut known: HashMap<String, (Arc<Replica>, C)> = state
            .replicas
            .drain(..)
            .map(|entry| (entry.0.url.clone(), entry))
            .collect();
        for address in addresses {
            let replica_url = format!("{scheme}://{address}");
            if let Some(entry) = known.remove(&replica_url) {
                state.replicas.push(entry);
                continue;
            }
            match (self.make_channel)(&replica_url, &self.security) {
                Ok(channel) => {
                    tracing::info!(%url, replica = %replica_url, "new replica");
                    state
                        .replicas
                        .push((Replica::new(replica_url), (self.make_client)(channel)));
                }
                Err(error) => tracing::warn!(%error, "cannot use a resolved address"),
            }
        }
        if state.replicas.is_empty() {
            // Nothing usable: keep what was there (the name itself at first).
            state.replicas.extend(known.into_values());
        }
    }
}

#[cfg(test)]
mod tests {
    use grapheqa_proto::ServiceError;

    use super::*;

    /// A pool whose "client" is the replica URL it was made for.
    fn pool(urls: &str, config: &PlacementConfig) -> Result<Pool<String>, UrlError> {
        Pool::new(
            "orchestrator.services.mapping",
            urls,
            &ClientSecurity::default(),
            config,
            Box::new(|url, security| {
                let endpoint = security.endpoint(url).map_err(|e| UrlError {
                    field: "test".into(),
                    url: url.into(),
                    reason: e.to_string(),
                })?;
                Ok(endpoint.connect_lazy())
            }),
            Box::new(|_channel| String::new()),
        )
    }

    const TWO: &str = "http://127.0.0.1:6001, http://127.0.0.1:6002";

    #[tokio::test]
    async fn a_bad_list_names_its_field() {
        let config = PlacementConfig::default();
        let error = pool("http://127.0.0.1:6001,,http://127.0.0.1:6002", &config).unwrap_err();
        assert_eq!(error.field, "orchestrator.services.mapping");
        assert!(error.reason.contains("entry 2"), "{error}");
        assert!(pool("", &config).is_err());
    }

    #[tokio::test]
    async fn episodes_go_to_the_least_busy_replica_and_alternate_among_equals() {
        let pool = pool(TWO, &PlacementConfig::default()).unwrap();
        let mut held = Vec::new();
        for _ in 0..4 {
            held.push(pool.place().await.0);
        }
        let on_first = held
            .iter()
            .filter(|lease| lease.url() == "http://127.0.0.1:6001")
            .count();
        assert_eq!(on_first, 2, "{held:?}");
        // Freeing one on the first replica makes it the least busy.
        let freed = held.iter().position(|l| l.url() == "http://127.0.0.1:6001");
        held.remove(freed.unwrap());
        assert_eq!(pool.place().await.0.url(), "http://127.0.0.1:6001");
        // Sequential episodes (nothing held) alternate.
        drop(held);
        let first = pool.place().await.0.url().to_owned();
        let second = pool.place().await.0.url().to_owned();
        assert_ne!(first, second);
    }

    #[tokio::test]
    async fn a_replica_that_was_unavailable_is_avoided_while_another_is_up() {
        let pool = pool(TWO, &PlacementConfig::default()).unwrap();
        let (mapping, _) = pool.place().await;
        let (memory, _) = pool.place().await;
        let dead = mapping.url().to_owned();
        let placement = Placement { mapping, memory };
        // An episode's own error (here a bad request) is no reason to avoid the replica.
        let refused = ServiceError::invalid_field("frame", "frame: bad");
        placement.episode_failed(&EpisodeError::new(Stage::Mapping, refused));
        let unavailable = EpisodeError::new(
            Stage::Mapping,
            ServiceError::from(tonic::Status::unavailable("connection refused")),
        );
        placement.episode_failed(&unavailable);
        drop(placement);
        for _ in 0..4 {
            assert_ne!(pool.place().await.0.url(), dead);
        }
        // With every replica avoided, the least busy one is still tried.
        let (other, _) = pool.place().await;
        let both = Placement {
            mapping: other,
            memory: pool.place().await.0,
        };
        both.episode_failed(&unavailable);
        let (held, _) = pool.place().await;
        assert_eq!(held.url(), dead, "the dead one holds nothing");
    }

    #[tokio::test]
    async fn a_dns_name_becomes_one_replica_per_address() {
        let config = PlacementConfig::default();
        // `localhost` is one server whatever it resolves to; another name is resolved.
        let local = pool("http://localhost:6001", &config).unwrap();
        assert!(matches!(local.source, Source::Listed));
        // A name that never resolves (RFC 2606) stays the one replica, so its calls fail
        // UNAVAILABLE as before instead of the orchestrator refusing to start.
        let named = pool("http://mapping.invalid:6001", &config).unwrap();
        assert!(matches!(named.source, Source::Resolved { .. }));
        assert_eq!(named.place().await.0.url(), "http://mapping.invalid:6001");

        // An answer of two pods replaces the name; a later answer keeps a pod still listed
        // with its running episodes, adds the new one and drops the gone one.
        let pod = |last: u8| std::net::SocketAddr::from(([10, 0, 0, last], 6001));
        let mut state = named.state.lock().await;
        named.merge(&mut state, vec![pod(2), pod(1), pod(2)]);
        let urls = |state: &Replicas<String>| -> Vec<String> {
            state.replicas.iter().map(|(r, _)| r.url.clone()).collect()
        };
        assert_eq!(
            urls(&state),
            ["http://10.0.0.1:6001", "http://10.0.0.2:6001"]
        );
        let kept = Lease::new(Arc::clone(&state.replicas[1].0), Duration::ZERO);
        named.merge(&mut state, vec![pod(3), pod(2)]);
        assert_eq!(
            urls(&state),
            ["http://10.0.0.2:6001", "http://10.0.0.3:6001"]
        );
        assert_eq!(state.replicas[0].0.active.load(Ordering::Relaxed), 1);
        drop(kept);
        // An empty answer keeps the previous list.
        named.merge(&mut state, Vec::new());
        assert_eq!(state.replicas.len(), 2);
    }
}
