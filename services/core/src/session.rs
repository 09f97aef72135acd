//! The one session store: mapping, memory and the simulator each keep one state per episode,
//! keyed by the caller and a session id, bounded in number (in all and per caller) and dropped
//! when idle, with the same errors ("too many sessions", "unknown session") so every service
//! answers them with the same code.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};
use std::time::{Duration, Instant};

use grapheqa_proto::{Caller, ServiceError};

/// How many sessions a store holds and how long an unused one lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SessionLimits {
    /// More sessions than this are refused with [`SessionError::TooMany`].
    pub max_sessions: usize,
    /// More sessions of one caller (bearer token) than this are refused with
    /// [`SessionError::TooManyForCaller`], so one client cannot lock the others out.
    pub max_sessions_per_caller: usize,
    /// A session not used for this long is dropped at the next store access.
    pub idle_expiry: Duration,
}

impl SessionLimits {
    /// The limits a service's `max_sessions`, `max_sessions_per_client` (all of
    /// `max_sessions` when unset) and `idle_expiry_s` settings give.
    pub fn new(
        max_sessions: usize,
        max_sessions_per_client: Option<usize>,
        idle_expiry_s: u64,
    ) -> Self {
        Self {
            max_sessions,
            max_sessions_per_caller: max_sessions_per_client.unwrap_or(max_sessions),
            idle_expiry: Duration::from_secs(idle_expiry_s),
        }
    }
}

/// `[<service>.sessions]`: how many sessions a stateful service (mapping, memory, the simulator)
/// holds and for how long. Each key the table leaves unset comes from the file's top-level
/// `[sessions]`, then from the service's own default.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(deny_unknown_fields)]
pub struct SessionSettings {
    /// Sessions held at once; a new one beyond this is refused until one is deleted.
    pub max_sessions: usize,
    /// Sessions one client (bearer token) may hold at once, so one cannot lock the others
    /// out; unset, all of `max_sessions`. Without auth every caller is the same client.
    pub max_sessions_per_client: Option<usize>,
    /// A session untouched this long is deleted, seconds: a caller that died without deleting
    /// its sessions frees them then.
    pub idle_expiry_s: u64,
}

impl SessionSettings {
    /// At most `max_sessions`, all of them for one client, each kept 30 minutes idle (a long
    /// episode's pause).
    pub const fn with_max_sessions(max_sessions: usize) -> Self {
        Self {
            max_sessions,
            max_sessions_per_client: None,
            idle_expiry_s: 1800,
        }
    }

    /// The store's limits.
    pub fn limits(&self) -> SessionLimits {
        SessionLimits::new(
            self.max_sessions,
            self.max_sessions_per_client,
            self.idle_expiry_s,
        )
    }

    /// The key (within the table) of a limit that would refuse every session, and why.
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        if self.max_sessions == 0 {
            return Err(("max_sessions", "must be at least 1".into()));
        }
        if self.max_sessions_per_client == Some(0) {
            return Err(("max_sessions_per_client", "must be at least 1".into()));
        }
        Ok(())
    }
}

/// Why a session could not be used; every service answers it through the one
/// `From<SessionError> for ServiceError` below (`TooMany` is `RESOURCE_EXHAUSTED`, `Unknown`
/// `NOT_FOUND`, `EmptyId` `INVALID_ARGUMENT`).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SessionError {
    #[error("session_id: no {kind} session {session_id:?} (never opened, deleted or expired)")]
    Unknown {
        kind: &'static str,
        session_id: String,
    },
    #[error(
        "already {max} {kind} sessions, the configured maximum (max_sessions); delete one first"
    )]
    TooMany { kind: &'static str, max: usize },
    #[error(
        "already {max} {kind} sessions of this client ({caller}), the configured maximum per client (max_sessions_per_client); delete one first"
    )]
    TooManyForCaller {
        kind: &'static str,
        max: usize,
        caller: Caller,
    },
    #[error("session_id: is empty")]
    EmptyId,
    /// Too long, or with control characters (it would be logged and echoed).
    #[error("session_id: {reason}")]
    BadId { reason: String },
    /// The session was closed after the request that would open it began (a cancelled
    /// episode's late frame): it is not reopened, so a cancel at any instant leaks nothing.
    #[error(
        "session_id: {kind} session {session_id:?} was closed while this request was in flight; it is not reopened"
    )]
    ClosedMeanwhile {
        kind: &'static str,
        session_id: String,
    },
    /// An update of the session panicked part-way: its state may be half-applied, so it only
    /// answers this until it is deleted or expires.
    #[error(
        "session_id: {kind} session {session_id:?} is broken (an update of it failed part-way); delete it and start a new one"
    )]
    Broken {
        kind: &'static str,
        session_id: String,
    },
}

impl From<SessionError> for ServiceError {
    fn from(error: SessionError) -> Self {
        let message = error.to_string();
        match error {
            SessionError::Unknown { session_id, .. }
            | SessionError::ClosedMeanwhile { session_id, .. } => {
                ServiceError::session_not_found(session_id, message)
            }
            SessionError::TooMany { max, .. } | SessionError::TooManyForCaller { max, .. } => {
                ServiceError::too_many_sessions(max, message)
            }
            SessionError::EmptyId | SessionError::BadId { .. } => {
                ServiceError::invalid_field("session_id", message)
            }
            SessionError::Broken { .. } => {
                ServiceError::new(grapheqa_proto::ErrorCode::FailedPrecondition, message)
            }
        }
    }
}

/// Sessions by caller and id, each behind its own lock so a slow request on one never blocks
/// another. A caller sees only its own sessions: another client's id is unknown to it.
#[derive(Debug)]
pub struct SessionStore<S> {
    /// What a session is, for messages and logs ("map", "memory", "environment").
    kind: &'static str,
    limits: SessionLimits,
    sessions: Mutex<HashMap<Key, Entry<S>>>,
    /// When each recently closed id was closed, so a request that began before the close
    /// cannot reopen it; locked only while `sessions` is (in that order).
    closed: Mutex<HashMap<Key, Instant>>,
}

/// A session's place in the store: whose it is and its id.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
struct Key {
    caller: Caller,
    session_id: String,
}

impl Key {
    fn new(caller: &Caller, session_id: &str) -> Self {
        Self {
            caller: caller.clone(),
            session_id: session_id.to_owned(),
        }
    }
}

/// How long a closed id is remembered: longer than any request takes to open a session.
const CLOSED_MEMORY: Duration = Duration::from_secs(600);

#[derive(Debug)]
struct Entry<S> {
    session: Arc<Mutex<S>>,
    last_used: Instant,
}

/// Locks a mutex that guards no session (a table, a counter), recovering the data if a
/// panicking holder poisoned it: those are changed in single steps that cannot be half-done.
/// Sessions are locked with [`SessionStore::lock`], which refuses a poisoned one.
pub fn lock<T>(mutex: &Mutex<T>) -> MutexGuard<'_, T> {
    mutex.lock().unwrap_or_else(PoisonError::into_inner)
}

impl<S> SessionStore<S> {
    pub fn new(kind: &'static str, limits: SessionLimits) -> Self {
        Self {
            kind,
            limits,
            sessions: Mutex::new(HashMap::new()),
            closed: Mutex::new(HashMap::new()),
        }
    }

    /// An existing session of `caller` (its idle clock restarts).
    pub fn get(&self, caller: &Caller, session_id: &str) -> Result<Arc<Mutex<S>>, SessionError> {
        check_id(session_id)?;
        let now = Instant::now();
        let mut sessions = self.live(now);
        let entry = sessions
            .get_mut(&Key::new(caller, session_id))
            .ok_or_else(|| self.unknown(session_id))?;
        entry.last_used = now;
        Ok(entry.session.clone())
    }

    /// `caller`'s session, created by `create` if there is none (and there is room for one, and it
    /// was not closed after `requested_at`, when the request began), and whether it was
    /// created (a caller whose first request on it fails [`Self::discard`]s it, so a refused
    /// request opens nothing).
    pub fn get_or_create<E: From<SessionError>>(
        &self,
        caller: &Caller,
        session_id: &str,
        requested_at: Instant,
        create: impl FnOnce() -> Result<S, E>,
    ) -> Result<(Arc<Mutex<S>>, bool), E> {
        check_id(session_id)?;
        let key = Key::new(caller, session_id);
        let now = Instant::now();
        let mut sessions = self.live(now);
        if let Some(entry) = sessions.get_mut(&key) {
            entry.last_used = now;
            return Ok((entry.session.clone(), false));
        }
        self.check_room(&sessions, caller)?;
        self.check_not_closed_since(&key, requested_at)?;
        Ok((open(&mut sessions, key, create()?, now), true))
    }

    /// Locks `session` (opened as `session_id`) for one request. A session whose holder
    /// panicked is [`SessionError::Broken`]: later requests never run on its half-applied state.
    pub fn lock<'a>(
        &self,
        session_id: &str,
        session: &'a Mutex<S>,
    ) -> Result<MutexGuard<'a, S>, SessionError> {
        session.lock().map_err(|_| {
            tracing::error!(session_id = %session_id, kind = self.kind, "session broken by a panic");
            SessionError::Broken {
                kind: self.kind,
                session_id: session_id.to_owned(),
            }
        })
    }

    /// Closes `session` if it is still the one `caller` has open under `session_id`.
    pub fn discard(&self, caller: &Caller, session_id: &str, session: &Arc<Mutex<S>>) {
        let key = Key::new(caller, session_id);
        let mut sessions = lock(&self.sessions);
        if sessions
            .get(&key)
            .is_some_and(|entry| Arc::ptr_eq(&entry.session, session))
        {
            sessions.remove(&key);
        }
    }

    /// Opens `session` as `caller`'s `session_id`, replacing a session of that id if there is
    /// one, unless the id was closed after `requested_at` (when the request began).
    pub fn insert(
        &self,
        caller: &Caller,
        session_id: &str,
        requested_at: Instant,
        session: S,
    ) -> Result<Arc<Mutex<S>>, SessionError> {
        check_id(session_id)?;
        let key = Key::new(caller, session_id);
        let now = Instant::now();
        let mut sessions = self.live(now);
        if !sessions.contains_key(&key) {
            self.check_room(&sessions, caller)?;
        }
        self.check_not_closed_since(&key, requested_at)?;
        Ok(open(&mut sessions, key, session, now))
    }

    /// Whether `session` is still the one `caller` has open under `session_id` (not replaced
    /// or closed).
    pub fn is_current(&self, caller: &Caller, session_id: &str, session: &Arc<Mutex<S>>) -> bool {
        lock(&self.sessions)
            .get(&Key::new(caller, session_id))
            .is_some_and(|entry| Arc::ptr_eq(&entry.session, session))
    }

    /// Closes `caller`'s session. The id is remembered even if nothing was open under it: a
    /// request still opening it (begun before now) will not.
    pub fn remove(&self, caller: &Caller, session_id: &str) -> Result<(), SessionError> {
        check_id(session_id)?;
        let key = Key::new(caller, session_id);
        let now = Instant::now();
        let mut sessions = self.live(now);
        let removed = sessions.remove(&key);
        let mut closed = lock(&self.closed);
        closed.retain(|_, at| now.duration_since(*at) < CLOSED_MEMORY);
        closed.insert(key, now);
        removed.map(|_| ()).ok_or_else(|| self.unknown(session_id))
    }

    /// Refuses to open `key` for a request begun at `requested_at` if it was closed since.
    fn check_not_closed_since(&self, key: &Key, requested_at: Instant) -> Result<(), SessionError> {
        match lock(&self.closed).get(key) {
            Some(closed_at) if *closed_at >= requested_at => Err(SessionError::ClosedMeanwhile {
                kind: self.kind,
                session_id: key.session_id.clone(),
            }),
            _ => Ok(()),
        }
    }

    /// `caller`'s live session ids, sorted.
    pub fn ids(&self, caller: &Caller) -> Vec<String> {
        let mut ids: Vec<String> = self
            .live(Instant::now())
            .keys()
            .filter(|key| key.caller == *caller)
            .map(|key| key.session_id.clone())
            .collect();
        ids.sort();
        ids
    }

    /// The table with sessions idle longer than the expiry dropped (run on every access, so
    /// no timer thread is needed).
    fn live(&self, now: Instant) -> MutexGuard<'_, HashMap<Key, Entry<S>>> {
        let mut sessions = lock(&self.sessions);
        sessions.retain(|key, entry| {
            let keep = now.duration_since(entry.last_used) < self.limits.idle_expiry;
            if !keep {
                tracing::info!(
                    session_id = %key.session_id,
                    caller = %key.caller,
                    kind = self.kind,
                    "session expired"
                );
            }
            keep
        });
        sessions
    }

    fn check_room(
        &self,
        sessions: &HashMap<Key, Entry<S>>,
        caller: &Caller,
    ) -> Result<(), SessionError> {
        if sessions.len() >= self.limits.max_sessions {
            return Err(SessionError::TooMany {
                kind: self.kind,
                max: self.limits.max_sessions,
            });
        }
        let max = self.limits.max_sessions_per_caller;
        if sessions.keys().filter(|key| key.caller == *caller).count() >= max {
            return Err(SessionError::TooManyForCaller {
                kind: self.kind,
                max,
                caller: caller.clone(),
            });
        }
        Ok(())
    }

    fn unknown(&self, session_id: &str) -> SessionError {
        SessionError::Unknown {
            kind: self.kind,
            session_id: session_id.to_owned(),
        }
    }
}

/// Puts `session` under `key` (replacing any), used as of `now`.
fn open<S>(
    sessions: &mut HashMap<Key, Entry<S>>,
    key: Key,
    session: S,
    now: Instant,
) -> Arc<Mutex<S>> {
    let session = Arc::new(Mutex::new(session));
    sessions.insert(
        key,
        Entry {
            session: session.clone(),
            last_used: now,
        },
    );
    session
}

/// The longest accepted session id, bytes (episode ids are a few dozen).
pub const MAX_SESSION_ID_BYTES: usize = 256;

fn check_id(session_id: &str) -> Result<(), SessionError> {
    if session_id.trim().is_empty() {
        return Err(SessionError::EmptyId);
    }
    if session_id.len() > MAX_SESSION_ID_BYTES {
        return Err(SessionError::BadId {
            reason: format!(
                "{} bytes, more than {MAX_SESSION_ID_BYTES}",
                session_id.len()
            ),
        });
    }
    if session_id.chars().any(char::is_control) {
        return Err(SessionError::BadId {
            reason: "contains a control character".into(),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn store(max_sessions: usize, idle_expiry: Duration) -> SessionStore<u32> {
        SessionStore::new(
            "test",
            SessionLimits {
                max_sessions,
                max_sessions_per_caller: max_sessions,
                idle_expiry,
            },
        )
    }

    fn me() -> Caller {
        Caller::anonymous()
    }

    fn create(value: u32) -> impl FnOnce() -> Result<u32, SessionError> {
        move || Ok(value)
    }

    #[test]
    fn sessions_are_bounded_listed_and_removed() {
        let store = store(2, Duration::from_secs(60));
        let (a, created) = store
            .get_or_create(&me(), "a", Instant::now(), create(1))
            .unwrap();
        assert!(created);
        *lock(&a) += 10;
        store
            .get_or_create(&me(), "b", Instant::now(), create(2))
            .unwrap();
        assert_eq!(
            store
                .get_or_create(&me(), "c", Instant::now(), create(3))
                .unwrap_err(),
            SessionError::TooMany {
                kind: "test",
                max: 2
            }
        );
        // The same id is the same session, full or not.
        let (again, created) = store
            .get_or_create(&me(), "a", Instant::now(), create(99))
            .unwrap();
        assert_eq!((*lock(&again), created), (11, false));
        assert_eq!(store.ids(&me()), ["a", "b"]);
        store.remove(&me(), "b").unwrap();
        assert_eq!(
            store.remove(&me(), "b").unwrap_err(),
            SessionError::Unknown {
                kind: "test",
                session_id: "b".into()
            }
        );
        assert_eq!(store.get(&me(), " ").unwrap_err(), SessionError::EmptyId);
        // Issue 17: ids that would flood logs and status messages are refused unechoed.
        let long = "x".repeat(MAX_SESSION_ID_BYTES + 1);
        let error = store
            .get_or_create(&me(), &long, Instant::now(), create(1))
            .unwrap_err();
        assert_eq!(error.to_string(), "session_id: 257 bytes, more than 256");
        assert!(matches!(
            store.get(&me(), "a\n\0"),
            Err(SessionError::BadId { .. })
        ));
    }

    #[test]
    fn insert_replaces_and_the_replaced_session_is_no_longer_current() {
        let store = store(1, Duration::from_secs(60));
        let first = store.insert(&me(), "a", Instant::now(), 1).unwrap();
        let second = store.insert(&me(), "a", Instant::now(), 2).unwrap();
        assert!(!store.is_current(&me(), "a", &first));
        assert!(store.is_current(&me(), "a", &second));
        assert!(matches!(
            store.insert(&me(), "b", Instant::now(), 3),
            Err(SessionError::TooMany { .. })
        ));
    }

    #[test]
    fn idle_sessions_expire() {
        let store = store(4, Duration::ZERO);
        store
            .get_or_create(&me(), "a", Instant::now(), create(1))
            .unwrap();
        assert!(store.ids(&me()).is_empty());
        assert!(matches!(
            store.get(&me(), "a"),
            Err(SessionError::Unknown { .. })
        ));
    }

    #[test]
    fn each_session_error_has_its_one_code() {
        use grapheqa_proto::ErrorCode;
        let code = |error: SessionError| ServiceError::from(error).code();
        assert_eq!(
            code(SessionError::TooMany {
                kind: "test",
                max: 1
            }),
            ErrorCode::ResourceExhausted
        );
        assert_eq!(
            code(SessionError::Unknown {
                kind: "test",
                session_id: "a".into()
            }),
            ErrorCode::NotFound
        );
        assert_eq!(code(SessionError::EmptyId), ErrorCode::InvalidArgument);
    }

    #[test]
    fn a_failed_create_opens_nothing() {
        let store = store(4, Duration::from_secs(60));
        let failed: Result<_, SessionError> =
            store.get_or_create(&me(), "a", Instant::now(), || Err(SessionError::EmptyId));
        assert!(failed.is_err());
        assert!(store.ids(&me()).is_empty());
    }

    #[test]
    fn a_session_whose_holder_panicked_is_broken_and_can_be_deleted() {
        let store = store(4, Duration::from_secs(60));
        let (a, _) = store
            .get_or_create(&me(), "a", Instant::now(), create(1))
            .unwrap();
        let held = a.clone();
        let panicked = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let _guard = held.lock();
            panic!("an update failed part-way");
        }));
        assert!(panicked.is_err());
        let error = store.lock("a", &a).map(|_| ()).unwrap_err();
        assert_eq!(
            error,
            SessionError::Broken {
                kind: "test",
                session_id: "a".into()
            }
        );
        assert_eq!(
            ServiceError::from(error).code(),
            grapheqa_proto::ErrorCode::FailedPrecondition
        );
        store.remove(&me(), "a").unwrap();
        let (fresh, created) = store
            .get_or_create(&me(), "a", Instant::now(), create(2))
            .unwrap();
        assert!(created);
        assert_eq!(*store.lock("a", &fresh).unwrap(), 2);
    }

    #[test]
    fn discard_closes_only_the_session_it_was_given() {
        let store = store(4, Duration::from_secs(60));
        let first = store.insert(&me(), "a", Instant::now(), 1).unwrap();
        let second = store.insert(&me(), "a", Instant::now(), 2).unwrap();
        store.discard(&me(), "a", &first);
        assert_eq!(store.ids(&me()), ["a"]);
        store.discard(&me(), "a", &second);
        assert!(store.ids(&me()).is_empty());
    }

    /// Issue 17: a cancelled episode's close can overtake the request that opens its session;
    /// that request then opens nothing, and a request begun after the close opens it again.
    #[test]
    fn a_request_begun_before_a_close_does_not_reopen_the_session() {
        let store = store(4, Duration::from_secs(60));
        let begun = Instant::now();
        assert!(store.remove(&me(), "late").is_err(), "nothing was open yet");
        assert_eq!(
            store
                .get_or_create(&me(), "late", begun, create(1))
                .unwrap_err(),
            SessionError::ClosedMeanwhile {
                kind: "test",
                session_id: "late".into()
            }
        );
        assert!(matches!(
            store.insert(&me(), "late", begun, 1),
            Err(SessionError::ClosedMeanwhile { .. })
        ));
        assert!(store.ids(&me()).is_empty());
        let (_, created) = store
            .get_or_create(&me(), "late", Instant::now(), create(2))
            .unwrap();
        assert!(created, "a new request reopens the id");
    }

    /// Issue 17: one token holder can neither fill the table nor see, use or close another's
    /// sessions, even under the same id.
    #[test]
    fn sessions_are_bounded_and_scoped_per_caller() {
        let store = SessionStore::new(
            "test",
            SessionLimits {
                max_sessions: 3,
                max_sessions_per_caller: 2,
                idle_expiry: Duration::from_secs(60),
            },
        );
        let (robot, flooder) = (Caller::token(0), Caller::token(1));
        store.insert(&flooder, "x1", Instant::now(), 1).unwrap();
        store.insert(&flooder, "x2", Instant::now(), 2).unwrap();
        assert_eq!(
            store.insert(&flooder, "x3", Instant::now(), 3).unwrap_err(),
            SessionError::TooManyForCaller {
                kind: "test",
                max: 2,
                caller: flooder.clone()
            }
        );
        store.insert(&robot, "x1", Instant::now(), 10).unwrap();
        assert_eq!(*lock(&store.get(&robot, "x1").unwrap()), 10);
        assert_eq!(*lock(&store.get(&flooder, "x1").unwrap()), 1);
        assert_eq!(store.ids(&robot), ["x1"]);
        assert_eq!(store.ids(&flooder), ["x1", "x2"]);
        assert!(matches!(
            store.get(&robot, "x2"),
            Err(SessionError::Unknown { .. })
        ));
        assert!(store.remove(&robot, "x2").is_err());
        assert_eq!(store.ids(&flooder), ["x1", "x2"]);
        // The total still holds across callers.
        assert!(matches!(
            store.insert(&robot, "y", Instant::now(), 4),
            Err(SessionError::TooMany { max: 3, .. })
        ));
        let message = SessionError::TooManyForCaller {
            kind: "map",
            max: 2,
            caller: flooder,
        }
        .to_string();
        assert!(message.contains("token #2"), "{message}");
        assert!(message.contains("max_sessions_per_client"), "{message}");
    }
}
