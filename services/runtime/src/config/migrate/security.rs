//! The security tables' pairs that became one value: a client's `token_env`/`token_file`
//! its `token`, a server's `tokens_file`/`token_env` its `tokens` list, and each
//! `cert_path`/`key_path` an `identity` list.
//!
//! A table that overrides its shared one (`[orchestrator.clients.<service>]` over `[client]`,
//! `[<service>.server.*]` over `[server.*]`) inherited those old keys one by one, and now
//! replaces the whole new value: the half it inherited is written into its new value, so that
//! it means what it did.

use figment::value::{Dict, Value};

use super::{ConfigError, Deprecation, get_path, insert_path, remove_path};

/// Where an old-style file's client tables are: the shared one, the orchestrator's old copy of
/// it, each of its per-service ones and the client of the environments a request names.
fn client_tables(tables: &Dict) -> Vec<String> {
    let mut paths = vec![
        "client".to_owned(),
        "orchestrator.client".to_owned(),
        "orchestrator.external_environments.client".to_owned(),
    ];
    if let Some(Value::Dict(_, clients)) = get_path(tables, "orchestrator.clients") {
        paths.extend(clients.keys().map(|k| format!("orchestrator.clients.{k}")));
    }
    paths
}

/// The table a client table inherited key by key: `[client]` for a per-service table of a
/// file without the old `[orchestrator.client]` (beside it they replaced it whole).
fn client_parent(tables: &Dict, path: &str) -> Option<&'static str> {
    (path.starts_with("orchestrator.clients.") && get_path(tables, "orchestrator.client").is_none())
        .then_some("client")
}

/// The `[server]` table `name` (`tls`, `auth`) of the file and of each section, each with the
/// shared table it inherited key by key.
fn server_tables(tables: &Dict, name: &str) -> Vec<(String, Option<String>)> {
    let shared = format!("server.{name}");
    let mut paths = vec![(shared.clone(), None)];
    for section in tables.keys().filter(|k| *k != "server") {
        let path = format!("{section}.server.{name}");
        if get_path(tables, &path).is_some() {
            paths.push((path, Some(shared.clone())));
        }
    }
    paths
}

/// What a file wrote at `path.key`, else what the table at `parent` did.
fn own_or_inherited(tables: &Dict, path: &str, parent: Option<&str>, key: &str) -> Option<Value> {
    get_path(tables, &format!("{path}.{key}"))
        .or_else(|| get_path(tables, &format!("{}.{key}", parent?)))
        .cloned()
}

/// Whether the file sets one of `keys` in the table at `path` itself.
fn sets_any(tables: &Dict, path: &str, keys: &[&str]) -> bool {
    keys.iter()
        .any(|k| get_path(tables, &format!("{path}.{k}")).is_some())
}

/// `{ <kind> = value }`, a secret source.
fn source(kind: &str, value: Value) -> Value {
    Value::from(Dict::from([(kind.to_owned(), value)]))
}

/// The key the file's `path.key` is called now: the old `[orchestrator.client]` is `[client]`.
fn new_name(path: &str, key: &str) -> String {
    match path {
        "orchestrator.client" => format!("client.{key}"),
        _ => format!("{path}.{key}"),
    }
}

/// Writes `value` at `path.new`, removing `olds` (those the file set) with a deprecation each;
/// a file that sets `path.new` too is refused, naming both.
fn replace(
    tables: &mut Dict,
    path: &str,
    olds: &[&str],
    new: &str,
    value: Value,
) -> Result<Vec<Deprecation>, ConfigError> {
    let set: Vec<String> = olds
        .iter()
        .map(|old| format!("{path}.{old}"))
        .filter(|old| get_path(tables, old).is_some())
        .collect();
    if get_path(tables, &format!("{path}.{new}")).is_some() {
        return Err(ConfigError::Conflict {
            old: set[0].clone(),
            new: new_name(path, new),
        });
    }
    for old in &set {
        remove_path(tables, old);
    }
    insert_path(tables, &format!("{path}.{new}"), value);
    Ok(set
        .into_iter()
        .map(|old| Deprecation::moved(old, new_name(path, new)))
        .collect())
}

/// A client's `token_env` or `token_file` became `token = { env }` or `{ file }`. Both in one
/// table, or an own `token_file` under an inherited `token_env`, read the variable and
/// ignored the file: refused, naming both, rather than kept or changed silently.
fn fold_client_tokens(tables: &mut Dict, old: &Dict) -> Result<Vec<Deprecation>, ConfigError> {
    let mut moved = Vec::new();
    for path in client_tables(old) {
        let env = get_path(old, &format!("{path}.token_env")).cloned();
        let file = get_path(old, &format!("{path}.token_file")).cloned();
        let inherited_env = client_parent(old, &path)
            .filter(|_| env.is_none())
            .and_then(|parent| get_path(old, &format!("{parent}.token_env")))
            .map(|_| "client.token_env");
        let value = match (env, file) {
            (None, None) => continue,
            (Some(env), None) => source("env", env),
            (None, Some(file)) if inherited_env.is_none() => source("file", file),
            (_, Some(_)) => {
                return Err(ConfigError::Invalid {
                    key: format!("{path}.token_file"),
                    message: format!(
                        "is ignored beside `{}`, whose variable was read instead: set `{}` to \
                         one of them",
                        inherited_env.map_or_else(|| format!("{path}.token_env"), Into::into),
                        new_name(&path, "token")
                    ),
                });
            }
        };
        moved.extend(replace(
            tables,
            &path,
            &["token_env", "token_file"],
            "token",
            value,
        )?);
    }
    Ok(moved)
}

/// A server's `tokens_file` and `token_env` became the `tokens` list, the file first as it
/// was read (a token's place is its caller's identity). A section's table inherited the
/// shared one's old keys one by one: the ones it did not set are in its list too.
fn fold_server_tokens(tables: &mut Dict, old: &Dict) -> Result<Vec<Deprecation>, ConfigError> {
    let mut moved = Vec::new();
    for (path, parent) in server_tables(old, "auth") {
        if !sets_any(old, &path, &["tokens_file", "token_env"]) {
            continue;
        }
        let sources: Vec<Value> = [("tokens_file", "file"), ("token_env", "env")]
            .into_iter()
            .filter_map(|(key, kind)| {
                own_or_inherited(old, &path, parent.as_deref(), key).map(|v| source(kind, v))
            })
            .collect();
        moved.extend(replace(
            tables,
            &path,
            &["tokens_file", "token_env"],
            "tokens",
            Value::from(sources),
        )?);
    }
    Ok(moved)
}

/// A client's or server's `cert_path` and `key_path` became `identity = [cert, key]`; a
/// table that set one of them inherited the other, which its list now holds.
fn fold_identities(tables: &mut Dict, old: &Dict) -> Result<Vec<Deprecation>, ConfigError> {
    let mut paths: Vec<(String, Option<String>)> = client_tables(old)
        .into_iter()
        .map(|path| {
            let parent = client_parent(old, &path).map(str::to_owned);
            (path, parent)
        })
        .collect();
    paths.extend(server_tables(old, "tls"));
    let mut moved = Vec::new();
    for (path, parent) in paths {
        if !sets_any(old, &path, &["cert_path", "key_path"]) {
            continue;
        }
        let pair = ["cert_path", "key_path"]
            .map(|key| own_or_inherited(old, &path, parent.as_deref(), key));
        let [Some(cert), Some(key)] = pair else {
            return Err(ConfigError::Invalid {
                key: format!("{path}.cert_path"),
                message: format!(
                    "`{path}.cert_path` and `{path}.key_path` go together: set `{}`, the \
                     certificate chain and key files",
                    new_name(&path, "identity")
                ),
            });
        };
        moved.extend(replace(
            tables,
            &path,
            &["cert_path", "key_path"],
            "identity",
            Value::from(vec![cert, key]),
        )?);
    }
    Ok(moved)
}

/// Folds every security pair of `tables` (a whole file), reading the file as it was: a
/// table's inherited half is the other table's old value, not its folded one.
pub(super) fn fold(tables: &mut Dict) -> Result<Vec<Deprecation>, ConfigError> {
    let old = tables.clone();
    let mut moved = fold_client_tokens(tables, &old)?;
    moved.extend(fold_server_tokens(tables, &old)?);
    moved.extend(fold_identities(tables, &old)?);
    Ok(moved)
}

#[cfg(test)]
mod tests {
    use figment::{
        Provider as _,
        providers::{Format as _, Toml},
    };

    use super::*;

    fn dict(text: &str) -> Dict {
        Toml::string(text)
            .data()
            .unwrap()
            .into_values()
            .next()
            .unwrap()
    }

    fn deprecations(moved: &[Deprecation]) -> Vec<(&str, &str)> {
        moved
            .iter()
            .map(|d| (d.old.as_str(), d.new.as_str()))
            .collect()
    }

    /// A client's token variable or file becomes its `token` source, in every client table;
    /// the old orchestrator copy's is named as `[client]`'s.
    #[test]
    fn old_client_tokens_become_sources() {
        let mut file = dict(
            "[client]\ntoken_file = \"t\"\n[orchestrator.client]\ntoken_env = \"O\"\n\
             [orchestrator.clients.mapping]\ntoken_env = \"M\"\n",
        );
        let moved = fold(&mut file).unwrap();
        assert_eq!(
            deprecations(&moved),
            [
                ("client.token_file", "client.token"),
                ("orchestrator.client.token_env", "client.token"),
                (
                    "orchestrator.clients.mapping.token_env",
                    "orchestrator.clients.mapping.token"
                ),
            ]
        );
        assert_eq!(
            get_path(&file, "client.token.file"),
            Some(&Value::from("t"))
        );
        assert_eq!(
            get_path(&file, "orchestrator.clients.mapping.token.env"),
            Some(&Value::from("M"))
        );
        assert!(get_path(&file, "client.token_file").is_none());
    }

    /// A token file that was ignored beside a variable, its own or inherited, is refused
    /// naming both; an old key beside `token` is a conflict.
    #[test]
    fn an_ignored_token_file_and_old_beside_new_are_refused() {
        for (text, other) in [
            (
                "[client]\ntoken_env = \"A\"\ntoken_file = \"t\"\n",
                "client.token_env",
            ),
            (
                "[client]\ntoken_env = \"A\"\n[orchestrator.clients.memory]\ntoken_file = \"t\"\n",
                "client.token_env",
            ),
        ] {
            let error = fold(&mut dict(text)).unwrap_err().to_string();
            assert!(
                error.contains("token_file") && error.contains(other),
                "{error}"
            );
        }
        let error = fold(&mut dict(
            "[client]\ntoken_env = \"A\"\ntoken = { env = \"B\" }\n",
        ))
        .unwrap_err()
        .to_string();
        assert!(
            error.contains("`client.token_env`") && error.contains("`client.token`"),
            "{error}"
        );
    }

    /// A server's token file and variable become one list, file first, nothing lost; a
    /// section's table keeps the shared one's old key it inherited.
    #[test]
    fn old_server_tokens_become_one_list() {
        let mut file = dict(
            "[server.auth]\ntoken_env = \"T\"\ntokens_file = \"all\"\n\
             [memory.server.auth]\ntokens_file = \"own\"\n",
        );
        let moved = fold(&mut file).unwrap();
        assert_eq!(moved.len(), 3, "{moved:?}");
        let list = |path: &str| get_path(&file, path).cloned().unwrap();
        let sources = |pairs: &[(&str, &str)]| {
            Value::from(
                pairs
                    .iter()
                    .map(|(k, v)| source(k, Value::from(*v)))
                    .collect::<Vec<_>>(),
            )
        };
        assert_eq!(
            list("server.auth.tokens"),
            sources(&[("file", "all"), ("env", "T")])
        );
        assert_eq!(
            list("memory.server.auth.tokens"),
            sources(&[("file", "own"), ("env", "T")])
        );
        let error = fold(&mut dict(
            "[server.auth]\ntoken_env = \"T\"\ntokens = [{ env = \"U\" }]\n",
        ))
        .unwrap_err()
        .to_string();
        assert!(
            error.contains("`server.auth.token_env`") && error.contains("`server.auth.tokens`"),
            "{error}"
        );
    }

    /// A certificate and key become one identity list, a section's half over the shared
    /// table's; a half with no other half, or beside `identity`, is refused naming both.
    #[test]
    fn old_certificate_pairs_become_identities() {
        let mut file = dict(
            "[server.tls]\ncert_path = \"c\"\nkey_path = \"k\"\n\
             [planner.server.tls]\nkey_path = \"own\"\n\
             [client]\ncert_path = \"cc\"\nkey_path = \"ck\"\n",
        );
        let moved = fold(&mut file).unwrap();
        assert_eq!(moved.len(), 5, "{moved:?}");
        let paths = |items: &[&str]| Value::from(items.to_vec());
        assert_eq!(
            get_path(&file, "planner.server.tls.identity"),
            Some(&paths(&["c", "own"]))
        );
        assert_eq!(
            get_path(&file, "client.identity"),
            Some(&paths(&["cc", "ck"]))
        );
        assert!(get_path(&file, "server.tls.cert_path").is_none());

        let error = fold(&mut dict("[client]\nkey_path = \"k\"\n"))
            .unwrap_err()
            .to_string();
        assert!(
            error.contains("`client.cert_path`") && error.contains("`client.identity`"),
            "{error}"
        );
        let error = fold(&mut dict(
            "[server.tls]\ncert_path = \"c\"\nkey_path = \"k\"\nidentity = [\"both\"]\n",
        ))
        .unwrap_err()
        .to_string();
        assert!(error.contains("`server.tls.identity`"), "{error}");
    }
}
