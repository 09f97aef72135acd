//! The configuration of every service, each from its own table of one file.

use std::path::Path;

use grapheqa_mapping::MappingConfig;
use grapheqa_memory::MemoryConfig;
use grapheqa_orchestrator::OrchestratorConfig;
use grapheqa_perception::PerceptionConfig;
use grapheqa_planner::PlannerConfig;
use grapheqa_sim::SimConfig;

use crate::wiring;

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

impl StackConfig {
    /// Every table but `[perception]` from `file` (none: the defaults) and the environment.
    pub fn load(file: Option<&Path>) -> anyhow::Result<Self> {
        let config = Self {
            mapping: wiring::load(file)?,
            memory: wiring::load(file)?,
            planner: wiring::load(file)?,
            sim: wiring::load(file)?,
            orchestrator: wiring::load(file)?,
            perception: None,
        };
        config.check()?;
        Ok(config)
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
            "configuration key `orchestrator.episode.top_k` is {k}, but memory keeps the pixels              of at most `memory.buffer.pixel_budget_frames` = {budget} frames"
        );
        Ok(())
    }
}
