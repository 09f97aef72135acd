//! Objects stage: each frame's instance segments are back-projected to world voxels and
//! associated to tracked objects by label and 3D box overlap. Instance ids are only used to
//! group pixels within one frame, never across frames (segmenters renumber them). Same-label
//! objects that come to overlap are merged; objects with too few voxels stay out of the graph.
//! Voxels seen as structure (walls, floor, ceiling) are remembered too, so that a segment of
//! structure the segmenter gave an object's label is recognised and not made an object.

use std::collections::{BTreeMap, HashMap, HashSet};

use glam::{IVec3, Vec3};

use crate::{FrameView, SceneGraphConfig};

/// An axis-aligned box, world frame, metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Aabb {
    pub min: Vec3,
    pub max: Vec3,
}

impl Aabb {
    fn grown(self, margin_m: f32) -> Self {
        Self {
            min: self.min - Vec3::splat(margin_m),
            max: self.max + Vec3::splat(margin_m),
        }
    }

    fn volume(self) -> f32 {
        (self.max - self.min).max(Vec3::ZERO).element_product()
    }

    fn intersection_volume(self, other: Self) -> f32 {
        (self.max.min(other.max) - self.min.max(other.min))
            .max(Vec3::ZERO)
            .element_product()
    }

    /// Intersection over the smaller volume: 1 when one box holds the other.
    fn overlap_of_smaller(self, other: Self) -> f32 {
        let smaller = self.volume().min(other.volume());
        if smaller <= 0.0 {
            return 0.0;
        }
        self.intersection_volume(other) / smaller
    }

    pub(crate) fn center(self) -> Vec3 {
        (self.min + self.max) * 0.5
    }
}

/// The pixels of one instance id in one frame, in world voxels.
#[derive(Debug, Clone)]
struct Segment {
    label: String,
    voxels: HashSet<IVec3>,
    color_sum: [f64; 3],
    color_samples: u64,
    /// How close the camera stood to it: the floor-plane distance to its nearest point seen.
    view_distance_m: f32,
}

/// An object tracked across frames.
#[derive(Debug, Clone)]
pub(crate) struct TrackedObject {
    /// The number in `object_<id>`; never reused.
    pub id: u32,
    label_votes: BTreeMap<String, u32>,
    voxels: HashSet<IVec3>,
    bounds: Aabb,
    color_sum: [f64; 3],
    color_samples: u64,
    /// Frames in which the object was seen.
    pub observation_count: u32,
    /// The closest the camera stood to it while seeing it (floor-plane distance to its
    /// nearest point seen), metres: what "seen from close by" means to a planner.
    pub closest_view_m: f32,
}

impl TrackedObject {
    /// The label most of its observations gave (ties: alphabetical, so it is deterministic).
    pub(crate) fn label(&self) -> &str {
        self.label_votes
            .iter()
            .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
            .map_or("", |(label, _)| label.as_str())
    }

    /// The box of its voxels, world frame.
    pub(crate) fn bounds(&self) -> Aabb {
        self.bounds
    }

    /// The centre of its box: a better estimate of the object's centre than the mean of the
    /// surfaces that happened to be seen.
    pub(crate) fn centroid(&self) -> Vec3 {
        self.bounds.center()
    }

    /// Mean sRGB colour of its pixels.
    pub(crate) fn mean_color(&self) -> [u8; 3] {
        if self.color_samples == 0 {
            return [0, 0, 0];
        }
        self.color_sum
            .map(|s| (s / self.color_samples as f64).round().clamp(0.0, 255.0) as u8)
    }

    fn absorb(&mut self, other: TrackedObject, voxel_size_m: f32) {
        for (label, votes) in other.label_votes {
            *self.label_votes.entry(label).or_default() += votes;
        }
        self.voxels.extend(other.voxels);
        self.bounds = voxel_bounds(&self.voxels, voxel_size_m);
        for c in 0..3 {
            self.color_sum[c] += other.color_sum[c];
        }
        self.color_samples += other.color_samples;
        self.observation_count += other.observation_count;
        self.closest_view_m = self.closest_view_m.min(other.closest_view_m);
    }
}

/// What one frame changed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ObjectsUpdate {
    pub segments: usize,
    pub created: usize,
    pub merged: usize,
    /// Segments ignored as mislabelled structure.
    pub structure: usize,
}

/// Every tracked object of a session.
#[derive(Debug, Clone, Default)]
pub(crate) struct ObjectMap {
    objects: BTreeMap<u32, TrackedObject>,
    next_id: u32,
    /// Voxels seen with a structure label (`object_ignored_labels`).
    structure: HashSet<IVec3>,
}

impl ObjectMap {
    /// Associates the frame's segments to objects (creating new ones), then merges duplicates.
    /// Points outside `config.object_{min,max}_height_m` over `floor_z_m` are another storey's.
    /// Depth readings outside `depth_range_m` are not trusted (the map's one range).
    pub(crate) fn integrate(
        &mut self,
        frame: &FrameView<'_>,
        floor_z_m: f32,
        depth_range_m: [f32; 2],
        config: &SceneGraphConfig,
    ) -> ObjectsUpdate {
        let (segments, structure) = extract_segments(frame, floor_z_m, depth_range_m, config);
        self.structure.extend(structure);
        let mut update = ObjectsUpdate {
            segments: segments.len(),
            ..ObjectsUpdate::default()
        };
        let mut seen_this_frame = HashSet::new();
        for segment in segments {
            if surface_overlap(&segment.voxels, &self.structure) >= config.object_structure_overlap
            {
                update.structure += 1;
                continue;
            }
            let bounds = voxel_bounds(&segment.voxels, config.object_voxel_size_m);
            let id = match self.associate(&segment, bounds, config) {
                Some(id) => id,
                None => {
                    let id = self.next_id;
                    self.next_id += 1;
                    update.created += 1;
                    self.objects.insert(
                        id,
                        TrackedObject {
                            id,
                            label_votes: BTreeMap::new(),
                            voxels: HashSet::new(),
                            bounds,
                            color_sum: [0.0; 3],
                            color_samples: 0,
                            observation_count: 0,
                            closest_view_m: f32::INFINITY,
                        },
                    );
                    id
                }
            };
            let Some(object) = self.objects.get_mut(&id) else {
                continue;
            };
            *object.label_votes.entry(segment.label).or_default() += 1;
            object.voxels.extend(segment.voxels);
            object.bounds = voxel_bounds(&object.voxels, config.object_voxel_size_m);
            for c in 0..3 {
                object.color_sum[c] += segment.color_sum[c];
            }
            object.color_samples += segment.color_samples;
            object.closest_view_m = object.closest_view_m.min(segment.view_distance_m);
            if seen_this_frame.insert(id) {
                object.observation_count += 1;
            }
        }
        update.merged = self.merge_duplicates(seen_this_frame, config);
        update
    }

    /// The objects big enough and seen often enough to be in the graph, by id.
    pub(crate) fn visible<'a>(
        &'a self,
        config: &SceneGraphConfig,
    ) -> impl Iterator<Item = &'a TrackedObject> + use<'a> {
        let min_voxels = config.object_min_voxels as usize;
        let min_observations = config.object_min_observations;
        self.objects.values().filter(move |o| {
            o.voxels.len() >= min_voxels && o.observation_count >= min_observations
        })
    }

    /// The best object for a segment: same label and enough box overlap, or another label
    /// when most of the segment's voxels lie on the object's (a mislabelled view of it).
    fn associate(&self, segment: &Segment, bounds: Aabb, config: &SceneGraphConfig) -> Option<u32> {
        let grown = bounds.grown(config.object_box_margin_m);
        let mut best: Option<(f32, u32)> = None;
        for object in self.objects.values() {
            let overlap = grown.overlap_of_smaller(object.bounds.grown(config.object_box_margin_m));
            if overlap < config.object_association_overlap {
                continue;
            }
            let score = if object.label_votes.contains_key(&segment.label) {
                Some(1.0 + overlap)
            } else {
                let on_surface = surface_overlap(&segment.voxels, &object.voxels);
                (on_surface >= config.object_relabel_overlap).then_some(on_surface)
            };
            if let Some(score) = score
                && best.is_none_or(|(s, _)| score > s)
            {
                best = Some((score, object.id));
            }
        }
        best.map(|(_, id)| id)
    }

    /// Merges same-label objects whose boxes overlap, checking only pairs with an object this
    /// frame touched; the older id survives. Returns how many objects were absorbed.
    fn merge_duplicates(&mut self, mut touched: HashSet<u32>, config: &SceneGraphConfig) -> usize {
        let margin_m = config.object_box_margin_m;
        let mut merged = 0;
        loop {
            let mut pair = None;
            let mut candidates: Vec<u32> = touched.iter().copied().collect();
            candidates.sort_unstable();
            'search: for a in candidates {
                let Some(oa) = self.objects.get(&a) else {
                    continue;
                };
                for ob in self.objects.values() {
                    if ob.id == a || oa.label() != ob.label() {
                        continue;
                    }
                    let overlap = oa
                        .bounds
                        .grown(margin_m)
                        .overlap_of_smaller(ob.bounds.grown(margin_m));
                    if overlap >= config.object_merge_overlap {
                        pair = Some((a.min(ob.id), a.max(ob.id)));
                        break 'search;
                    }
                }
            }
            let Some((keep, absorb)) = pair else {
                return merged;
            };
            if let Some(other) = self.objects.remove(&absorb)
                && let Some(kept) = self.objects.get_mut(&keep)
            {
                kept.absorb(other, config.object_voxel_size_m);
                merged += 1;
            }
            touched.remove(&absorb);
            touched.insert(keep);
        }
    }
}

/// The fraction of `segment` voxels within one voxel of an `object` voxel.
fn surface_overlap(segment: &HashSet<IVec3>, object: &HashSet<IVec3>) -> f32 {
    if segment.is_empty() {
        return 0.0;
    }
    let near = segment
        .iter()
        .filter(|v| {
            (-1..=1).any(|dz| {
                (-1..=1)
                    .any(|dy| (-1..=1).any(|dx| object.contains(&(**v + IVec3::new(dx, dy, dz)))))
            })
        })
        .count();
    near as f32 / segment.len() as f32
}

fn voxel_bounds(voxels: &HashSet<IVec3>, voxel_size_m: f32) -> Aabb {
    let mut min = IVec3::MAX;
    let mut max = IVec3::MIN;
    for v in voxels {
        min = min.min(*v);
        max = max.max(*v);
    }
    if voxels.is_empty() {
        return Aabb {
            min: Vec3::ZERO,
            max: Vec3::ZERO,
        };
    }
    Aabb {
        min: min.as_vec3() * voxel_size_m,
        max: (max + IVec3::ONE).as_vec3() * voxel_size_m,
    }
}

/// Groups the frame's pixels by instance id, keeping only pixels whose four neighbours share
/// the id (depth at segment borders often belongs to the background), and back-projects them.
/// Pixels with a structure label are returned apart, as voxels. Points outside the storey
/// over `floor_z_m`, and pixels whose depth is outside `depth_range_m`, are dropped.
fn extract_segments(
    frame: &FrameView<'_>,
    floor_z_m: f32,
    depth_range_m: [f32; 2],
    config: &SceneGraphConfig,
) -> (Vec<Segment>, HashSet<IVec3>) {
    let [nearest_m, farthest_m] = depth_range_m;
    let [lowest_m, highest_m] = config.object_height_range_m;
    let storey_z = floor_z_m + lowest_m..=floor_z_m + highest_m;
    let mut structure = HashSet::new();
    let k = frame.intrinsics;
    let (width, height) = (k.width, k.height);
    let stride = config.object_pixel_stride.max(1) as usize;
    let camera_m = Vec3::from(frame.world_from_camera.translation).truncate();
    let mut by_id: HashMap<u32, (Segment, u32)> = HashMap::new();
    for v in (1..height.saturating_sub(1)).step_by(stride) {
        for u in (1..width.saturating_sub(1)).step_by(stride) {
            let i = v * width + u;
            let id = frame.instance_ids[i];
            if id == 0 {
                continue;
            }
            let depth_m = frame.depth_m[i];
            if depth_m <= 0.0 || depth_m < nearest_m || depth_m > farthest_m {
                continue;
            }
            let ids = frame.instance_ids;
            if ids[i - 1] != id || ids[i + 1] != id || ids[i - width] != id || ids[i + width] != id
            {
                continue;
            }
            let Some(label) = frame.instance_labels.get(&id) else {
                continue;
            };
            let point_m = frame
                .world_from_camera
                .transform_point3(k.unproject(u, v, depth_m));
            if !storey_z.contains(&point_m.z) {
                continue;
            }
            if config.object_ignored_labels.iter().any(|l| l == label) {
                structure.insert((point_m / config.object_voxel_size_m).floor().as_ivec3());
                continue;
            }
            let (segment, points) = by_id.entry(id).or_insert_with(|| {
                (
                    Segment {
                        label: label.clone(),
                        voxels: HashSet::new(),
                        color_sum: [0.0; 3],
                        color_samples: 0,
                        view_distance_m: f32::INFINITY,
                    },
                    0,
                )
            });
            segment
                .voxels
                .insert((point_m / config.object_voxel_size_m).floor().as_ivec3());
            segment.view_distance_m = segment
                .view_distance_m
                .min(point_m.truncate().distance(camera_m));
            *points += 1;
            if let Some(rgb) = frame.rgb {
                for c in 0..3 {
                    segment.color_sum[c] += f64::from(rgb[i * 3 + c]);
                }
                segment.color_samples += 1;
            }
        }
    }
    let mut segments: Vec<Segment> = by_id
        .into_values()
        .filter(|(_, points)| *points >= config.object_min_segment_points)
        .map(|(segment, _)| segment)
        .collect();
    // Deterministic order: the map's iteration order is not.
    segments.sort_by(|a, b| {
        a.label
            .cmp(&b.label)
            .then(a.voxels.len().cmp(&b.voxels.len()).reverse())
    });
    (segments, structure)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::DEPTH_RANGE_M;
    use crate::synthetic::{BoxObject, intrinsics, look_at, render};
    use grapheqa_core::vocabulary::nearest_colour_name;

    /// Single views count, so each test can see what one frame does.
    fn config() -> SceneGraphConfig {
        SceneGraphConfig {
            object_min_observations: 1,
            ..SceneGraphConfig::default()
        }
    }

    /// Eye positions around a point at 1.5 m height, `radius_m` away.
    fn ring(center: Vec3, radius_m: f32, count: usize) -> Vec<Vec3> {
        (0..count)
            .map(|i| {
                let a = i as f32 / count as f32 * std::f32::consts::TAU;
                center + Vec3::new(a.cos() * radius_m, a.sin() * radius_m, 1.5)
            })
            .collect()
    }

    /// Integrates the scene from each eye, with instance ids reshuffled every frame.
    fn observe(boxes: &[BoxObject], eyes: &[Vec3], target: Vec3, map: &mut ObjectMap) {
        observe_on_floor(boxes, eyes, target, 0.0, map);
    }

    /// [`observe`] by a session whose floor is at `floor_z_m`.
    fn observe_on_floor(
        boxes: &[BoxObject],
        eyes: &[Vec3],
        target: Vec3,
        floor_z_m: f32,
        map: &mut ObjectMap,
    ) {
        let k = intrinsics(120, 90);
        for (frame, eye) in eyes.iter().enumerate() {
            let shuffle = |i: usize| ((i as u32 + 7 * frame as u32 + 3) % 13) * 17 + 1;
            let decoded = render(boxes, look_at(*eye, target), k, shuffle);
            map.integrate(&decoded.view(), floor_z_m, DEPTH_RANGE_M, &config());
        }
    }

    /// Issue 18: a session maps the storey it starts on; an object one storey up (seen past
    /// the ceiling band) or down (seen through a stairwell) is not in its graph.
    #[test]
    fn objects_of_other_storeys_stay_out_of_the_map() {
        let floor_z_m = 1.3;
        let chair_at = |z: f32| {
            BoxObject::new(
                Vec3::new(0.75, 0.75, z),
                Vec3::new(1.25, 1.25, z + 0.9),
                "chair",
                [186, 40, 40],
            )
        };
        let mut map = ObjectMap::default();
        for storey_z in [floor_z_m, floor_z_m + 3.0, floor_z_m - 3.0] {
            let center = Vec3::new(1.0, 1.0, storey_z);
            observe_on_floor(
                &[chair_at(storey_z)],
                &ring(center, 2.5, 4),
                center + Vec3::Z * 0.4,
                floor_z_m,
                &mut map,
            );
        }
        let objects: Vec<_> = map.visible(&config()).collect();
        assert_eq!(objects.len(), 1, "{objects:#?}");
        assert!((objects[0].centroid().z - (floor_z_m + 0.45)).abs() < 0.08);
    }

    #[test]
    fn a_box_seen_from_around_with_reshuffled_ids_is_one_object() {
        let chair = BoxObject::new(
            Vec3::new(0.75, 0.75, 0.0),
            Vec3::new(1.25, 1.25, 0.9),
            "chair",
            [186, 40, 40],
        );
        let center = Vec3::new(1.0, 1.0, 0.0);
        let eyes = ring(center, 2.5, 6);
        let mut map = ObjectMap::default();
        observe(
            std::slice::from_ref(&chair),
            &eyes,
            center + Vec3::Z * 0.4,
            &mut map,
        );

        let objects: Vec<_> = map.visible(&config()).collect();
        assert_eq!(objects.len(), 1, "{objects:#?}");
        let o = objects[0];
        assert_eq!(o.label(), "chair");
        assert_eq!(o.observation_count, 6);
        assert!(
            o.centroid().distance(Vec3::new(1.0, 1.0, 0.45)) < 0.08,
            "centroid {}",
            o.centroid()
        );
        let b = o.bounds();
        assert!(
            (b.max - b.min - Vec3::new(0.5, 0.5, 0.9))
                .abs()
                .max_element()
                < 0.12,
            "{b:?}"
        );
        assert_eq!(nearest_colour_name(o.mean_color()), "red");
        // The eyes stand 2.5 m from the box centre, 2.25 m from its nearest face.
        assert!(
            (o.closest_view_m - 2.25).abs() < 0.12,
            "{}",
            o.closest_view_m
        );
    }

    #[test]
    fn two_same_label_boxes_apart_stay_two_objects() {
        let boxes = [
            BoxObject::new(
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(0.5, 0.5, 0.9),
                "chair",
                [40, 40, 186],
            ),
            BoxObject::new(
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(1.5, 0.5, 0.9),
                "chair",
                [40, 40, 186],
            ),
        ];
        let center = Vec3::new(0.75, 0.25, 0.0);
        let mut map = ObjectMap::default();
        observe(&boxes, &ring(center, 3.0, 5), center, &mut map);
        let mut centroids: Vec<Vec3> = map.visible(&config()).map(|o| o.centroid()).collect();
        centroids.sort_by(|a, b| a.x.total_cmp(&b.x));
        assert_eq!(centroids.len(), 2, "{centroids:?}");
        assert!((centroids[0].x - 0.25).abs() < 0.1 && (centroids[1].x - 1.25).abs() < 0.1);
    }

    #[test]
    fn the_floor_seen_again_under_an_object_label_is_no_object() {
        let chair = BoxObject::new(
            Vec3::new(0.75, 0.75, 0.0),
            Vec3::new(1.25, 1.25, 0.9),
            "chair",
            [186, 40, 40],
        );
        let center = Vec3::new(1.0, 1.0, 0.0);
        let eyes = ring(center, 2.5, 4);
        let k = intrinsics(120, 90);
        let mut map = ObjectMap::default();
        // Two laps round the chair; on the second the segmenter calls the floor a bed.
        for lap in 0..2 {
            for (i, eye) in eyes.iter().enumerate() {
                let frame = (lap * eyes.len() + i) as u32;
                let id = |box_index: usize| box_index as u32 + 1 + 10 * frame;
                let mut decoded = render(
                    std::slice::from_ref(&chair),
                    look_at(*eye, center + Vec3::Z * 0.4),
                    k,
                    id,
                );
                if lap == 1 {
                    decoded.instance_labels.insert(id(1), "bed".into());
                }
                let update = map.integrate(&decoded.view(), 0.0, DEPTH_RANGE_M, &config());
                assert_eq!(update.structure, lap, "frame {frame}");
            }
        }
        let labels: Vec<&str> = map.visible(&config()).map(|o| o.label()).collect();
        assert_eq!(labels, ["chair"]);
    }

    #[test]
    fn the_front_and_back_of_a_long_box_merge_once_its_side_is_seen() {
        let couch = BoxObject::new(
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(2.0, 0.9, 0.8),
            "couch",
            [134, 86, 48],
        );
        let boxes = [couch];
        let mut map = ObjectMap::default();
        // Straight on from -y and +y: two faces 0.9 m apart, too far to associate.
        observe(
            &boxes,
            &[Vec3::new(1.0, -2.5, 0.0)],
            Vec3::new(1.0, 0.45, 0.4),
            &mut map,
        );
        observe(
            &boxes,
            &[Vec3::new(1.0, 3.4, 0.0)],
            Vec3::new(1.0, 0.45, 0.4),
            &mut map,
        );
        assert_eq!(map.visible(&config()).count(), 2);
        // From the end, the side spans both faces: one couch.
        observe(
            &boxes,
            &[Vec3::new(-2.5, 0.45, 0.0)],
            Vec3::new(1.0, 0.45, 0.4),
            &mut map,
        );
        let objects: Vec<_> = map.visible(&config()).collect();
        assert_eq!(objects.len(), 1);
        assert_eq!(objects[0].id, 0, "the older id survives");
        assert_eq!(objects[0].observation_count, 3);
    }

    #[test]
    fn a_mislabelled_view_joins_the_object_and_is_outvoted() {
        let lamp = BoxObject::new(
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(0.4, 0.4, 1.2),
            "lamp",
            [232, 200, 48],
        );
        let mut wrong = lamp.clone();
        wrong.label = "vase".into();
        let center = Vec3::new(0.2, 0.2, 0.0);
        let eyes = ring(center, 2.0, 4);
        let mut map = ObjectMap::default();
        observe(std::slice::from_ref(&lamp), &eyes, center, &mut map);
        // Seen again from near an earlier pose, with another label.
        observe(
            &[wrong],
            &[eyes[1] + Vec3::new(0.2, 0.0, 0.0)],
            center,
            &mut map,
        );
        let objects: Vec<_> = map.visible(&config()).collect();
        assert_eq!(objects.len(), 1);
        assert_eq!(objects[0].label(), "lamp");
    }

    #[test]
    fn tiny_segments_and_structure_labels_are_left_out() {
        let boxes = [
            BoxObject::new(
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(0.03, 0.03, 0.03),
                "cup",
                [236, 236, 232],
            ),
            BoxObject::new(
                Vec3::new(-1.0, 2.0, 0.0),
                Vec3::new(2.0, 2.1, 2.5),
                "wall",
                [236, 236, 232],
            ),
        ];
        let mut map = ObjectMap::default();
        observe(
            &boxes,
            &[Vec3::new(0.0, -2.0, 0.0)],
            Vec3::new(0.0, 0.5, 0.3),
            &mut map,
        );
        let labels: Vec<&str> = map.visible(&config()).map(|o| o.label()).collect();
        assert!(labels.is_empty(), "{labels:?}");
    }

    #[test]
    fn an_object_seen_once_stays_out_of_the_graph_by_default() {
        let vase = BoxObject::new(Vec3::ZERO, Vec3::new(0.4, 0.4, 0.6), "vase", [44, 84, 196]);
        let mut map = ObjectMap::default();
        observe(
            &[vase],
            &[Vec3::new(0.2, -1.2, 0.8)],
            Vec3::new(0.2, 0.2, 0.3),
            &mut map,
        );
        assert_eq!(map.visible(&config()).count(), 1);
        assert_eq!(map.visible(&SceneGraphConfig::default()).count(), 0);
    }
}
