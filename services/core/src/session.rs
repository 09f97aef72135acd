//! The one session store: mapping, memory and the simulator each keep one state per episode,
//! keyed by a session id, bounded in number and dropped when idle, with the same two errors
//! ("too many sessions", "unknown session") so every service answers them with the same code.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};
use std::time::{Duration, Instant};

use grapheqa_proto::ServiceError;

/// How many sessions a store holds and how long an unused one lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SessionLimits {
    /// More sessions than this are refused with [`SessionError::TooMany`].
    pub max_sessions: usize,
    /// A session not used for this long is dropped at the next store access.
    pub idle_expiry: Duration,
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
            SessionError::TooMany { max, .. } => ServiceError::too_many_sessions(max, message),
            SessionError::EmptyId | SessionError::BadId { .. } => {
                ServiceError::invalid_field("session_id", message)
            }
            SessionError::Broken { .. } => {
                ServiceError::new(grapheqa_proto::ErrorCode::FailedPrecondition, message)
            }
        }
    }
}

/// Sessions by id, each behind its own lock so a slow request on one never blocks another.
#[derive(Debug)]
pub struct SessionStore<S> {
    /// What a session is, for messages and logs ("map", "memory", "environment").
    kind: &'static str,
    limits: SessionLimits,
    sessions: Mutex<HashMap<String, Entry<S>>>,
    /// When each recently closed id was closed, so a request that began before the close
    /// cannot reopen it; locked only while `sessions` is (in that order).
    closed: Mutex<HashMap<String, Instant>>,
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

    /// An existing session (its idle clock restarts).
    pub fn get(&self, session_id: &str) -> Result<Arc<Mutex<S>>, SessionError> {
        check_id(session_id)?;
        let now = Instant::now();
        let mut sessions = self.live(now);
        let entry = sessions
            .get_mut(session_id)
            .ok_or_else(|| self.unknown(session_id))?;
        entry.last_used = now;
        Ok(entry.session.clone())
    }

    /// The session, created by `create` if there is none (and there is room for one, and it
    /// was not closed after `requested_at`, when the request began), and whether it was
    /// created (a caller whose first request on it fails [`Self::discard`]s it, so a refused
    /// request opens nothing).
    pub fn get_or_create<E: From<SessionError>>(
        &self,
        session_id: &str,
        requested_at: Instant,
        create: impl FnOnce() -> Result<S, E>,
    ) -> Result<(Arc<Mutex<S>>, bool), E> {
        check_id(session_id)?;
        let now = Instant::now();
        let mut sessions = self.live(now);
        if let Some(entry) = sessions.get_mut(session_id) {
            entry.last_used = now;
            return Ok((entry.session.clone(), false));
        }
        self.check_room(&sessions)?;
        self.check_not_closed_since(session_id, requested_at)?;
        Ok((open(&mut sessions, session_id, create()?, now), true))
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

    /// Closes `session` if it is still the one open under `session_id`.
    pub fn discard(&self, session_id: &str, session: &Arc<Mutex<S>>) {
        let mut sessions = lock(&self.sessions);
        if sessions
            .get(session_id)
            .is_some_and(|entry| Arc::ptr_eq(&entry.session, session))
        {
            sessions.remove(session_id);
        }
    }

    /// Opens `session` under `session_id`, replacing a session of that id if there is one,
    /// unless the id was closed after `requested_at` (when the request began).
    pub fn insert(
        &self,
        session_id: &str,
        requested_at: Instant,
        session: S,
    ) -> Result<Arc<Mutex<S>>, SessionError> {
        check_id(session_id)?;
        let now = Instant::now();
        let mut sessions = self.live(now);
        if !sessions.contains_key(session_id) {
            self.check_room(&sessions)?;
        }
        self.check_not_closed_since(session_id, requested_at)?;
        Ok(open(&mut sessions, session_id, session, now))
    }

    /// Whether `session` is still the one open under `session_id` (not replaced or closed).
    pub fn is_current(&self, session_id: &str, session: &Arc<Mutex<S>>) -> bool {
        lock(&self.sessions)
            .get(session_id)
            .is_some_and(|entry| Arc::ptr_eq(&entry.session, session))
    }

    /// Closes a session. The id is remembered even if nothing was open under it: a request
    /// still opening it (begun before now) will not.
    pub fn remove(&self, session_id: &str) -> Result<(), SessionError> {
        check_id(session_id)?;
        let now = Instant::now();
        let mut sessions = self.live(now);
        let removed = sessions.remove(session_id);
        let mut closed = lock(&self.closed);
        closed.retain(|_, at| now.duration_since(*at) < CLOSED_MEMORY);
        closed.insert(session_id.to_owned(), now);
        removed.map(|_| ()).ok_or_else(|| self.unknown(session_id))
    }

    /// Refuses to open `session_id` for a request begun at `requested_at` if the id was closed
    /// since.
    fn check_not_closed_since(
        &self,
        session_id: &str,
        requested_at: Instant,
    ) -> Result<(), SessionError> {
        match lock(&self.closed).get(session_id) {
            Some(closed_at) if *closed_at >= requested_at => Err(SessionError::ClosedMeanwhile {
                kind: self.kind,
                session_id: session_id.to_owned(),
            }),
            _ => Ok(()),
        }
    }

    /// Live session ids, sorted.
    pub fn ids(&self) -> Vec<String> {
        let mut ids: Vec<String> = self.live(Instant::now()).keys().cloned().collect();
        ids.sort();
        ids
    }

    /// The table with sessions idle longer than the expiry dropped (run on every access, so
    /// no timer thread is needed).
    fn live(&self, now: Instant) -> MutexGuard<'_, HashMap<String, Entry<S>>> {
        let mut sessions = lock(&self.sessions);
        sessions.retain(|id, entry| {
            let keep = now.duration_since(entry.last_used) < self.limits.idle_expiry;
            if !keep {
                tracing::info!(session_id = %id, kind = self.kind, "session expired");
            }
            keep
        });
        sessions
    }

    fn check_room(&self, sessions: &HashMap<String, Entry<S>>) -> Result<(), SessionError> {
        if sessions.len() >= self.limits.max_sessions {
            return Err(SessionError::TooMany {
                kind: self.kind,
                max: self.limits.max_sessions,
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

/// Puts `session` under `session_id` (replacing any), used as of `now`.
fn open<S>(
    sessions: &mut HashMap<String, Entry<S>>,
    session_id: &str,
    session: S,
    now: Instant,
) -> Arc<Mutex<S>> {
    let session = Arc::new(Mutex::new(session));
    sessions.insert(
        session_id.to_owned(),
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
                idle_expiry,
            },
        )
    }

    fn create(value: u32) -> impl FnOnce() -> Result<u32, SessionError> {
        move || Ok(value)
    }

    #[test]
    fn sessions_are_bounded_listed_and_removed() {
        let store = store(2, Duration::from_secs(60));
        let (a, created) = store.get_or_create("a", Instant::now(), create(1)).unwrap();
        assert!(created);
        *lock(&a) += 10;
        store.get_or_create("b", Instant::now(), create(2)).unwrap();
        assert_eq!(
            store
                .get_or_create("c", Instant::now(), create(3))
                .unwrap_err(),
            SessionError::TooMany {
                kind: "test",
                max: 2
            }
        );
        // The same id is the same session, full or not.
        let (again, created) = store
            .get_or_create("a", Instant::now(), create(99))
            .unwrap();
        assert_eq!((*lock(&again), created), (11, false));
        assert_eq!(store.ids(), ["a", "b"]);
        store.remove("b").unwrap();
        assert_eq!(
            store.remove("b").unwrap_err(),
            SessionError::Unknown {
                kind: "test",
                session_id: "b".into()
            }
        );
        assert_eq!(store.get(" ").unwrap_err(), SessionError::EmptyId);
        // Issue 17: ids that would flood logs and status messages are refused unechoed.
        let long = "x".repeat(MAX_SESSION_ID_BYTES + 1);
        let error = store
            .get_or_create(&long, Instant::now(), create(1))
            .unwrap_err();
        assert_eq!(error.to_string(), "session_id: 257 bytes, more than 256");
        assert!(matches!(
            store.get("a\n\0"),
            Err(SessionError::BadId { .. })
        ));
    }

    #[test]
    fn insert_replaces_and_the_replaced_session_is_no_longer_current() {
        let store = store(1, Duration::from_secs(60));
        let first = store.insert("a", Instant::now(), 1).unwrap();
        let second = store.insert("a", Instant::now(), 2).unwrap();
        assert!(!store.is_current("a", &first));
        assert!(store.is_current("a", &second));
        assert!(matches!(
            store.insert("b", Instant::now(), 3),
            Err(SessionError::TooMany { .. })
        ));
    }

    #[test]
    fn idle_sessions_expire() {
        let store = store(4, Duration::ZERO);
        store.get_or_create("a", Instant::now(), create(1)).unwrap();
        assert!(store.ids().is_empty());
        assert!(matches!(store.get("a"), Err(SessionError::Unknown { .. })));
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
            store.get_or_create("a", Instant::now(), || Err(SessionError::EmptyId));
        assert!(failed.is_err());
        assert!(store.ids().is_empty());
    }

    #[test]
    fn a_session_whose_holder_panicked_is_broken_and_can_be_deleted() {
        let store = store(4, Duration::from_secs(60));
        let (a, _) = store.get_or_create("a", Instant::now(), create(1)).unwrap();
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
        store.remove("a").unwrap();
        let (fresh, created) = store.get_or_create("a", Instant::now(), create(2)).unwrap();
        assert!(created);
        assert_eq!(*store.lock("a", &fresh).unwrap(), 2);
    }

    #[test]
    fn discard_closes_only_the_session_it_was_given() {
        let store = store(4, Duration::from_secs(60));
        let first = store.insert("a", Instant::now(), 1).unwrap();
        let second = store.insert("a", Instant::now(), 2).unwrap();
        store.discard("a", &first);
        assert_eq!(store.ids(), ["a"]);
        store.discard("a", &second);
        assert!(store.ids().is_empty());
    }

    /// Issue 17: a cancelled episode's close can overtake the request that opens its session;
    /// that request then opens nothing, and a request begun after the close opens it again.
    #[test]
    fn a_request_begun_before_a_close_does_not_reopen_the_session() {
        let store = store(4, Duration::from_secs(60));
        let begun = Instant::now();
        assert!(store.remove("late").is_err(), "nothing was open yet");
        assert_eq!(
            store.get_or_create("late", begun, create(1)).unwrap_err(),
            SessionError::ClosedMeanwhile {
                kind: "test",
                session_id: "late".into()
            }
        );
        assert!(matches!(
            store.insert("late", begun, 1),
            Err(SessionError::ClosedMeanwhile { .. })
        ));
        assert!(store.ids().is_empty());
        let (_, created) = store
            .get_or_create("late", Instant::now(), create(2))
            .unwrap();
        assert!(created, "a new request reopens the id");
    }
}
