//! The configuration of every service, each from its own table of one file, and the effective
//! configuration `grapheqa config` prints.

use std::path::Path;

use anyhow::Context as _;
use grapheqa_mapping::MappingConfig;
use grapheqa_memory::MemoryConfig;
use grapheqa_orchestrator::OrchestratorConfig;
use grapheqa_perception::PerceptionConfig;
use grapheqa_planner::PlannerConfig;
use grapheqa_runtime::{ServiceConfig, config::load_reporting};
use grapheqa_sim::SimConfig;

/// The configuration of every service, each from its own table of one file.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct StackConfig {
    pub mapping: MappingConfig,
    pub memory: MemoryConfig,
    pub planner: PlannerConfig,
    pub sim: SimConfig,
    pub orchestrator: OrchestratorConfig,
    /// The perception service, started only when set (`grapheqa ask --perception`): its
    /// config needs a model and a class list, which the other services' users do not have.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub perception: Option<PerceptionConfig>,
}

/// What `grapheqa config` prints: the configuration in effect and what its file should change.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Effective {
    /// Every service's table with the file, the environment and inheritance resolved, as a
    /// TOML file that means the same.
    pub toml: String,
    /// One line per deprecated key the file uses and per key that newly inherits, once each.
    pub warnings: Vec<String>,
}

/// Loads `C`, adding its warnings to `warnings` unless one is there already (a key that moved
/// between two services is reported by both).
fn load_one<C: ServiceConfig>(
    file: Option<&Path>,
    warnings: &mut Vec<String>,
) -> anyhow::Result<C> {
    let loaded = load_reporting::<C>(file)
        .with_context(|| format!("loading the [{}] configuration", C::SECTION))?;
    let lines = (loaded.deprecations.iter().map(ToString::to_string))
        .chain(loaded.inherited.iter().map(ToString::to_string));
    for line in lines {
        if !warnings.contains(&line) {
            warnings.push(line);
        }
    }
    Ok(loaded.config)
}

/// Whether `[perception]` is configured: a table in `file` or a `GRAPHEQA_PERCEPTION__` variable.
fn has_perception(file: Option<&Path>) -> anyhow::Result<bool> {
    let in_env = std::env::vars_os()
        .any(|(key, _)| key.to_string_lossy().starts_with("GRAPHEQA_PERCEPTION__"));
    let in_file = match file {
        Some(path) => std::fs::read_to_string(path)
            .with_context(|| format!("reading {}", path.display()))?
            .parse::<toml::Table>()
            .is_ok_and(|tables| tables.contains_key("perception")),
        None => false,
    };
    Ok(in_env || in_file)
}

/// Floats in the fewest digits of the `f32` they were read into (`0.2`, not
/// `0.20000000298023224`), when they are one.
fn shortest_floats(value: &mut toml::Value) {
    match value {
        toml::Value::Float(f) => {
            let narrow = *f as f32;
            if f64::from(narrow) == *f {
                *f = narrow.to_string().parse().unwrap_or(*f);
            }
        }
        toml::Value::Array(items) => items.iter_mut().for_each(shortest_floats),
        toml::Value::Table(table) => table.iter_mut().for_each(|(_, v)| shortest_floats(v)),
        _ => {}
    }
}

impl StackConfig {
    /// Every table but `[perception]` from `file` (none: the defaults) and the environment;
    /// logs a warning per deprecated or newly inherited key, once.
    pub fn load(file: Option<&Path>) -> anyhow::Result<Self> {
        let (config, warnings) = Self::load_reporting(file, false)?;
        for warning in warnings {
            tracing::warn!("{warning}");
        }
        Ok(config)
    }

    /// As [`Self::load`], returning the warnings; with `perception`, `[perception]` too.
    fn load_reporting(
        file: Option<&Path>,
        perception: bool,
    ) -> anyhow::Result<(Self, Vec<String>)> {
        let mut warnings = Vec::new();
        let config = Self {
            mapping: load_one(file, &mut warnings)?,
            memory: load_one(file, &mut warnings)?,
            planner: load_one(file, &mut warnings)?,
            sim: load_one(file, &mut warnings)?,
            orchestrator: load_one(file, &mut warnings)?,
            perception: match perception {
                true => Some(load_one(file, &mut warnings)?),
                false => None,
            },
        };
        config.check()?;
        Ok((config, warnings))
    }

    /// The configuration in effect for `file` (none: the defaults) and the environment, every
    /// service's table with inheritance resolved, `[perception]` when the file or the
    /// environment configures it; and the file's warnings.
    pub fn effective(file: Option<&Path>) -> anyhow::Result<Effective> {
        let (config, warnings) = Self::load_reporting(file, has_perception(file)?)?;
        let mut tables = toml::Table::try_from(&config).context("writing the configuration")?;
        // `[world]` is one table for mapping and memory, not a key of either.
        for service in ["memory", "mapping"] {
            if let Some(world) = tables
                .get_mut(service)
                .and_then(toml::Value::as_table_mut)
                .and_then(|table| table.remove("world"))
            {
                tables.insert("world".into(), world);
            }
        }
        let mut value = toml::Value::Table(tables);
        shortest_floats(&mut value);
        let toml = toml::to_string(&value).context("writing the configuration")?;
        Ok(Effective { toml, warnings })
    }

    /// Checks what two services must agree on: the episode's K fits in the frames memory keeps
    /// pixels of (each service alone cannot know).
    pub fn check(&self) -> anyhow::Result<()> {
        let (k, budget) = (
            self.orchestrator.episode.top_k as usize,
            self.memory.buffer.pixel_budget_frames,
        );
        anyhow::ensure!(
            k <= budget,
            "configuration key `orchestrator.episode.top_k` is {k}, but memory keeps the pixels \
             of at most `memory.buffer.pixel_budget_frames` = {budget} frames"
        );
        Ok(())
    }
}
