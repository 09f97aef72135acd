//! The paper's baselines and ablations as loop options (Section 4, Table 1), so one runner
//! compares them: which evidence the planner is given, who chooses where the agent goes, and
//! whether the house is mapped before the first planning step.

use grapheqa_proto::v1::{RunEpisodeRequest, Variant};

/// Who chooses the agent's next target.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Exploration {
    /// The planner's first reachable step (GraphEQA).
    Planner,
    /// A random reachable frontier, whatever the planner says (GraphEQA-Vis: the planner sees
    /// no graph, so it has no node to choose).
    RandomFrontier,
}

/// What a variant changes in the loop; the full method has every input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct LoopInputs {
    /// The scene graph and its prompt form go to the planner (and rooms are labelled for it).
    pub scene_graph: bool,
    /// The top-K task-relevant frames go to the planner.
    pub top_k_frames: bool,
    /// The current view goes to the planner.
    pub current_view: bool,
    /// Frontiers carry their frontier–object edges (the enrichment of paper Section 3.2).
    pub frontier_object_edges: bool,
    pub exploration: Exploration,
    /// Walk to every reachable frontier before the first planning step (SayPlanVision-like).
    pub map_first: bool,
}

impl LoopInputs {
    pub(crate) fn of(variant: Variant) -> Self {
        let full = Self {
            scene_graph: true,
            top_k_frames: true,
            current_view: true,
            frontier_object_edges: true,
            exploration: Exploration::Planner,
            map_first: false,
        };
        match variant {
            Variant::Unspecified | Variant::Full => full,
            Variant::SceneGraphOnly => Self {
                top_k_frames: false,
                current_view: false,
                ..full
            },
            Variant::VisionOnly => Self {
                scene_graph: false,
                exploration: Exploration::RandomFrontier,
                ..full
            },
            Variant::NoEnrichment => Self {
                frontier_object_edges: false,
                ..full
            },
            Variant::CurrentView => Self {
                top_k_frames: false,
                ..full
            },
            Variant::MapFirst => Self {
                map_first: true,
                ..full
            },
        }
    }

    /// Whether the planner gets any image.
    pub(crate) fn images(&self) -> bool {
        self.top_k_frames || self.current_view
    }
}

/// The request's variant; unset (or `VARIANT_UNSPECIFIED`) is the full method. On error returns
/// the message for `InvalidArgument`, naming the field.
pub(crate) fn requested_variant(request: &RunEpisodeRequest) -> Result<Variant, String> {
    let Some(value) = request.overrides.as_ref().and_then(|o| o.variant) else {
        return Ok(Variant::Full);
    };
    match Variant::try_from(value) {
        Ok(Variant::Unspecified) => Ok(Variant::Full),
        Ok(variant) => Ok(variant),
        Err(_) => Err(format!(
            "overrides.variant: unknown value {value}; known: {}",
            known_names().join(", ")
        )),
    }
}

fn known_names() -> Vec<&'static str> {
    (1..)
        .map_while(|value| Variant::try_from(value).ok())
        .map(|variant| variant.as_str_name())
        .collect()
}

#[cfg(test)]
mod tests {
    use grapheqa_proto::v1::LoopOverrides;

    use super::*;

    fn with_variant(variant: Option<i32>) -> RunEpisodeRequest {
        RunEpisodeRequest {
            overrides: Some(LoopOverrides {
                variant,
                ..Default::default()
            }),
            ..Default::default()
        }
    }

    #[test]
    fn unset_and_unspecified_are_the_full_method() {
        assert_eq!(
            requested_variant(&RunEpisodeRequest::default()),
            Ok(Variant::Full)
        );
        assert_eq!(requested_variant(&with_variant(None)), Ok(Variant::Full));
        assert_eq!(requested_variant(&with_variant(Some(0))), Ok(Variant::Full));
        assert_eq!(
            requested_variant(&with_variant(Some(Variant::MapFirst.into()))),
            Ok(Variant::MapFirst)
        );
    }

    #[test]
    fn an_unknown_variant_names_the_field_and_the_known_values() {
        let error = requested_variant(&with_variant(Some(42))).unwrap_err();
        assert!(
            error.starts_with("overrides.variant: unknown value 42"),
            "{error}"
        );
        assert!(error.contains("VARIANT_FULL"), "{error}");
        assert!(error.contains("VARIANT_MAP_FIRST"), "{error}");
        assert!(!error.contains("UNSPECIFIED"), "{error}");
        assert!(requested_variant(&with_variant(Some(-1))).is_err());
    }

    #[test]
    fn each_variant_removes_what_the_paper_removes() {
        let full = LoopInputs::of(Variant::Full);
        assert!(full.scene_graph && full.top_k_frames && full.current_view);
        assert!(full.frontier_object_edges && !full.map_first);
        assert_eq!(full.exploration, Exploration::Planner);
        assert_eq!(LoopInputs::of(Variant::Unspecified), full);

        let sg = LoopInputs::of(Variant::SceneGraphOnly);
        assert!(sg.scene_graph && !sg.images());

        let vis = LoopInputs::of(Variant::VisionOnly);
        assert!(!vis.scene_graph && vis.top_k_frames && vis.current_view);
        assert_eq!(vis.exploration, Exploration::RandomFrontier);

        let no_enrich = LoopInputs::of(Variant::NoEnrichment);
        assert_eq!(
            no_enrich,
            LoopInputs {
                frontier_object_edges: false,
                ..full
            }
        );

        let current = LoopInputs::of(Variant::CurrentView);
        assert!(!current.top_k_frames && current.current_view && current.scene_graph);

        let map_first = LoopInputs::of(Variant::MapFirst);
        assert_eq!(
            map_first,
            LoopInputs {
                map_first: true,
                ..full
            }
        );
    }
}
