//! The configuration reference, derived from the config types rather than kept by hand: a
//! type's JSON Schema (`schemars`, doc comments as descriptions) gives every key and its doc
//! line, and its serialized `Default` gives the default, walked together.

use schemars::JsonSchema;
use serde::Serialize;
use serde_json::Value;

/// The schema extension that marks a table as inheriting a shared top-level one key by key:
/// `#[schemars(extend("x-inherits" = "server"))]` on a service's `server` field. The reference
/// lists the shared table's keys once, under it, and only the table's own keys here.
pub const INHERITS: &str = "x-inherits";

/// The schema extension that marks a table as having the keys of a shared table without
/// inheriting it (`#[schemars(extend("x-keys-of" = "client"))]`): the reference gives it one row.
pub const KEYS_OF: &str = "x-keys-of";

/// One key of the reference.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct KeyDoc {
    /// The dotted key, with its section: `mapping.tsdf.voxel_size_m`.
    pub key: String,
    /// The default as TOML would write it; `None` when the key is unset by default.
    pub default: Option<String>,
    /// The key's doc comment, on one line.
    pub doc: String,
    /// For a table that inherits a shared one (`x-inherits`): that table's name. Such a row
    /// stands for every key of the shared table and is not itself a key.
    pub inherits: Option<String>,
    /// For a table with the keys of a shared one that does not inherit it (`x-keys-of`): that
    /// table's name. Such a row stands for those keys and is not itself a key.
    pub keys_of: Option<String>,
}

impl KeyDoc {
    /// Whether this row is a key one can set (not a row standing for a shared table's keys).
    pub fn is_key(&self) -> bool {
        self.inherits.is_none() && self.keys_of.is_none()
    }
}

/// Every key of `T` (its table named `section`; empty for the file's top level), with the
/// defaults of `defaults`.
pub fn keys<T: JsonSchema + Serialize>(section: &str, defaults: &T) -> Vec<KeyDoc> {
    let schema = schemars::schema_for!(T).to_value();
    let defaults = serde_json::to_value(defaults).unwrap_or(Value::Null);
    let shared_schema = schemars::schema_for!(super::SharedTables).to_value();
    let shared_defaults =
        serde_json::to_value(super::SharedTables::reference_defaults()).unwrap_or(Value::Null);
    let walker = Walker {
        root: &schema,
        section,
        defaults: &defaults,
        shared_schema: &shared_schema,
        shared_defaults: &shared_defaults,
    };
    let mut out = Vec::new();
    walker.table(&schema, Some(&defaults), section, &mut out);
    out
}

struct Walker<'a> {
    root: &'a Value,
    /// The section being walked, to resolve `x-inherits` of one of its own tables.
    section: &'a str,
    defaults: &'a Value,
    shared_schema: &'a Value,
    shared_defaults: &'a Value,
}

/// `root`'s node at the dotted `path` of properties, `$ref`s followed.
fn node_at<'v>(root: &'v Value, path: &str) -> Option<&'v Value> {
    let mut node = resolve(root, root);
    for part in path.split('.').filter(|p| !p.is_empty()) {
        node = resolve(root, node.get("properties")?.get(part)?);
    }
    Some(node)
}

/// `node` with `$ref`s into `root`'s `$defs` followed and `Option<T>`'s `anyOf [T, null]`
/// unwrapped to `T`.
fn resolve<'v>(root: &'v Value, mut node: &'v Value) -> &'v Value {
    loop {
        if let Some(name) = node
            .get("$ref")
            .and_then(Value::as_str)
            .and_then(|r| r.strip_prefix("#/$defs/"))
            && let Some(target) = root.get("$defs").and_then(|d| d.get(name))
        {
            node = target;
            continue;
        }
        if let Some(options) = node.get("anyOf").and_then(Value::as_array) {
            let not_null: Vec<&Value> = options
                .iter()
                .filter(|o| o.get("type").and_then(Value::as_str) != Some("null"))
                .collect();
            if not_null.len() == 1 && not_null.len() < options.len() {
                node = not_null[0];
                continue;
            }
        }
        return node;
    }
}

/// `value`'s entry at the dotted `path`.
fn value_at<'v>(value: &'v Value, path: &str) -> Option<&'v Value> {
    path.split('.')
        .filter(|p| !p.is_empty())
        .try_fold(value, |v, part| v.get(part))
}

impl Walker<'_> {
    /// The table `shared` names (a top-level shared table, or a dotted table of this section):
    /// its first-level keys and its defaults.
    fn shared(&self, shared: &str) -> (Vec<String>, Option<&Value>) {
        let own = shared
            .strip_prefix(self.section)
            .and_then(|rest| rest.strip_prefix('.'))
            .filter(|_| !self.section.is_empty());
        let (node, defaults) = match own {
            Some(path) => (node_at(self.root, path), value_at(self.defaults, path)),
            None => (
                node_at(self.shared_schema, shared),
                value_at(self.shared_defaults, shared),
            ),
        };
        let keys = node
            .and_then(|n| n.get("properties"))
            .and_then(Value::as_object)
            .map(|p| p.keys().cloned().collect())
            .unwrap_or_default();
        (keys, defaults)
    }

    /// The row standing for every key `key` (a table) inherits from `shared`: its default
    /// column holds the table's defaults that differ from `shared`'s (a service's own session
    /// limits under an unset `[sessions]`).
    fn inherits_row(
        &self,
        key: &str,
        shared: &str,
        defaults: Option<&Value>,
        skip: &[String],
    ) -> KeyDoc {
        let (_, shared_defaults) = self.shared(shared);
        let differing: serde_json::Map<String, Value> = skip
            .iter()
            .filter_map(|name| {
                let own = defaults?.get(name).filter(|v| !v.is_null())?;
                let theirs = shared_defaults.and_then(|d| d.get(name));
                (theirs != Some(own)).then(|| (name.clone(), own.clone()))
            })
            .collect();
        KeyDoc {
            key: format!("{key}.*"),
            default: (!differing.is_empty()).then(|| toml_value(&Value::Object(differing))),
            doc: format!("every key of `[{shared}]`, overriding it for this table"),
            inherits: Some(shared.to_owned()),
            keys_of: None,
        }
    }

    fn table(&self, node: &Value, defaults: Option<&Value>, path: &str, out: &mut Vec<KeyDoc>) {
        let node = resolve(self.root, node);
        let Some(properties) = node.get("properties").and_then(Value::as_object) else {
            return;
        };
        // A table whose type inherits a shared one (`[perception]` over `[onnx]`).
        let type_skip = match node.get(INHERITS).and_then(Value::as_str) {
            Some(shared) => {
                let (skip, _) = self.shared(shared);
                out.push(self.inherits_row(path, shared, defaults, &skip));
                skip
            }
            None => Vec::new(),
        };
        for (name, property) in properties {
            if type_skip.contains(name) {
                continue;
            }
            let key = match path {
                "" => name.clone(),
                _ => format!("{path}.{name}"),
            };
            let default = defaults.and_then(|d| d.get(name)).filter(|v| !v.is_null());
            let target = resolve(self.root, property);
            let doc = description(property)
                .or_else(|| description(target))
                .unwrap_or_default();
            // A table with the keys of a shared one that deliberately does not inherit it.
            if let Some(shape) = property.get(KEYS_OF).and_then(Value::as_str) {
                out.push(KeyDoc {
                    key: format!("{key}.*"),
                    default: None,
                    doc: format!(
                        "{doc} Its keys and defaults are `[{shape}]`'s; it does not inherit \
                         `[{shape}]`."
                    ),
                    inherits: None,
                    keys_of: Some(shape.to_owned()),
                });
                continue;
            }
            let skip = match property.get(INHERITS).and_then(Value::as_str) {
                Some(shared) => {
                    let (skip, _) = self.shared(shared);
                    out.push(self.inherits_row(&key, shared, default, &skip));
                    skip
                }
                None => Vec::new(),
            };
            if target.get("properties").is_some() {
                let mut inner = Vec::new();
                self.table(property, default, &key, &mut inner);
                out.extend(inner.into_iter().filter(|row| {
                    let own = &row.key[key.len() + 1..];
                    !skip
                        .iter()
                        .any(|s| own == s || own.starts_with(&format!("{s}.")))
                }));
            } else if skip.is_empty() {
                out.push(KeyDoc {
                    key,
                    default: default.map(toml_value),
                    doc,
                    inherits: None,
                    keys_of: None,
                });
            }
        }
    }
}

fn description(node: &Value) -> Option<String> {
    let text = node.get("description")?.as_str()?;
    Some(text.split_whitespace().collect::<Vec<_>>().join(" "))
}

/// A JSON value as TOML writes it inline.
pub(crate) fn toml_value(value: &Value) -> String {
    match value {
        Value::Null => String::new(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => match n.as_f64().filter(|_| n.is_f64()) {
            Some(f) => float(f),
            None => n.to_string(),
        },
        Value::String(s) => format!("{s:?}"),
        Value::Array(items) => {
            let items: Vec<String> = items.iter().map(toml_value).collect();
            format!("[{}]", items.join(", "))
        }
        Value::Object(map) => {
            let items: Vec<String> = map
                .iter()
                .filter(|(_, v)| !v.is_null())
                .map(|(k, v)| {
                    match k
                        .chars()
                        .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
                    {
                        true => format!("{k} = {}", toml_value(v)),
                        false => format!("{k:?} = {}", toml_value(v)),
                    }
                })
                .collect();
            match items.is_empty() {
                true => "{}".into(),
                false => format!("{{ {} }}", items.join(", ")),
            }
        }
    }
}

/// A float as TOML writes it, in the fewest digits of the `f32` most keys hold (`0.2`, not
/// `0.20000000298023224`) when it is one.
pub(crate) fn float(f: f64) -> String {
    let narrow = f as f32;
    let text = match f64::from(narrow) == f {
        true => narrow.to_string(),
        false => f.to_string(),
    };
    match text.contains(['.', 'e', 'E', 'N', 'n']) {
        true => text,
        false => format!("{text}.0"),
    }
}
