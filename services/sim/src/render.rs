//! The RGB-D-semantic renderer: one parry3d BVH over every box of the house, one ray per
//! pixel, rows in parallel with rayon.

use std::collections::BTreeMap;

use glam::{Affine3A, Vec3};
use grapheqa_core::Intrinsics;
use grapheqa_proto::v1;
use parry3d::bounding_volume::Aabb;
use parry3d::partitioning::{Bvh, BvhBuildStrategy};
use parry3d::query::Ray;
use rayon::prelude::*;

use crate::SimError;
use crate::camera::{BasePose, CameraConfig};
use crate::house::{House, Part, StructureKind};

/// Segmentation id of every wall piece.
pub const WALL_ID: u32 = 1_000_000;
/// Segmentation id of every floor slab.
pub const FLOOR_ID: u32 = 1_000_001;
/// Segmentation id of every ceiling slab.
pub const CEILING_ID: u32 = 1_000_002;
/// Segmentation id of every part of the stairs (flights and stairwell railings).
pub const STAIRS_ID: u32 = 1_000_003;

/// Simulated time between frames, milliseconds: [`route_frames`]' clock, and the simulator's
/// `frame_period_ms` unless configured (10 Hz).
pub const FRAME_PERIOD_MS: u64 = 100;

/// The timestamp of frame `index` on a clock of one frame every `period_ms`: index × period,
/// so a run's frames are stamped the same every time (saturating, never wrapping).
pub(crate) fn frame_timestamp_ns(index: u64, period_ms: u64) -> i64 {
    let period_ns = i64::try_from(period_ms)
        .unwrap_or(i64::MAX)
        .saturating_mul(1_000_000);
    i64::try_from(index)
        .unwrap_or(i64::MAX)
        .saturating_mul(period_ns)
}

/// The wire frames of `poses` seen by `renderer`, rendered one at a time as the iterator is
/// read: the k-th has index `first_index + k` and, whatever `first_index`, timestamp index ×
/// [`FRAME_PERIOD_MS`] (0.1 s), as the simulator's environment stamps its frames by default,
/// so a route continued from `first_index` keeps its clock. Noise-free, segmentation included.
pub fn route_frames(
    renderer: &Renderer,
    poses: impl IntoIterator<Item = BasePose>,
    first_index: u64,
) -> impl Iterator<Item = v1::SensorFrame> {
    poses
        .into_iter()
        .zip(first_index..)
        .map(move |(pose, index)| {
            renderer
                .render(pose)
                .to_proto(index, frame_timestamp_ns(index, FRAME_PERIOD_MS))
        })
}

/// One rendered observation.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub agent_pose: BasePose,
    /// Optical convention (x right, y down, z forward), z-up world.
    pub world_from_camera: Affine3A,
    pub intrinsics: Intrinsics,
    /// Row-major RGB8, top row first.
    pub rgb: Vec<u8>,
    /// Depth along the optical axis (z, not ray length), metres; 0 = no measurement.
    pub depth_m: Vec<f32>,
    /// Instance id per pixel: object ids ([`crate::Object::id`]) or [`WALL_ID`],
    /// [`FLOOR_ID`], [`CEILING_ID`], [`STAIRS_ID`]; 0 = nothing.
    pub instance_ids: Vec<u32>,
    /// Category label of every id present in `instance_ids`.
    pub labels: BTreeMap<u32, String>,
}

impl Frame {
    /// The wire form, with depth as f32 metres.
    pub fn to_proto(&self, index: u64, timestamp_ns: i64) -> v1::SensorFrame {
        let intrinsics = v1::CameraIntrinsics::from(self.intrinsics);
        let (width, height) = (intrinsics.width, intrinsics.height);
        v1::SensorFrame {
            index,
            timestamp_ns,
            world_from_camera: Some(self.world_from_camera.into()),
            intrinsics: Some(intrinsics),
            rgb: Some(v1::RgbImage {
                width,
                height,
                data: self.rgb.clone().into(),
            }),
            depth: Some(v1::DepthImage {
                width,
                height,
                encoding: v1::DepthEncoding::F32M.into(),
                data: self
                    .depth_m
                    .iter()
                    .flat_map(|d| d.to_le_bytes())
                    .collect::<Vec<u8>>()
                    .into(),
            }),
            segmentation: Some(v1::SegmentationImage {
                width,
                height,
                data: self
                    .instance_ids
                    .iter()
                    .flat_map(|d| d.to_le_bytes())
                    .collect::<Vec<u8>>()
                    .into(),
                labels: self
                    .labels
                    .iter()
                    .map(|(&instance_id, label)| v1::InstanceLabel {
                        instance_id,
                        label: label.clone(),
                        // Ground truth, not a detector's.
                        score: 0.0,
                    })
                    .collect(),
            }),
            agent_pose: Some(self.agent_pose.into()),
        }
    }
}

/// A box to render.
#[derive(Debug, Clone, Copy)]
struct Prim {
    aabb: Aabb,
    rgb: [f32; 3],
    emissive: bool,
    id: u32,
}

/// Renders frames of one house. Cheap to share across threads (`&self` rendering).
///
/// Floors and ceilings are flat at the house's floor height and a wall height above it, so they
/// are intersected as planes (then looked up by room) and bound the BVH query; walls and objects are in the BVH.
#[derive(Debug)]
pub struct Renderer {
    camera: CameraConfig,
    /// Walls and object parts, indexed by BVH leaf.
    prims: Vec<Prim>,
    bvh: Bvh,
    floors: Vec<Prim>,
    ceilings: Vec<Prim>,
    floor_z_m: f32,
    ceiling_z_m: f32,
    labels: BTreeMap<u32, String>,
}

/// What a ray hit.
#[derive(Debug, Clone, Copy)]
enum Hit<'a> {
    /// A wall or object part, by BVH leaf index.
    Leaf(usize),
    Slab(&'a Prim),
}

/// Ray-box slab test with a precomputed inverse direction; the entry parameter if the ray
/// enters the box before `max_t`.
#[inline]
fn slab_entry(aabb: &Aabb, origin: Vec3, inv_dir: Vec3, max_t: f32) -> Option<f32> {
    let t0 = (aabb.mins - origin) * inv_dir;
    let t1 = (aabb.maxs - origin) * inv_dir;
    let t_enter = t0.min(t1).max_element().max(0.0);
    let t_exit = t0.max(t1).min_element().min(max_t);
    (t_enter <= t_exit && t_enter < max_t).then_some(t_enter)
}

/// Brightness by the axis a face looks along (+x, -x, +y, -y, +z, -z): a fixed key light from
/// above, so every box shows distinct faces and colours stay close to their names.
const FACE_LIGHT: [f32; 6] = [0.88, 0.74, 0.81, 0.68, 1.0, 0.8];

impl Renderer {
    pub fn new(house: &House, camera: CameraConfig) -> Result<Self, SimError> {
        camera.validate()?;
        let prim = |part: &Part, id: u32| Prim {
            aabb: Aabb::new(part.bounds.min, part.bounds.max),
            rgb: part.rgb.map(f32::from),
            emissive: part.emissive,
            id,
        };
        let mut prims = Vec::new();
        let (mut floors, mut ceilings) = (Vec::new(), Vec::new());
        let mut labels = BTreeMap::new();
        for s in &house.structure {
            let (id, list) = match s.kind {
                StructureKind::Wall => (WALL_ID, &mut prims),
                StructureKind::Stairs => (STAIRS_ID, &mut prims),
                StructureKind::Floor => (FLOOR_ID, &mut floors),
                StructureKind::Ceiling => (CEILING_ID, &mut ceilings),
            };
            labels.insert(id, s.kind.label().to_owned());
            list.push(prim(&s.part, id));
        }
        for o in &house.objects {
            labels.insert(o.id, o.category.label().to_owned());
            prims.extend(o.parts.iter().map(|p| prim(p, o.id)));
        }
        // Locally-ordered clustering traces about a quarter faster than binned SAH here.
        let aabbs: Vec<Aabb> = prims.iter().map(|p| p.aabb).collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Ploc, &aabbs);
        Ok(Self {
            camera,
            prims,
            bvh,
            floors,
            ceilings,
            floor_z_m: house.floor_z_m,
            ceiling_z_m: house.floor_z_m + house.wall_height_m,
            labels,
        })
    }

    pub fn camera(&self) -> &CameraConfig {
        &self.camera
    }

    /// The label of instance id `id` (an object category, "wall", "floor", "ceiling" or
    /// "stairs").
    pub fn label(&self, id: u32) -> Option<&str> {
        self.labels.get(&id).map(String::as_str)
    }

    /// The nearest surface along a world ray and its ray parameter (with `dir` scaled to unit
    /// optical z, the parameter is the z-depth). `hint` is a leaf to try first (the previous
    /// pixel's): coherent rays usually hit it, and its distance then prunes the BVH query.
    fn cast(&self, origin: Vec3, dir: Vec3, hint: Option<usize>) -> Option<(f32, Hit<'_>)> {
        let mut best: Option<(f32, Hit<'_>)> = None;
        let plane = if dir.z < 0.0 {
            Some(((self.floor_z_m - origin.z) / dir.z, &self.floors))
        } else if dir.z > 0.0 {
            Some(((self.ceiling_z_m - origin.z) / dir.z, &self.ceilings))
        } else {
            None
        };
        if let Some((t, slabs)) = plane {
            let p = origin + dir * t;
            if let Some(slab) = slabs.iter().find(|s| {
                p.x >= s.aabb.mins.x
                    && p.x <= s.aabb.maxs.x
                    && p.y >= s.aabb.mins.y
                    && p.y <= s.aabb.maxs.y
            }) {
                best = Some((t, Hit::Slab(slab)));
            }
        }
        let inv_dir = dir.recip();
        let mut max_t = best.map_or(self.camera.max_depth_m * 3.0, |(t, _)| t);
        if let Some(leaf) = hint
            && let Some(t) = slab_entry(&self.prims[leaf].aabb, origin, inv_dir, max_t)
        {
            max_t = t;
            best = Some((t, Hit::Leaf(leaf)));
        }
        let ray = Ray::new(origin, dir);
        if let Some((leaf, t)) = self.bvh.cast_ray(&ray, max_t, |leaf, bound| {
            slab_entry(&self.prims[leaf as usize].aabb, origin, inv_dir, bound)
        }) {
            best = Some((t, Hit::Leaf(leaf as usize)));
        }
        best
    }

    /// The colour seen along a ray hitting `prim` at parameter `t`.
    fn shade(prim: &Prim, origin: Vec3, dir: Vec3, t: f32) -> [u8; 3] {
        if prim.emissive {
            return prim.rgb.map(|c| c as u8);
        }
        let p = origin + dir * t;
        let (lo, hi) = (prim.aabb.mins, prim.aabb.maxs);
        // The face whose plane the hit point lies closest to.
        let gaps = [
            (hi.x - p.x).abs(),
            (p.x - lo.x).abs(),
            (hi.y - p.y).abs(),
            (p.y - lo.y).abs(),
            (hi.z - p.z).abs(),
            (p.z - lo.z).abs(),
        ];
        let mut face = 0;
        for k in 1..6 {
            if gaps[k] < gaps[face] {
                face = k;
            }
        }
        let distance = (dir * t).length();
        let light = FACE_LIGHT[face] / (1.0 + 0.035 * distance);
        prim.rgb.map(|c| (c * light).min(255.0) as u8)
    }

    /// Renders the view from base pose `pose`.
    pub fn render(&self, pose: BasePose) -> Frame {
        let k = self.camera.intrinsics();
        let mut world_from_camera = self.camera.world_from_camera(pose);
        world_from_camera.translation.z += self.floor_z_m;
        let (w, h) = (k.width, k.height);
        let mut rgb = vec![0u8; w * h * 3];
        let mut depth_m = vec![0f32; w * h];
        let mut instance_ids = vec![0u32; w * h];
        let origin = Vec3::from(world_from_camera.translation);
        let rotation = world_from_camera.matrix3;
        let x_step = Vec3::from(rotation.x_axis) / k.fx;
        let max_depth = self.camera.max_depth_m;
        rgb.par_chunks_mut(w * 3)
            .zip(depth_m.par_chunks_mut(w))
            .zip(instance_ids.par_chunks_mut(w))
            .enumerate()
            .for_each(|(v, ((rgb_row, depth_row), id_row))| {
                let yc = (v as f32 + 0.5 - k.cy) / k.fy;
                let row = Vec3::from(rotation * glam::Vec3A::new(-k.cx / k.fx, yc, 1.0));
                let mut hint = None;
                for u in 0..w {
                    let dir = row + x_step * (u as f32 + 0.5);
                    if let Some((t, hit)) = self.cast(origin, dir, hint) {
                        let prim = match hit {
                            Hit::Leaf(leaf) => {
                                hint = Some(leaf);
                                &self.prims[leaf]
                            }
                            Hit::Slab(slab) => slab,
                        };
                        let colour = Self::shade(prim, origin, dir, t);
                        rgb_row[u * 3..u * 3 + 3].copy_from_slice(&colour);
                        depth_row[u] = if t <= max_depth { t } else { 0.0 };
                        id_row[u] = prim.id;
                    }
                }
            });
        let mut labels = BTreeMap::new();
        let mut last = 0;
        for &id in &instance_ids {
            if id != 0 && id != last {
                last = id;
                labels
                    .entry(id)
                    .or_insert_with(|| self.labels.get(&id).cloned().unwrap_or_default());
            }
        }
        Frame {
            agent_pose: pose,
            world_from_camera,
            intrinsics: k,
            rgb,
            depth_m,
            instance_ids,
            labels,
        }
    }
}

#[cfg(test)]
mod tests {
    use glam::{Vec2, Vec3};

    use super::*;
    use crate::catalog::{Category, ColourName, RoomType};
    use crate::house::{Box3, Object, Room, StructurePart};

    /// One 6 m room with two red cubes: one straight ahead of (1, 3) facing +x, one to its
    /// right (world -y).
    fn two_cubes() -> House {
        let slab = |kind, z0: f32, z1: f32| StructurePart {
            kind,
            part: Part {
                bounds: Box3 {
                    min: Vec3::new(0.0, 0.0, z0),
                    max: Vec3::new(6.0, 6.0, z1),
                },
                rgb: [200, 200, 200],
                emissive: false,
            },
        };
        let cube = |id: u32, centre: Vec3| Object {
            id,
            category: Category::TrashCan,
            colour: ColourName::Red,
            state: None,
            room: 0,
            support: None,
            parts: vec![Part {
                bounds: Box3 {
                    min: centre - 0.2,
                    max: centre + 0.2,
                },
                rgb: ColourName::Red.rgb(),
                emissive: false,
            }],
        };
        House {
            seed: 0,
            floor: 0,
            floor_z_m: 0.0,
            wall_height_m: 2.6,
            rooms: vec![Room {
                id: 0,
                room_type: RoomType::LivingRoom,
                min: Vec2::ZERO,
                max: Vec2::splat(6.0),
            }],
            openings: Vec::new(),
            structure: vec![
                slab(StructureKind::Floor, -0.1, 0.0),
                slab(StructureKind::Ceiling, 2.6, 2.7),
            ],
            objects: vec![
                cube(1, Vec3::new(4.0, 3.0, 0.4)),
                cube(2, Vec3::new(4.0, 2.0, 0.4)),
            ],
        }
    }

    #[test]
    fn a_known_object_projects_where_the_camera_convention_says() {
        let house = two_cubes();
        let renderer = Renderer::new(&house, CameraConfig::default()).unwrap();
        let pose = BasePose::new(1.0, 3.0, 0.0);
        let frame = renderer.render(pose);
        let k = frame.intrinsics;
        let camera_from_world = frame.world_from_camera.inverse();
        for (id, front_face_centre) in
            [(1, Vec3::new(3.8, 3.0, 0.4)), (2, Vec3::new(3.8, 2.0, 0.4))]
        {
            let p = camera_from_world.transform_point3(front_face_centre);
            assert!(p.z > 0.0, "in front of the camera: {p}");
            let (u, v) = (k.fx * p.x / p.z + k.cx, k.fy * p.y / p.z + k.cy);
            let pixel = v as usize * k.width + u as usize;
            assert_eq!(frame.instance_ids[pixel], id, "object {id} at ({u}, {v})");
            assert!(
                (frame.depth_m[pixel] - p.z).abs() < 0.02,
                "{} vs {}",
                frame.depth_m[pixel],
                p.z
            );
            // Worked by hand: the face centre is 2.8 m ahead and 1.1 m below the camera (and
            // 1 m to the right for cube 2); with the -30 degree tilt that is z = 2.975 m,
            // y = -0.447 m (above the optical axis), x = 0 or 1 m.
            let (x_c, y_c, z_c) = (if id == 2 { 1.0 } else { 0.0 }, -0.4474, 2.9749);
            assert!((u - (k.cx + k.fx * x_c / z_c)).abs() < 0.5, "{u}");
            assert!((v - (k.cy + k.fy * y_c / z_c)).abs() < 0.5, "{v}");
        }
        assert_eq!(frame.labels.get(&1).map(String::as_str), Some("trash can"));
        assert_eq!(
            frame.labels.get(&FLOOR_ID).map(String::as_str),
            Some("floor")
        );
        // The optical axis points along the yaw, pitched down by the tilt.
        let forward = frame.world_from_camera.transform_vector3(Vec3::Z);
        assert!(forward.distance(Vec3::new(30_f32.to_radians().cos(), 0.0, -0.5)) < 1e-5);
        let down = frame.world_from_camera.transform_vector3(Vec3::Y);
        assert!(down.z < -0.8, "{down}");
    }

    #[test]
    fn depth_is_along_the_optical_axis_not_the_ray() {
        // Looking straight at a wall of floor: every pixel of a flat plane facing the camera
        // has the same z-depth.
        let mut house = two_cubes();
        house.objects.clear();
        house.structure.push(StructurePart {
            kind: StructureKind::Wall,
            part: Part {
                bounds: Box3 {
                    min: Vec3::new(4.0, 0.0, 0.0),
                    max: Vec3::new(4.1, 6.0, 2.6),
                },
                rgb: [220, 220, 220],
                emissive: false,
            },
        });
        let camera = CameraConfig {
            tilt_rad: 0.0,
            resolution: [64, 48],
            ..CameraConfig::default()
        };
        let frame = Renderer::new(&house, camera)
            .unwrap()
            .render(BasePose::new(1.0, 3.0, 0.0));
        let centre_row = &frame.depth_m[24 * 64..25 * 64];
        for &d in &centre_row[20..44] {
            assert!((d - 3.0).abs() < 1e-3, "{d}");
        }
    }

    #[test]
    fn the_same_house_and_pose_render_identical_bytes() {
        let house = House::generate(11);
        let camera = CameraConfig {
            resolution: [160, 120],
            ..CameraConfig::default()
        };
        let pose = house.coverage_route()[3];
        let a = Renderer::new(&house, camera.clone()).unwrap().render(pose);
        let b = Renderer::new(&House::generate(11), camera)
            .unwrap()
            .render(pose);
        assert_eq!(a, b);
        assert!(a.labels.len() > 2, "{:?}", a.labels);
        let wire = a.to_proto(4, 9);
        assert_eq!(wire.rgb.map(|i| i.data.len()), Some(160 * 120 * 3));
        assert_eq!(wire.depth.map(|i| i.data.len()), Some(160 * 120 * 4));
        let seg = wire.segmentation.unwrap();
        assert_eq!(seg.labels.len(), a.labels.len());
    }

    #[test]
    fn route_frames_are_numbered_from_the_first_index_on_a_tenth_of_a_second_clock() {
        let house = House::generate(11);
        let camera = CameraConfig {
            resolution: [32, 24],
            ..CameraConfig::default()
        };
        let renderer = Renderer::new(&house, camera).unwrap();
        let poses: Vec<BasePose> = house.coverage_route().into_iter().take(3).collect();
        let frames: Vec<v1::SensorFrame> = route_frames(&renderer, poses.clone(), 7).collect();
        let stamps: Vec<(u64, i64)> = frames.iter().map(|f| (f.index, f.timestamp_ns)).collect();
        assert_eq!(
            stamps,
            [(7, 700_000_000), (8, 800_000_000), (9, 900_000_000)]
        );
        assert_eq!(
            frames[1],
            renderer.render(poses[1]).to_proto(8, 800_000_000)
        );
        assert_eq!(frame_timestamp_ns(u64::MAX, FRAME_PERIOD_MS), i64::MAX);
    }
}
