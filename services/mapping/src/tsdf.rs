//! Stage 1: a block-hashed truncated signed distance field with colour and semantic label votes.
//!
//! Voxel -> block (8^3 voxels) -> layer (blocks in a hash map), as in nvblox. Integration is
//! projective: every voxel of every block in the frame's truncation band is projected into the
//! depth image and its distance to the measured surface along the optical axis is averaged in,
//! blocks in parallel with rayon.

use glam::{Affine3A, IVec3, Vec3, Vec3A};
use grapheqa_core::Intrinsics;
use rayon::prelude::*;
use rustc_hash::{FxHashMap, FxHashSet};

use crate::TsdfConfig;
use crate::labels::LabelId;

/// Voxels along one edge of a block.
pub(crate) const BLOCK_SIDE: usize = 8;
/// Voxels in a block.
pub(crate) const VOXELS_PER_BLOCK: usize = BLOCK_SIDE * BLOCK_SIDE * BLOCK_SIDE;

/// One voxel: signed distance to the nearest surface, its confidence, colour and label vote.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TsdfVoxel {
    /// Distance to the surface along the camera rays, metres, truncated to the truncation
    /// distance; positive in front of the surface (observed free), negative behind it.
    pub distance_m: f32,
    /// Sum of observation weights; 0 means never observed.
    pub weight: f32,
    /// Weighted mean RGB of the observations.
    pub color: [u8; 3],
    /// The label currently winning this voxel's vote (Boyer-Moore majority over observations
    /// near the surface), [`LabelId::UNLABELLED`] if none.
    pub label: LabelId,
    /// The winning label's lead in the vote.
    pub label_votes: u16,
}

impl TsdfVoxel {
    pub fn is_observed(&self) -> bool {
        self.weight > 0.0
    }

    fn vote(&mut self, label: LabelId) {
        if self.label == label {
            self.label_votes = self.label_votes.saturating_add(1);
        } else if self.label_votes == 0 {
            self.label = label;
            self.label_votes = 1;
        } else {
            self.label_votes -= 1;
        }
    }
}

/// Integer coordinates of a block: block `b` spans `[b, b + 1) * block_size_m` on each axis.
pub(crate) type BlockIndex = IVec3;

/// `BLOCK_SIDE^3` voxels, x fastest then y then z.
#[derive(Debug, Clone)]
pub struct TsdfBlock {
    pub index: BlockIndex,
    pub voxels: Box<[TsdfVoxel]>,
    /// The integration pass that last touched this block.
    updated_pass: u64,
}

impl TsdfBlock {
    fn new(index: BlockIndex) -> Self {
        Self {
            index,
            voxels: vec![TsdfVoxel::default(); VOXELS_PER_BLOCK].into_boxed_slice(),
            updated_pass: 0,
        }
    }

    /// The voxel at local coordinates (each in `0..BLOCK_SIDE`).
    pub fn voxel(&self, local: IVec3) -> &TsdfVoxel {
        &self.voxels[local_offset(local)]
    }
}

fn local_offset(local: IVec3) -> usize {
    local.x as usize + BLOCK_SIDE * (local.y as usize + BLOCK_SIDE * local.z as usize)
}

/// What one frame's integration did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct IntegrationStats {
    pub blocks_allocated: usize,
    pub blocks_updated: usize,
    pub voxels_updated: usize,
}

/// A depth image with its pose and optional colour and per-pixel labels, as integration reads it.
#[derive(Debug, Clone, Copy)]
pub struct DepthView<'a> {
    pub world_from_camera: Affine3A,
    pub intrinsics: Intrinsics,
    /// Metres along the optical axis; 0 = no measurement.
    pub depth_m: &'a [f32],
    pub rgb: Option<&'a [u8]>,
    pub labels: Option<&'a [LabelId]>,
}

/// The blocks one frame will touch; computed before integration so a caller can refuse the
/// frame (memory bound) without changing the layer.
#[derive(Debug, Clone, Default)]
pub struct BlockBand {
    pub blocks: Vec<BlockIndex>,
    /// How many of `blocks` are not allocated yet.
    pub new_blocks: usize,
}

/// A zero crossing of the distance field: a point on a reconstructed surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    pub position_m: Vec3,
    pub color: [u8; 3],
    pub label: LabelId,
}

/// The TSDF layer of one map.
#[derive(Debug, Clone)]
pub struct TsdfLayer {
    voxel_size_m: f32,
    truncation_m: f32,
    blocks: Vec<TsdfBlock>,
    index: FxHashMap<BlockIndex, usize>,
    passes: u64,
}

impl TsdfLayer {
    pub fn new(voxel_size_m: f32, truncation_m: f32) -> Self {
        Self {
            voxel_size_m,
            truncation_m,
            blocks: Vec::new(),
            index: FxHashMap::default(),
            passes: 0,
        }
    }

    pub fn voxel_size_m(&self) -> f32 {
        self.voxel_size_m
    }

    pub fn block_size_m(&self) -> f32 {
        self.voxel_size_m * BLOCK_SIDE as f32
    }

    pub fn truncation_m(&self) -> f32 {
        self.truncation_m
    }

    pub fn block_count(&self) -> usize {
        self.blocks.len()
    }

    /// Heap bytes one block costs.
    pub const fn bytes_per_block() -> usize {
        size_of::<TsdfBlock>()
            + VOXELS_PER_BLOCK * size_of::<TsdfVoxel>()
            + size_of::<(BlockIndex, usize)>()
    }

    pub fn memory_bytes(&self) -> usize {
        self.blocks.len() * Self::bytes_per_block()
    }

    pub fn blocks(&self) -> impl Iterator<Item = &TsdfBlock> {
        self.blocks.iter()
    }

    pub fn block(&self, index: BlockIndex) -> Option<&TsdfBlock> {
        self.index.get(&index).map(|&i| &self.blocks[i])
    }

    /// Global integer coordinates of the voxel containing `position_m`.
    pub fn voxel_coordinates(&self, position_m: Vec3) -> IVec3 {
        (position_m / self.voxel_size_m).floor().as_ivec3()
    }

    /// Centre of the voxel with global coordinates `voxel`.
    pub fn voxel_centre_m(&self, voxel: IVec3) -> Vec3 {
        (voxel.as_vec3() + 0.5) * self.voxel_size_m
    }

    /// The voxel with global integer coordinates `voxel`, if its block exists.
    pub fn voxel(&self, voxel: IVec3) -> Option<&TsdfVoxel> {
        let side = BLOCK_SIDE as i32;
        let block = voxel.div_euclid(IVec3::splat(side));
        let local = voxel.rem_euclid(IVec3::splat(side));
        self.block(block).map(|b| b.voxel(local))
    }

    /// The blocks within the truncation band of `view`'s depth readings in `depth_range_m`.
    pub fn block_band(&self, view: &DepthView<'_>, depth_range_m: [f32; 2]) -> BlockBand {
        let k = view.intrinsics;
        let block_size_m = self.block_size_m();
        // Sample pixels densely enough that neighbouring samples at max depth are under half a
        // block apart, and points along each ray every half truncation.
        let [min_depth_m, max_depth_m] = depth_range_m;
        let stride = ((block_size_m * k.fx.min(k.fy) / (2.0 * max_depth_m)) as usize).clamp(1, 8);
        let steps = [-1.0, -0.5, 0.0, 0.5, 1.0].map(|s| s * self.truncation_m);
        let mut band: FxHashSet<BlockIndex> = FxHashSet::default();
        for v in (0..k.height).step_by(stride) {
            for u in (0..k.width).step_by(stride) {
                let depth_m = view.depth_m[v * k.width + u];
                if depth_m < min_depth_m || depth_m > max_depth_m {
                    continue;
                }
                let ray = k.unproject(u, v, 1.0);
                let mut last = None;
                for step in steps {
                    let z = (depth_m + step).max(min_depth_m);
                    let point = view.world_from_camera.transform_point3(ray * z);
                    let block = (point / block_size_m).floor().as_ivec3();
                    if last != Some(block) {
                        band.insert(block);
                        last = Some(block);
                    }
                }
            }
        }
        let mut blocks: Vec<BlockIndex> = band.into_iter().collect();
        blocks.sort_unstable_by_key(|b| (b.z, b.y, b.x));
        let new_blocks = blocks
            .iter()
            .filter(|b| !self.index.contains_key(b))
            .count();
        BlockBand { blocks, new_blocks }
    }

    /// Fuses `view` into the blocks of `band` (from [`Self::block_band`] on this layer),
    /// allocating the new ones.
    pub fn integrate_frame(
        &mut self,
        view: &DepthView<'_>,
        band: &BlockBand,
        config: &TsdfConfig,
        depth_range_m: [f32; 2],
    ) -> IntegrationStats {
        self.passes += 1;
        let pass = self.passes;
        let mut blocks_allocated = 0;
        for &index in &band.blocks {
            let slot = match self.index.get(&index) {
                Some(&slot) => slot,
                None => {
                    self.blocks.push(TsdfBlock::new(index));
                    self.index.insert(index, self.blocks.len() - 1);
                    blocks_allocated += 1;
                    self.blocks.len() - 1
                }
            };
            self.blocks[slot].updated_pass = pass;
        }
        let integrator = BlockIntegrator::new(
            view,
            config,
            depth_range_m,
            self.voxel_size_m,
            self.truncation_m,
        );
        let voxels_updated = self
            .blocks
            .par_iter_mut()
            .filter(|block| block.updated_pass == pass)
            .map(|block| integrator.integrate_block(block))
            .sum();
        IntegrationStats {
            blocks_allocated,
            blocks_updated: band.blocks.len(),
            voxels_updated,
        }
    }

    /// Every zero crossing between observed neighbouring voxels (along +x, +y, +z), linearly
    /// interpolated; the colour and label are the nearer voxel's. Pairs with a truncated value
    /// are skipped: their crossing is not a surface, only the edge of what was seen.
    pub fn surface_points(&self) -> Vec<SurfacePoint> {
        let near_m = self.truncation_m;
        let side = BLOCK_SIDE as i32;
        let mut points = Vec::new();
        for block in &self.blocks {
            let origin = block.index * side;
            for (offset, voxel) in block.voxels.iter().enumerate() {
                if !voxel.is_observed() || voxel.distance_m.abs() >= near_m {
                    continue;
                }
                let local = IVec3::new(
                    (offset % BLOCK_SIDE) as i32,
                    ((offset / BLOCK_SIDE) % BLOCK_SIDE) as i32,
                    (offset / (BLOCK_SIDE * BLOCK_SIDE)) as i32,
                );
                let global = origin + local;
                for axis in [IVec3::X, IVec3::Y, IVec3::Z] {
                    let Some(next) = self.voxel(global + axis) else {
                        continue;
                    };
                    let (a, b) = (voxel.distance_m, next.distance_m);
                    if !next.is_observed() || b.abs() >= near_m || (a > 0.0) == (b > 0.0) {
                        continue;
                    }
                    let t = a / (a - b);
                    let nearer = if t < 0.5 { voxel } else { next };
                    points.push(SurfacePoint {
                        position_m: self.voxel_centre_m(global)
                            + axis.as_vec3() * (t * self.voxel_size_m),
                        color: nearer.color,
                        label: nearer.label,
                    });
                }
            }
        }
        points
    }
}

/// Per-frame constants of the voxel loop.
struct BlockIntegrator<'a> {
    view: &'a DepthView<'a>,
    camera_from_world: Affine3A,
    voxel_size_m: f32,
    truncation_m: f32,
    label_band_m: f32,
    min_depth_m: f32,
    max_depth_m: f32,
    max_weight: f32,
}

impl<'a> BlockIntegrator<'a> {
    fn new(
        view: &'a DepthView<'a>,
        config: &TsdfConfig,
        [min_depth_m, max_depth_m]: [f32; 2],
        voxel_size_m: f32,
        truncation_m: f32,
    ) -> Self {
        Self {
            view,
            camera_from_world: view.world_from_camera.inverse(),
            voxel_size_m,
            truncation_m,
            label_band_m: voxel_size_m,
            min_depth_m,
            max_depth_m,
            max_weight: config.max_weight,
        }
    }

    /// Projects every voxel of `block` into the depth image and averages in its distance;
    /// returns how many voxels changed.
    fn integrate_block(&self, block: &mut TsdfBlock) -> usize {
        let k = self.view.intrinsics;
        let (width, height) = (k.width as f32, k.height as f32);
        let rotation = self.camera_from_world.matrix3;
        let block_origin_m = block.index.as_vec3a() * (self.voxel_size_m * BLOCK_SIDE as f32);
        let first_centre_m = block_origin_m + Vec3A::splat(0.5 * self.voxel_size_m);
        let step_x = rotation.x_axis * self.voxel_size_m;
        let step_y = rotation.y_axis * self.voxel_size_m;
        let step_z = rotation.z_axis * self.voxel_size_m;
        let base = self.camera_from_world.transform_point3a(first_centre_m);
        let mut updated = 0;
        let mut offset = 0;
        for z in 0..BLOCK_SIDE {
            let plane = base + step_z * z as f32;
            for y in 0..BLOCK_SIDE {
                let mut point = plane + step_y * y as f32;
                for _ in 0..BLOCK_SIDE {
                    let voxel_offset = offset;
                    let point_in_camera = point;
                    offset += 1;
                    point += step_x;
                    let z_m = point_in_camera.z;
                    if z_m < self.min_depth_m {
                        continue;
                    }
                    let inv_z = 1.0 / z_m;
                    // Pixel (u, v) spans [u, u + 1) x [v, v + 1), centre at +0.5.
                    let u = k.fx * point_in_camera.x * inv_z + k.cx;
                    let v = k.fy * point_in_camera.y * inv_z + k.cy;
                    if !(u >= 0.0 && v >= 0.0 && u < width && v < height) {
                        continue;
                    }
                    let pixel = v as usize * k.width + u as usize;
                    let depth_m = self.view.depth_m[pixel];
                    if depth_m < self.min_depth_m || depth_m > self.max_depth_m {
                        continue;
                    }
                    let sdf_m = depth_m - z_m;
                    if sdf_m < -self.truncation_m {
                        continue;
                    }
                    let voxel = &mut block.voxels[voxel_offset];
                    self.update_voxel(voxel, sdf_m.min(self.truncation_m), pixel);
                    updated += 1;
                }
            }
        }
        updated
    }

    fn update_voxel(&self, voxel: &mut TsdfVoxel, tsdf_m: f32, pixel: usize) {
        // Observations far behind the surface are the least reliable (they are what smears
        // corners), so their weight drops linearly to zero at the truncation distance (voxblox).
        let behind_m = -tsdf_m - self.voxel_size_m;
        let observation_weight = if behind_m > 0.0 {
            (1.0 - behind_m / (self.truncation_m - self.voxel_size_m)).max(0.05)
        } else {
            1.0
        };
        let old_weight = voxel.weight;
        let new_weight = old_weight + observation_weight;
        let inv_new_weight = 1.0 / new_weight;
        voxel.distance_m =
            (voxel.distance_m * old_weight + tsdf_m * observation_weight) * inv_new_weight;
        // Colour only near a surface: free space clamped at +truncation says nothing about it.
        if tsdf_m < self.truncation_m
            && let Some(rgb) = self.view.rgb
        {
            let observed = &rgb[pixel * 3..pixel * 3 + 3];
            for (channel, &c) in voxel.color.iter_mut().zip(observed) {
                let mixed = (f32::from(*channel) * old_weight + f32::from(c) * observation_weight)
                    * inv_new_weight;
                *channel = (mixed + 0.5) as u8;
            }
        }
        if let Some(labels) = self.view.labels {
            let label = labels[pixel];
            if label != LabelId::UNLABELLED && tsdf_m.abs() < self.label_band_m {
                voxel.vote(label);
            }
        }
        voxel.weight = new_weight.min(self.max_weight);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::Frame;
    use crate::labels::LabelVocabulary;
    use crate::test_scene::{Scene, SceneBox, box_distance_m, camera, robot_camera};
    use grapheqa_scene_graph::DEPTH_RANGE_M;

    fn integrate(
        layer: &mut TsdfLayer,
        labels: &mut LabelVocabulary,
        scene: &Scene,
        pose: Affine3A,
    ) {
        let config = TsdfConfig::default();
        let frame = Frame::from_proto(
            Some(&scene.render(0, pose)),
            &grapheqa_core::WorldExtent::default(),
        )
        .unwrap();
        let pixel_labels = labels.pixel_labels(&frame);
        let view = DepthView {
            world_from_camera: frame.world_from_camera,
            intrinsics: frame.intrinsics,
            depth_m: &frame.depth_m,
            rgb: frame.rgb.as_deref(),
            labels: pixel_labels.as_deref(),
        };
        let band = layer.block_band(&view, DEPTH_RANGE_M);
        let stats = layer.integrate_frame(&view, &band, &config, DEPTH_RANGE_M);
        assert!(stats.voxels_updated > 0);
    }

    #[test]
    fn a_plane_is_reconstructed_within_a_voxel() {
        let config = TsdfConfig::default();
        let scene = Scene {
            floor: true,
            ..Scene::default()
        };
        let mut layer = TsdfLayer::new(config.voxel_size_m, config.truncation_m);
        let mut labels = LabelVocabulary::default();
        for (i, yaw) in [0.0f32, 0.4, -0.4].into_iter().enumerate() {
            integrate(
                &mut layer,
                &mut labels,
                &scene,
                robot_camera(0.1 * i as f32, 0.0, yaw),
            );
        }
        let points = layer.surface_points();
        assert!(points.len() > 500, "{} surface points", points.len());
        let worst = points
            .iter()
            .map(|p| p.position_m.z.abs())
            .fold(0.0, f32::max);
        let mean = points.iter().map(|p| p.position_m.z.abs()).sum::<f32>() / points.len() as f32;
        assert!(worst < config.voxel_size_m, "worst plane error {worst} m");
        assert!(
            mean < 0.25 * config.voxel_size_m,
            "mean plane error {mean} m"
        );
        // The floor seen from 1.5 m up at -30 degrees spans metres ahead of the camera.
        let far = points.iter().map(|p| p.position_m.x).fold(0.0, f32::max);
        assert!(far > 3.0, "floor reconstructed only to x = {far}");
    }

    #[test]
    fn a_box_is_reconstructed_within_a_voxel_and_keeps_its_label() {
        let config = TsdfConfig::default();
        let (min, max) = (Vec3::new(1.53, -0.41, 0.0), Vec3::new(2.37, 0.46, 0.93));
        let scene = Scene {
            floor: true,
            boxes: vec![SceneBox {
                min,
                max,
                instance_id: 7,
                label: "cabinet",
            }],
            ..Scene::default()
        };
        let mut layer = TsdfLayer::new(config.voxel_size_m, config.truncation_m);
        let mut labels = LabelVocabulary::default();
        let centre = (min + max) / 2.0;
        for step in 0..8 {
            let angle = step as f32 * std::f32::consts::TAU / 8.0;
            let position = centre + Vec3::new(angle.cos(), angle.sin(), 0.0) * 2.0;
            let yaw = (centre.y - position.y).atan2(centre.x - position.x);
            integrate(
                &mut layer,
                &mut labels,
                &scene,
                camera(position.x, position.y, 1.5, yaw, -0.5),
            );
        }
        let points = layer.surface_points();
        assert!(points.len() > 300, "{} surface points", points.len());
        let errors: Vec<f32> = points
            .iter()
            .map(|p| {
                box_distance_m(p.position_m, min, max)
                    .abs()
                    .min(p.position_m.z.abs())
            })
            .collect();
        let worst = errors.iter().copied().fold(0.0, f32::max);
        let mean = errors.iter().sum::<f32>() / errors.len() as f32;
        assert!(worst < config.voxel_size_m, "worst box error {worst} m");
        assert!(mean < 0.25 * config.voxel_size_m, "mean box error {mean} m");
        let cabinet = labels.id("cabinet").unwrap();
        let on_box: Vec<_> = points.iter().filter(|p| p.position_m.z > 0.15).collect();
        let labelled = on_box.iter().filter(|p| p.label == cabinet).count();
        assert!(on_box.len() > 200, "{} points on the box", on_box.len());
        assert!(
            labelled * 10 >= on_box.len() * 9,
            "{labelled} of {} points labelled",
            on_box.len()
        );
    }

    #[test]
    fn re_integrating_the_same_frame_does_not_allocate_new_blocks() {
        let config = TsdfConfig::default();
        let scene = Scene::room(4.0, 3.0, None);
        let mut layer = TsdfLayer::new(config.voxel_size_m, config.truncation_m);
        let mut labels = LabelVocabulary::default();
        integrate(&mut layer, &mut labels, &scene, robot_camera(1.0, 1.5, 0.0));
        let blocks = layer.block_count();
        assert!(blocks > 0);
        integrate(&mut layer, &mut labels, &scene, robot_camera(1.0, 1.5, 0.0));
        assert_eq!(layer.block_count(), blocks);
        assert_eq!(layer.memory_bytes(), blocks * TsdfLayer::bytes_per_block());
    }
}
