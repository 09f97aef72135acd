//! Analytic scenes for tests and benchmarks that need no simulator: axis-aligned boxes on a
//! floor, rendered exactly by ray casting into segmented RGB-D frames, and floor plans drawn
//! as free-space grids.

use std::collections::HashMap;

use glam::{Affine3A, Mat3, Quat, Vec2, Vec3};

use crate::objects::Aabb;
use crate::{Cell, DecodedFrame, FreeSpaceGrid, Intrinsics};

/// A box-shaped object.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxObject {
    pub bounds: Aabb,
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
) -> DecodedFrame {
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
    DecodedFrame {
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
    let cells: Vec<Cell> = (0..width * height)
        .map(|c| {
            let p =
                origin_m + (Vec2::new((c % width) as f32, (c / width) as f32) + 0.5) * cell_size_m;
            if free_rects_m
                .iter()
                .any(|(lo, hi)| p.cmpge(*lo).all() && p.cmple(*hi).all())
            {
                Cell::Free
            } else {
                Cell::Occupied
            }
        })
        .collect();
    let navigable = cells.iter().map(|&c| c == Cell::Free).collect();
    FreeSpaceGrid {
        cell_size_m,
        origin_m,
        width,
        height,
        cells,
        navigable,
    }
}
