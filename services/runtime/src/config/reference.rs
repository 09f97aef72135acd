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
}

impl KeyDoc {
    /// Whether this row is a key one can set (not an "inherits every key of" row).
    pub fn is_key(&self) -> bool {
        self.inherits.is_none()
    }
}

/// Every key of `T` (its table named `section`; empty for the file's top level), with the
/// defaults of `defaults`.
pub fn keys<T: JsonSchema + Serialize>(section: &str, defaults: &T) -> Vec<KeyDoc> {
    let schema = schemars::schema_for!(T).to_value();
    let defaults = serde_json::to_value(defaults).unwrap_or(Value::Null);
    let mut out = Vec::new();
    Walker { root: &schema }.table(&schema, Some(&defaults), section, &mut out);
    out
}

struct Walker<'a> {
    root: &'a Value,
}

impl Walker<'_> {
    /// `node` with `$ref`s followed and `Option<T>`'s `anyOf [T, null]` unwrapped to `T`.
    fn resolve<'v>(&'v self, mut node: &'v Value) -> &'v Value {
        loop {
            if let Some(name) = node
                .get("$ref")
                .and_then(Value::as_str)
                .and_then(|r| r.strip_prefix("#/$defs/"))
                && let Some(target) = self.root.get("$defs").and_then(|d| d.get(name))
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

    fn table(&self, node: &Value, defaults: Option<&Value>, path: &str, out: &mut Vec<KeyDoc>) {
        let node = self.resolve(node);
        let Some(properties) = node.get("properties").and_then(Value::as_object) else {
            return;
        };
        for (name, property) in properties {
            let key = match path {
                "" => name.clone(),
                _ => format!("{path}.{name}"),
            };
            let default = defaults.and_then(|d| d.get(name)).filter(|v| !v.is_null());
            let doc = description(property)
                .or_else(|| description(self.resolve(property)))
                .unwrap_or_default();
            if let Some(shared) = property.get(INHERITS).and_then(Value::as_str) {
                out.push(KeyDoc {
                    key: format!("{key}.*"),
                    default: None,
                    doc: format!("every key of `[{shared}]`, overriding it for this table"),
                    inherits: Some(shared.to_owned()),
                });
            }
            let target = self.resolve(property);
            if target.get("properties").is_some() {
                let skip: Vec<String> = match property.get(INHERITS).and_then(Value::as_str) {
                    Some(shared) => self.shared_keys(shared),
                    None => Vec::new(),
                };
                let mut inner = Vec::new();
                self.table(property, default, &key, &mut inner);
                out.extend(inner.into_iter().filter(|row| {
                    let own = &row.key[key.len() + 1..];
                    !skip
                        .iter()
                        .any(|s| own == s || own.starts_with(&format!("{s}.")))
                }));
            } else {
                out.push(KeyDoc {
                    key,
                    default: default.map(toml_value),
                    doc,
                    inherits: None,
                });
            }
        }
    }

    /// The first-level keys of the shared table `shared` (`server`, `client`): listed under
    /// it, not again under each table that inherits it.
    fn shared_keys(&self, shared: &str) -> Vec<String> {
        super::shared_table_keys(shared)
    }
}

fn description(node: &Value) -> Option<String> {
    let text = node.get("description")?.as_str()?;
    Some(text.split_whitespace().collect::<Vec<_>>().join(" "))
}

/// A JSON value as TOML writes it inline.
fn toml_value(value: &Value) -> String {
    match value {
        Value::Null => String::new(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => n.to_string(),
        Value::String(s) => format!("{s:?}"),
        Value::Array(items) => {
            let items: Vec<String> = items.iter().map(toml_value).collect();
            format!("[{}]", items.join(", "))
        }
        Value::Object(map) => {
            let items: Vec<String> = map
                .iter()
                .filter(|(_, v)| !v.is_null())
                .map(|(k, v)| format!("{k:?} = {}", toml_value(v)))
                .collect();
            match items.is_empty() {
                true => "{}".into(),
                false => format!("{{ {} }}", items.join(", ")),
            }
        }
    }
}
