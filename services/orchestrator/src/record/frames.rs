//! What the episode record keeps of the agent's sensing, for viewers (Rerun) and for replaying
//! an episode: per kept environment frame a `frames/NNNNN/` directory (camera intrinsics and
//! `world_from_camera`, RGB, depth and segmentation as PNGs, `frame.json` describing them),
//! and per planning step the occupancy map and the planned path. The layout is documented in
//! the crate README ("The episode record").
//!
//! Frames are decoded by the one wire decoder ([`grapheqa_core::Frame`]) and encoded with the
//! workspace's `image` crate; encoding runs on a blocking thread.

use std::io::{self, Cursor};

use grapheqa_core::{CellState, Frame, FrameError, FreeSpaceGrid, GridError, WorldExtent};
use grapheqa_proto::v1::{GetOccupancyResponse, Pose2D, SensorFrame};
use image::{ExtendedColorType, ImageEncoder as _, codecs::png::PngEncoder};
use serde::{Deserialize, Serialize};
use serde_json::json;
use tokio::sync::mpsc;

use super::RecordWriter;

/// Depth in the record's `depth.png`: metres per unit (u16 millimetres).
pub(crate) const DEPTH_M_PER_UNIT: f64 = 1e-3;

/// `[orchestrator.record_frames]`: which environment frames the episode record keeps, and at
/// what resolution. The occupancy map and the planned path of every planning step are always
/// kept (a few kilobytes each).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct FrameRecordConfig {
    /// Keeps every Nth frame the environment delivers, counted over the episode from its
    /// first frame (1 = every frame); 0 keeps none. Default 1.
    pub every_n: u32,
    /// Divides each image side by this before writing (1 = the sensor's resolution), and the
    /// intrinsics with it. Default 2: a 640×480 frame is kept at 320×240.
    pub downscale: u32,
}

impl Default for FrameRecordConfig {
    fn default() -> Self {
        Self {
            every_n: 1,
            downscale: 2,
        }
    }
}

/// The largest accepted `downscale`.
const MAX_DOWNSCALE: u32 = 16;

impl FrameRecordConfig {
    /// Checks the parameters; on error returns the offending key and why.
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        if !(1..=MAX_DOWNSCALE).contains(&self.downscale) {
            return Err((
                "downscale",
                format!("must be in 1..={MAX_DOWNSCALE}, got {}", self.downscale),
            ));
        }
        Ok(())
    }

    /// Whether the episode's `sequence`-th frame (0-based) is kept.
    pub(crate) fn keeps(&self, sequence: u64) -> bool {
        self.every_n > 0 && sequence.is_multiple_of(u64::from(self.every_n))
    }
}

/// The directory of the episode's `sequence`-th frame inside the record.
pub(crate) fn frame_dir(sequence: u64) -> String {
    format!("frames/{sequence:05}")
}

/// One kept frame, as `frames.json` lists it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub(crate) struct KeptFrame {
    pub sequence: u64,
    /// The environment's `SensorFrame.index`.
    pub index: u64,
    /// Planning steps decided before the frame was taken: 0 for the reset's (and a map-first
    /// walk's) frames, s + 1 for the walk after step s.
    pub planning_steps: u32,
    pub dir: String,
}

/// One frame stream of the episode as the record sees it: where its frames are numbered from
/// and how many planning steps were decided before it.
pub(crate) struct FrameRecording<'a> {
    pub record: &'a RecordWriter,
    /// Frames the environment delivered in the episode before this stream.
    pub first_sequence: u64,
    pub planning_steps: u32,
}

impl FrameRecording<'_> {
    /// Whether the episode's `sequence`-th frame is kept.
    pub(crate) fn keeps(&self, sequence: u64) -> bool {
        self.record.frames().keeps(sequence)
    }

    /// Encodes (on a blocking thread) and writes the kept frames `(sequence, frame)` as they
    /// arrive; returns them. A frame the decoder refuses is left out and logged (mapping
    /// refuses it too and fails the episode, naming the field); a failed write is an error.
    pub(crate) async fn keep(
        &self,
        mut frames: mpsc::Receiver<(u64, SensorFrame)>,
    ) -> io::Result<Vec<KeptFrame>> {
        let downscale = self.record.frames().downscale;
        let planning_steps = self.planning_steps;
        let mut kept = Vec::new();
        while let Some((sequence, frame)) = frames.recv().await {
            let index = frame.index;
            let encoded = tokio::task::spawn_blocking(move || {
                encode_frame(&frame, sequence, planning_steps, downscale)
            })
            .await
            .map_err(|e| io::Error::other(format!("frame encoder failed: {e}")))?;
            let files = match encoded {
                Ok(files) => files,
                Err(error) => {
                    tracing::warn!(sequence, %error, "frame not recorded");
                    continue;
                }
            };
            for (path, bytes) in files {
                self.record
                    .write(&path, &bytes)
                    .await
                    .map_err(|e| io::Error::new(e.kind(), format!("{path}: {e}")))?;
            }
            kept.push(KeptFrame {
                sequence,
                index,
                planning_steps,
                dir: frame_dir(sequence),
            });
        }
        Ok(kept)
    }
}

/// The files of one kept frame, relative to the record: `(path, bytes)`, `frame.json` last.
pub(crate) type FrameFiles = Vec<(String, Vec<u8>)>;

/// Why a frame or grid could not be encoded.
#[derive(Debug, thiserror::Error)]
pub(crate) enum EncodeError {
    #[error(transparent)]
    Frame(#[from] FrameError),
    #[error("{}: {}", .0.field, .0.reason)]
    Grid(GridError),
    #[error("encoding {what}: {source}")]
    Png {
        what: &'static str,
        source: image::ImageError,
    },
    #[error("{what}: {reason}")]
    Unrecordable { what: &'static str, reason: String },
}

fn png(
    what: &'static str,
    bytes: &[u8],
    width: usize,
    height: usize,
    color: ExtendedColorType,
) -> Result<Vec<u8>, EncodeError> {
    let mut out = Vec::new();
    let (width, height) = (side(width)?, side(height)?);
    PngEncoder::new(Cursor::new(&mut out))
        .write_image(bytes, width, height, color)
        .map_err(|source| EncodeError::Png { what, source })?;
    Ok(out)
}

fn side(pixels: usize) -> Result<u32, EncodeError> {
    u32::try_from(pixels).map_err(|_| EncodeError::Unrecordable {
        what: "image size",
        reason: format!("{pixels} pixels per side"),
    })
}

/// A 16-bit grey PNG of `values`.
fn png16(
    what: &'static str,
    values: &[u16],
    width: usize,
    height: usize,
) -> Result<Vec<u8>, EncodeError> {
    // The encoder takes 16-bit samples in native byte order.
    let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_ne_bytes()).collect();
    png(what, &bytes, width, height, ExtendedColorType::L16)
}

/// The sensor image sampled at every `factor`-th pixel: the pixel right of and below the
/// centre of each `factor`×`factor` block (exactly it for odd factors, half a sensor pixel off
/// for even ones), so no depth or id is blended with its neighbour's.
fn sampled<T: Copy>(values: &[T], width: usize, factor: usize) -> Vec<T> {
    let height = values.len() / width;
    let (w, h) = (width / factor, height / factor);
    let mut out = Vec::with_capacity(w * h);
    for v in 0..h {
        let row = (v * factor + factor / 2) * width;
        out.extend((0..w).map(|u| values[row + u * factor + factor / 2]));
    }
    out
}

/// RGB8 averaged over each `factor`×`factor` block.
fn averaged_rgb(rgb: &[u8], width: usize, factor: usize) -> Vec<u8> {
    let height = rgb.len() / (3 * width);
    let (w, h) = (width / factor, height / factor);
    let count = (factor * factor) as u32;
    let mut out = Vec::with_capacity(w * h * 3);
    for v in 0..h {
        for u in 0..w {
            let mut sum = [0_u32; 3];
            for dv in 0..factor {
                let row = (v * factor + dv) * width;
                for du in 0..factor {
                    let at = 3 * (row + u * factor + du);
                    for (s, c) in sum.iter_mut().zip(&rgb[at..at + 3]) {
                        *s += u32::from(*c);
                    }
                }
            }
            // A mean of u8 values fits a u8.
            out.extend(sum.map(|s| ((s + count / 2) / count) as u8));
        }
    }
    out
}

/// Depth in millimetres, rounded; 0 (no measurement) where the sensor had none or the depth
/// is beyond the 65.535 m a u16 holds.
fn depth_mm(depth_m: &[f32]) -> Vec<u16> {
    depth_m
        .iter()
        .map(|d| {
            let mm = (f64::from(*d) / DEPTH_M_PER_UNIT).round();
            if mm > 0.0 && mm <= f64::from(u16::MAX) {
                mm as u16
            } else {
                0
            }
        })
        .collect()
}

/// Encodes the episode's `sequence`-th frame: `rgb.png` (RGB8), `depth.png` (u16 mm),
/// `segmentation.png` (u16 values, 0 unlabelled, k the k-th entry of `frame.json`'s labels)
/// and `frame.json`, each only for what the frame carries.
pub(crate) fn encode_frame(
    frame: &SensorFrame,
    sequence: u64,
    planning_steps: u32,
    downscale: u32,
) -> Result<FrameFiles, EncodeError> {
    // The orchestrator checks no world bounds of its own: mapping refuses a frame outside its
    // configured extent, naming the field.
    let decoded = Frame::from_proto(frame, &WorldExtent::largest())?;
    let factor = downscale.max(1) as usize;
    let (width, height) = (decoded.width / factor, decoded.height / factor);
    if width == 0 || height == 0 {
        return Err(EncodeError::Unrecordable {
            what: "frame",
            reason: format!(
                "{}x{} is smaller than [orchestrator.record_frames] downscale {downscale}",
                decoded.width, decoded.height
            ),
        });
    }
    let dir = frame_dir(sequence);
    let mut files = FrameFiles::new();
    let mut meta = json!({
        "sequence": sequence,
        "index": frame.index,
        "timestampNs": frame.timestamp_ns,
        "planningSteps": planning_steps,
        "worldFromCamera": frame.world_from_camera,
        "agentPose": {
            "x": decoded.agent_pose.position_m.x,
            "y": decoded.agent_pose.position_m.y,
            "yawRad": decoded.agent_pose.yaw_rad,
        },
        "width": width,
        "height": height,
        "downscale": factor,
    });
    // The wire values (f64) divided by the factor: the camera of the recorded images, with
    // pixel (u, v) spanning [u, u + 1) as the sensor's.
    if let Some(k) = &frame.intrinsics {
        let f = factor as f64;
        meta["intrinsics"] = json!({
            "width": width, "height": height,
            "fx": k.fx / f, "fy": k.fy / f, "cx": k.cx / f, "cy": k.cy / f,
        });
    }
    if let Some(rgb) = &decoded.rgb {
        let rgb = match factor {
            1 => rgb.clone(),
            _ => averaged_rgb(rgb, decoded.width, factor),
        };
        let bytes = png("rgb", &rgb, width, height, ExtendedColorType::Rgb8)?;
        files.push((format!("{dir}/rgb.png"), bytes));
        meta["rgb"] = json!("rgb.png");
    }
    if let Some(depth_m) = &decoded.depth_m {
        let mm = depth_mm(&sampled(depth_m, decoded.width, factor));
        files.push((
            format!("{dir}/depth.png"),
            png16("depth", &mm, width, height)?,
        ));
        meta["depth"] = json!({"file": "depth.png", "metresPerUnit": DEPTH_M_PER_UNIT});
    }
    if let Some(segmentation) = &decoded.segmentation {
        let ids = sampled(&segmentation.instance_ids, decoded.width, factor);
        let mut present: Vec<u32> = ids.iter().copied().filter(|id| *id != 0).collect();
        present.sort_unstable();
        present.dedup();
        if present.len() > usize::from(u16::MAX) {
            return Err(EncodeError::Unrecordable {
                what: "frame.segmentation",
                reason: format!("{} instances do not fit a u16 image", present.len()),
            });
        }
        // Dense values, so any u32 ids fit the 16-bit image; the table keeps the ids.
        let value = |id: u32| match present.binary_search(&id) {
            Ok(k) => (k + 1) as u16,
            Err(_) => 0,
        };
        let values: Vec<u16> = ids.iter().map(|id| value(*id)).collect();
        let bytes = png16("segmentation", &values, width, height)?;
        files.push((format!("{dir}/segmentation.png"), bytes));
        let labels: Vec<_> = present
            .iter()
            .enumerate()
            .map(|(k, id)| {
                json!({
                    "value": k + 1,
                    "instanceId": id,
                    "label": segmentation.labels.get(id).cloned().unwrap_or_default(),
                })
            })
            .collect();
        meta["segmentation"] = json!({"file": "segmentation.png", "labels": labels});
    }
    let meta = serde_json::to_vec_pretty(&meta).map_err(|e| EncodeError::Unrecordable {
        what: "frame.json",
        reason: e.to_string(),
    })?;
    files.push((format!("{dir}/frame.json"), meta));
    Ok(files)
}

/// `occupancy.png` values: what a cell is. Grey levels a person can read (black walls, white
/// free space, grey unknown) that a viewer maps to classes.
pub(crate) const OCCUPANCY_OCCUPIED: u8 = 0;
pub(crate) const OCCUPANCY_UNEXPLORED: u8 = 128;
pub(crate) const OCCUPANCY_NAVIGABLE: u8 = 224;
pub(crate) const OCCUPANCY_FREE: u8 = 255;

/// The step's occupancy map: `occupancy.png` (8-bit grey, one pixel per cell, top row the
/// grid's last row so +y is up) and `occupancy.json` (cell size, origin, floor height, values).
pub(crate) fn encode_occupancy(
    response: &GetOccupancyResponse,
) -> Result<(Vec<u8>, Vec<u8>), EncodeError> {
    let wire = response.grid.clone().unwrap_or_default();
    let grid = FreeSpaceGrid::from_proto(&wire).map_err(EncodeError::Grid)?;
    let mut pixels = Vec::with_capacity(grid.cells.len());
    for row in (0..grid.height).rev() {
        for col in 0..grid.width {
            let at = row * grid.width + col;
            pixels.push(match (grid.cells[at], grid.navigable[at]) {
                (CellState::Occupied, _) => OCCUPANCY_OCCUPIED,
                (CellState::Unexplored, _) => OCCUPANCY_UNEXPLORED,
                (CellState::Free, true) => OCCUPANCY_NAVIGABLE,
                (CellState::Free, false) => OCCUPANCY_FREE,
            });
        }
    }
    let image = match grid.width * grid.height {
        0 => Vec::new(),
        _ => png(
            "occupancy",
            &pixels,
            grid.width,
            grid.height,
            ExtendedColorType::L8,
        )?,
    };
    let origin = wire.origin.unwrap_or_default();
    let meta = json!({
        "image": "occupancy.png",
        "cellSizeM": wire.cell_size_m,
        "originM": [origin.x, origin.y],
        "width": grid.width,
        "height": grid.height,
        "floorZM": response.floor.as_ref().map(|f| f.z_m),
        "rowOrder": "top row = largest y (the grid's last row)",
        "values": {
            "occupied": OCCUPANCY_OCCUPIED,
            "unexplored": OCCUPANCY_UNEXPLORED,
            "navigable": OCCUPANCY_NAVIGABLE,
            "free": OCCUPANCY_FREE,
        },
    });
    let meta = serde_json::to_vec_pretty(&meta).map_err(|e| EncodeError::Unrecordable {
        what: "occupancy.json",
        reason: e.to_string(),
    })?;
    Ok((image, meta))
}

/// The step's planned path: the node it goes to and the base poses (world frame, on the floor).
pub(crate) fn path_json(target_id: &str, poses: &[Pose2D]) -> Vec<u8> {
    let poses: Vec<_> = poses
        .iter()
        .map(|p| json!({"x": p.x, "y": p.y, "yawRad": p.yaw_rad}))
        .collect();
    serde_json::to_vec_pretty(&json!({"targetId": target_id, "poses": poses})).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use grapheqa_proto::v1::{
        CameraIntrinsics, DepthEncoding, DepthImage, InstanceLabel, MapFloor, OccupancyGrid, Pose,
        Quaternion, RgbImage, SegmentationImage, Vec2, Vec3,
    };

    use super::*;

    /// A 4×2 frame: RGB ramps, depth 1..8 m, two instances with large ids.
    fn frame() -> SensorFrame {
        let (w, h) = (4_u32, 2_u32);
        let rgb: Vec<u8> = (0..w * h * 3).map(|i| (i * 10) as u8).collect();
        let depth: Vec<u8> = (1..=w * h)
            .flat_map(|i| ((i * 1000) as u16).to_le_bytes())
            .collect();
        let ids: Vec<u8> = [0_u32, 7, 7, 1 << 30, 0, 7, 1 << 30, 1 << 30]
            .iter()
            .flat_map(|id| id.to_le_bytes())
            .collect();
        SensorFrame {
            index: 9,
            timestamp_ns: 5,
            world_from_camera: Some(Pose {
                translation: Some(Vec3 {
                    x: 1.0,
                    y: 2.0,
                    z: 1.5,
                }),
                rotation: Some(Quaternion {
                    w: 1.0,
                    ..Default::default()
                }),
            }),
            intrinsics: Some(CameraIntrinsics {
                width: w,
                height: h,
                fx: 3.0,
                fy: 3.0,
                cx: 2.0,
                cy: 1.0,
            }),
            rgb: Some(RgbImage {
                width: w,
                height: h,
                data: rgb.into(),
            }),
            depth: Some(DepthImage {
                width: w,
                height: h,
                encoding: DepthEncoding::U16Mm.into(),
                data: depth.into(),
            }),
            segmentation: Some(SegmentationImage {
                width: w,
                height: h,
                data: ids.into(),
                labels: vec![
                    InstanceLabel {
                        instance_id: 7,
                        label: "Chair".into(),
                        score: 0.0,
                    },
                    InstanceLabel {
                        instance_id: 1 << 30,
                        label: "table".into(),
                        score: 0.0,
                    },
                ],
            }),
            agent_pose: None,
        }
    }

    fn file<'a>(files: &'a FrameFiles, name: &str) -> &'a [u8] {
        &files.iter().find(|(p, _)| p.ends_with(name)).unwrap().1
    }

    #[test]
    fn a_frame_is_kept_losslessly_at_full_resolution() {
        let sent = frame();
        let files = encode_frame(&sent, 3, 1, 1).unwrap();
        let names: Vec<&str> = files.iter().map(|(p, _)| p.as_str()).collect();
        assert_eq!(
            names,
            [
                "frames/00003/rgb.png",
                "frames/00003/depth.png",
                "frames/00003/segmentation.png",
                "frames/00003/frame.json"
            ]
        );
        let rgb = image::load_from_memory(file(&files, "rgb.png")).unwrap();
        assert_eq!(rgb.to_rgb8().into_raw(), sent.rgb.unwrap().data.to_vec());
        let depth = image::load_from_memory(file(&files, "depth.png"))
            .unwrap()
            .into_luma16();
        assert_eq!(
            depth.into_raw(),
            [1000, 2000, 3000, 4000, 5000, 6000, 7000, 8000]
        );
        let segmentation = image::load_from_memory(file(&files, "segmentation.png"))
            .unwrap()
            .into_luma16();
        assert_eq!(segmentation.into_raw(), [0, 1, 1, 2, 0, 1, 2, 2]);
        let meta: serde_json::Value = serde_json::from_slice(file(&files, "frame.json")).unwrap();
        assert_eq!(meta["sequence"], 3);
        assert_eq!(meta["index"], 9);
        assert_eq!(meta["planningSteps"], 1);
        assert_eq!(meta["intrinsics"]["fx"], 3.0);
        assert_eq!(meta["worldFromCamera"]["translation"]["z"], 1.5);
        assert_eq!(
            meta["segmentation"]["labels"],
            json!([
                {"value": 1, "instanceId": 7, "label": "chair"},
                {"value": 2, "instanceId": 1 << 30, "label": "table"},
            ])
        );
    }

    #[test]
    fn downscaling_divides_the_images_and_the_intrinsics() {
        let files = encode_frame(&frame(), 0, 0, 2).unwrap();
        let meta: serde_json::Value = serde_json::from_slice(file(&files, "frame.json")).unwrap();
        assert_eq!(
            meta["intrinsics"],
            json!({"width": 2, "height": 1, "fx": 1.5, "fy": 1.5, "cx": 1.0, "cy": 0.5})
        );
        let rgb = image::load_from_memory(file(&files, "rgb.png"))
            .unwrap()
            .to_rgb8();
        // The first block's red: pixels 0, 1 (row 0) and 4, 5 (row 1) -> 0, 30, 120, 150.
        assert_eq!(rgb.dimensions(), (2, 1));
        assert_eq!(rgb.get_pixel(0, 0).0[0], 75);
        // Depth and ids come from the pixel below and right of each block's centre.
        let depth = image::load_from_memory(file(&files, "depth.png"))
            .unwrap()
            .into_luma16();
        assert_eq!(depth.into_raw(), [6000, 8000]);
        let too_small = encode_frame(&frame(), 0, 0, 3).unwrap_err();
        assert!(too_small.to_string().contains("downscale 3"), "{too_small}");
    }

    #[test]
    fn a_frame_the_decoder_refuses_is_not_encoded_and_says_why() {
        let mut bad = frame();
        bad.depth.as_mut().unwrap().data = vec![0; 3].into();
        let error = encode_frame(&bad, 0, 0, 1).unwrap_err();
        assert!(error.to_string().starts_with("frame.depth.data"), "{error}");
    }

    #[test]
    fn depth_beyond_a_u16_or_missing_is_no_measurement() {
        assert_eq!(depth_mm(&[0.0, 0.0004, 1.2345, 70.0]), [0, 0, 1235, 0]);
    }

    #[test]
    fn the_occupancy_map_is_drawn_with_y_up() {
        // 2×2: row 0 (y = origin) occupied | navigable, row 1 unexplored | free.
        let response = GetOccupancyResponse {
            grid: Some(OccupancyGrid {
                cell_size_m: 0.1,
                origin: Some(Vec2 { x: -1.0, y: 2.0 }),
                width: 2,
                height: 2,
                cells: vec![3, 2, 1, 2].into(),
                navigable: vec![0, 1, 0, 0].into(),
            }),
            floor: Some(MapFloor {
                z_m: 0.25,
                ..Default::default()
            }),
            ..Default::default()
        };
        let (image, meta) = encode_occupancy(&response).unwrap();
        let image = image::load_from_memory(&image).unwrap().into_luma8();
        assert_eq!(
            image.into_raw(),
            [
                OCCUPANCY_UNEXPLORED,
                OCCUPANCY_FREE,
                OCCUPANCY_OCCUPIED,
                OCCUPANCY_NAVIGABLE
            ]
        );
        let meta: serde_json::Value = serde_json::from_slice(&meta).unwrap();
        assert_eq!(meta["originM"], json!([-1.0, 2.0]));
        assert_eq!(meta["floorZM"], 0.25);
        let broken = GetOccupancyResponse {
            grid: Some(OccupancyGrid {
                cells: vec![1].into(),
                ..response.grid.unwrap()
            }),
            ..Default::default()
        };
        let error = encode_occupancy(&broken).unwrap_err();
        assert!(error.to_string().starts_with("grid.cells"), "{error}");
    }

    #[test]
    fn every_nth_frame_is_kept_and_zero_keeps_none() {
        let every = |every_n| FrameRecordConfig {
            every_n,
            downscale: 1,
        };
        let kept: Vec<u64> = (0..7).filter(|s| every(3).keeps(*s)).collect();
        assert_eq!(kept, [0, 3, 6]);
        assert!(!(0..7).any(|s| every(0).keeps(s)));
        assert!(
            FrameRecordConfig {
                downscale: 0,
                ..Default::default()
            }
            .check()
            .is_err()
        );
    }
}
