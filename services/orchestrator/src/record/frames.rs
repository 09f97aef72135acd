//! What the episode record keeps of the agent's sensing, for viewers (Rerun) and for replaying
//! an episode: per kept environment frame a `frames/NNNNN/` directory in the project's one
//! frame-record format ([`grapheqa_core::record`], documented in `docs/records.md`), and per
//! planning step the occupancy map and the planned path. The record's layout is in the crate
//! README ("The episode record").
//!
//! Frames are encoded by [`grapheqa_core::encode_frame`] on a blocking thread; occupancy maps
//! with the workspace's `image` crate.

use std::io::{self, Cursor};

use grapheqa_core::record::{MAX_DOWNSCALE, frame_dir};
use grapheqa_core::{CellState, FramePlace, FreeSpaceGrid, GridError, encode_frame};
use grapheqa_proto::v1::{GetOccupancyResponse, Pose2D, SensorFrame};
use image::{ExtendedColorType, ImageEncoder as _, codecs::png::PngEncoder};
use serde::{Deserialize, Serialize};
use serde_json::json;
use tokio::sync::mpsc;

use super::RecordWriter;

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
            let place = FramePlace {
                sequence,
                planning_steps,
                floor_z_m: None,
            };
            let encoded =
                tokio::task::spawn_blocking(move || encode_frame(&frame, &place, downscale))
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

/// Why an occupancy map could not be encoded.
#[derive(Debug, thiserror::Error)]
pub(crate) enum EncodeError {
    #[error("{}: {}", .0.field, .0.reason)]
    Grid(GridError),
    #[error("encoding occupancy: {0}")]
    Png(image::ImageError),
    #[error("occupancy.json: {0}")]
    Json(serde_json::Error),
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
        _ => {
            let mut out = Vec::new();
            PngEncoder::new(Cursor::new(&mut out))
                .write_image(&pixels, wire.width, wire.height, ExtendedColorType::L8)
                .map_err(EncodeError::Png)?;
            out
        }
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
    let meta = serde_json::to_vec_pretty(&meta).map_err(EncodeError::Json)?;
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
    use grapheqa_proto::v1::{MapFloor, OccupancyGrid, Vec2};

    use super::*;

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
