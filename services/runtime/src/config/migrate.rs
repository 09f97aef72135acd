//! Keys that moved between releases: [`MOVED_KEYS`] lists them, [`migrate`] rewrites an
//! old-style file into the new shape before it is read, keeping its meaning, and returns a
//! [`Deprecation`] per old key it found. A file that sets an old key and its new one is an error.

use figment::value::{Dict, Value};

use super::ConfigError;
use crate::security::ClientSecurity;

/// A key of an old-style file that moved: it still works for one release, with a warning.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Deprecation {
    /// The old dotted key, as the file has it: `orchestrator.client`.
    pub old: String,
    /// Where it lives now: `client`.
    pub new: String,
}

impl std::fmt::Display for Deprecation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "configuration key `{}` is deprecated and will be removed in the next release: \
             use `{}`",
            self.old, self.new
        )
    }
}

/// Keys that moved, old → new. Each old key keeps working for one release; a file that sets
/// both is an error naming both.
pub const MOVED_KEYS: &[(&str, &str)] = &[
    // One [client] for every caller instead of the orchestrator's own copy.
    ("orchestrator.client", "client"),
];

pub(super) fn get_path<'a>(dict: &'a Dict, path: &str) -> Option<&'a Value> {
    let mut parts = path.split('.');
    let mut value = dict.get(parts.next()?)?;
    for part in parts {
        value = value.as_dict()?.get(part)?;
    }
    Some(value)
}

fn remove_path(dict: &mut Dict, path: &str) -> Option<Value> {
    match path.split_once('.') {
        None => dict.remove(path),
        Some((head, rest)) => match dict.get_mut(head)? {
            Value::Dict(_, inner) => remove_path(inner, rest),
            _ => None,
        },
    }
}

pub(super) fn insert_path(dict: &mut Dict, path: &str, value: Value) {
    match path.split_once('.') {
        None => {
            dict.insert(path.to_owned(), value);
        }
        Some((head, rest)) => {
            let entry = dict
                .entry(head.to_owned())
                .or_insert_with(|| Value::from(Dict::new()));
            if !matches!(entry, Value::Dict(..)) {
                *entry = Value::from(Dict::new());
            }
            if let Value::Dict(_, inner) = entry {
                insert_path(inner, rest, value);
            }
        }
    }
}

/// Moves the old keys of `tables` (a whole file) to their new places, returning what moved.
/// Meaning is kept: `[orchestrator.clients.<service>]` tables of a file that still has
/// `[orchestrator.client]` replaced it whole, so they get its unset keys' defaults rather than
/// inheriting the moved table.
pub fn migrate(tables: &mut Dict) -> Result<Vec<Deprecation>, ConfigError> {
    let mut moved = Vec::new();
    for &(old, new) in MOVED_KEYS {
        if get_path(tables, old).is_none() {
            continue;
        }
        if get_path(tables, new).is_some() {
            return Err(ConfigError::Conflict {
                old: old.into(),
                new: new.into(),
            });
        }
        if old == "orchestrator.client"
            && let Some(Value::Dict(_, clients)) = get_path(tables, "orchestrator.clients")
        {
            let defaults = match Value::serialize(ClientSecurity::default()) {
                Ok(Value::Dict(_, defaults)) => defaults,
                _ => Dict::new(),
            };
            let mut filled = clients.clone();
            for own in filled.values_mut() {
                if let Value::Dict(_, own) = own {
                    for (key, value) in &defaults {
                        own.entry(key.clone()).or_insert_with(|| value.clone());
                    }
                }
            }
            insert_path(tables, "orchestrator.clients", Value::from(filled));
        }
        if let Some(value) = remove_path(tables, old) {
            insert_path(tables, new, value);
        }
        moved.push(Deprecation {
            old: old.into(),
            new: new.into(),
        });
    }
    Ok(moved)
}
