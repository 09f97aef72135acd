//! Snapshot assembly and the session's scene-graph state. [`SceneGraphBuilder`] runs the cheap
//! objects stage on every frame and the expensive layout stages (places, rooms) on the grid it
//! was last handed, when its owner calls [`SceneGraphBuilder::update_layout`] or a snapshot
//! finds a grid waiting (the mapping service hands one over every `layout_period_frames`
//! frames, so snapshots in between reuse the layout); a snapshot is assembled from one state at one instant (memberships and enrichment
//! recomputed together), so it is always consistent, and it is cached until something changes.

use std::collections::BTreeMap;
use std::sync::Arc;

use glam::Vec2;
use grapheqa_core::vocabulary::nearest_colour_name;
use grapheqa_core::{BasePose, FreeSpaceGrid, Frontier};
use grapheqa_proto::v1;

use crate::grid::NONE;
use crate::objects::{ObjectMap, ObjectsUpdate};
use crate::places::{PlaceTracker, Places, clearance_m};
use crate::rooms::{RoomTracker, Rooms};
use crate::{FrameView, SceneGraphConfig, SceneGraphError, enrichment, ids, topdown};

/// Layer sizes, for the mapping service's `MapCounts`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct UpdateCounts {
    pub objects: usize,
    pub regions: usize,
    pub rooms: usize,
    pub frontiers: usize,
}

/// The places and rooms of the last free-space grid they were computed from.
#[derive(Debug, Clone)]
struct Layout {
    grid: FreeSpaceGrid,
    places: Places,
    rooms: Rooms,
}

/// One session's scene graph.
#[derive(Debug)]
pub struct SceneGraphBuilder {
    config: SceneGraphConfig,
    /// Depth readings outside `[nearest, farthest]` are not trusted, metres: the map's one
    /// range, which the TSDF uses too.
    depth_range_m: [f32; 2],
    objects: ObjectMap,
    place_tracker: PlaceTracker,
    room_tracker: RoomTracker,
    layout: Option<Layout>,
    /// A grid newer than `layout`'s, waiting for the layout stages.
    pending_grid: Option<FreeSpaceGrid>,
    /// The floor's height in the world, metres: where frontiers and the agent stand, and what
    /// the objects stage's height band is relative to.
    floor_z_m: f32,
    frontiers: Vec<Frontier>,
    agent: Option<BasePose>,
    trajectory_m: Vec<Vec2>,
    room_labels: BTreeMap<u32, String>,
    version: u64,
    cached: Option<Arc<v1::SceneGraph>>,
}

/// Trajectory points closer than this to the previous one are not kept, metres.
const TRAJECTORY_SPACING_M: f32 = 0.1;

impl SceneGraphBuilder {
    /// A builder for a map whose floor is at height `floor_z_m`, trusting depth readings in
    /// `depth_range_m` ([`DEPTH_RANGE_M`](crate::DEPTH_RANGE_M) unless the map says otherwise).
    pub fn new(
        config: SceneGraphConfig,
        floor_z_m: f32,
        depth_range_m: [f32; 2],
    ) -> Result<Self, SceneGraphError> {
        config.validate()?;
        Ok(Self {
            floor_z_m,
            config,
            depth_range_m,
            objects: ObjectMap::default(),
            place_tracker: PlaceTracker::default(),
            room_tracker: RoomTracker::default(),
            layout: None,
            pending_grid: None,
            frontiers: Vec::new(),
            agent: None,
            trajectory_m: Vec::new(),
            room_labels: BTreeMap::new(),
            version: 0,
            cached: None,
        })
    }

    pub fn config(&self) -> &SceneGraphConfig {
        &self.config
    }

    /// Objects stage for one frame (cheap; every frame).
    pub fn integrate_frame(
        &mut self,
        frame: &FrameView<'_>,
    ) -> Result<ObjectsUpdate, SceneGraphError> {
        frame.validate()?;
        let update =
            self.objects
                .integrate(frame, self.floor_z_m, self.depth_range_m, &self.config);
        self.cached = None;
        Ok(update)
    }

    /// Hands over the latest free-space grid; the layout stages run on it when due. A grid
    /// equal to the one the layout already has changes nothing (the snapshot stays cached).
    pub fn set_free_space(&mut self, grid: FreeSpaceGrid) {
        if self.pending_grid.is_none() && self.layout.as_ref().is_some_and(|l| l.grid == grid) {
            return;
        }
        self.pending_grid = Some(grid);
        self.cached = None;
    }

    /// Replaces the frontier list (a list with the same ids, positions and areas changes
    /// nothing: those are all the graph shows of a frontier).
    pub fn set_frontiers(&mut self, frontiers: &[Frontier]) {
        let shown = |f: &Frontier| (f.id, f.position_m, f.unexplored_area_m2);
        if !frontiers
            .iter()
            .map(shown)
            .eq(self.frontiers.iter().map(shown))
        {
            self.frontiers = frontiers.to_vec();
            self.cached = None;
        }
    }

    /// Moves the agent and extends its trajectory.
    pub fn set_agent(&mut self, pose: BasePose) {
        let p = pose.position_m;
        if self
            .trajectory_m
            .last()
            .is_none_or(|q| q.distance(p) >= TRAJECTORY_SPACING_M)
        {
            self.trajectory_m.push(p);
        }
        if self.agent != Some(pose) {
            self.agent = Some(pose);
            self.cached = None;
        }
    }

    /// Whether the layout stages have run at least once.
    pub fn has_layout(&self) -> bool {
        self.layout.is_some()
    }

    /// Runs the layout stages (places, rooms) now on the newest grid, if there is one.
    pub fn update_layout(&mut self) {
        let Some(grid) = self.pending_grid.take() else {
            return;
        };
        let clearance = clearance_m(&grid);
        let places = self.place_tracker.update(&grid, &clearance, &self.config);
        let rooms = self.room_tracker.update(&grid, &clearance, &self.config);
        self.layout = Some(Layout {
            grid,
            places,
            rooms,
        });
        self.cached = None;
    }

    /// Sets room labels (the planner's room labelling); they outlive re-segmentation because
    /// room ids are stable. Unknown ids are refused and nothing is changed.
    pub fn set_room_labels(&mut self, labels: &[(String, String)]) -> Result<(), SceneGraphError> {
        self.update_layout();
        let known: Vec<u32> = self
            .layout
            .as_ref()
            .map(|l| l.rooms.rooms.iter().map(|r| r.id).collect())
            .unwrap_or_default();
        let mut parsed = Vec::with_capacity(labels.len());
        for (room_id, label) in labels {
            match ids::number(room_id, "room_") {
                Some(n) if known.contains(&n) => parsed.push((n, label.trim().to_string())),
                _ => {
                    return Err(SceneGraphError::UnknownRoom {
                        room_id: room_id.clone(),
                    });
                }
            }
        }
        self.room_labels.extend(parsed);
        self.cached = None;
        Ok(())
    }

    /// Layer sizes of the current snapshot.
    pub fn counts(&mut self) -> UpdateCounts {
        let graph = self.snapshot();
        UpdateCounts {
            objects: graph.objects.len(),
            regions: graph.regions.len(),
            rooms: graph.rooms.len(),
            frontiers: graph.frontiers.len(),
        }
    }

    /// The agent positions so far, floor metres, at least 0.1 m apart.
    pub fn trajectory_m(&self) -> &[Vec2] {
        &self.trajectory_m
    }

    /// The free-space grid and the room of each of its cells, from the last layout update.
    pub fn room_cells(&self) -> Option<(&FreeSpaceGrid, &[u32])> {
        self.layout
            .as_ref()
            .map(|l| (&l.grid, l.rooms.room_of_cell.as_slice()))
    }

    /// The rooms of the last layout update (with the clearance sweep that produced them).
    pub fn rooms(&self) -> Option<&Rooms> {
        self.layout.as_ref().map(|l| &l.rooms)
    }

    /// The top-down PNG of the current snapshot (see [`crate::topdown`]); `None` before the
    /// first free-space grid.
    pub fn render_topdown(&mut self) -> Option<Result<Vec<u8>, SceneGraphError>> {
        let graph = self.snapshot();
        let layout = self.layout.as_ref()?;
        Some(topdown::render(
            &layout.grid,
            &layout.rooms.room_of_cell,
            &graph,
            &self.trajectory_m,
        ))
    }

    /// A consistent snapshot, running the layout stages first if a grid is waiting (on
    /// demand).
    pub fn snapshot(&mut self) -> Arc<v1::SceneGraph> {
        if self.pending_grid.is_some() {
            self.update_layout();
        }
        if let Some(graph) = &self.cached {
            return Arc::clone(graph);
        }
        self.version += 1;
        let graph = Arc::new(self.assemble());
        self.cached = Some(Arc::clone(&graph));
        graph
    }

    /// Every layer from the current state, memberships and enrichment computed together.
    fn assemble(&self) -> v1::SceneGraph {
        let layout = self.layout.as_ref();
        let objects = self.object_nodes(layout);
        let regions = layout.map(region_nodes).unwrap_or_default();
        let frontiers = self.frontier_nodes(layout, &objects);
        let rooms = layout
            .map(|l| self.room_nodes(l, &objects))
            .unwrap_or_default();
        let building_m = layout
            .filter(|l| !l.rooms.rooms.is_empty())
            .map(|l| {
                l.rooms.rooms.iter().map(|r| r.centroid_m).sum::<Vec2>()
                    / l.rooms.rooms.len() as f32
            })
            .unwrap_or(Vec2::ZERO);

        v1::SceneGraph {
            version: self.version,
            objects,
            regions,
            frontiers,
            rooms,
            building: Some(v1::BuildingNode {
                id: ids::BUILDING.to_string(),
                position: Some(building_m.extend(0.0).into()),
            }),
            agent: self.agent.map(|a| v1::AgentNode {
                position: Some(a.position_m.extend(self.floor_z_m).into()),
                yaw_rad: f64::from(a.yaw_rad),
                region_id: region_of(layout, a.position_m),
                room_id: room_of(layout, a.position_m),
            }),
        }
    }

    fn object_nodes(&self, layout: Option<&Layout>) -> Vec<v1::ObjectNode> {
        self.objects
            .visible(&self.config)
            .map(|o| {
                let centroid = o.centroid();
                let bounds = o.bounds();
                let [r, g, b] = o.mean_color();
                v1::ObjectNode {
                    id: ids::object(o.id),
                    label: o.label().to_string(),
                    centroid: Some(centroid.into()),
                    bounding_box: Some(v1::Box3 {
                        min: Some(bounds.min.into()),
                        max: Some(bounds.max.into()),
                    }),
                    color_r: u32::from(r),
                    color_g: u32::from(g),
                    color_b: u32::from(b),
                    color_name: nearest_colour_name([r, g, b]).to_string(),
                    observation_count: o.observation_count,
                    closest_view_m: f64::from(o.closest_view_m),
                    region_id: region_of(layout, centroid.truncate()),
                    room_id: room_of(layout, centroid.truncate()),
                }
            })
            .collect()
    }

    /// Frontiers in id order, each with the objects near it (the paper's enrichment).
    fn frontier_nodes(
        &self,
        layout: Option<&Layout>,
        objects: &[v1::ObjectNode],
    ) -> Vec<v1::FrontierNode> {
        let object_positions: Vec<(u32, Vec2)> = objects
            .iter()
            .filter_map(|o| {
                let id = ids::number(&o.id, "object_")?;
                let c = o.centroid.as_ref()?;
                Some((id, Vec2::new(c.x as f32, c.y as f32)))
            })
            .collect();
        let mut frontiers: Vec<v1::FrontierNode> = self
            .frontiers
            .iter()
            .map(|f| v1::FrontierNode {
                id: ids::frontier(f.id.0),
                position: Some(f.position_m.extend(self.floor_z_m).into()),
                unexplored_area_m2: f64::from(f.unexplored_area_m2),
                room_id: room_of(layout, f.position_m),
                object_ids: enrichment::nearest_objects(
                    f.position_m,
                    &object_positions,
                    self.config.frontier_object_count,
                    self.config.frontier_object_distance_m,
                )
                .into_iter()
                .map(ids::object)
                .collect(),
            })
            .collect();
        frontiers.sort_by_key(|f| ids::number(&f.id, "frontier_"));
        frontiers
    }

    /// Rooms with their label: the planner's when it gave one, else the objects' prior.
    fn room_nodes(&self, layout: &Layout, objects: &[v1::ObjectNode]) -> Vec<v1::RoomNode> {
        layout
            .rooms
            .rooms
            .iter()
            .map(|r| {
                let id = ids::room(r.id);
                let label = match self.room_labels.get(&r.id) {
                    Some(label) => label.clone(),
                    None => enrichment::room_label_from_objects(
                        objects
                            .iter()
                            .filter(|o| o.room_id == id)
                            .map(|o| o.label.as_str()),
                    )
                    .unwrap_or_default()
                    .to_string(),
                };
                v1::RoomNode {
                    id,
                    label,
                    centroid: Some(r.centroid_m.extend(0.0).into()),
                    polygon: r
                        .polygon_m
                        .iter()
                        .map(|p| v1::Vec2 {
                            x: f64::from(p.x),
                            y: f64::from(p.y),
                        })
                        .collect(),
                    neighbour_ids: r.neighbour_ids.iter().map(|&n| ids::room(n)).collect(),
                }
            })
            .collect()
    }
}

/// The id of the node of `cells` (a per-cell id layer of the layout) under `p`; empty off the
/// grid, in no node, or before the first layout.
fn node_at(
    layout: Option<&Layout>,
    cells: fn(&Layout) -> &[u32],
    p: Vec2,
    id: fn(u32) -> String,
) -> String {
    layout
        .and_then(|l| {
            let cell = l.grid.cell_at(p)?;
            let node = cells(l)[cell];
            (node != NONE).then(|| id(node))
        })
        .unwrap_or_default()
}

fn room_of(layout: Option<&Layout>, p: Vec2) -> String {
    node_at(layout, |l| &l.rooms.room_of_cell, p, ids::room)
}

fn region_of(layout: Option<&Layout>, p: Vec2) -> String {
    node_at(layout, |l| &l.places.region_of_cell, p, ids::region)
}

/// Regions in id order with their room and their neighbours along place edges.
fn region_nodes(layout: &Layout) -> Vec<v1::RegionNode> {
    let mut neighbours: BTreeMap<u32, Vec<String>> = BTreeMap::new();
    for &(a, b) in &layout.places.edges {
        neighbours.entry(a).or_default().push(ids::region(b));
        neighbours.entry(b).or_default().push(ids::region(a));
    }
    let mut regions: Vec<v1::RegionNode> = layout
        .places
        .regions
        .iter()
        .map(|r| v1::RegionNode {
            id: ids::region(r.id),
            position: Some(r.position_m.extend(0.0).into()),
            clearance_m: f64::from(r.clearance_m.min(1e3)),
            room_id: room_of(Some(layout), r.position_m),
            neighbour_ids: neighbours.remove(&r.id).unwrap_or_default(),
        })
        .collect();
    regions.sort_by_key(|r| ids::number(&r.id, "region_"));
    regions
}

#[cfg(test)]
mod tests {
    use glam::Vec3;
    use grapheqa_core::FrontierId;

    use super::*;
    use crate::synthetic::{GridHouse, intrinsics};

    /// A 2 x 1 house (bedroom, kitchen) seen from every view, with two frontiers.
    fn built_house() -> (GridHouse, SceneGraphBuilder) {
        let house = GridHouse::new(2, 1, 4.0, 0.1);
        let mut builder = house
            .build(SceneGraphConfig::default(), intrinsics(128, 96))
            .unwrap();
        builder.set_frontiers(&[
            Frontier {
                id: FrontierId(4),
                position_m: Vec2::new(1.6, 3.0),
                cells: 1,
                unexplored_area_m2: 2.5,
            },
            Frontier {
                id: FrontierId(9),
                position_m: Vec2::new(7.5, 1.0),
                cells: 1,
                unexplored_area_m2: 1.25,
            },
        ]);
        (house, builder)
    }

    fn room_index_of(house: &GridHouse, p: Vec2) -> Option<usize> {
        house
            .rooms_m
            .iter()
            .position(|(lo, hi)| p.cmpge(*lo).all() && p.cmple(*hi).all())
    }

    #[test]
    fn every_box_becomes_an_object_in_its_room() {
        let (house, mut builder) = built_house();
        let graph = builder.snapshot();
        assert_eq!(
            graph.objects.len(),
            house.boxes.len(),
            "{:#?}",
            graph.objects
        );
        assert_eq!(graph.rooms.len(), 2);
        // Rooms are identified by the room their centroid lies in.
        let room_of_id: BTreeMap<String, usize> = graph
            .rooms
            .iter()
            .map(|r| {
                let c = r.centroid.unwrap_or_default();
                let p = Vec2::new(c.x as f32, c.y as f32);
                (r.id.clone(), room_index_of(&house, p).unwrap())
            })
            .collect();
        for b in &house.boxes {
            let truth = b.bounds.center();
            let o = graph
                .objects
                .iter()
                .find(|o| {
                    let c = o.centroid.unwrap_or_default();
                    o.label == b.label
                        && Vec3::new(c.x as f32, c.y as f32, c.z as f32).distance(truth) < 0.25
                })
                .unwrap_or_else(|| panic!("no {} near {truth}", b.label));
            assert_eq!(
                room_of_id.get(&o.room_id).copied(),
                room_index_of(&house, truth.truncate()),
                "{} in the wrong room",
                o.id
            );
            assert!(!o.region_id.is_empty());
            assert!(o.observation_count >= 1);
        }
        // Offline default labels from the objects.
        let mut labels: Vec<&str> = graph.rooms.iter().map(|r| r.label.as_str()).collect();
        labels.sort_unstable();
        assert_eq!(labels, ["bedroom", "kitchen"]);
    }

    #[test]
    fn frontiers_link_to_their_nearest_objects_and_the_agent_is_placed() {
        let (_, mut builder) = built_house();
        let graph = builder.snapshot();
        let by_id = |id: &str| graph.objects.iter().find(|o| o.id == id).unwrap();
        let f4 = &graph.frontiers[0];
        assert_eq!(f4.id, "frontier_4");
        assert!(!f4.object_ids.is_empty() && f4.object_ids.len() <= 3);
        let mut last = 0.0;
        for id in &f4.object_ids {
            let c = by_id(id).centroid.unwrap();
            let d = ((c.x - 1.6).powi(2) + (c.y - 3.0).powi(2)).sqrt();
            assert!(d <= 2.0 && d >= last, "{id} at {d}");
            last = d;
        }
        assert!(!f4.room_id.is_empty());
        let agent = graph.agent.clone().unwrap();
        assert!(!agent.room_id.is_empty() && !agent.region_id.is_empty());
        assert_eq!(
            graph.building.as_ref().map(|b| b.id.as_str()),
            Some("building_0")
        );
        for region in &graph.regions {
            assert!(!region.room_id.is_empty(), "{} has no room", region.id);
        }
    }

    #[test]
    fn snapshots_are_cached_until_something_changes() {
        let (_, mut builder) = built_house();
        let a = builder.snapshot();
        let b = builder.snapshot();
        assert!(Arc::ptr_eq(&a, &b));
        builder.set_agent(BasePose {
            position_m: Vec2::new(1.0, 1.0),
            yaw_rad: 1.0,
        });
        let c = builder.snapshot();
        assert_eq!(c.version, a.version + 1);
        // Handing over what the builder already has changes nothing.
        let grid = builder.room_cells().map(|(g, _)| g.clone()).unwrap();
        let frontiers = builder.frontiers.clone();
        builder.set_free_space(grid);
        builder.set_frontiers(&frontiers);
        builder.set_agent(builder.agent.unwrap());
        assert!(Arc::ptr_eq(&c, &builder.snapshot()));
    }

    #[test]
    fn room_labels_from_the_api_override_the_default_and_unknown_ids_are_refused() {
        let (_, mut builder) = built_house();
        let room = builder.snapshot().rooms[0].id.clone();
        builder
            .set_room_labels(&[(room.clone(), "master bedroom".into())])
            .unwrap();
        let graph = builder.snapshot();
        assert_eq!(graph.rooms[0].label, "master bedroom");
        let err = builder
            .set_room_labels(&[(room, "x".into()), ("room_99".into(), "attic".into())])
            .unwrap_err();
        assert_eq!(
            err,
            SceneGraphError::UnknownRoom {
                room_id: "room_99".into()
            }
        );
        assert_eq!(
            builder.snapshot().rooms[0].label,
            "master bedroom",
            "nothing changed"
        );
    }

    #[test]
    fn without_frontier_object_edges_no_form_links_a_frontier_to_an_object() {
        let (_, mut builder) = built_house();
        let full = builder.snapshot();
        assert!(full.frontiers.iter().any(|f| !f.object_ids.is_empty()));
        // Spark-DSG edges between a frontier ('f') and an object ('O') node symbol.
        let spark_edges = |json: &str| -> usize {
            let value: serde_json::Value = serde_json::from_str(json).unwrap();
            let category = |end: &serde_json::Value| (end.as_u64().unwrap() >> 56) as u8;
            value["edges"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|e| {
                    let mut ends = [category(&e["source"]), category(&e["target"])];
                    ends.sort_unstable();
                    ends == [b'O', b'f']
                })
                .count()
        };
        assert!(spark_edges(&crate::spark_dsg::to_json(&full)) > 0);
        assert!(crate::prompt_form::to_json(&full).contains("\"near\""));

        let bare = enrichment::without_frontier_object_edges(&full);
        assert!(bare.frontiers.iter().all(|f| f.object_ids.is_empty()));
        assert_eq!(spark_edges(&crate::spark_dsg::to_json(&bare)), 0);
        assert!(!crate::prompt_form::to_json(&bare).contains("\"near\""));
        // Everything else is the same graph.
        let mut relinked = bare.clone();
        for (f, g) in relinked.frontiers.iter_mut().zip(&full.frontiers) {
            f.object_ids.clone_from(&g.object_ids);
        }
        assert_eq!(&relinked, &*full);
        assert_eq!(bare.frontiers.len(), full.frontiers.len());
    }

    #[test]
    fn bad_frames_are_refused_naming_the_field() {
        let mut builder =
            SceneGraphBuilder::new(SceneGraphConfig::default(), 0.0, crate::DEPTH_RANGE_M).unwrap();
        let labels = std::collections::HashMap::new();
        let frame = FrameView {
            world_from_camera: glam::Affine3A::IDENTITY,
            intrinsics: intrinsics(4, 4),
            depth_m: &[1.0; 15],
            instance_ids: &[0; 16],
            instance_labels: &labels,
            rgb: None,
        };
        let err = builder.integrate_frame(&frame).unwrap_err();
        assert!(err.to_string().starts_with("frame.depth"), "{err}");
    }
}
