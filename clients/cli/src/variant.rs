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
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The flag's names are the ones results are labelled with, so a label reads as the flag
    /// that made it.
    #[test]
    fn every_variant_has_its_own_proto_value_named_as_results_name_it() {
        let names: Vec<String> = VariantArg::value_variants()
            .iter()
            .filter_map(|v| v.to_possible_value())
            .map(|v| v.get_name().to_owned())
            .collect();
        assert_eq!(
            names,
            ["full", "sg", "vis", "no-enrich", "curr-view", "map-first"]
        );
        for (variant, name) in VariantArg::value_variants().iter().zip(&names) {
            assert_eq!(
                grapheqa_eval::benchmark::variant_name(variant.proto()),
                name
            );
        }
        let mut values: Vec<i32> = VariantArg::value_variants()
            .iter()
            .map(|v| v.proto().into())
            .collect();
        values.dedup();
        assert_eq!(values.len(), 6);
        assert!(!values.contains(&Variant::Unspecified.into()));
    }
}
