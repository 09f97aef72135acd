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
}

impl From<SessionError> for ServiceError {
    fn from(error: SessionError) -> Self {
        let message = error.to_string();
        match error {
            SessionError::Unknown { session_id, .. } => {
                ServiceError::session_not_found(session_id, message)
            }
            SessionError::TooMany { max, .. } => ServiceError::too_many_sessions(max, message),
            SessionError::EmptyId => ServiceError::invalid_field("session_id", message),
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
}

#[derive(Debug)]
struct Entry<S> {
    session: Arc<Mutex<S>>,
    last_used: Instant,
}

/// Locks a mutex, recovering the data if a panicking holder poisoned it: every session
/// mutation is validated before it starts, so the state is still consistent.
pub fn lock<T>(mutex: &Mutex<T>) -> MutexGuard<'_, T> {
    mutex.lock().unwrap_or_else(PoisonError::into_inner)
}

impl<S> SessionStore<S> {
    pub fn new(kind: &'static str, limits: SessionLimits) -> Self {
        Self {
            kind,
            limits,
            sessions: Mutex::new(HashMap::new()),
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

    /// The session, created by `create` if there is none (and there is room for one).
    pub fn get_or_create<E: From<SessionError>>(
        &self,
        session_id: &str,
        create: impl FnOnce() -> Result<S, E>,
    ) -> Result<Arc<Mutex<S>>, E> {
        check_id(session_id)?;
        let now = Instant::now();
        let mut sessions = self.live(now);
        if let Some(entry) = sessions.get_mut(session_id) {
            entry.last_used = now;
            return Ok(entry.session.clone());
        }
        self.check_room(&sessions)?;
        Ok(open(&mut sessions, session_id, create()?, now))
    }

    /// Opens `session` under `session_id`, replacing a session of that id if there is one.
    pub fn insert(&self, session_id: &str, session: S) -> Result<Arc<Mutex<S>>, SessionError> {
        check_id(session_id)?;
        let now = Instant::now();
        let mut sessions = self.live(now);
        if !sessions.contains_key(session_id) {
            self.check_room(&sessions)?;
        }
        Ok(open(&mut sessions, session_id, session, now))
    }

    /// Whether `session` is still the one open under `session_id` (not replaced or closed).
    pub fn is_current(&self, session_id: &str, session: &Arc<Mutex<S>>) -> bool {
        lock(&self.sessions)
            .get(session_id)
            .is_some_and(|entry| Arc::ptr_eq(&entry.session, session))
    }

    /// Closes a session.
    pub fn remove(&self, session_id: &str) -> Result<(), SessionError> {
        check_id(session_id)?;
        self.live(Instant::now())
            .remove(session_id)
            .map(|_| ())
            .ok_or_else(|| self.unknown(session_id))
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

fn check_id(session_id: &str) -> Result<(), SessionError> {
    if session_id.trim().is_empty() {
        return Err(SessionError::EmptyId);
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
        *lock(&store.get_or_create("a", create(1)).unwrap()) += 10;
        store.get_or_create("b", create(2)).unwrap();
        assert_eq!(
            store.get_or_create("c", create(3)).unwrap_err(),
            SessionError::TooMany {
                kind: "test",
                max: 2
            }
        );
        // The same id is the same session, full or not.
        assert_eq!(*lock(&store.get_or_create("a", create(99)).unwrap()), 11);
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
    }

    #[test]
    fn insert_replaces_and_the_replaced_session_is_no_longer_current() {
        let store = store(1, Duration::from_secs(60));
        let first = store.insert("a", 1).unwrap();
        let second = store.insert("a", 2).unwrap();
        assert!(!store.is_current("a", &first));
        assert!(store.is_current("a", &second));
        assert!(matches!(
            store.insert("b", 3),
            Err(SessionError::TooMany { .. })
        ));
    }

    #[test]
    fn idle_sessions_expire() {
        let store = store(4, Duration::ZERO);
        store.get_or_create("a", create(1)).unwrap();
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
            store.get_or_create("a", || Err(SessionError::EmptyId));
        assert!(failed.is_err());
        assert!(store.ids().is_empty());
    }
}
