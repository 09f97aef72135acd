//! Analytic scenes for tests and benchmarks that need no simulator: axis-aligned boxes on a
//! floor, rendered exactly by ray casting into segmented RGB-D frames, and floor plans drawn
//! as free-space grids.

use std::collections::HashMap;

use glam::{Affine3A, Mat3, Quat, Vec2, Vec3};

use grapheqa_core::{BasePose, CellState, FreeSpaceGrid, Frontier, FrontierId, Intrinsics};

use crate::objects::Aabb;
use crate::{FrameView, SceneGraphBuilder, SceneGraphConfig, SceneGraphError};

/// A rendered frame: the buffers a [`FrameView`] borrows.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderedFrame {
    pub world_from_camera: Affine3A,
    pub intrinsics: Intrinsics,
    pub depth_m: Vec<f32>,
    pub instance_ids: Vec<u32>,
    pub instance_labels: HashMap<u32, String>,
    pub rgb: Option<Vec<u8>>,
}

impl RenderedFrame {
    /// Borrows the buffers.
    pub fn view(&self) -> FrameView<'_> {
        FrameView {
            world_from_camera: self.world_from_camera,
            intrinsics: self.intrinsics,
            depth_m: &self.depth_m,
            instance_ids: &self.instance_ids,
            instance_labels: &self.instance_labels,
            rgb: self.rgb.as_deref(),
        }
    }
}

/// A box-shaped object.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxObject {
    pub(crate) bounds: Aabb,
    pub label: String,
    pub rgb: [u8; 3],
}

impl BoxObject {
    pub fn new(min: Vec3, max: Vec3, label: &str, rgb: [u8; 3]) -> Self {
        Self {
            bounds: Aabb { min, max },
            label: label.to_string(),
            rgb,
        }
    }
}

/// A camera at `eye_m` looking at `target_m` (optical frame, z-up world).
pub fn look_at(eye_m: Vec3, target_m: Vec3) -> Affine3A {
    let forward = (target_m - eye_m).normalize();
    let right = forward.cross(Vec3::Z).normalize();
    let down = forward.cross(right);
    Affine3A::from_rotation_translation(
        Quat::from_mat3(&Mat3::from_cols(right, down, forward)),
        eye_m,
    )
}

/// Small pinhole intrinsics with a 90° horizontal field of view.
pub fn intrinsics(width: usize, height: usize) -> Intrinsics {
    let f = width as f32 / 2.0;
    Intrinsics {
        width,
        height,
        fx: f,
        fy: f,
        cx: width as f32 / 2.0,
        cy: height as f32 / 2.0,
    }
}

/// Renders boxes on a floor (z = 0, labelled "floor") from `world_from_camera`. Instance ids
/// are `first_instance_id + index` (index into `boxes`, floor last), so a caller can reshuffle
/// them between frames as a segmenter would.
pub fn render(
    boxes: &[BoxObject],
    world_from_camera: Affine3A,
    k: Intrinsics,
    instance_id_of: impl Fn(usize) -> u32,
) -> RenderedFrame {
    let pixels = k.width * k.height;
    let mut depth_m = vec![0.0; pixels];
    let mut instance_ids = vec![0; pixels];
    let mut rgb = vec![0; pixels * 3];
    let mut instance_labels = HashMap::new();
    let eye = Vec3::from(world_from_camera.translation);
    for v in 0..k.height {
        for u in 0..k.width {
            let ray_camera = k.unproject(u, v, 1.0);
            let dir = world_from_camera.transform_vector3(ray_camera);
            let mut best: Option<(f32, usize, [u8; 3])> = None;
            for (i, b) in boxes.iter().enumerate() {
                if let Some(t) = ray_box(eye, dir, b.bounds)
                    && best.is_none_or(|(bt, _, _)| t < bt)
                {
                    best = Some((t, i, b.rgb));
                }
            }
            if dir.z < 0.0 {
                let t = -eye.z / dir.z;
                if best.is_none_or(|(bt, _, _)| t < bt) {
                    best = Some((t, boxes.len(), [150, 150, 150]));
                }
            }
            if let Some((t, i, colour)) = best {
                let p = v * k.width + u;
                // t is along a ray with unit optical z, so it is the depth.
                depth_m[p] = t;
                let id = instance_id_of(i);
                instance_ids[p] = id;
                let label = boxes.get(i).map_or("floor", |b| b.label.as_str());
                instance_labels.insert(id, label.to_string());
                rgb[p * 3..p * 3 + 3].copy_from_slice(&colour);
            }
        }
    }
    RenderedFrame {
        world_from_camera,
        intrinsics: k,
        depth_m,
        instance_ids,
        instance_labels,
        rgb: Some(rgb),
    }
}

/// The entry parameter of a ray into a box (slab method), if it hits in front.
fn ray_box(origin: Vec3, dir: Vec3, b: Aabb) -> Option<f32> {
    let inv = dir.recip();
    let t0 = (b.min - origin) * inv;
    let t1 = (b.max - origin) * inv;
    let near = t0.min(t1).max_element();
    let far = t0.max(t1).min_element();
    (near <= far && near > 0.0).then_some(near)
}

/// A floor plan: rectangles of free space (floor metres, min and max corners) inside walls,
/// everything else occupied, all of it explored and navigable where free.
pub fn floor_plan(cell_size_m: f32, size_m: Vec2, free_rects_m: &[(Vec2, Vec2)]) -> FreeSpaceGrid {
    let width = (size_m.x / cell_size_m).round() as usize;
    let height = (size_m.y / cell_size_m).round() as usize;
    let origin_m = Vec2::ZERO;
    let cells: Vec<CellState> = (0..width * height)
        .map(|c| {
            let p =
                origin_m + (Vec2::new((c % width) as f32, (c / width) as f32) + 0.5) * cell_size_m;
            if free_rects_m
                .iter()
                .any(|(lo, hi)| p.cmpge(*lo).all() && p.cmple(*hi).all())
            {
                CellState::Free
            } else {
                CellState::Occupied
            }
        })
        .collect();
    let navigable = cells.iter().map(|&c| c == CellState::Free).collect();
    FreeSpaceGrid {
        cell_size_m,
        origin_m,
        width,
        height,
        cells,
        navigable,
    }
}

/// A house of `cols` x `rows` square rooms with doorways between neighbours, a few furniture
/// boxes per room, and camera poses that look at every box.
#[derive(Debug, Clone)]
pub struct GridHouse {
    pub grid: FreeSpaceGrid,
    pub boxes: Vec<BoxObject>,
    /// Each room's free rectangle (min, max corner), floor metres.
    pub rooms_m: Vec<(Vec2, Vec2)>,
    /// The room type of each room, as a person would name it.
    pub room_kinds: Vec<&'static str>,
    /// (eye, target) camera poses, world metres.
    pub views_m: Vec<(Vec3, Vec3)>,
}

const WALL_M: f32 = 0.2;
const DOOR_M: f32 = 1.0;

/// Room types and their furniture: (label, footprint x, footprint y, height), metres.
/// (label, [footprint x, footprint y, height] metres).
type Furniture = (&'static str, [f32; 3]);

const KINDS: &[(&str, [Furniture; 3])] = &[
    (
        "bedroom",
        [
            ("bed", [2.0, 1.6, 0.6]),
            ("nightstand", [0.5, 0.4, 0.6]),
            ("lamp", [0.3, 0.3, 1.4]),
        ],
    ),
    (
        "kitchen",
        [
            ("refrigerator", [0.8, 0.7, 1.8]),
            ("stove", [0.7, 0.6, 0.9]),
            ("table", [1.2, 0.8, 0.75]),
        ],
    ),
    (
        "living room",
        [
            ("couch", [2.0, 0.9, 0.8]),
            ("tv", [1.0, 0.3, 0.7]),
            ("coffee table", [1.0, 0.6, 0.45]),
        ],
    ),
    (
        "bathroom",
        [
            ("toilet", [0.5, 0.7, 0.8]),
            ("bathtub", [1.6, 0.8, 0.6]),
            ("towel", [0.5, 0.2, 0.8]),
        ],
    ),
    (
        "office",
        [
            ("desk", [1.4, 0.7, 0.75]),
            ("office chair", [0.6, 0.6, 1.0]),
            ("plant", [0.4, 0.4, 1.0]),
        ],
    ),
];

/// Where each of a room's three boxes goes, as a fraction of the room.
const SPOTS: [[f32; 2]; 3] = [[0.3, 0.28], [0.78, 0.3], [0.5, 0.78]];

impl GridHouse {
    pub fn new(cols: usize, rows: usize, room_size_m: f32, cell_size_m: f32) -> Self {
        let pitch = room_size_m + WALL_M;
        let size = Vec2::new(cols as f32, rows as f32) * pitch + WALL_M;
        let mut free = Vec::new();
        let mut rooms_m = Vec::new();
        let mut room_kinds = Vec::new();
        let mut boxes = Vec::new();
        let mut views_m = Vec::new();
        for row in 0..rows {
            for col in 0..cols {
                let lo = Vec2::new(col as f32, row as f32) * pitch + WALL_M;
                let hi = lo + room_size_m;
                free.push((lo, hi));
                rooms_m.push((lo, hi));
                let mid = (lo + hi) * 0.5;
                if col + 1 < cols {
                    free.push((
                        Vec2::new(hi.x, mid.y - DOOR_M / 2.0),
                        Vec2::new(hi.x + WALL_M, mid.y + DOOR_M / 2.0),
                    ));
                }
                if row + 1 < rows {
                    free.push((
                        Vec2::new(mid.x - DOOR_M / 2.0, hi.y),
                        Vec2::new(mid.x + DOOR_M / 2.0, hi.y + WALL_M),
                    ));
                }
                let (kind, furniture) = KINDS[(row * cols + col) % KINDS.len()];
                room_kinds.push(kind);
                for (i, (label, [sx, sy, sz])) in furniture.iter().enumerate() {
                    let c = lo + Vec2::from(SPOTS[i]) * room_size_m;
                    let half = Vec2::new(*sx, *sy) * 0.5;
                    let rgb = [[236, 236, 232], [134, 86, 48], [44, 84, 196]][i];
                    boxes.push(BoxObject::new(
                        (c - half).extend(0.0),
                        (c + half).extend(*sz),
                        label,
                        rgb,
                    ));
                    let target = c.extend(sz * 0.5);
                    // Two views per box, from either side of the room centre.
                    for side in [-0.6f32, 0.6] {
                        let eye = (mid + (mid - c).perp().normalize_or_zero() * side).extend(1.5);
                        views_m.push((eye, target));
                    }
                }
            }
        }
        let grid = floor_plan(cell_size_m, size, &free);
        Self {
            grid,
            boxes,
            rooms_m,
            room_kinds,
            views_m,
        }
    }

    /// One frontier per room, near its far corner, ids counting up from 1.
    pub fn frontiers(&self) -> Vec<Frontier> {
        self.rooms_m
            .iter()
            .enumerate()
            .map(|(i, (lo, hi))| Frontier {
                id: FrontierId(i as u32 + 1),
                position_m: Vec2::new(lo.x + 0.4, hi.y - 0.4),
                cells: 1,
                unexplored_area_m2: 2.0,
            })
            .collect()
    }

    /// Feeds every view to a new builder (the agent standing under each camera in turn, the
    /// layout updated when due), then the frontiers.
    pub fn build(
        &self,
        config: SceneGraphConfig,
        k: Intrinsics,
    ) -> Result<SceneGraphBuilder, SceneGraphError> {
        let mut builder = SceneGraphBuilder::new(config, 0.0, crate::DEPTH_RANGE_M)?;
        for i in 0..self.views_m.len() {
            let frame = self.render_view(i, k);
            builder.integrate_frame(&frame.view())?;
            builder.set_agent(BasePose {
                position_m: self.views_m[i].0.truncate(),
                yaw_rad: 0.0,
            });
            builder.set_free_space(self.grid.clone());
            builder.update_layout();
        }
        builder.set_frontiers(&self.frontiers());
        Ok(builder)
    }

    /// Renders view `i` with instance ids reshuffled per frame.
    pub fn render_view(&self, i: usize, k: Intrinsics) -> RenderedFrame {
        let (eye, target) = self.views_m[i];
        let offset = (i as u32).wrapping_mul(2_654_435_761) % 1000;
        render(&self.boxes, look_at(eye, target), k, |b| {
            b as u32 * 7 + offset + 1
        })
    }
}
