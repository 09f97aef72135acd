//! Keys that moved between releases: [`MOVED_KEYS`] lists them, [`migrate`] rewrites an
//! old-style file into the new shape before it is read, keeping its meaning, and returns a
//! [`Deprecation`] per old key it found. A file that sets an old key and its new one is an error.

use std::path::{Path, PathBuf};

use figment::{
    error::Actual,
    value::{Dict, Value},
};

use super::ConfigError;
use crate::security::ClientSecurity;

mod security;

/// A key of an old-style file that moved: it still works for one release, with a warning.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Deprecation {
    /// The old dotted key, as the file has it: `orchestrator.client`.
    pub old: String,
    /// Where it lives now: `client`.
    pub new: String,
    /// What the user should know beyond the new key: that the old value had no effect.
    pub note: Option<String>,
}

impl Deprecation {
    /// `old` moved to `new`, meaning what it did.
    pub fn moved(old: impl Into<String>, new: impl Into<String>) -> Self {
        Self {
            old: old.into(),
            new: new.into(),
            note: None,
        }
    }
}

impl std::fmt::Display for Deprecation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "configuration key `{}` is deprecated and will be removed in the next release: \
             use `{}`",
            self.old, self.new
        )?;
        match &self.note {
            Some(note) => write!(f, " ({note})"),
            None => Ok(()),
        }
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
    (
        "sim.look_around_frames",
        "orchestrator.episode.look_around_frames",
    ),
    // Mapping and memory refuse frames outside one world box: one [world] for both.
    ("mapping.world", "world"),
    ("memory.world", "world"),
    // Bounds that always go together are one `[min, max]` pair; the map trusts one depth range,
    // the TSDF's and the objects stage's.
    ("mapping.tsdf.min_depth_m", "mapping.depth_range_m[0]"),
    ("mapping.tsdf.max_depth_m", "mapping.depth_range_m[1]"),
    (
        "mapping.occupancy.obstacle_min_height_m",
        "mapping.occupancy.obstacle_height_range_m[0]",
    ),
    (
        "mapping.occupancy.obstacle_max_height_m",
        "mapping.occupancy.obstacle_height_range_m[1]",
    ),
    (
        "mapping.frontiers.min_agent_distance_m",
        "mapping.frontiers.agent_distance_range_m[0]",
    ),
    (
        "mapping.frontiers.max_agent_distance_m",
        "mapping.frontiers.agent_distance_range_m[1]",
    ),
    (
        "mapping.scene_graph.object_min_height_m",
        "mapping.scene_graph.object_height_range_m[0]",
    ),
    (
        "mapping.scene_graph.object_max_height_m",
        "mapping.scene_graph.object_height_range_m[1]",
    ),
    // Hydra's room sweep, `[lowest, highest, step]`.
    (
        "mapping.scene_graph.room_clearance_min_m",
        "mapping.scene_graph.room_clearance_sweep_m[0]",
    ),
    (
        "mapping.scene_graph.room_clearance_max_m",
        "mapping.scene_graph.room_clearance_sweep_m[1]",
    ),
    (
        "mapping.scene_graph.room_clearance_step_m",
        "mapping.scene_graph.room_clearance_sweep_m[2]",
    ),
    ("sim.camera.width", "sim.camera.resolution[0]"),
    ("sim.camera.height", "sim.camera.resolution[1]"),
    ("sim.house.min_rooms", "sim.house.room_count_range[0]"),
    ("sim.house.max_rooms", "sim.house.room_count_range[1]"),
    // Values read together are one array: the heuristic's confidence by evidence.
    (
        "planner.heuristic.unseen_confidence",
        "planner.heuristic.confidences[0]",
    ),
    (
        "planner.heuristic.distant_confidence",
        "planner.heuristic.confidences[1]",
    ),
    (
        "planner.heuristic.verified_confidence",
        "planner.heuristic.confidences[2]",
    ),
    (
        "planner.http.backoff_initial_ms",
        "planner.http.backoff_range_ms[0]",
    ),
    (
        "planner.http.backoff_max_ms",
        "planner.http.backoff_range_ms[1]",
    ),
];

/// Keys folded into another on a condition, beside [`MOVED_KEYS`]: `(old, new, how)`. Each
/// keeps working for one release, with a warning, when the file's meaning survives the fold,
/// and is an error naming both keys when it would not.
pub const FOLDED_KEYS: &[(&str, &str, &str)] = &[
    (
        OBJECT_MAX_DEPTH,
        "mapping.depth_range_m[1]",
        "only when equal to it: the map trusts one depth range",
    ),
    (
        HEADER_ENVS,
        HEADERS,
        "each entry as `{ env = \"VAR\" }`; a name in both is an error",
    ),
    (
        API_VERSION,
        VERSION_HEADER,
        "one header for every backend; beside an `anthropic-version` header it is an error",
    ),
    (
        JUDGE_API_VERSION,
        VERSION_HEADER,
        "only when equal to `planner.anthropic.api_version` (each 2023-06-01 when unset): the \
         judge has no HTTP block of its own",
    ),
    (
        PROMPT_FILE,
        PROMPTS_DIR,
        "with `prompt_extra_answers_file`, when the two are `<dir>/mmbench.txt` and \
         `<dir>/mmbench-extra.txt`: else an error naming both",
    ),
    (PROMPT_EXTRA, PROMPTS_DIR, "with `prompt_file`, as above"),
    (
        "client.token_env",
        "client.token",
        "as `{ env = \"VAR\" }`; likewise in `[orchestrator.clients.<service>]` and \
         `[orchestrator.external_environments.client]`",
    ),
    (
        "client.token_file",
        "client.token",
        "as `{ file = \"path\" }`; beside `token_env`, which was read instead, it is an error",
    ),
    (
        "server.auth.tokens_file",
        "server.auth.tokens",
        "as `{ file = \"path\" }`, first; likewise in `[<service>.server.auth]`, which keeps \
         the shared table's old key it inherited",
    ),
    (
        "server.auth.token_env",
        "server.auth.tokens",
        "as `{ env = \"VAR\" }`, after the file",
    ),
    (
        "client.cert_path",
        "client.identity",
        "with `key_path` as `[cert_path, key_path]`; likewise in every client table",
    ),
    ("client.key_path", "client.identity", "as above"),
    (
        "server.tls.cert_path",
        "server.tls.identity",
        "with `key_path` as `[cert_path, key_path]`; likewise in `[<service>.server.tls]`, \
         whose half is over the shared table's",
    ),
    ("server.tls.key_path", "server.tls.identity", "as above"),
    (
        STRICT,
        RESPONSE_FORMAT,
        "`false` under `json_schema` as `\"json_schema_nonstrict\"`; it never applied to \
         another format; likewise `planner.judge.openai.strict`",
    ),
    (
        MATCH_DISTANCE,
        MERGE_DISTANCE,
        "only when equal to it: kept frontiers are that far apart, and a new one keeps the id \
         of an old one that near",
    ),
];

const OBJECT_MAX_DEPTH: &str = "mapping.scene_graph.object_max_depth_m";
const HEADER_ENVS: &str = "planner.http.header_envs";
const HEADERS: &str = "planner.http.headers";
const API_VERSION: &str = "planner.anthropic.api_version";
const JUDGE_API_VERSION: &str = "planner.judge.anthropic.api_version";
const VERSION_HEADER: &str = "planner.http.headers.\"anthropic-version\"";
const PROMPT_FILE: &str = "planner.judge.prompt_file";
const PROMPT_EXTRA: &str = "planner.judge.prompt_extra_answers_file";
const PROMPTS_DIR: &str = "planner.judge.openeqa_prompts_dir";
const STRICT: &str = "planner.openai.strict";
const RESPONSE_FORMAT: &str = "planner.openai.response_format";
const MATCH_DISTANCE: &str = "mapping.frontiers.match_distance_m";
const MERGE_DISTANCE: &str = "mapping.frontiers.merge_distance_m";

/// `new` without a pair index, and the index: `depth_range_m[1]` is `(depth_range_m, 1)`.
fn split_index(new: &str) -> (&str, Option<usize>) {
    match new.strip_suffix(']').and_then(|n| n.rsplit_once('[')) {
        Some((key, index)) => (key, index.parse().ok()),
        None => (new, None),
    }
}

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

/// Moves the old keys of `tables` (a whole file) to their new places, returning what moved;
/// `defaults` (in the file's shape: the loading section's defaults) fills the half of a
/// `[min, max]` pair an old file leaves unset.
/// Meaning is kept: `[orchestrator.clients.<service>]` tables of a file that still has
/// `[orchestrator.client]` replaced it whole, so they get its unset keys' defaults rather than
/// inheriting the moved table.
pub fn migrate(tables: &mut Dict, defaults: &Dict) -> Result<Vec<Deprecation>, ConfigError> {
    // Before the moves: `[orchestrator.client]`'s per-service tables get its defaults there,
    // which would hide their own old keys' halves.
    let mut moved = security::fold(tables)?;
    // The new keys this run wrote, each with the old key that wrote it: another old key may
    // land on one (the other half of a pair, or another service's copy of one setting).
    let mut written: Vec<(&str, &str)> = Vec::new();
    for &(old, new) in MOVED_KEYS {
        let Some(value) = get_path(tables, old).cloned() else {
            continue;
        };
        let (key, index) = split_index(new);
        let first = written.iter().find(|(n, _)| *n == key).map(|w| w.1);
        let value = match (get_path(tables, key).cloned(), index, first) {
            (Some(_), _, None) => {
                return Err(ConfigError::Conflict {
                    old: old.into(),
                    new: new.into(),
                });
            }
            // The other half of a pair this run wrote: set this half.
            (Some(Value::Array(tag, mut items)), Some(i), Some(_)) if i < items.len() => {
                items[i] = value;
                Value::Array(tag, items)
            }
            (Some(existing), _, Some(first)) => {
                if existing != value {
                    return Err(ConfigError::Invalid {
                        key: new.into(),
                        message: format!(
                            "`{first}` and `{old}` both moved here and differ; set `{new}` \
                             once instead"
                        ),
                    });
                }
                existing
            }
            // One half of a pair: the other is the default. A pair of a section whose defaults
            // this load lacks is not read by it, and stays as it is.
            (None, Some(i), _) => match get_path(defaults, key) {
                Some(Value::Array(tag, items)) if i < items.len() => {
                    let mut items = items.clone();
                    items[i] = value;
                    Value::Array(*tag, items)
                }
                _ => continue,
            },
            (None, None, _) => {
                if old == "orchestrator.client" {
                    fill_client_tables(tables);
                }
                value
            }
        };
        remove_path(tables, old);
        insert_path(tables, key, value);
        if first.is_none() {
            written.push((key, old));
        }
        moved.push(Deprecation::moved(old, new));
    }
    moved.extend(fold_object_max_depth(tables, defaults)?);
    moved.extend(fold_header_envs(tables)?);
    moved.extend(fold_api_version(tables)?);
    moved.extend(fold_judge_prompts(tables)?);
    moved.extend(fold_strict(tables)?);
    moved.extend(fold_match_distance(tables, defaults)?);
    Ok(moved)
}

/// `[planner.openai] strict` went into `response_format`: `strict = false` under
/// `json_schema` (the default) is `"json_schema_nonstrict"`; under another format it had no
/// effect. The judge's block inherits the planner's key by key, so its format in effect
/// before (its own, else the planner's, with the strictness likewise) is written where the
/// fold changed what it would inherit.
fn fold_strict(tables: &mut Dict) -> Result<Vec<Deprecation>, ConfigError> {
    const JUDGE: &str = "planner.judge.openai";
    const PLANNER: &str = "planner.openai";
    let text = |path: String| {
        get_path(tables, &path)
            .and_then(Value::as_str)
            .map(str::to_owned)
    };
    let flag = |path: String| get_path(tables, &path).and_then(Value::to_bool);
    let (planner_format, judge_format) = (
        text(format!("{PLANNER}.response_format")),
        text(format!("{JUDGE}.response_format")),
    );
    let (planner_strict, judge_strict) = (
        flag(format!("{PLANNER}.strict")),
        flag(format!("{JUDGE}.strict")),
    );
    if planner_strict.is_none() && judge_strict.is_none() {
        return Ok(Vec::new());
    }
    // The format a block meant, from its format and strictness in effect.
    let meant = |format: &str, strict: bool| match (format, strict) {
        ("json_schema", false) => "json_schema_nonstrict".to_owned(),
        (format, _) => format.to_owned(),
    };
    let planner_in_effect = planner_format.clone().unwrap_or("json_schema".into());
    let judge_in_effect = judge_format.clone().unwrap_or(planner_in_effect.clone());
    let planner_meant = meant(&planner_in_effect, planner_strict.unwrap_or(true));
    let judge_meant = meant(
        &judge_in_effect,
        judge_strict.or(planner_strict).unwrap_or(true),
    );
    let mut moved = Vec::new();
    for (block, format, strict, in_effect, means) in [
        (
            PLANNER,
            &planner_format,
            planner_strict,
            &planner_in_effect,
            &planner_meant,
        ),
        (
            JUDGE,
            &judge_format,
            judge_strict,
            &judge_in_effect,
            &judge_meant,
        ),
    ] {
        let (old, new) = (
            format!("{block}.strict"),
            format!("{block}.response_format"),
        );
        if strict.is_some() && format.as_deref() == Some("json_schema_nonstrict") {
            return Err(ConfigError::Conflict { old, new });
        }
        if strict.is_some() {
            remove_path(tables, &old);
            moved.push(Deprecation {
                note: (in_effect != "json_schema")
                    .then(|| "it had no effect: it applies to `json_schema` only".to_owned()),
                ..Deprecation::moved(old, new.clone())
            });
        }
        // What the block now reads: its own format, else (the judge) the planner's new one.
        let reads = match block {
            PLANNER => planner_format.clone(),
            _ => judge_format.clone().or(Some(planner_meant.clone())),
        };
        if reads.as_deref().unwrap_or("json_schema") != means {
            insert_path(tables, &new, Value::from(means.clone()));
        }
    }
    Ok(moved)
}

/// A new frontier kept the id of an old one within `match_distance_m`; kept frontiers are
/// `merge_distance_m` apart, so that is the one distance now. An old value equal to the merge
/// distance in effect means what it did; another is refused naming both. A load without
/// mapping's defaults does not read it and leaves it.
fn fold_match_distance(
    tables: &mut Dict,
    defaults: &Dict,
) -> Result<Option<Deprecation>, ConfigError> {
    let Some(old) = get_path(tables, MATCH_DISTANCE).and_then(metres) else {
        return Ok(None);
    };
    let Some(merge) = get_path(tables, MERGE_DISTANCE)
        .or_else(|| get_path(defaults, MERGE_DISTANCE))
        .and_then(metres)
    else {
        return Ok(None);
    };
    // Both are read into `f32`.
    if old as f32 != merge as f32 {
        return Err(ConfigError::Invalid {
            key: MATCH_DISTANCE.into(),
            message: format!(
                "is {old} but `{MERGE_DISTANCE}` is {merge}: a new frontier now keeps the id of \
                 an old one within the merge distance; remove `{MATCH_DISTANCE}` and set \
                 `{MERGE_DISTANCE}`"
            ),
        });
    }
    remove_path(tables, MATCH_DISTANCE);
    Ok(Some(Deprecation::moved(MATCH_DISTANCE, MERGE_DISTANCE)))
}

/// OpenEQA's two judge prompt files became the directory holding them under OpenEQA's names:
/// old paths `<dir>/mmbench.txt` and `<dir>/mmbench-extra.txt` become `<dir>`. Any other pair
/// (or one file alone, refused before too) cannot be said as that directory, so it is an error
/// naming both keys rather than a judge that silently reads other files.
fn fold_judge_prompts(tables: &mut Dict) -> Result<Vec<Deprecation>, ConfigError> {
    let single = get_path(tables, PROMPT_FILE).cloned();
    let extra = get_path(tables, PROMPT_EXTRA).cloned();
    if single.is_none() && extra.is_none() {
        return Ok(Vec::new());
    }
    // The directory of `value` when its file is named `name`.
    let dir = |value: &Option<Value>, name: &str| {
        let path = Path::new(value.as_ref()?.as_str()?);
        let parent = path.parent()?;
        (path.file_name()? == name).then(|| {
            if parent.as_os_str().is_empty() {
                PathBuf::from(".")
            } else {
                parent.to_owned()
            }
        })
    };
    let Some(dir) = dir(&single, "mmbench.txt")
        .filter(|d| dir(&extra, "mmbench-extra.txt").as_ref() == Some(d))
    else {
        return Err(ConfigError::Invalid {
            key: PROMPT_FILE.into(),
            message: format!(
                "`{PROMPT_FILE}` and `{PROMPT_EXTRA}` are now `{PROMPTS_DIR}`, one directory \
                 holding OpenEQA's `mmbench.txt` and `mmbench-extra.txt` under those names \
                 (open-eqa's `prompts/`), and these are not both there: set `{PROMPTS_DIR}` \
                 instead"
            ),
        });
    };
    if get_path(tables, PROMPTS_DIR).is_some() {
        return Err(ConfigError::Conflict {
            old: PROMPT_FILE.into(),
            new: PROMPTS_DIR.into(),
        });
    }
    remove_path(tables, PROMPT_FILE);
    remove_path(tables, PROMPT_EXTRA);
    insert_path(
        tables,
        PROMPTS_DIR,
        Value::from(dir.to_string_lossy().into_owned()),
    );
    Ok([PROMPT_FILE, PROMPT_EXTRA]
        .map(|old| Deprecation::moved(old, PROMPTS_DIR))
        .to_vec())
}

/// `[planner.anthropic] api_version` went: `anthropic-version` is a header like any other,
/// 2023-06-01 unless `[planner.http] headers` names another, and an old value moves there. The
/// judge's Anthropic model shares the planner's `[planner.http]`, so its old value must be the
/// planner's (each 2023-06-01 when unset, as in the release that had them), or the file would
/// change what one of them sends.
fn fold_api_version(tables: &mut Dict) -> Result<Vec<Deprecation>, ConfigError> {
    const DEFAULT: &str = "2023-06-01";
    let planner = get_path(tables, API_VERSION).cloned();
    let judge = get_path(tables, JUDGE_API_VERSION).cloned();
    let Some(version) = planner.clone().or_else(|| judge.clone()) else {
        return Ok(Vec::new());
    };
    let text = |value: Option<&Value>| {
        value.map_or(DEFAULT.to_owned(), |v| {
            v.as_str().map_or_else(|| format!("{v:?}"), str::to_owned)
        })
    };
    if judge.is_some() && text(judge.as_ref()) != text(planner.as_ref()) {
        return Err(ConfigError::Invalid {
            key: JUDGE_API_VERSION.into(),
            message: format!(
                "is {:?} but `{API_VERSION}` is {:?}: the planner and its judge now send one \
                 `anthropic-version` header, `{VERSION_HEADER}`; set it once",
                text(judge.as_ref()),
                text(planner.as_ref())
            ),
        });
    }
    let mut headers = match get_path(tables, HEADERS) {
        Some(Value::Dict(_, headers)) => headers.clone(),
        _ => Dict::new(),
    };
    let old = if planner.is_some() {
        API_VERSION
    } else {
        JUDGE_API_VERSION
    };
    if let Some(set) = headers
        .keys()
        .find(|h| h.eq_ignore_ascii_case("anthropic-version"))
    {
        return Err(ConfigError::Conflict {
            old: old.into(),
            new: format!("{HEADERS}.\"{set}\""),
        });
    }
    headers.insert("anthropic-version".to_owned(), version);
    insert_path(tables, HEADERS, Value::from(headers));
    let mut moved = Vec::new();
    for (old, value) in [(API_VERSION, planner), (JUDGE_API_VERSION, judge)] {
        if value.is_some() {
            remove_path(tables, old);
            moved.push(Deprecation::moved(old, VERSION_HEADER));
        }
    }
    Ok(moved)
}

/// A length as the file wrote it, `6` or `6.0`.
fn metres(value: &Value) -> Option<f64> {
    match value.to_actual() {
        Actual::Float(f) => Some(f),
        Actual::Signed(i) => Some(i as f64),
        Actual::Unsigned(u) => Some(u as f64),
        _ => None,
    }
}

/// `[planner.http] header_envs` went into `headers`: each `name = "VAR"` becomes
/// `name = { env = "VAR" }`, read and sent as before. A header named in both (header names
/// ignore case) is an error naming both.
fn fold_header_envs(tables: &mut Dict) -> Result<Option<Deprecation>, ConfigError> {
    let Some(Value::Dict(_, envs)) = get_path(tables, HEADER_ENVS).cloned() else {
        return Ok(None);
    };
    let mut headers = match get_path(tables, HEADERS) {
        Some(Value::Dict(_, headers)) => headers.clone(),
        _ => Dict::new(),
    };
    for (name, var) in envs {
        if let Some(set) = headers.keys().find(|h| h.eq_ignore_ascii_case(&name)) {
            return Err(ConfigError::Conflict {
                old: format!("{HEADER_ENVS}.{name}"),
                new: format!("{HEADERS}.{set}"),
            });
        }
        headers.insert(name, Value::from(Dict::from([("env".to_owned(), var)])));
    }
    remove_path(tables, HEADER_ENVS);
    insert_path(tables, HEADERS, Value::from(headers));
    Ok(Some(Deprecation::moved(HEADER_ENVS, HEADERS)))
}

/// The objects stage's own far bound went: the map trusts one depth range. An old value equal
/// to the far bound in effect (the file's, else the default) means what it did; another would
/// change what the objects stage sees, so it is refused. A load without mapping's defaults
/// does not read it and leaves it.
fn fold_object_max_depth(
    tables: &mut Dict,
    defaults: &Dict,
) -> Result<Option<Deprecation>, ConfigError> {
    const RANGE: &str = "mapping.depth_range_m";
    let Some(old) = get_path(tables, OBJECT_MAX_DEPTH).and_then(metres) else {
        return Ok(None);
    };
    let far = get_path(tables, RANGE)
        .or_else(|| get_path(defaults, RANGE))
        .and_then(Value::as_array)
        .and_then(|range| range.get(1))
        .and_then(metres);
    let Some(far) = far else {
        return Ok(None);
    };
    if old != far {
        return Err(ConfigError::Invalid {
            key: OBJECT_MAX_DEPTH.into(),
            message: format!(
                "is {old} but `{RANGE}[1]` is {far}: the map now trusts one depth range, for the \
                 TSDF and the objects alike; remove `{OBJECT_MAX_DEPTH}` and set `{RANGE}`"
            ),
        });
    }
    remove_path(tables, OBJECT_MAX_DEPTH);
    Ok(Some(Deprecation::moved(
        OBJECT_MAX_DEPTH,
        format!("{RANGE}[1]"),
    )))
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
            insert_path(&mut dict, split_index(key).0, Value::from(7));
        }
        dict
    }

    /// Defaults holding every array a moved key lands in, as `[1, 2]` (a pair) or `[1, 2, 3]`.
    fn pair_defaults() -> Dict {
        let mut dict = Dict::new();
        for (_, new) in MOVED_KEYS {
            if let (key, Some(i)) = split_index(new) {
                let len = get_path(&dict, key)
                    .and_then(Value::as_array)
                    .map_or(2, |items| items.len())
                    .max(i + 1);
                insert_path(
                    &mut dict,
                    key,
                    Value::from((1..=len as i64).collect::<Vec<_>>()),
                );
            }
        }
        dict
    }

    /// `new`'s value, an element of its pair for a pair's half.
    fn value_of(dict: &Dict, new: &str) -> Option<Value> {
        match split_index(new) {
            (key, Some(i)) => get_path(dict, key)?.as_array()?.get(i).cloned(),
            (key, None) => get_path(dict, key).cloned(),
        }
    }

    /// Every moved key, alone, lands at its new key with a deprecation naming it; with its new
    /// key also set, it is a conflict naming both.
    #[test]
    fn every_moved_key_moves_with_a_warning_and_both_set_is_a_conflict() {
        for &(old, new) in MOVED_KEYS {
            let mut file = with(&[old]);
            let moved = migrate(&mut file, &pair_defaults()).unwrap();
            assert_eq!(moved, vec![Deprecation::moved(old, new)]);
            assert!(moved[0].to_string().contains(&format!("use `{new}`")));
            assert!(get_path(&file, old).is_none(), "{old}");
            assert_eq!(value_of(&file, new), Some(Value::from(7)), "{new}");

            // An old key beside its new one: the file is refused, naming both.
            let mut both = with(&[old, new]);
            match migrate(&mut both, &pair_defaults()) {
                Err(ConfigError::Conflict { old: o, new: n }) => {
                    assert_eq!((o, n), (old.into(), new.into()));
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
        let moved = migrate(&mut same, &Dict::new()).unwrap();
        assert_eq!(moved.len(), 2);
        assert_eq!(
            get_path(&same, "world.half_extent_m"),
            Some(&Value::from(7))
        );
        assert!(get_path(&same, "memory.world").is_none());

        let mut differ = with(&["mapping.world.half_extent_m"]);
        insert_path(&mut differ, "memory.world.half_extent_m", Value::from(8));
        let error = migrate(&mut differ, &Dict::new()).unwrap_err().to_string();
        assert!(
            error.contains("`mapping.world`") && error.contains("`memory.world`"),
            "{error}"
        );
    }

    /// The two bounds of an old file become one `[min, max]` pair; one bound alone takes the
    /// other from the defaults, and a file without the defaults leaves them as they are.
    #[test]
    fn two_old_bounds_become_one_pair() {
        let mut both = Dict::new();
        insert_path(&mut both, "mapping.tsdf.min_depth_m", Value::from(0.2));
        insert_path(&mut both, "mapping.tsdf.max_depth_m", Value::from(5.0));
        let moved = migrate(&mut both, &pair_defaults()).unwrap();
        assert_eq!(moved.len(), 2);
        assert_eq!(
            get_path(&both, "mapping.depth_range_m"),
            Some(&Value::from(vec![0.2, 5.0]))
        );
        assert!(get_path(&both, "mapping.tsdf.max_depth_m").is_none());

        let mut one = with(&["mapping.tsdf.max_depth_m"]);
        migrate(&mut one, &pair_defaults()).unwrap();
        assert_eq!(
            get_path(&one, "mapping.depth_range_m"),
            Some(&Value::from(vec![1, 7]))
        );
        // Another section's pair (no defaults here): not read by this load, left alone.
        let mut other = with(&["mapping.tsdf.max_depth_m"]);
        assert!(migrate(&mut other, &Dict::new()).unwrap().is_empty());
        assert!(get_path(&other, "mapping.tsdf.max_depth_m").is_some());
    }

    /// The objects stage's old far bound folds into the map's one range when it equals the far
    /// bound in effect, and is refused, naming both keys, when it does not.
    #[test]
    fn an_old_object_max_depth_folds_only_when_it_is_the_far_bound() {
        let defaults = pair_defaults();
        let mut same = with(&["mapping.tsdf.max_depth_m", OBJECT_MAX_DEPTH]);
        let moved = migrate(&mut same, &defaults).unwrap();
        assert!(
            moved.contains(&Deprecation::moved(
                OBJECT_MAX_DEPTH,
                "mapping.depth_range_m[1]"
            )),
            "{moved:?}"
        );
        assert!(get_path(&same, OBJECT_MAX_DEPTH).is_none());

        // Alone, it is compared with the default far bound (2 here).
        let mut differ = with(&[OBJECT_MAX_DEPTH]);
        let error = migrate(&mut differ, &defaults).unwrap_err().to_string();
        assert!(
            error.contains(OBJECT_MAX_DEPTH)
                && error.contains("`mapping.depth_range_m[1]`")
                && error.contains("one depth range"),
            "{error}"
        );
        // Another service's load does not read it.
        let mut other = with(&[OBJECT_MAX_DEPTH]);
        assert!(migrate(&mut other, &Dict::new()).unwrap().is_empty());
    }

    /// Old `header_envs` entries become `{ env = "VAR" }` headers beside the written-out ones;
    /// a name in both, in any case, is a conflict naming both.
    #[test]
    fn old_header_envs_become_env_headers() {
        let mut old = Dict::new();
        insert_path(
            &mut old,
            "planner.http.headers.OpenAI-Organization",
            Value::from("org"),
        );
        insert_path(
            &mut old,
            "planner.http.header_envs.api-key",
            Value::from("AZURE_KEY"),
        );
        let moved = migrate(&mut old, &Dict::new()).unwrap();
        assert_eq!(moved, vec![Deprecation::moved(HEADER_ENVS, HEADERS)]);
        assert!(get_path(&old, HEADER_ENVS).is_none());
        assert_eq!(
            get_path(&old, "planner.http.headers.api-key.env"),
            Some(&Value::from("AZURE_KEY"))
        );
        assert_eq!(
            get_path(&old, "planner.http.headers.OpenAI-Organization"),
            Some(&Value::from("org"))
        );

        let mut both = Dict::new();
        insert_path(&mut both, "planner.http.headers.API-Key", Value::from("k"));
        insert_path(
            &mut both,
            "planner.http.header_envs.api-key",
            Value::from("AZURE_KEY"),
        );
        let error = migrate(&mut both, &Dict::new()).unwrap_err().to_string();
        assert!(
            error.contains("`planner.http.header_envs.api-key`")
                && error.contains("`planner.http.headers.API-Key`"),
            "{error}"
        );
    }

    /// An old `api_version` becomes the `anthropic-version` header; the judge's must be the
    /// planner's (each the default when unset), and either beside the header is a conflict.
    #[test]
    fn an_old_api_version_becomes_the_anthropic_version_header() {
        let version = "planner.http.headers.anthropic-version";
        let mut old = Dict::new();
        insert_path(&mut old, API_VERSION, Value::from("2024-01-01"));
        insert_path(&mut old, JUDGE_API_VERSION, Value::from("2024-01-01"));
        let moved = migrate(&mut old, &Dict::new()).unwrap();
        assert_eq!(moved.len(), 2, "{moved:?}");
        assert!(moved.iter().all(|d| d.new == VERSION_HEADER));
        assert_eq!(get_path(&old, version), Some(&Value::from("2024-01-01")));
        assert!(
            get_path(&old, API_VERSION).is_none() && get_path(&old, JUDGE_API_VERSION).is_none()
        );

        // The judge's alone, at the default the planner's had.
        let mut judge = Dict::new();
        insert_path(&mut judge, JUDGE_API_VERSION, Value::from("2023-06-01"));
        assert_eq!(migrate(&mut judge, &Dict::new()).unwrap().len(), 1);
        assert_eq!(get_path(&judge, version), Some(&Value::from("2023-06-01")));

        let mut differ = Dict::new();
        insert_path(&mut differ, JUDGE_API_VERSION, Value::from("2024-01-01"));
        let error = migrate(&mut differ, &Dict::new()).unwrap_err().to_string();
        assert!(
            error.contains(JUDGE_API_VERSION) && error.contains(API_VERSION),
            "{error}"
        );

        let mut both = Dict::new();
        insert_path(&mut both, API_VERSION, Value::from("2024-01-01"));
        insert_path(
            &mut both,
            "planner.http.headers.Anthropic-Version",
            Value::from("x"),
        );
        let error = migrate(&mut both, &Dict::new()).unwrap_err().to_string();
        assert!(
            error.contains(API_VERSION) && error.contains("Anthropic-Version"),
            "{error}"
        );
    }

    /// `strict = false` under `json_schema` becomes `json_schema_nonstrict`; under another
    /// format it had no effect, and says so; beside `json_schema_nonstrict` it is a conflict.
    #[test]
    fn an_old_strict_becomes_the_response_format_it_meant() {
        let format =
            |dict: &Dict, block: &str| get_path(dict, &format!("{block}.response_format")).cloned();
        let mut loose = Dict::new();
        insert_path(&mut loose, STRICT, Value::from(false));
        let moved = migrate(&mut loose, &Dict::new()).unwrap();
        assert_eq!(moved, vec![Deprecation::moved(STRICT, RESPONSE_FORMAT)]);
        assert_eq!(
            format(&loose, "planner.openai"),
            Some(Value::from("json_schema_nonstrict"))
        );
        assert!(get_path(&loose, STRICT).is_none());

        let mut other = Dict::new();
        insert_path(&mut other, STRICT, Value::from(false));
        insert_path(&mut other, RESPONSE_FORMAT, Value::from("guided_json"));
        let moved = migrate(&mut other, &Dict::new()).unwrap();
        assert!(moved[0].to_string().contains("no effect"), "{moved:?}");
        assert_eq!(
            format(&other, "planner.openai"),
            Some(Value::from("guided_json"))
        );

        let mut strict = Dict::new();
        insert_path(&mut strict, STRICT, Value::from(true));
        let moved = migrate(&mut strict, &Dict::new()).unwrap();
        assert_eq!((moved.len(), moved[0].note.as_ref()), (1, None));
        assert_eq!(format(&strict, "planner.openai"), None);

        let mut both = Dict::new();
        insert_path(&mut both, STRICT, Value::from(false));
        insert_path(
            &mut both,
            RESPONSE_FORMAT,
            Value::from("json_schema_nonstrict"),
        );
        let error = migrate(&mut both, &Dict::new()).unwrap_err().to_string();
        assert!(
            error.contains(STRICT) && error.contains(RESPONSE_FORMAT),
            "{error}"
        );
    }

    /// The judge's block inherits the planner's: the format each meant, its own or inherited
    /// strictness with its own or inherited format, is what each reads after the fold.
    #[test]
    fn the_judges_old_strict_keeps_what_it_meant() {
        let judge = "planner.judge.openai";
        let format = |dict: &Dict| get_path(dict, &format!("{judge}.response_format")).cloned();
        // Its own `json_schema` under the planner's `strict = false`: non-strict, as it was.
        let mut own_format = Dict::new();
        insert_path(&mut own_format, STRICT, Value::from(false));
        insert_path(
            &mut own_format,
            &format!("{judge}.response_format"),
            Value::from("json_schema"),
        );
        migrate(&mut own_format, &Dict::new()).unwrap();
        assert_eq!(
            format(&own_format),
            Some(Value::from("json_schema_nonstrict"))
        );
        // Its own `strict = true` under a non-strict planner: strict, no longer inherited.
        let mut own_strict = Dict::new();
        insert_path(&mut own_strict, STRICT, Value::from(false));
        insert_path(
            &mut own_strict,
            &format!("{judge}.strict"),
            Value::from(true),
        );
        let moved = migrate(&mut own_strict, &Dict::new()).unwrap();
        assert_eq!(moved.len(), 2, "{moved:?}");
        assert_eq!(format(&own_strict), Some(Value::from("json_schema")));
        assert!(get_path(&own_strict, &format!("{judge}.strict")).is_none());
        // Nothing of its own: it inherits the planner's new format.
        let mut inherits = Dict::new();
        insert_path(&mut inherits, STRICT, Value::from(false));
        migrate(&mut inherits, &Dict::new()).unwrap();
        assert_eq!(format(&inherits), None);
    }

    /// The old frontier match distance folds into the merge distance when it equals the one in
    /// effect, and is refused, naming both keys, when it does not.
    #[test]
    fn an_old_match_distance_folds_only_when_it_is_the_merge_distance() {
        let mut defaults = Dict::new();
        insert_path(&mut defaults, MERGE_DISTANCE, Value::from(1.0_f32));
        let mut same = Dict::new();
        insert_path(&mut same, MATCH_DISTANCE, Value::from(1));
        let moved = migrate(&mut same, &defaults).unwrap();
        assert_eq!(
            moved,
            vec![Deprecation::moved(MATCH_DISTANCE, MERGE_DISTANCE)]
        );
        assert!(get_path(&same, MATCH_DISTANCE).is_none());
        // Against the file's merge distance, read as the `f32` both are.
        let mut own = Dict::new();
        insert_path(&mut own, MATCH_DISTANCE, Value::from(0.3));
        insert_path(&mut own, MERGE_DISTANCE, Value::from(0.3_f32));
        assert_eq!(migrate(&mut own, &defaults).unwrap().len(), 1);

        let mut differ = Dict::new();
        insert_path(&mut differ, MATCH_DISTANCE, Value::from(2.0));
        let error = migrate(&mut differ, &defaults).unwrap_err().to_string();
        assert!(
            error.contains(MATCH_DISTANCE) && error.contains(MERGE_DISTANCE),
            "{error}"
        );
        // Another service's load does not read it.
        let mut other = Dict::new();
        insert_path(&mut other, MATCH_DISTANCE, Value::from(2.0));
        assert!(migrate(&mut other, &Dict::new()).unwrap().is_empty());
    }

    /// OpenEQA's two prompt files, under its names in one directory, become that directory;
    /// other files are refused naming both keys.
    #[test]
    fn old_judge_prompt_files_become_their_directory_or_an_error() {
        let old = |single: &str, extra: &str| {
            let mut dict = Dict::new();
            insert_path(&mut dict, PROMPT_FILE, Value::from(single));
            insert_path(&mut dict, PROMPT_EXTRA, Value::from(extra));
            dict
        };
        let mut file = old(
            "open-eqa/prompts/mmbench.txt",
            "open-eqa/prompts/mmbench-extra.txt",
        );
        let moved = migrate(&mut file, &Dict::new()).unwrap();
        assert_eq!(moved.len(), 2, "{moved:?}");
        assert_eq!(
            get_path(&file, PROMPTS_DIR),
            Some(&Value::from("open-eqa/prompts"))
        );
        assert!(get_path(&file, PROMPT_FILE).is_none() && get_path(&file, PROMPT_EXTRA).is_none());
        let mut here = old("mmbench.txt", "mmbench-extra.txt");
        migrate(&mut here, &Dict::new()).unwrap();
        assert_eq!(get_path(&here, PROMPTS_DIR), Some(&Value::from(".")));

        for (single, extra) in [
            ("a/mmbench.txt", "b/mmbench-extra.txt"),
            ("a/single.txt", "a/mmbench-extra.txt"),
        ] {
            let error = migrate(&mut old(single, extra), &Dict::new())
                .unwrap_err()
                .to_string();
            assert!(
                error.contains(PROMPT_FILE) && error.contains(PROMPT_EXTRA),
                "{error}"
            );
        }
        let mut alone = Dict::new();
        insert_path(&mut alone, PROMPT_FILE, Value::from("a/mmbench.txt"));
        assert!(migrate(&mut alone, &Dict::new()).is_err());
    }
}
