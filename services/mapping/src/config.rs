//! The `[mapping]` table of the config file: every parameter of the mapping service.

use grapheqa_core::WorldExtent;
use grapheqa_runtime::{ConfigError, ServerConfig, ServiceConfig};
use serde::{Deserialize, Serialize};

/// Configuration of the mapping service (`[mapping]`). Every parameter has its unit in its
/// name; the defaults follow the paper's reference setup (DESIGN.md, "Reference facts").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct MappingConfig {
    /// `[mapping.server]`: listen address (default `0.0.0.0:50051`), over `[server]`.
    #[schemars(extend("x-inherits" = "server"))]
    pub server: ServerConfig,
    /// Depth readings outside `[nearest, farthest]` are ignored by the TSDF and by the objects
    /// stage alike (one range the map trusts), metres. Default [0.1, 6.0] (a large room;
    /// farther, depth gets noisy).
    pub depth_range_m: [f32; 2],
    /// `[mapping.tsdf]`: voxel grid and depth integration.
    pub tsdf: TsdfConfig,
    /// `[mapping.occupancy]`: the 2D map and the robot's footprint.
    pub occupancy: OccupancyConfig,
    /// `[mapping.frontiers]`: frontier detection and clustering.
    pub frontiers: FrontierConfig,
    /// `[mapping.paths]`: path planning.
    pub paths: PathConfig,
    /// `[mapping.sessions]`: how many maps, how long (default 64, 30 min idle; over
    /// `[sessions]`), how big.
    #[schemars(extend("x-inherits" = "sessions"))]
    pub sessions: SessionConfig,
    /// `[mapping.scene_graph]`: objects, regions, rooms and enrichment (issue #5).
    pub scene_graph: grapheqa_scene_graph::SceneGraphConfig,
    /// The file's `[world]`: frames whose camera or agent is outside `±half_extent_m` (default
    /// 500 m) on any axis, and path targets outside it, are refused (as memory refuses them).
    #[schemars(skip)]
    pub world: WorldExtent,
}

/// Voxel grid and projective integration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct TsdfConfig {
    /// Voxel edge, metres. Default 0.1: the reference's TSDF and frontier grid size, so one voxel
    /// column is one occupancy cell; 8x fewer voxels than 0.05 m keeps a 640x480 frame well
    /// inside the 10 ms budget on 2 cores, and house objects (>= 0.3 m) still span 3+ voxels.
    pub voxel_size_m: f32,
    /// Truncation distance, metres (reference 0.3-0.5). Default 0.3 = 3 voxels.
    pub truncation_m: f32,
    /// Voxel weights saturate here so the map can still change. Default 100.
    pub max_weight: f32,
}

/// The 2D occupancy map derived from the TSDF (cell size = voxel size).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct OccupancyConfig {
    /// Surfaces between these heights above the floor are obstacles, metres: lower is floor
    /// (rugs, thresholds, one TSDF voxel of floor noise), higher does not block the robot.
    /// Default [0.2, 1.6] (camera at 1.5 m).
    pub obstacle_height_range_m: [f32; 2],
    /// Clearance the robot needs from occupied cells, metres. Default 0.25 (paper's robot).
    pub robot_radius_m: f32,
}

/// Frontier detection and clustering.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct FrontierConfig {
    /// A navigable cell is a frontier cell with at least this many unexplored 8-neighbours.
    /// Default 2 (reference 2-3).
    pub min_unexplored_neighbours: u8,
    /// Connected frontier pieces with fewer cells are noise. Default 3.
    pub min_cells: usize,
    /// A connected frontier longer than this is split so that every cell is within this radius
    /// of its cluster's centre, metres. Default 1.0.
    pub cluster_radius_m: f32,
    /// Frontiers closer than this to a larger kept one are dropped, metres (reference 1.0).
    /// Kept frontiers are therefore this far apart, and a new one within it of an old one
    /// keeps the old id.
    pub merge_distance_m: f32,
    /// Frontiers nearer the agent than the first or farther than the second are dropped,
    /// metres (reference [1.0, 10.0]).
    pub agent_distance_range_m: [f32; 2],
    /// At most this many frontiers, largest first (reference samples 10).
    pub max_count: usize,
    /// Unexplored area behind a frontier is counted within this radius of it, metres. Default 2.0.
    pub area_radius_m: f32,
}

/// Path planning on the navigable grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct PathConfig {
    /// Spacing of the returned poses along the path, metres (paper: 0.2).
    pub pose_spacing_m: f32,
    /// Paths to objects (and to points that are not navigable) stop within this distance of the
    /// target's footprint with a line of sight to it, metres. Default 1.0.
    pub view_distance_m: f32,
    /// Footprint radius of a point target that is not navigable (a point on an object), metres:
    /// occupied cells this close to it are the object itself. Default 0.4.
    pub point_target_radius_m: f32,
}

/// Session bookkeeping: the keys of [`grapheqa_core::SessionSettings`] (over `[sessions]`) and
/// a map's memory budget.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct SessionConfig {
    /// Maps held at once; a new session beyond this is refused. Default 64.
    pub max_sessions: usize,
    /// Maps one client (bearer token) may hold at once, so one cannot lock the others out;
    /// unset, all of `max_sessions`. Without auth every caller is the same client.
    pub max_sessions_per_client: Option<usize>,
    /// A session untouched this long is deleted, seconds. Default 1800 (a long episode's pause).
    pub idle_expiry_s: u64,
    /// Memory one session may use, MiB: its TSDF blocks and its 2D grids (with what the
    /// per-frame and layout stages allocate per cell); frames that would exceed it, and renders
    /// that would, are refused with RESOURCE_EXHAUSTED. Default 512 (a 10-room house at 0.1 m
    /// needs about 20).
    pub max_memory_mib: usize,
}

impl Default for MappingConfig {
    fn default() -> Self {
        Self {
            server: ServerConfig::on_port(50051),
            depth_range_m: grapheqa_scene_graph::DEPTH_RANGE_M,
            tsdf: TsdfConfig::default(),
            occupancy: OccupancyConfig::default(),
            frontiers: FrontierConfig::default(),
            paths: PathConfig::default(),
            sessions: SessionConfig::default(),
            scene_graph: grapheqa_scene_graph::SceneGraphConfig::default(),
            world: WorldExtent::default(),
        }
    }
}

impl Default for TsdfConfig {
    fn default() -> Self {
        Self {
            voxel_size_m: 0.1,
            truncation_m: 0.3,
            max_weight: 100.0,
        }
    }
}

impl Default for OccupancyConfig {
    fn default() -> Self {
        Self {
            obstacle_height_range_m: [0.2, 1.6],
            robot_radius_m: 0.25,
        }
    }
}

impl Default for FrontierConfig {
    fn default() -> Self {
        Self {
            min_unexplored_neighbours: 2,
            min_cells: 3,
            cluster_radius_m: 1.0,
            merge_distance_m: 1.0,
            agent_distance_range_m: [1.0, 10.0],
            max_count: 10,
            area_radius_m: 2.0,
        }
    }
}

impl Default for PathConfig {
    fn default() -> Self {
        Self {
            pose_spacing_m: 0.2,
            view_distance_m: 1.0,
            point_target_radius_m: 0.4,
        }
    }
}

impl Default for SessionConfig {
    fn default() -> Self {
        Self {
            max_sessions: 64,
            max_sessions_per_client: None,
            idle_expiry_s: 1800,
            max_memory_mib: 512,
        }
    }
}

impl SessionConfig {
    /// The session limits, as every stateful service has them.
    pub fn settings(&self) -> grapheqa_core::SessionSettings {
        grapheqa_core::SessionSettings {
            max_sessions: self.max_sessions,
            max_sessions_per_client: self.max_sessions_per_client,
            idle_expiry_s: self.idle_expiry_s,
        }
    }
}

impl ServiceConfig for MappingConfig {
    const SECTION: &'static str = "mapping";
    const INHERITS: &'static [(&'static str, &'static str)] = &[
        ("server", "server"),
        ("sessions", "sessions"),
        ("world", "world"),
    ];

    fn validate(&self) -> Result<(), ConfigError> {
        self.server.validate(Self::SECTION)?;
        if let Err(message) = self.world.validate() {
            return Err(ConfigError::Invalid {
                key: "world.half_extent_m".into(),
                message,
            });
        }
        if let Err(error) = self.scene_graph.validate() {
            return Err(invalid("scene_graph", &error.to_string()));
        }
        let positive = [
            ("tsdf.voxel_size_m", self.tsdf.voxel_size_m),
            ("tsdf.truncation_m", self.tsdf.truncation_m),
            ("depth_range_m", self.depth_range_m[1]),
            ("tsdf.max_weight", self.tsdf.max_weight),
            (
                "occupancy.obstacle_height_range_m",
                self.occupancy.obstacle_height_range_m[1],
            ),
            (
                "frontiers.cluster_radius_m",
                self.frontiers.cluster_radius_m,
            ),
            ("paths.pose_spacing_m", self.paths.pose_spacing_m),
            ("paths.view_distance_m", self.paths.view_distance_m),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(invalid(name, "must be a positive number"));
            }
        }
        let [nearest_m, farthest_m] = self.depth_range_m;
        if !(nearest_m >= 0.0 && nearest_m < farthest_m) {
            return Err(invalid(
                "depth_range_m",
                &format!(
                    "must be [nearest, farthest] with 0 <= nearest < farthest, got [{nearest_m}, {farthest_m}]"
                ),
            ));
        }
        if self.occupancy.robot_radius_m < 0.0 {
            return Err(invalid("occupancy.robot_radius_m", "must be >= 0"));
        }
        let [lowest_m, highest_m] = self.occupancy.obstacle_height_range_m;
        if !(lowest_m.is_finite() && highest_m.is_finite() && lowest_m < highest_m) {
            return Err(invalid(
                "occupancy.obstacle_height_range_m",
                &format!(
                    "must be [lowest, highest] with lowest < highest, got [{lowest_m}, {highest_m}]"
                ),
            ));
        }
        let [nearest_m, farthest_m] = self.frontiers.agent_distance_range_m;
        if nearest_m > farthest_m || nearest_m.is_nan() || farthest_m.is_nan() {
            return Err(invalid(
                "frontiers.agent_distance_range_m",
                &format!(
                    "must be [nearest, farthest] with nearest <= farthest, got [{nearest_m}, {farthest_m}]"
                ),
            ));
        }
        if let Err((key, message)) = self.sessions.settings().check() {
            return Err(invalid(&format!("sessions.{key}"), &message));
        }
        if self.sessions.max_memory_mib == 0 {
            return Err(invalid("sessions.max_memory_mib", "must be at least 1"));
        }
        Ok(())
    }
}

fn invalid(field: &str, reason: &str) -> ConfigError {
    ConfigError::Invalid {
        key: format!("{}.{field}", MappingConfig::SECTION),
        message: reason.to_owned(),
    }
}
