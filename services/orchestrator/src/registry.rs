//! Running and recently finished episodes, for `GetEpisode` and `ListEpisodes`.

use std::{
    collections::{HashMap, VecDeque},
    sync::Mutex,
};

use grapheqa_proto::v1::{
    EpisodeRecord, EpisodeResult, EpisodeState, RunEpisodeRequest, RunEpisodeResponse,
};

/// Refuses ids that could not be a directory name of their own.
pub(crate) fn check_episode_id(id: &str) -> Result<(), String> {
    let valid = !id.is_empty()
        && id.len() <= 64
        && !id.starts_with('.')
        && id
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_' || c == '.');
    if valid {
        Ok(())
    } else {
        Err(format!(
            "episode_id {id:?} must be 1-64 characters of A-Z, a-z, 0-9, '-', '_' or '.', not starting with '.'"
        ))
    }
}

/// The episodes this orchestrator knows, newest finished ones kept up to a bound.
#[derive(Debug)]
pub struct Registry {
    inner: Mutex<Inner>,
    max_kept: usize,
}

#[derive(Debug, Default)]
struct Inner {
    records: HashMap<String, EpisodeRecord>,
    finished: VecDeque<String>,
}

impl Registry {
    pub fn new(max_kept: usize) -> Self {
        Self {
            inner: Mutex::new(Inner::default()),
            max_kept,
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Inner> {
        // A panic while holding the lock cannot leave a record half-updated in a way that
        // matters more than losing the registry, so keep serving.
        self.inner
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    /// Registers a new running episode; false when the id is taken.
    pub fn start(&self, id: &str, request: RunEpisodeRequest, started_ns: i64) -> bool {
        let mut inner = self.lock();
        if inner.records.contains_key(id) {
            return false;
        }
        inner.records.insert(
            id.to_owned(),
            EpisodeRecord {
                episode_id: id.to_owned(),
                state: EpisodeState::Running.into(),
                request: Some(request),
                events: Vec::new(),
                result: None,
                started_ns,
            },
        );
        true
    }

    pub fn push_event(&self, id: &str, event: RunEpisodeResponse) {
        if let Some(record) = self.lock().records.get_mut(id) {
            record.events.push(event);
        }
    }

    /// Marks an episode ended and evicts the oldest finished ones beyond the bound.
    pub fn end(&self, id: &str, state: EpisodeState, result: EpisodeResult) {
        let mut inner = self.lock();
        if let Some(record) = inner.records.get_mut(id) {
            record.state = state.into();
            record.result = Some(result);
            inner.finished.push_back(id.to_owned());
        }
        while inner.finished.len() > self.max_kept {
            if let Some(oldest) = inner.finished.pop_front() {
                inner.records.remove(&oldest);
            }
        }
    }

    pub fn get(&self, id: &str) -> Option<EpisodeRecord> {
        self.lock().records.get(id).cloned()
    }

    /// Every record without its events, oldest first.
    pub fn list(&self) -> Vec<EpisodeRecord> {
        let mut records: Vec<EpisodeRecord> = self
            .lock()
            .records
            .values()
            .map(|record| EpisodeRecord {
                events: Vec::new(),
                ..record.clone()
            })
            .collect();
        records.sort_by(|a, b| (a.started_ns, &a.episode_id).cmp(&(b.started_ns, &b.episode_id)));
        records
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_plain_names() {
        assert!(check_episode_id("ep-12_a.b").is_ok());
        for bad in ["", ".hidden", "../x", "a/b", "x y", &"a".repeat(65)] {
            assert!(check_episode_id(bad).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn ended_episodes_are_kept_up_to_the_bound() {
        let registry = Registry::new(2);
        for (i, id) in ["a", "b", "c"].iter().enumerate() {
            assert!(registry.start(id, RunEpisodeRequest::default(), i as i64));
        }
        assert!(!registry.start("a", RunEpisodeRequest::default(), 9));
        registry.push_event("a", RunEpisodeResponse::default());
        assert_eq!(registry.get("a").unwrap().events.len(), 1);
        assert!(registry.list().iter().all(|r| r.events.is_empty()));
        for id in ["a", "b", "c"] {
            registry.end(id, EpisodeState::Finished, EpisodeResult::default());
        }
        let ids: Vec<_> = registry.list().into_iter().map(|r| r.episode_id).collect();
        assert_eq!(ids, vec!["b", "c"]);
        assert_eq!(registry.get("c").unwrap().state(), EpisodeState::Finished);
    }
}
