//! Stage 0: sessions. One [`MapSession`] per episode runs the pipeline per frame;
//! [`SessionStore`] holds many, with deletion, idle expiry and a memory bound each.

use std::sync::{Arc, Mutex};
use std::time::Instant;

use glam::{Vec2, Vec3};
use grapheqa_core::{FreeSpaceGrid, FrontierId, SessionError};
use grapheqa_proto::{Caller, v1};
use grapheqa_scene_graph::{FrameView, SceneGraphBuilder, SceneGraphError, ids};

use crate::MappingConfig;
use crate::error::MapError;
use grapheqa_core::BasePose;

use crate::floor::{self, Floor};
use crate::frame::Frame;
use crate::frontiers::{FrontierChanges, FrontierLayer};
use crate::labels::LabelVocabulary;
use crate::occupancy::{OccupancyGrid, OccupancyUpdate};
use crate::paths::{self, Goal, PathOutcome};
use crate::tsdf::{DepthView, IntegrationStats, TsdfLayer};

/// What integrating one frame did and how long it took.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FrameReport {
    pub frame_index: u64,
    /// TSDF integration, milliseconds.
    pub integrate_ms: f64,
    /// Occupancy and frontier update, milliseconds.
    pub update_ms: f64,
    pub integration: IntegrationStats,
    pub occupancy: OccupancyUpdate,
    pub frontiers: FrontierChanges,
    pub blocks: usize,
    pub frontier_count: usize,
}

/// A path target, resolved by the session.
#[derive(Debug, Clone, PartialEq)]
pub enum PathTarget {
    /// A node id: `frontier_3`, `object_7`, `region_2` or `room_1`.
    Node(String),
    Point(Vec3),
}

/// Memory a session needs per 2D grid cell, bytes: the grid's states and navigability, their
/// copies while it grows, the navigable flood fill, the scene graph's free-space copy and its
/// layout arrays. Measured at about 19 bytes per cell over 100 M cells (issue 17: 1.9 GB).
const GRID_BYTES_PER_CELL: usize = 24;

/// Memory a top-down render needs per pixel, bytes (RGB8).
const RENDER_BYTES_PER_PIXEL: usize = 3;

/// The map of one episode.
#[derive(Debug)]
pub struct MapSession {
    id: String,
    tsdf: TsdfLayer,
    occupancy: OccupancyGrid,
    frontiers: FrontierLayer,
    labels: LabelVocabulary,
    trajectory: Vec<BasePose>,
    frames: u64,
    /// The floor every height band is relative to.
    floor: Floor,
    /// The index of the last integrated frame: indices strictly increase within a map.
    last_frame_index: Option<u64>,
    /// The hierarchical scene graph on top of this map (objects every frame, layout stages
    /// on the first frame and every `scene_graph.layout_period_frames`).
    scene: SceneGraphBuilder,
}

impl MapSession {
    /// A map whose floor is at world z = 0.
    pub fn new(id: impl Into<String>, config: &MappingConfig) -> Result<Self, MapError> {
        Self::on_floor(id, config, Floor::default())
    }

    /// A map of the storey whose floor is `floor`.
    pub fn on_floor(
        id: impl Into<String>,
        config: &MappingConfig,
        floor: Floor,
    ) -> Result<Self, MapError> {
        Ok(Self {
            id: id.into(),
            tsdf: TsdfLayer::new(config.tsdf.voxel_size_m, config.tsdf.truncation_m),
            occupancy: OccupancyGrid::new(config.tsdf.voxel_size_m),
            frontiers: FrontierLayer::default(),
            labels: LabelVocabulary::default(),
            trajectory: Vec::new(),
            frames: 0,
            floor,
            last_frame_index: None,
            scene: SceneGraphBuilder::new(
                config.scene_graph.clone(),
                floor.z_m,
                config.depth_range_m,
            )?,
        })
    }

    /// The floor the height bands are relative to.
    pub fn floor(&self) -> Floor {
        self.floor
    }

    pub fn id(&self) -> &str {
        &self.id
    }

    pub fn tsdf(&self) -> &TsdfLayer {
        &self.tsdf
    }

    pub fn occupancy(&self) -> &OccupancyGrid {
        &self.occupancy
    }

    pub fn frontiers(&self) -> &FrontierLayer {
        &self.frontiers
    }

    pub fn labels(&self) -> &LabelVocabulary {
        &self.labels
    }

    /// Base poses of every integrated frame, oldest first.
    pub fn trajectory(&self) -> &[BasePose] {
        &self.trajectory
    }

    pub fn agent_pose(&self) -> Option<BasePose> {
        self.trajectory.last().copied()
    }

    pub fn frames_integrated(&self) -> u64 {
        self.frames
    }

    /// Runs the pipeline on one validated frame. Every refusal (memory bound over the TSDF and
    /// the grown grids, label vocabulary full, a segmentation the scene graph cannot read)
    /// happens before anything changes.
    pub fn integrate_frame(
        &mut self,
        frame: &Frame,
        config: &MappingConfig,
    ) -> Result<FrameReport, MapError> {
        let started = Instant::now();
        if let Some(last) = self.last_frame_index
            && frame.index <= last
        {
            return Err(MapError::InvalidRequest {
                field: "frame.index".into(),
                reason: format!(
                    "{} does not follow this map's last frame {last}; indices strictly increase",
                    frame.index
                ),
            });
        }
        let probe = DepthView {
            world_from_camera: frame.world_from_camera,
            intrinsics: frame.intrinsics,
            depth_m: &frame.depth_m,
            rgb: None,
            labels: None,
        };
        let band = self.tsdf.block_band(&probe, config.depth_range_m);
        let blocks_bytes =
            (self.tsdf.block_count() + band.new_blocks) * TsdfLayer::bytes_per_block();
        let cells = self.occupancy.cells_after_update(
            &band.blocks,
            frame.agent_pose.position_m,
            &config.occupancy,
        );
        let needed = blocks_bytes.saturating_add(cells.saturating_mul(GRID_BYTES_PER_CELL));
        self.check_memory("this frame", needed, config)?;
        if let Some(view) = scene_view(frame) {
            view.validate()?;
        }
        if self.labels.new_names_in(frame) > self.labels.capacity_left() {
            return Err(MapError::InvalidRequest {
                field: "frame.segmentation.labels".into(),
                reason: "more distinct labels than one map can hold (65535)".into(),
            });
        }

        let pixel_labels = self.labels.pixel_labels(frame);
        let view = DepthView {
            rgb: frame.rgb.as_deref(),
            labels: pixel_labels.as_deref(),
            ..probe
        };
        let integration =
            self.tsdf
                .integrate_frame(&view, &band, &config.tsdf, config.depth_range_m);
        let integrated = Instant::now();

        let agent_m = frame.agent_pose.position_m;
        self.trajectory.push(frame.agent_pose);
        self.frames += 1;
        self.last_frame_index = Some(frame.index);
        let occupancy = self.occupancy.update_occupancy(
            &self.tsdf,
            &band.blocks,
            agent_m,
            self.floor.z_m,
            &config.occupancy,
        );
        let frontiers =
            self.frontiers
                .update_frontiers(&self.occupancy, agent_m, &config.frontiers);
        self.update_scene_graph(frame, config)?;
        let updated = Instant::now();
        Ok(FrameReport {
            frame_index: frame.index,
            integrate_ms: (integrated - started).as_secs_f64() * 1e3,
            update_ms: (updated - integrated).as_secs_f64() * 1e3,
            integration,
            occupancy,
            frontiers,
            blocks: self.tsdf.block_count(),
            frontier_count: self.frontiers.frontiers().len(),
        })
    }

    /// What the session holds now: TSDF blocks and the grids with their per-cell work memory.
    fn memory_bytes(&self) -> usize {
        self.tsdf.memory_bytes() + self.occupancy.cells().len() * GRID_BYTES_PER_CELL
    }

    /// Refuses `what` if the session would need more than `sessions.max_memory_mib` for it.
    fn check_memory(
        &self,
        what: &'static str,
        needed_bytes: usize,
        config: &MappingConfig,
    ) -> Result<(), MapError> {
        let bound_mib = config.sessions.max_memory_mib;
        if needed_bytes > bound_mib.saturating_mul(1024 * 1024) {
            return Err(MapError::MemoryBound {
                session_id: self.id.clone(),
                what,
                needed_mib: needed_bytes as f64 / (1024.0 * 1024.0),
                bound_mib,
            });
        }
        Ok(())
    }

    /// Refuses a render of `pixels` RGB pixels that would take the session over its bound.
    pub(crate) fn check_render(
        &self,
        pixels: usize,
        config: &MappingConfig,
    ) -> Result<(), MapError> {
        let needed = self
            .memory_bytes()
            .saturating_add(pixels.saturating_mul(RENDER_BYTES_PER_PIXEL));
        self.check_memory("this render", needed, config)
    }

    /// Feeds the scene graph: this frame's segments, the agent, the frontiers, and — when the
    /// layout stages are due — the free-space grid.
    fn update_scene_graph(
        &mut self,
        frame: &Frame,
        config: &MappingConfig,
    ) -> Result<(), MapError> {
        if let Some(view) = scene_view(frame) {
            self.scene.integrate_frame(&view)?;
        }
        self.scene.set_agent(frame.agent_pose);
        self.scene.set_frontiers(self.frontiers.frontiers());
        // The layout stages run at a lower rate than frames arrive (as Hydra's do): on the
        // first frame, then every `layout_period_frames`; snapshots in between use the last.
        let period = u64::from(config.scene_graph.layout_period_frames.max(1));
        if self.frames.is_multiple_of(period) || !self.scene.has_layout() {
            self.scene.set_free_space(self.free_space()?);
            self.scene.update_layout();
        }
        Ok(())
    }

    /// The occupancy grid as the scene graph reads it.
    fn free_space(&self) -> Result<FreeSpaceGrid, MapError> {
        let grid = &self.occupancy;
        FreeSpaceGrid::new(
            grid.cell_size_m(),
            grid.origin_m(),
            grid.width(),
            grid.height(),
            grid.cells().to_vec(),
            grid.navigable().to_vec(),
        )
        .map_err(|e| MapError::SceneGraph(SceneGraphError::from(e)))
    }

    /// A consistent scene-graph snapshot: objects, frontiers and agent as they are now, places
    /// and rooms from the last layout (at most `layout_period_frames - 1` frames old). Cached
    /// until a frame or a room label changes it, so repeated calls cost a clone.
    pub fn scene_graph(&mut self) -> Result<Arc<v1::SceneGraph>, MapError> {
        Ok(self.scene.snapshot())
    }

    /// Sets room labels; returns the graph version that carries them. Unknown rooms are refused
    /// and nothing changes.
    pub fn set_room_labels(&mut self, labels: &[(String, String)]) -> Result<u64, MapError> {
        self.scene.set_room_labels(labels)?;
        Ok(self.scene.snapshot().version)
    }

    /// The scene graph's top-down PNG (rooms, objects, frontier links, agent, trajectory), once
    /// there is a layout; refused if its pixels would take the session over its memory bound.
    pub fn render_scene_graph(
        &mut self,
        config: &MappingConfig,
    ) -> Option<Result<Vec<u8>, MapError>> {
        if let Err(error) = self.check_render(grapheqa_scene_graph::TOPDOWN_MAX_PIXELS, config) {
            return Some(Err(error));
        }
        if let Err(error) = self.scene_graph() {
            return Some(Err(error));
        }
        self.scene
            .render_topdown()
            .map(|png| png.map_err(MapError::from))
    }

    /// Where a node id leads: frontiers and regions are reached, objects and rooms viewed.
    fn goal_for_node(&mut self, id: &str, config: &MappingConfig) -> Result<Goal, MapError> {
        if let Some(frontier) = FrontierId::parse(id).and_then(|id| self.frontiers.get(id)) {
            return Ok(Goal::Reach(frontier.position_m));
        }
        let not_found = || MapError::NodeNotFound(id.to_owned());
        if ids::number(id, "frontier_").is_some() {
            return Err(not_found());
        }
        let graph = self.scene_graph()?;
        let xy = |p: Option<&v1::Vec3>| p.map(|p| Vec2::new(p.x as f32, p.y as f32));
        if let Some(object) = graph.objects.iter().find(|o| o.id == id) {
            let centre = xy(object.centroid.as_ref()).ok_or_else(not_found)?;
            // Stand clear of the object's footprint, at viewing distance.
            let half_extent = object
                .bounding_box
                .as_ref()
                .and_then(|b| Some((b.min.as_ref()?, b.max.as_ref()?)))
                .map_or(config.paths.point_target_radius_m, |(min, max)| {
                    (((max.x - min.x).hypot(max.y - min.y)) / 2.0) as f32
                });
            return Ok(Goal::View {
                target_m: centre,
                clear_radius_m: half_extent,
            });
        }
        if let Some(region) = graph.regions.iter().find(|r| r.id == id) {
            return Ok(Goal::Reach(
                xy(region.position.as_ref()).ok_or_else(not_found)?,
            ));
        }
        if let Some(room) = graph.rooms.iter().find(|r| r.id == id) {
            return Ok(Goal::View {
                target_m: xy(room.centroid.as_ref()).ok_or_else(not_found)?,
                clear_radius_m: config.paths.point_target_radius_m,
            });
        }
        Err(not_found())
    }

    /// Plans from the agent's latest pose to `target`.
    pub fn plan_path(
        &mut self,
        target: &PathTarget,
        config: &MappingConfig,
    ) -> Result<PathOutcome, MapError> {
        let mut only_in_view = false;
        let goal = match target {
            PathTarget::Node(id) => self.goal_for_node(id, config)?,
            PathTarget::Point(point) => {
                if !config.world.contains(&point.to_array()) {
                    return Err(MapError::InvalidRequest {
                        field: "target.point".into(),
                        reason: config.world.outside(&point.to_array()),
                    });
                }
                let point_m = Vec2::new(point.x, point.y);
                match self.occupancy.cell_at(point_m) {
                    Some(cell) if self.occupancy.is_navigable(cell) => Goal::Reach(point_m),
                    _ => {
                        only_in_view = true;
                        Goal::View {
                            target_m: point_m,
                            clear_radius_m: config.paths.point_target_radius_m,
                        }
                    }
                }
            }
        };
        let Some(agent) = self.agent_pose() else {
            return Ok(PathOutcome::Unreachable);
        };
        Ok(
            match paths::plan_path(&self.occupancy, agent.position_m, &goal, &config.paths) {
                PathOutcome::Found(path) if only_in_view => PathOutcome::InView(path),
                outcome => outcome,
            },
        )
    }
}

/// What the scene graph reads of a segmented frame.
fn scene_view(frame: &Frame) -> Option<FrameView<'_>> {
    let segmentation = frame.segmentation.as_ref()?;
    Some(FrameView {
        world_from_camera: frame.world_from_camera,
        intrinsics: frame.intrinsics,
        depth_m: &frame.depth_m,
        instance_ids: &segmentation.instance_ids,
        instance_labels: &segmentation.labels,
        rgb: frame.rgb.as_deref(),
    })
}

/// Every live map, in the shared [`grapheqa_core::SessionStore`] (bounded by
/// `sessions.max_sessions`, idle maps dropped after `sessions.idle_expiry_s`).
#[derive(Debug)]
pub(crate) struct SessionStore {
    config: Arc<MappingConfig>,
    sessions: grapheqa_core::SessionStore<MapSession>,
}

impl SessionStore {
    pub(crate) fn new(config: Arc<MappingConfig>) -> Self {
        let limits = config.sessions.settings().limits();
        Self {
            config,
            sessions: grapheqa_core::SessionStore::new("map", limits),
        }
    }

    pub(crate) fn config(&self) -> &MappingConfig {
        &self.config
    }

    /// Integrates a validated frame, whose request began at `requested_at`, into its session;
    /// a frame refused on a session it would have opened leaves no session behind, and a
    /// session deleted since `requested_at` is not reopened.
    /// `floor_z_m` (validated) is the floor of a session this frame creates; on an existing
    /// session it must be absent or that session's floor.
    pub(crate) fn integrate_frame(
        &self,
        caller: &Caller,
        session_id: &str,
        frame: &Frame,
        floor_z_m: Option<f32>,
        requested_at: Instant,
    ) -> Result<FrameReport, MapError> {
        let (session, created) =
            self.session_for_frame(caller, session_id, frame, floor_z_m, requested_at)?;
        let report = self
            .sessions
            .lock(session_id, &session)
            .map_err(MapError::from)
            .and_then(|mut map| {
                let floor = map.floor();
                if let Some(z) = floor_z_m
                    && z != floor.z_m
                {
                    return Err(MapError::InvalidRequest {
                        field: "floor_z_m".into(),
                        reason: format!(
                            "{z} differs from this map's floor at {} m, which its first frame set",
                            floor.z_m
                        ),
                    });
                }
                map.integrate_frame(frame, &self.config)
            });
        if report.is_err() && created {
            self.sessions.discard(caller, session_id, &session);
        }
        report
    }

    /// The session for a frame: existing, or new when the frame's index is 0 (the start of an
    /// environment session) on the requested floor or the one its frame shows, and whether it
    /// is new. A later frame of an unknown session is refused: it means the map was deleted or
    /// expired mid-episode, and a silently fresh map would mislead the planner.
    fn session_for_frame(
        &self,
        caller: &Caller,
        session_id: &str,
        frame: &Frame,
        floor_z_m: Option<f32>,
        requested_at: Instant,
    ) -> Result<(Arc<Mutex<MapSession>>, bool), MapError> {
        let frame_index = frame.index;
        if frame_index == 0 {
            return self
                .sessions
                .get_or_create(caller, session_id, requested_at, || {
                    let floor = floor::resolve_floor(floor_z_m, frame, &self.config);
                    MapSession::on_floor(session_id, &self.config, floor)
                });
        }
        let session = self
            .sessions
            .get(caller, session_id)
            .map_err(|error| match error {
                SessionError::Unknown { .. } => MapError::UnknownSessionForFrame {
                    session_id: session_id.to_owned(),
                    frame_index,
                },
                other => other.into(),
            })?;
        Ok((session, false))
    }

    /// Runs `work` on an existing session under its lock (refused if an earlier request on it
    /// panicked part-way).
    pub(crate) fn with_session<T>(
        &self,
        caller: &Caller,
        session_id: &str,
        work: impl FnOnce(&mut MapSession, &MappingConfig) -> Result<T, MapError>,
    ) -> Result<T, MapError> {
        let session = self.sessions.get(caller, session_id)?;
        let mut map = self.sessions.lock(session_id, &session)?;
        work(&mut map, &self.config)
    }

    pub(crate) fn delete(&self, caller: &Caller, session_id: &str) -> Result<(), MapError> {
        Ok(self.sessions.remove(caller, session_id)?)
    }

    /// `caller`'s live session ids, sorted.
    pub(crate) fn list(&self, caller: &Caller) -> Vec<String> {
        self.sessions.ids(caller)
    }
}

#[cfg(test)]
mod tests {
    fn me() -> Caller {
        Caller::anonymous()
    }

    use super::*;
    use crate::test_scene::{robot_camera, spin, two_rooms};

    fn frame(index: u64, x: f32) -> Frame {
        let world = grapheqa_core::WorldExtent::default();
        Frame::from_proto(
            Some(&two_rooms().render(index, robot_camera(x, 2.0, 0.0))),
            &world,
        )
        .unwrap()
    }

    #[test]
    fn a_frame_over_the_memory_bound_is_refused_and_changes_nothing() {
        let mut config = MappingConfig::default();
        config.sessions.max_memory_mib = 1;
        let mut session = MapSession::new("s", &config).unwrap();
        let error = session
            .integrate_frame(&frame(0, 1.5), &config)
            .unwrap_err();
        assert!(
            matches!(error, MapError::MemoryBound { bound_mib: 1, .. }),
            "{error}"
        );
        assert_eq!(session.tsdf().block_count(), 0);
        assert_eq!(session.frames_integrated(), 0);
        assert!(session.trajectory().is_empty());
    }

    #[test]
    fn the_store_creates_on_frame_zero_expires_lists_and_deletes() {
        let mut config = MappingConfig::default();
        config.sessions.max_sessions = 2;
        let store = SessionStore::new(Arc::new(config.clone()));
        assert_eq!(
            store
                .integrate_frame(&me(), "late", &frame(5, 1.5), None, Instant::now())
                .unwrap_err(),
            MapError::UnknownSessionForFrame {
                session_id: "late".into(),
                frame_index: 5
            }
        );
        store
            .integrate_frame(&me(), "a", &frame(0, 1.5), None, Instant::now())
            .unwrap();
        store
            .integrate_frame(&me(), "b", &frame(0, 1.5), None, Instant::now())
            .unwrap();
        assert_eq!(
            store
                .integrate_frame(&me(), "c", &frame(0, 1.5), None, Instant::now())
                .unwrap_err(),
            MapError::Session(SessionError::TooMany {
                kind: "map",
                max: 2
            })
        );
        assert_eq!(store.list(&me()), ["a", "b"]);
        // The same id continues the same map.
        store
            .integrate_frame(&me(), "a", &frame(1, 2.0), None, Instant::now())
            .unwrap();
        let frames = |id: &str| store.with_session(&me(), id, |map, _| Ok(map.frames_integrated()));
        assert_eq!(frames("a"), Ok(2));
        store.delete(&me(), "b").unwrap();
        let unknown = |id: &str| {
            MapError::Session(SessionError::Unknown {
                kind: "map",
                session_id: id.into(),
            })
        };
        assert_eq!(store.delete(&me(), "b").unwrap_err(), unknown("b"));
        assert_eq!(store.list(&me()), ["a"]);
        assert_eq!(frames(""), Err(MapError::Session(SessionError::EmptyId)));

        config.sessions.idle_expiry_s = 0;
        let expiring = SessionStore::new(Arc::new(config));
        expiring
            .integrate_frame(&me(), "a", &frame(0, 1.5), None, Instant::now())
            .unwrap();
        assert!(expiring.list(&me()).is_empty());
        assert_eq!(
            expiring
                .with_session(&me(), "a", |_, _| Ok(()))
                .unwrap_err(),
            unknown("a")
        );
    }

    /// Issue 17: a frame refused on the session it would open (here over the memory bound)
    /// leaves no session behind.
    /// Issue 17: a repeated or older frame index on a live map is refused and changes nothing.
    #[test]
    fn frame_indices_strictly_increase() {
        let config = MappingConfig::default();
        let mut session = MapSession::new("s", &config).unwrap();
        session.integrate_frame(&frame(3, 1.5), &config).unwrap();
        for index in [3, 0] {
            let error = session
                .integrate_frame(&frame(index, 2.0), &config)
                .unwrap_err();
            assert!(error.to_string().starts_with("frame.index: "), "{error}");
        }
        assert_eq!(session.frames_integrated(), 1);
        session.integrate_frame(&frame(4, 2.0), &config).unwrap();
    }

    #[test]
    fn a_refused_first_frame_opens_no_session() {
        let mut config = MappingConfig::default();
        config.sessions.max_memory_mib = 1;
        let store = SessionStore::new(Arc::new(config));
        let error = store
            .integrate_frame(&me(), "a", &frame(0, 1.5), None, Instant::now())
            .unwrap_err();
        assert!(matches!(error, MapError::MemoryBound { .. }), "{error}");
        assert!(store.list(&me()).is_empty());
    }

    /// Issue 17: a panic while a session is locked marks it broken; later frames and queries
    /// are refused naming it instead of running on its half-applied state.
    #[test]
    fn a_session_whose_update_panicked_is_refused_until_deleted() {
        let store = SessionStore::new(Arc::new(MappingConfig::default()));
        store
            .integrate_frame(&me(), "a", &frame(0, 1.5), None, Instant::now())
            .unwrap();
        let session = store.sessions.get(&me(), "a").unwrap();
        let panicked = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let _map = session.lock();
            panic!("an update failed part-way");
        }));
        assert!(panicked.is_err());
        let broken = MapError::Session(SessionError::Broken {
            kind: "map",
            session_id: "a".into(),
        });
        assert_eq!(
            store.integrate_frame(&me(), "a", &frame(1, 2.0), None, Instant::now()),
            Err(broken.clone())
        );
        assert_eq!(store.with_session(&me(), "a", |_, _| Ok(())), Err(broken));
        store.delete(&me(), "a").unwrap();
        store
            .integrate_frame(&me(), "a", &frame(0, 1.5), None, Instant::now())
            .unwrap();
    }

    #[test]
    fn the_layout_runs_on_the_first_frame_and_every_period_and_snapshots_between_reuse_it() {
        let mut config = MappingConfig::default();
        config.scene_graph.layout_period_frames = 3;
        let mut session = MapSession::new("s", &config).unwrap();
        let laid_out = |s: &MapSession| s.scene.room_cells().map(|(grid, _)| grid.clone());

        session.integrate_frame(&frame(0, 1.5), &config).unwrap();
        let first = laid_out(&session).expect("laid out on the first frame");
        let a = session.scene_graph().unwrap();
        assert!(Arc::ptr_eq(&a, &session.scene_graph().unwrap()), "cached");

        // Frame 2 changes the occupancy; neither it nor a snapshot re-runs the layout.
        session.integrate_frame(&frame(1, 2.5), &config).unwrap();
        assert_ne!(session.free_space().unwrap(), first, "the map grew");
        let b = session.scene_graph().unwrap();
        assert_eq!(laid_out(&session).unwrap(), first);
        assert!(b.version > a.version, "objects and agent are current");
        assert_eq!(b.rooms, a.rooms);

        // Frame 3 is the period: the layout catches up with the map.
        session.integrate_frame(&frame(2, 3.0), &config).unwrap();
        assert_eq!(laid_out(&session).unwrap(), session.free_space().unwrap());
    }

    #[test]
    fn sessions_do_not_share_state() {
        let config = MappingConfig::default();
        let scene = two_rooms();
        let mut a = MapSession::new("a", &config).unwrap();
        let b = MapSession::new("b", &config).unwrap();
        spin(&mut a, &scene, 1.5, 2.0, 2, 0);
        assert!(a.tsdf().block_count() > 0);
        assert_eq!(b.tsdf().block_count(), 0);
        assert!(b.frontiers().frontiers().is_empty());
    }
}
