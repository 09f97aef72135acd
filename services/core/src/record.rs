//! The project's one frame-record format: how a `SensorFrame` is kept on disk so any recorded
//! run (simulated, from a robot, `grapheqa sim render`) replays through the loop. The episode
//! record keeps its frames in it, `grapheqa sim render` writes it, and the Python
//! `ReplayEnvironment`/`CameraEnvironment` read it (see `docs/records.md`).
//!
//! A record is a directory holding `frames/NNNNN/`, one directory per frame, NNNNN its
//! `sequence` (0-based, five digits or more); frames replay in sequence order. Each holds:
//!
//! ```text
//! frame.json        camelCase: sequence, index (the environment's SensorFrame.index),
//!                   timestampNs, planningSteps (planning steps decided before the frame),
//!                   floorZM (world z of the floor the frame was taken on, when known),
//!                   worldFromCamera {translation {x, y, z}, rotation {w, x, y, z}} (proto
//!                   JSON: zero fields left out; z-up world, metres, optical axes x right,
//!                   y down, z forward), agentPose {x, y, yawRad}, width, height, downscale,
//!                   intrinsics {width, height, fx, fy, cx, cy} of the recorded images,
//!                   rgb (file name), depth {file, metresPerUnit},
//!                   segmentation {file, labels: [{value, instanceId, label, score?}]}
//! rgb.png           RGB8
//! depth.png         16-bit grey, depth along the optical axis in metresPerUnit (0.001: u16
//!                   millimetres); 0 = no measurement or beyond 65.535 m
//! segmentation.png  16-bit grey: 0 unlabelled, v = the instance of labels' entry with value v
//! ```
//!
//! Each image is present only if the frame carried it. The segmentation stores dense values
//! rather than the ids, so any u32 id fits a 16-bit image and the table keeps ids and labels
//! exactly. At `downscale` 1 a frame with u16-millimetre depth reads back as it was sent;
//! f32-metre depth is rounded to the millimetre. A larger `downscale` divides each side and the
//! intrinsics by it (RGB averaged over each block, depth and ids sampled from one pixel of it).
//!
//! [`encode_frame`] and [`decode_frame`] are pure (bytes in, bytes out): the callers own the
//! files (the orchestrator writes through its record writer, `sim render` straight to disk).

use std::collections::BTreeMap;
use std::io::{self, Cursor};

use grapheqa_proto::v1::{self, DepthEncoding};
use image::{ExtendedColorType, ImageEncoder as _, ImageFormat, codecs::png::PngEncoder};
use serde::{Deserialize, Serialize};

use crate::frame::{Frame, FrameError};
use crate::world::WorldExtent;

/// Depth in `depth.png` as written: metres per unit (u16 millimetres).
pub const DEPTH_M_PER_UNIT: f64 = 1e-3;

/// The directory of a record's `sequence`-th frame, relative to the record.
pub fn frame_dir(sequence: u64) -> String {
    format!("frames/{sequence:05}")
}

/// Where a frame sits in its record, and what the recorder knew beside the frame.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FramePlace {
    /// The frame's position in the record (0-based).
    pub sequence: u64,
    /// Planning steps decided before the frame was taken (0 for a reset's frames).
    pub planning_steps: u32,
    /// World z of the floor the frame was taken on, metres, when the recorder knows it.
    pub floor_z_m: Option<f64>,
}

/// The files of one frame, relative to the record: `(path, bytes)`, `frame.json` last.
pub type FrameFiles = Vec<(String, Vec<u8>)>;

/// A frame read back from a record.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordedFrame {
    pub place: FramePlace,
    /// The factor the recorded images were divided by (1 = the sensor's resolution).
    pub downscale: u32,
    /// The frame as the recorded images and `frame.json` give it.
    pub frame: v1::SensorFrame,
}

/// Why a frame could not be recorded or read back; the message names the field or file.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// The wire frame is refused by the one decoder.
    #[error(transparent)]
    Frame(#[from] FrameError),
    /// The frame cannot be written in this format.
    #[error("{what}: {reason}")]
    Unrecordable { what: &'static str, reason: String },
    /// A recorded file is missing or wrong.
    #[error("{file}: {reason}")]
    Invalid { file: String, reason: String },
}

fn invalid(file: impl Into<String>, reason: impl Into<String>) -> RecordError {
    RecordError::Invalid {
        file: file.into(),
        reason: reason.into(),
    }
}

/// `frame.json`, read and written by one definition.
#[derive(Debug, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct FrameJson {
    sequence: u64,
    index: u64,
    timestamp_ns: i64,
    planning_steps: u32,
    #[serde(rename = "floorZM", default, skip_serializing_if = "Option::is_none")]
    floor_z_m: Option<f64>,
    world_from_camera: v1::Pose,
    agent_pose: AgentPoseJson,
    width: u32,
    height: u32,
    downscale: u32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    intrinsics: Option<IntrinsicsJson>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    rgb: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    depth: Option<DepthJson>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    segmentation: Option<SegmentationJson>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct AgentPoseJson {
    x: f64,
    y: f64,
    yaw_rad: f64,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct IntrinsicsJson {
    width: u32,
    height: u32,
    fx: f64,
    fy: f64,
    cx: f64,
    cy: f64,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct DepthJson {
    file: String,
    metres_per_unit: f64,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentationJson {
    file: String,
    labels: Vec<LabelJson>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct LabelJson {
    value: u16,
    instance_id: u32,
    label: String,
    /// A detector's confidence; ground truth (0) is left out.
    #[serde(default, skip_serializing_if = "is_zero")]
    score: f32,
}

fn is_zero(score: &f32) -> bool {
    *score == 0.0
}

/// The largest accepted `downscale`.
pub const MAX_DOWNSCALE: u32 = 16;

/// Encodes `frame` as the `place.sequence`-th frame of a record, its images divided by
/// `downscale` (1..=[`MAX_DOWNSCALE`]): `rgb.png`, `depth.png`, `segmentation.png` (each only
/// if the frame carries it) and `frame.json`. The frame is checked by the one decoder first.
pub fn encode_frame(
    frame: &v1::SensorFrame,
    place: &FramePlace,
    downscale: u32,
) -> Result<FrameFiles, RecordError> {
    if !(1..=MAX_DOWNSCALE).contains(&downscale) {
        return Err(RecordError::Unrecordable {
            what: "downscale",
            reason: format!("must be in 1..={MAX_DOWNSCALE}, got {downscale}"),
        });
    }
    // A recorder checks no world bounds of its own: mapping refuses a frame outside its
    // configured extent, naming the field.
    let decoded = Frame::from_proto(frame, &WorldExtent::largest())?;
    let factor = downscale as usize;
    let (width, height) = (decoded.width / factor, decoded.height / factor);
    if width == 0 || height == 0 {
        return Err(RecordError::Unrecordable {
            what: "frame",
            reason: format!(
                "{}x{} is smaller than downscale {downscale}",
                decoded.width, decoded.height
            ),
        });
    }
    let world_from_camera = frame.world_from_camera.ok_or(FrameError::Missing {
        field: "frame.world_from_camera",
    })?;
    let agent_pose = match &frame.agent_pose {
        Some(p) => AgentPoseJson {
            x: p.x,
            y: p.y,
            yaw_rad: p.yaw_rad,
        },
        None => AgentPoseJson {
            x: f64::from(decoded.agent_pose.position_m.x),
            y: f64::from(decoded.agent_pose.position_m.y),
            yaw_rad: f64::from(decoded.agent_pose.yaw_rad),
        },
    };
    let (width_px, height_px) = (side(width)?, side(height)?);
    let dir = frame_dir(place.sequence);
    let mut files = FrameFiles::new();
    let mut meta = FrameJson {
        sequence: place.sequence,
        index: frame.index,
        timestamp_ns: frame.timestamp_ns,
        planning_steps: place.planning_steps,
        floor_z_m: place.floor_z_m,
        world_from_camera,
        agent_pose,
        width: width_px,
        height: height_px,
        downscale,
        // The wire values divided by the factor: the camera of the recorded images, with
        // pixel (u, v) spanning [u, u + 1) as the sensor's.
        intrinsics: frame.intrinsics.as_ref().map(|k| {
            let f = f64::from(downscale);
            IntrinsicsJson {
                width: width_px,
                height: height_px,
                fx: k.fx / f,
                fy: k.fy / f,
                cx: k.cx / f,
                cy: k.cy / f,
            }
        }),
        rgb: None,
        depth: None,
        segmentation: None,
    };
    if let Some(rgb) = &decoded.rgb {
        let rgb = match factor {
            1 => rgb.clone(),
            _ => averaged_rgb(rgb, decoded.width, factor),
        };
        let bytes = png("frame.rgb", &rgb, width, height, ExtendedColorType::Rgb8)?;
        files.push((format!("{dir}/rgb.png"), bytes));
        meta.rgb = Some("rgb.png".into());
    }
    if let Some(depth_m) = &decoded.depth_m {
        let mm = depth_mm(&sampled(depth_m, decoded.width, factor));
        files.push((
            format!("{dir}/depth.png"),
            png16("frame.depth", &mm, width, height)?,
        ));
        meta.depth = Some(DepthJson {
            file: "depth.png".into(),
            metres_per_unit: DEPTH_M_PER_UNIT,
        });
    }
    if let Some(segmentation) = &decoded.segmentation {
        let ids = sampled(&segmentation.instance_ids, decoded.width, factor);
        let mut present: Vec<u32> = ids.iter().copied().filter(|id| *id != 0).collect();
        present.sort_unstable();
        present.dedup();
        if present.len() > usize::from(u16::MAX) {
            return Err(RecordError::Unrecordable {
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
        let bytes = png16("frame.segmentation", &values, width, height)?;
        files.push((format!("{dir}/segmentation.png"), bytes));
        let scores: BTreeMap<u32, f32> = frame
            .segmentation
            .iter()
            .flat_map(|s| &s.labels)
            .map(|l| (l.instance_id, l.score))
            .collect();
        let labels = present
            .iter()
            .map(|id| LabelJson {
                value: value(*id),
                instance_id: *id,
                label: segmentation.labels.get(id).cloned().unwrap_or_default(),
                score: scores.get(id).copied().unwrap_or_default(),
            })
            .collect();
        meta.segmentation = Some(SegmentationJson {
            file: "segmentation.png".into(),
            labels,
        });
    }
    let meta = serde_json::to_vec_pretty(&meta).map_err(|e| RecordError::Unrecordable {
        what: "frame.json",
        reason: e.to_string(),
    })?;
    files.push((format!("{dir}/frame.json"), meta));
    Ok(files)
}

/// Reads one recorded frame back: `frame_json` is its `frame.json`, `file` reads a file of
/// the frame's directory by the name `frame.json` gives (a plain file name, checked here).
/// Errors name the file and what is wrong with it.
pub fn decode_frame(
    frame_json: &[u8],
    mut file: impl FnMut(&str) -> io::Result<Vec<u8>>,
) -> Result<RecordedFrame, RecordError> {
    let meta: FrameJson =
        serde_json::from_slice(frame_json).map_err(|e| invalid("frame.json", e.to_string()))?;
    let (width, height) = (meta.width, meta.height);
    let mut read = |field: &str, name: &str| -> Result<image::DynamicImage, RecordError> {
        if name.is_empty() || name == "." || name == ".." || name.contains(['/', '\\']) {
            return Err(invalid(
                "frame.json",
                format!("{field} {name:?} is not a file name in the frame's directory"),
            ));
        }
        let bytes = file(name).map_err(|e| invalid(name, e.to_string()))?;
        let image = image::load_from_memory_with_format(&bytes, ImageFormat::Png)
            .map_err(|e| invalid(name, e.to_string()))?;
        if (image.width(), image.height()) != (width, height) {
            return Err(invalid(
                name,
                format!(
                    "{}x{} pixels, frame.json says {width}x{height}",
                    image.width(),
                    image.height()
                ),
            ));
        }
        Ok(image)
    };
    let rgb = match &meta.rgb {
        Some(name) => {
            let image = read("rgb", name)?;
            Some(v1::RgbImage {
                width,
                height,
                data: image.into_rgb8().into_raw().into(),
            })
        }
        None => None,
    };
    let depth = match &meta.depth {
        Some(depth) => {
            let values = grey16(read("depth.file", &depth.file)?, &depth.file)?;
            let unit = depth.metres_per_unit;
            if !(unit.is_finite() && unit > 0.0) {
                return Err(invalid(
                    "frame.json",
                    format!("depth.metresPerUnit {unit} is not a positive number"),
                ));
            }
            // Millimetres travel as they are stored; any other unit as f32 metres.
            let (encoding, data) = if unit == DEPTH_M_PER_UNIT {
                let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
                (DepthEncoding::U16Mm, bytes)
            } else {
                let bytes: Vec<u8> = values
                    .iter()
                    .flat_map(|v| ((f64::from(*v) * unit) as f32).to_le_bytes())
                    .collect();
                (DepthEncoding::F32M, bytes)
            };
            Some(v1::DepthImage {
                width,
                height,
                encoding: encoding.into(),
                data: data.into(),
            })
        }
        None => None,
    };
    let segmentation = match &meta.segmentation {
        Some(segmentation) => {
            let name = &segmentation.file;
            let values = grey16(read("segmentation.file", name)?, name)?;
            let mut ids = vec![0_u32; usize::from(u16::MAX) + 1];
            for entry in &segmentation.labels {
                let slot = &mut ids[usize::from(entry.value)];
                if entry.value == 0 || *slot != 0 || entry.instance_id == 0 {
                    return Err(invalid(
                        "frame.json",
                        format!(
                            "segmentation.labels: value {} (instance {}) is 0, repeated or \
                             names instance 0",
                            entry.value, entry.instance_id
                        ),
                    ));
                }
                *slot = entry.instance_id;
            }
            let mut data = Vec::with_capacity(values.len() * 4);
            for (at, value) in values.iter().enumerate() {
                let id = ids[usize::from(*value)];
                if *value != 0 && id == 0 {
                    let (u, v) = (at % width as usize, at / width as usize);
                    return Err(invalid(
                        name.as_str(),
                        format!("pixel ({u}, {v}) has value {value}, which no label names"),
                    ));
                }
                data.extend(id.to_le_bytes());
            }
            Some(v1::SegmentationImage {
                width,
                height,
                data: data.into(),
                labels: segmentation
                    .labels
                    .iter()
                    .map(|l| v1::InstanceLabel {
                        instance_id: l.instance_id,
                        label: l.label.clone(),
                        score: l.score,
                    })
                    .collect(),
            })
        }
        None => None,
    };
    let frame = v1::SensorFrame {
        index: meta.index,
        timestamp_ns: meta.timestamp_ns,
        world_from_camera: Some(meta.world_from_camera),
        intrinsics: meta.intrinsics.map(|k| v1::CameraIntrinsics {
            width: k.width,
            height: k.height,
            fx: k.fx,
            fy: k.fy,
            cx: k.cx,
            cy: k.cy,
        }),
        rgb,
        depth,
        segmentation,
        agent_pose: Some(v1::Pose2D {
            x: meta.agent_pose.x,
            y: meta.agent_pose.y,
            yaw_rad: meta.agent_pose.yaw_rad,
        }),
    };
    Ok(RecordedFrame {
        place: FramePlace {
            sequence: meta.sequence,
            planning_steps: meta.planning_steps,
            floor_z_m: meta.floor_z_m,
        },
        downscale: meta.downscale,
        frame,
    })
}

/// The values of a 16-bit grey PNG; any other kind is refused (an 8-bit depth image read as
/// 16-bit would silently scale by 257).
fn grey16(image: image::DynamicImage, name: &str) -> Result<Vec<u16>, RecordError> {
    match image {
        image::DynamicImage::ImageLuma16(grey) => Ok(grey.into_raw()),
        other => Err(invalid(
            name,
            format!("expected a 16-bit grey PNG, got {:?}", other.color()),
        )),
    }
}

fn png(
    what: &'static str,
    bytes: &[u8],
    width: usize,
    height: usize,
    color: ExtendedColorType,
) -> Result<Vec<u8>, RecordError> {
    let mut out = Vec::new();
    let (width, height) = (side(width)?, side(height)?);
    PngEncoder::new(Cursor::new(&mut out))
        .write_image(bytes, width, height, color)
        .map_err(|e| RecordError::Unrecordable {
            what,
            reason: e.to_string(),
        })?;
    Ok(out)
}

fn side(pixels: usize) -> Result<u32, RecordError> {
    u32::try_from(pixels).map_err(|_| RecordError::Unrecordable {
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
) -> Result<Vec<u8>, RecordError> {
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

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

    use grapheqa_proto::v1::{
        CameraIntrinsics, DepthImage, InstanceLabel, Pose, Pose2D, Quaternion, RgbImage,
        SegmentationImage, Vec3,
    };

    use super::*;

    /// A 4×2 frame: RGB ramps, depth 1..8 m in u16 millimetres, two instances with large
    /// ids, a rotated camera with coordinates no decimal prints short.
    fn frame() -> v1::SensorFrame {
        let (w, h) = (4_u32, 2_u32);
        let rgb: Vec<u8> = (0..w * h * 3).map(|i| (i * 10) as u8).collect();
        let depth: Vec<u8> = (1..=w * h)
            .flat_map(|i| ((i * 1000 + 7) as u16).to_le_bytes())
            .collect();
        let ids: Vec<u8> = [0_u32, 7, 7, 1 << 30, 0, 7, 1 << 30, 1 << 30]
            .iter()
            .flat_map(|id| id.to_le_bytes())
            .collect();
        let half = std::f64::consts::FRAC_1_SQRT_2;
        v1::SensorFrame {
            index: 9,
            timestamp_ns: 1_700_000_000_123_456_789,
            world_from_camera: Some(Pose {
                translation: Some(Vec3 {
                    x: 1.0 / 3.0,
                    y: -std::f64::consts::E,
                    z: 1.5,
                }),
                rotation: Some(Quaternion {
                    w: half,
                    x: -half,
                    y: 0.0,
                    z: 0.0,
                }),
            }),
            intrinsics: Some(CameraIntrinsics {
                width: w,
                height: h,
                fx: std::f64::consts::PI,
                fy: 3.0,
                cx: 2.0,
                cy: 1.0 / 7.0,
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
                        label: "chair".into(),
                        score: 0.0,
                    },
                    InstanceLabel {
                        instance_id: 1 << 30,
                        label: "table".into(),
                        score: 0.75,
                    },
                ],
            }),
            agent_pose: Some(Pose2D {
                x: 1.0 / 3.0,
                y: -std::f64::consts::E,
                yaw_rad: 0.1,
            }),
        }
    }

    fn place() -> FramePlace {
        FramePlace {
            sequence: 3,
            planning_steps: 1,
            floor_z_m: Some(2.9),
        }
    }

    /// Reads `files` back as one frame directory would be.
    fn decode(files: &FrameFiles) -> Result<RecordedFrame, RecordError> {
        let by_name: BTreeMap<&str, &[u8]> = files
            .iter()
            .map(|(p, b)| (p.rsplit('/').next().unwrap(), b.as_slice()))
            .collect();
        decode_frame(by_name["frame.json"], |name| {
            by_name
                .get(name)
                .map(|b| b.to_vec())
                .ok_or_else(|| io::Error::new(io::ErrorKind::NotFound, "missing"))
        })
    }

    #[test]
    fn a_frame_reads_back_exactly_as_it_was_sent() {
        let sent = frame();
        let files = encode_frame(&sent, &place(), 1).unwrap();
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
        let read = decode(&files).unwrap();
        assert_eq!(read.place, place());
        assert_eq!(read.downscale, 1);
        // Frames in = frames out: pose, intrinsics, depth, ids, labels and scores exact.
        assert_eq!(read.frame, sent);
    }

    #[test]
    fn a_frame_without_segmentation_or_a_known_floor_reads_back_without_them() {
        let mut sent = frame();
        sent.segmentation = None;
        sent.rgb = None;
        let files = encode_frame(&sent, &FramePlace::default(), 1).unwrap();
        assert_eq!(files.len(), 2, "depth.png and frame.json");
        let meta: serde_json::Value = serde_json::from_slice(&files[1].1).unwrap();
        assert!(meta.get("floorZM").is_none() && meta.get("segmentation").is_none());
        let read = decode(&files).unwrap();
        assert_eq!(read.place.floor_z_m, None);
        assert_eq!(read.frame, sent);
    }

    #[test]
    fn f32_depth_is_kept_to_the_millimetre() {
        let mut sent = frame();
        let metres = [0.0_f32, 0.0004, 1.2345, 70.0, 2.0, 3.0, 4.0, 5.0];
        sent.depth = Some(DepthImage {
            width: 4,
            height: 2,
            encoding: DepthEncoding::F32M.into(),
            data: metres
                .iter()
                .flat_map(|m| m.to_le_bytes())
                .collect::<Vec<u8>>()
                .into(),
        });
        let read = decode(&encode_frame(&sent, &place(), 1).unwrap()).unwrap();
        let depth = read.frame.depth.unwrap();
        assert_eq!(depth.encoding, i32::from(DepthEncoding::U16Mm));
        let mm: Vec<u16> = depth
            .data
            .chunks_exact(2)
            .map(|b| u16::from_le_bytes([b[0], b[1]]))
            .collect();
        // Beyond a u16 (70 m) and below half a millimetre are no measurement.
        assert_eq!(mm, [0, 0, 1235, 0, 2000, 3000, 4000, 5000]);
    }

    #[test]
    fn downscaling_divides_the_images_and_the_intrinsics() {
        let files = encode_frame(&frame(), &place(), 2).unwrap();
        let read = decode(&files).unwrap();
        assert_eq!(read.downscale, 2);
        let k = read.frame.intrinsics.unwrap();
        assert_eq!(
            (k.width, k.height, k.fx, k.fy, k.cx, k.cy),
            (2, 1, std::f64::consts::PI / 2.0, 1.5, 1.0, 1.0 / 14.0)
        );
        // The first block's red: pixels 0, 1 (row 0) and 4, 5 (row 1) -> 0, 30, 120, 150.
        assert_eq!(read.frame.rgb.unwrap().data[0], 75);
        // Depth and ids come from the pixel below and right of each block's centre.
        let depth = read.frame.depth.unwrap().data;
        assert_eq!(
            depth.to_vec(),
            [6007_u16, 8007].map(u16::to_le_bytes).concat()
        );
        let too_small = encode_frame(&frame(), &place(), 3).unwrap_err();
        assert!(too_small.to_string().contains("downscale 3"), "{too_small}");
        assert!(encode_frame(&frame(), &place(), 0).is_err());
    }

    #[test]
    fn a_frame_the_decoder_refuses_is_not_encoded_and_says_why() {
        let mut bad = frame();
        bad.depth.as_mut().unwrap().data = vec![0; 3].into();
        let error = encode_frame(&bad, &place(), 1).unwrap_err();
        assert!(error.to_string().starts_with("frame.depth.data"), "{error}");
    }

    #[test]
    fn broken_records_name_the_file_and_field() {
        let files = encode_frame(&frame(), &place(), 1).unwrap();
        let with = |name: &str, bytes: Vec<u8>| -> String {
            let mut files = files.clone();
            for (path, b) in &mut files {
                if path.ends_with(name) {
                    *b = bytes.clone();
                }
            }
            decode(&files).unwrap_err().to_string()
        };
        let meta = |edit: &dyn Fn(&mut serde_json::Value)| {
            let mut value: serde_json::Value =
                serde_json::from_slice(&files.last().unwrap().1).unwrap();
            edit(&mut value);
            with("frame.json", serde_json::to_vec(&value).unwrap())
        };
        // An 8-bit depth image would be read 257 times too far.
        let grey8 = png("t", &[1; 8], 4, 2, ExtendedColorType::L8).unwrap();
        let error = with("depth.png", grey8);
        assert!(error.starts_with("depth.png: expected a 16-bit"), "{error}");
        let error = with(
            "segmentation.png",
            png16("t", &[0, 9, 0, 0, 0, 0, 0, 0], 4, 2).unwrap(),
        );
        assert!(error.contains("pixel (1, 0) has value 9"), "{error}");
        let error = meta(&|m| m["width"] = 5.into());
        assert!(
            error.starts_with("rgb.png: 4x2 pixels, frame.json says 5x2"),
            "{error}"
        );
        let error = meta(&|m| m["rgb"] = "../../secret.png".into());
        assert!(error.contains("not a file name"), "{error}");
        let error = meta(&|m| m["segmentation"]["labels"][1]["value"] = 1.into());
        assert!(error.contains("segmentation.labels: value 1"), "{error}");
        let error = meta(&|m| m["depth"]["metresPerUnit"] = 0.into());
        assert!(error.contains("depth.metresPerUnit"), "{error}");
        let error = meta(&|m| m["colour"] = "red".into());
        assert!(
            error.starts_with("frame.json: unknown field `colour`"),
            "{error}"
        );
        let error = meta(&|m| {
            m.as_object_mut().unwrap().remove("worldFromCamera");
        });
        assert!(error.contains("worldFromCamera"), "{error}");
    }
}
