//! Every parameter of the scene-graph stages, with its unit and default. The mapping service
//! embeds this as its `[mapping.scene_graph]` table.

use serde::{Deserialize, Serialize};

use crate::SceneGraphError;

/// The depth readings a map trusts by default, `[nearest, farthest]` metres: beyond 6 m depth
/// gets noisy (a large room). The mapping service's `depth_range_m` sets it for the TSDF and the
/// objects stage alike.
pub const DEPTH_RANGE_M: [f32; 2] = [0.1, 6.0];

/// Scene-graph parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct SceneGraphConfig {
    /// Voxel edge of an object's point set, metres.
    pub object_voxel_size_m: f32,
    /// Back-project every n-th pixel of a segment in each direction.
    pub object_pixel_stride: u32,
    /// A segment with fewer back-projected points than this is ignored.
    pub object_min_segment_points: u32,
    /// Boxes are grown by this much on every side before overlap tests, metres.
    pub object_box_margin_m: f32,
    /// Same-label association: intersection of the grown boxes over the smaller box's volume.
    pub object_association_overlap: f32,
    /// Association across labels (label noise): the fraction of a segment's voxels that must
    /// lie within one voxel of the object's.
    pub object_relabel_overlap: f32,
    /// Two same-label objects whose grown boxes overlap this much (over the smaller) merge.
    pub object_merge_overlap: f32,
    /// Objects with fewer voxels than this are left out of the graph as too small.
    pub object_min_voxels: u32,
    /// Objects seen in fewer frames than this are left out of the graph (one mislabelled
    /// segment should not become an object).
    pub object_min_observations: u32,
    /// Labels that are structure, not objects.
    pub object_ignored_labels: Vec<String>,
    /// Object points outside these heights relative to the session's floor are ignored,
    /// metres: lower is the storey below (seen down a stairwell), higher the storey above.
    /// Default [-0.3, 2.9] (the floor band with one voxel of noise; above a 2.6 m ceiling,
    /// below the next storey's floor).
    pub object_height_range_m: [f32; 2],
    /// A segment whose voxels lie this much (fraction within one voxel) on voxels seen as
    /// structure is a wall, floor or ceiling the segmenter mislabelled, and is no object.
    pub object_structure_overlap: f32,
    /// Spacing of regions along the free-space skeleton, metres.
    pub region_spacing_m: f32,
    /// Skeleton cells with less clearance than this carry no region, metres.
    pub region_min_clearance_m: f32,
    /// The room sweep's clearance thresholds, `[lowest, highest, step]` metres (Hydra's
    /// [0.5, 1.2, 0.1]).
    pub room_clearance_sweep_m: [f32; 3],
    /// A thresholded free-space component smaller than this seeds no room, square metres.
    pub room_min_seed_area_m2: f32,
    /// j: each frontier links to its j nearest objects (0 = every object within the distance).
    pub frontier_object_count: u32,
    /// d: frontier–object links only within this floor distance, metres.
    pub frontier_object_distance_m: f32,
    /// The mapping service recomputes places and rooms on the first frame and every this many
    /// frames after; snapshots in between reuse the last layout (Hydra's lower rate).
    pub layout_period_frames: u32,
}

impl Default for SceneGraphConfig {
    fn default() -> Self {
        Self {
            object_voxel_size_m: 0.05,
            object_pixel_stride: 2,
            object_min_segment_points: 20,
            object_box_margin_m: 0.1,
            object_association_overlap: 0.15,
            object_relabel_overlap: 0.6,
            object_merge_overlap: 0.4,
            object_min_voxels: 8,
            object_min_observations: 2,
            object_ignored_labels: ["wall", "floor", "ceiling", "stairs"]
                .map(String::from)
                .to_vec(),
            object_height_range_m: [-0.3, 2.9],
            object_structure_overlap: 0.8,
            region_spacing_m: 1.5,
            region_min_clearance_m: 0.2,
            room_clearance_sweep_m: [0.5, 1.2, 0.1],
            room_min_seed_area_m2: 0.5,
            frontier_object_count: 3,
            frontier_object_distance_m: 2.0,
            layout_period_frames: 5,
        }
    }
}

impl SceneGraphConfig {
    /// Refuses values that parse but make no sense, naming the key.
    pub fn validate(&self) -> Result<(), SceneGraphError> {
        let positive = [
            ("object_voxel_size_m", self.object_voxel_size_m),
            ("region_spacing_m", self.region_spacing_m),
            ("room_clearance_sweep_m", self.room_clearance_sweep_m[0]),
            ("room_clearance_sweep_m", self.room_clearance_sweep_m[2]),
        ];
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(SceneGraphError::invalid(
                    field,
                    format!("must be positive, got {value}"),
                ));
            }
        }
        let fractions = [
            (
                "object_association_overlap",
                self.object_association_overlap,
            ),
            ("object_relabel_overlap", self.object_relabel_overlap),
            ("object_merge_overlap", self.object_merge_overlap),
            ("object_structure_overlap", self.object_structure_overlap),
        ];
        for (field, value) in fractions {
            if !(0.0..=1.0).contains(&value) {
                return Err(SceneGraphError::invalid(
                    field,
                    format!("must be in 0..=1, got {value}"),
                ));
            }
        }
        let [lowest_m, highest_m] = self.object_height_range_m;
        if !(lowest_m.is_finite() && highest_m.is_finite() && lowest_m < highest_m) {
            return Err(SceneGraphError::invalid(
                "object_height_range_m",
                format!(
                    "must be [lowest, highest], finite, lowest < highest, got [{lowest_m}, {highest_m}]"
                ),
            ));
        }
        let [lowest_m, highest_m, step_m] = self.room_clearance_sweep_m;
        if lowest_m > highest_m || highest_m.is_nan() {
            return Err(SceneGraphError::invalid(
                "room_clearance_sweep_m",
                format!(
                    "must be [lowest, highest, step] with lowest <= highest, got \
                     [{lowest_m}, {highest_m}, {step_m}]"
                ),
            ));
        }
        if self.object_pixel_stride == 0 {
            return Err(SceneGraphError::invalid(
                "object_pixel_stride",
                "must be at least 1",
            ));
        }
        let non_negative = [
            ("object_box_margin_m", self.object_box_margin_m),
            ("region_min_clearance_m", self.region_min_clearance_m),
            ("room_min_seed_area_m2", self.room_min_seed_area_m2),
            (
                "frontier_object_distance_m",
                self.frontier_object_distance_m,
            ),
        ];
        for (field, value) in non_negative {
            if !(value.is_finite() && value >= 0.0) {
                return Err(SceneGraphError::invalid(
                    field,
                    format!("must be finite and not negative, got {value}"),
                ));
            }
        }
        Ok(())
    }

    /// The sweep's clearance thresholds, lowest first.
    pub(crate) fn room_thresholds_m(&self) -> Vec<f32> {
        let [lowest_m, highest_m, step_m] = self.room_clearance_sweep_m;
        let steps = ((highest_m - lowest_m) / step_m + 1e-3).floor() as usize;
        (0..=steps).map(|i| lowest_m + i as f32 * step_m).collect()
    }
}
