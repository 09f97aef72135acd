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
    // One [<service>.sessions] shape (mapping's) for every stateful service.
    ("memory.max_sessions", "memory.sessions.max_sessions"),
    (
        "memory.max_sessions_per_client",
        "memory.sessions.max_sessions_per_client",
    ),
    ("memory.idle_expiry_s", "memory.sessions.idle_expiry_s"),
    ("sim.max_sessions", "sim.sessions.max_sessions"),
    (
        "sim.max_sessions_per_client",
        "sim.sessions.max_sessions_per_client",
    ),
    ("sim.idle_expiry_s", "sim.sessions.idle_expiry_s"),
    // K and the look-around are the episode's, in one place; a request's 0 means the paper's
    // K = 2 to memory and the simulator's 8 frames to it.
    ("memory.top_k", "orchestrator.episode.top_k"),
    // Mapping and memory refuse frames outside one world box: one [world] for both.
    ("mapping.world", "world"),
    ("memory.world", "world"),
    (
        "sim.look_around_frames",
        "orchestrator.episode.look_around_frames",
    ),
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
    // The new keys this run wrote, each with the old key that wrote it: another old key may
    // land on one (two services' copies of one setting) when the two agree.
    let mut written: Vec<(&str, &str)> = Vec::new();
    for &(old, new) in MOVED_KEYS {
        let Some(value) = get_path(tables, old).cloned() else {
            continue;
        };
        if let Some(existing) = get_path(tables, new) {
            match written.iter().find(|(n, _)| *n == new) {
                None => {
                    return Err(ConfigError::Conflict {
                        old: old.into(),
                        new: new.into(),
                    });
                }
                Some((_, first)) if *existing != value => {
                    return Err(ConfigError::Invalid {
                        key: new.into(),
                        message: format!(
                            "`{first}` and `{old}` both moved here and differ; set `{new}` \
                             once instead"
                        ),
                    });
                }
                Some(_) => {
                    remove_path(tables, old);
                }
            }
        } else {
            if old == "orchestrator.client" {
                fill_client_tables(tables);
            }
            remove_path(tables, old);
            insert_path(tables, new, value);
            written.push((new, old));
        }
        moved.push(Deprecation {
            old: old.into(),
            new: new.into(),
        });
    }
    Ok(moved)
}

/// `[orchestrator.clients.<service>]` tables beside `[orchestrator.client]` replaced it whole:
/// their unset keys get the defaults, so they do not inherit the table moved to `[client]`.
fn fill_client_tables(tables: &mut Dict) {
    let Some(Value::Dict(_, clients)) = get_path(tables, "orchestrator.clients") else {
        return;
    };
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

#[cfg(test)]
mod tests {
    use super::*;

    fn with(keys: &[&str]) -> Dict {
        let mut dict = Dict::new();
        for key in keys {
            insert_path(&mut dict, key, Value::from(7));
        }
        dict
    }

    /// Every moved key, alone, lands at its new key with a deprecation naming it; with its new
    /// key also set, it is a conflict naming both.
    #[test]
    fn every_moved_key_moves_with_a_warning_and_both_set_is_a_conflict() {
        for &(old, new) in MOVED_KEYS {
            let mut file = with(&[old]);
            let moved = migrate(&mut file).unwrap();
            assert_eq!(
                moved,
                vec![Deprecation {
                    old: old.into(),
                    new: new.into()
                }]
            );
            assert!(moved[0].to_string().contains(&format!("use `{new}`")));
            assert!(get_path(&file, old).is_none(), "{old}");
            assert_eq!(get_path(&file, new), Some(&Value::from(7)), "{new}");

            // Every old key, and its new key: the new wins nothing, the file is refused.
            let mut both = with(&[old, new]);
            match migrate(&mut both) {
                Err(ConfigError::Conflict { old: o, new: n }) => {
                    assert_eq!((o, n), (old.into(), new.into()))
                }
                other => panic!("{old} and {new}: {other:?}"),
            }
        }
    }

    /// Two services' copies of one setting land on its one key when they agree, and are
    /// refused, naming both, when they do not.
    #[test]
    fn two_old_copies_of_one_setting_merge_when_they_agree() {
        let mut same = with(&["mapping.world.half_extent_m", "memory.world.half_extent_m"]);
        let moved = migrate(&mut same).unwrap();
        assert_eq!(moved.len(), 2);
        assert_eq!(
            get_path(&same, "world.half_extent_m"),
            Some(&Value::from(7))
        );
        assert!(get_path(&same, "memory.world").is_none());

        let mut differ = with(&["mapping.world.half_extent_m"]);
        insert_path(&mut differ, "memory.world.half_extent_m", Value::from(8));
        let error = migrate(&mut differ).unwrap_err().to_string();
        assert!(
            error.contains("`mapping.world`") && error.contains("`memory.world`"),
            "{error}"
        );
    }
}
