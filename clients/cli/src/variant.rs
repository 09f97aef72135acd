//! `--variant`: which GraphEQA variant runs the loop, so `ask`, `demo` and `eval` compare the
//! paper's method with its baselines and ablations (orchestrator.proto `Variant`).

use clap::ValueEnum;
use grapheqa_proto::v1::Variant;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum VariantArg {
    /// GraphEQA: the scene graph, the top-K task-relevant frames and the current view.
    Full,
    /// GraphEQA-SG: the scene graph only, no images.
    Sg,
    /// GraphEQA-Vis: images only, no scene graph; the agent walks to random frontiers.
    Vis,
    /// GraphEQA-NoEnrich: no frontier–object edges in the scene graph.
    NoEnrich,
    /// GraphEQA-CurrView: the current view only, no top-K frames.
    CurrView,
    /// SayPlanVision-like: map the whole house first, then plan on the full graph.
    MapFirst,
}

impl VariantArg {
    pub(crate) fn proto(self) -> Variant {
        match self {
            Self::Full => Variant::Full,
            Self::Sg => Variant::SceneGraphOnly,
            Self::Vis => Variant::VisionOnly,
            Self::NoEnrich => Variant::NoEnrichment,
            Self::CurrView => Variant::CurrentView,
            Self::MapFirst => Variant::MapFirst,
        }
    }

    /// The name on the command line (`no-enrich`), for result labels.
    pub(crate) fn name(self) -> String {
        self.to_possible_value()
            .map(|value| value.get_name().to_owned())
            .unwrap_or_default()
    }
}

/// The `LoopOverrides.variant` value for an optional `--variant`; unset keeps the server's
/// default, the full method.
pub(crate) fn override_value(variant: Option<VariantArg>) -> Option<i32> {
    variant.map(|v| v.proto().into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_variant_has_a_clear_name_and_its_own_proto_value() {
        let names: Vec<String> = VariantArg::value_variants()
            .iter()
            .map(|v| v.name())
            .collect();
        assert_eq!(
            names,
            ["full", "sg", "vis", "no-enrich", "curr-view", "map-first"]
        );
        let mut values: Vec<i32> = VariantArg::value_variants()
            .iter()
            .map(|v| v.proto().into())
            .collect();
        values.dedup();
        assert_eq!(values.len(), 6);
        assert!(!values.contains(&Variant::Unspecified.into()));
        assert_eq!(override_value(None), None);
        assert_eq!(
            override_value(Some(VariantArg::MapFirst)),
            Some(Variant::MapFirst.into())
        );
    }
}
