//! `docs/configuration.md`: every key of the one config file with its default and doc line,
//! generated from the config types (their JSON Schema and their `Default`), never by hand.

use grapheqa_mapping::MappingConfig;
use grapheqa_memory::MemoryConfig;
use grapheqa_orchestrator::OrchestratorConfig;
use grapheqa_perception::PerceptionConfig;
use grapheqa_planner::PlannerConfig;
use grapheqa_runtime::{
    ServiceConfig,
    config::{
        FOLDED_KEYS, MOVED_KEYS, SHARED_TABLES, SharedTables,
        reference::{KeyDoc, keys},
    },
};
use grapheqa_sim::SimConfig;

/// The command that regenerates `docs/configuration.md`.
pub const REGENERATE: &str =
    "GRAPHEQA_UPDATE_REFERENCE=1 cargo test -p grapheqa-stack --test configuration";

fn section<C: ServiceConfig>() -> (&'static str, Vec<KeyDoc>) {
    (C::SECTION, keys(C::SECTION, &C::default()))
}

/// Every table's rows: the shared top-level tables first (`[server]`, `[client]`, ...), then
/// each service's.
pub fn tables() -> Vec<(&'static str, Vec<KeyDoc>)> {
    let shared = keys("", &SharedTables::reference_defaults());
    let mut tables: Vec<(&'static str, Vec<KeyDoc>)> = SHARED_TABLES
        .iter()
        .map(|&table| {
            let rows = shared
                .iter()
                .filter(|row| row.key.split('.').next() == Some(table))
                .cloned()
                .collect();
            (table, rows)
        })
        .collect();
    tables.extend([
        section::<MappingConfig>(),
        section::<MemoryConfig>(),
        section::<PlannerConfig>(),
        section::<OrchestratorConfig>(),
        section::<SimConfig>(),
        section::<PerceptionConfig>(),
    ]);
    tables
}

/// The number of keys one can set, per table (rows that stand for an inherited table are not
/// keys).
pub fn key_counts() -> Vec<(&'static str, usize)> {
    tables()
        .into_iter()
        .map(|(name, rows)| (name, rows.iter().filter(|r| r.is_key()).count()))
        .collect()
}

fn cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// The reference as Markdown.
pub fn markdown() -> String {
    let counts = key_counts();
    let total: usize = counts.iter().map(|(_, n)| n).sum();
    let mut out = format!(
        "<!-- Generated from the config types; do not edit. Regenerate with:\n     {REGENERATE} -->\n\n\
         # Configuration reference\n\n\
         One TOML file (`--config FILE` or `GRAPHEQA_CONFIG`) configures every service, each from \
         its own table; environment variables `GRAPHEQA_<TABLE>__<KEY>` (`__` between nested \
         keys) override the file. The top-level `[server]`, `[client]`, `[sessions]`, `[onnx]` \
         and `[world]` are shared: a row ending in `.*` is a table that inherits one key by key \
         (each key it leaves unset comes from the table it names, whose keys are listed once, \
         there), such as every `[<service>.server]` over `[server]`, every \
         `[orchestrator.clients.<service>]` over `[client]` and the judge's model blocks over \
         the planner's; its default column holds the defaults of its own that differ. \
         `GRAPHEQA_SERVER__...` (and so on) set the shared tables, below each service's own. \
         Unknown keys are errors. `grapheqa config` prints the configuration in effect, \
         `grapheqa config --reference` this page.\n\n\
         {total} keys. An empty default is unset.\n\n"
    );
    for (name, rows) in tables() {
        out.push_str(&format!(
            "## `[{name}]`\n\n| key | default | |\n|---|---|---|\n"
        ));
        for row in rows {
            let default = row.default.as_deref().map(|d| format!("`{}`", cell(d)));
            out.push_str(&format!(
                "| `{}` | {} | {} |\n",
                row.key,
                default.unwrap_or_default(),
                cell(&row.doc)
            ));
        }
        out.push('\n');
    }
    out.push_str(
        "## Deprecated keys\n\nThese still work for one release, with a warning naming the new \
         key; a file that sets both is an error.\n\n| old | new |\n|---|---|\n",
    );
    for (old, new) in MOVED_KEYS {
        out.push_str(&format!("| `{old}` | `{new}` |\n"));
    }
    for (old, new, how) in FOLDED_KEYS {
        out.push_str(&format!("| `{old}` | `{new}`, {} |\n", cell(how)));
    }
    out
}
