//! What the simulator's tools write to disk (`grapheqa sim render`, `capture`, `questions`):
//! one rendered frame as a one-frame record, a camera recording in the TUM RGB-D layout, and a
//! synthetic HM-EQA question set. They live here, beside the renderer and the generator, so
//! the CLI only parses flags and reports what was written; errors name the file.

use std::collections::BTreeMap;
use std::ops::RangeInclusive;
use std::path::{Path, PathBuf};

use grapheqa_core::{FramePlace, RecordError, encode_frame};

use crate::{
    BasePose, CameraConfig, EqaQuestion, House, HouseConfig, QuestionConfig, Renderer, SimError,
    StartPose, storey_questions, write_questions, write_start_poses,
};

/// A tool's output that could not be made or written.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error(transparent)]
    Sim(#[from] SimError),
    #[error(transparent)]
    Record(#[from] RecordError),
    #[error("writing {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
}

/// Writes `bytes` to `path`, creating its directory.
fn write(path: &Path, bytes: &[u8]) -> Result<(), ExportError> {
    let io = |source| ExportError::Io {
        path: path.to_owned(),
        source,
    };
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(io)?;
    }
    std::fs::write(path, bytes).map_err(io)
}

fn invalid_pose(field: &str, reason: String) -> SimError {
    SimError::InvalidPose {
        field: field.into(),
        reason,
    }
}

/// The pose `sim render` renders from: `pose` when given, else the `view`-th pose of the
/// house's coverage route; refused unless on free floor (a pose inside furniture renders the
/// inside of a box).
pub fn viewpoint(house: &House, pose: Option<BasePose>, view: usize) -> Result<BasePose, SimError> {
    let pose = match pose {
        Some(pose) => pose,
        None => {
            let route = house.coverage_route();
            *route.get(view).ok_or_else(|| {
                invalid_pose(
                    &format!("--view {view}:"),
                    format!("the coverage route has {} poses", route.len()),
                )
            })?
        }
    };
    if !house.is_free(pose.x, pose.y) {
        return Err(invalid_pose(
            &format!("--pose ({}, {})", pose.x, pose.y),
            format!("is not free floor in {}", house.scene_name()),
        ));
    }
    Ok(pose)
}

/// Renders `house` from `pose` and writes it as a one-frame record under `out`
/// (`frames/00000/`: frame.json, rgb.png, depth.png, segmentation.png; docs/records.md), with
/// the house's floor height, so `ReplayEnvironment` replays it as it replays an episode's
/// record. Returns how many labels the frame shows.
pub fn write_render(
    house: &House,
    pose: BasePose,
    camera: &CameraConfig,
    out: &Path,
) -> Result<usize, ExportError> {
    let frame = Renderer::new(house, camera.clone())?.render(pose);
    let place = FramePlace {
        floor_z_m: Some(f64::from(house.floor_z_m)),
        ..FramePlace::default()
    };
    for (name, bytes) in encode_frame(&frame.to_proto(0, 0), &place, 1)? {
        write(&out.join(name), &bytes)?;
    }
    Ok(frame.labels.len())
}

/// Seconds between captured frames, as the simulator's default frame period.
const CAPTURE_PERIOD_S: f64 = 0.1;
/// Depth PNG units per metre: millimetres, as the record's depth.png.
const CAPTURE_DEPTH_SCALE: f64 = 1000.0;

/// Records the first `frames` poses of `house`'s coverage route under `out` as an RGB-D camera
/// without segmentation would, in the TUM RGB-D layout real datasets come in: `rgb/` and
/// `depth/` PNGs (16-bit millimetres, 1000 units per metre: the record format's own images),
/// `poses.txt` (`timestamp tx ty tz qx qy qz qw`, camera-to-world, optical convention, z-up
/// world) and `camera.json` (intrinsics, depth_scale). The Python `CameraEnvironment` serves
/// it.
pub fn write_capture(
    house: &House,
    camera: &CameraConfig,
    frames: usize,
    out: &Path,
) -> Result<(), ExportError> {
    let route = house.coverage_route();
    if frames == 0 || frames > route.len() {
        return Err(SimError::Config {
            field: format!("--frames {frames}:"),
            reason: format!("the coverage route has {} poses", route.len()),
        }
        .into());
    }
    let renderer = Renderer::new(house, camera.clone())?;
    let mut poses =
        String::from("# timestamp tx ty tz qx qy qz qw (camera-to-world, optical, z-up)\n");
    let mut intrinsics = None;
    for (index, pose) in route.iter().take(frames).enumerate() {
        let frame = renderer.render(*pose);
        // The record's rgb.png and depth.png (u16 mm), as a camera without segmentation.
        let mut wire = frame.to_proto(index as u64, 0);
        wire.segmentation = None;
        for (name, bytes) in encode_frame(&wire, &FramePlace::default(), 1)? {
            if let Some(dir) = name.rsplit('/').next().and_then(|n| n.strip_suffix(".png")) {
                write(&out.join(dir).join(format!("{index:06}.png")), &bytes)?;
            }
        }
        let (_, rotation, translation) = frame.world_from_camera.to_scale_rotation_translation();
        poses.push_str(&format!(
            "{:.6} {} {} {} {} {} {} {}\n",
            index as f64 * CAPTURE_PERIOD_S,
            translation.x,
            translation.y,
            translation.z,
            rotation.x,
            rotation.y,
            rotation.z,
            rotation.w
        ));
        intrinsics = Some(frame.intrinsics);
    }
    write(&out.join("poses.txt"), poses.as_bytes())?;
    let camera = serde_json::json!({
        "intrinsics": intrinsics,
        "depth_scale": CAPTURE_DEPTH_SCALE,
        "source": format!("grapheqa sim capture, {}", house.scene_name()),
    });
    let json = serde_json::to_vec_pretty(&camera).unwrap_or_default();
    write(&out.join("camera.json"), &json)
}

/// What [`write_question_set`] wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct QuestionSet {
    pub questions: Vec<EqaQuestion>,
    /// One start pose per storey of every house, as HM-EQA has one per (scene, floor).
    pub starts: Vec<StartPose>,
}

impl QuestionSet {
    /// Questions per HM-EQA label, for the summary line.
    pub fn by_label(&self) -> BTreeMap<&str, usize> {
        let mut by_label = BTreeMap::new();
        for q in &self.questions {
            *by_label.entry(q.label.as_str()).or_default() += 1;
        }
        by_label
    }
}

/// The file name a saved storey gets under `houses/`: the scene name, with `-fN` above the
/// ground floor.
fn storey_file(house: &House) -> String {
    match house.floor {
        0 => format!("{}.json", house.scene_name()),
        floor => format!("{}-f{floor}.json", house.scene_name()),
    }
}

/// Writes a synthetic HM-EQA under `out`: `questions.csv` and `scene_init_poses.csv` for every
/// storey of the houses `seeds` builds with `house`, and with `save_houses` every storey's JSON
/// under `houses/`. The questions are [`storey_questions`]', the ones `synth:` datasets ask.
pub fn write_question_set(
    seeds: RangeInclusive<u64>,
    house: &HouseConfig,
    config: &QuestionConfig,
    save_houses: bool,
    out: &Path,
) -> Result<QuestionSet, ExportError> {
    let mut set = QuestionSet {
        questions: Vec::new(),
        starts: Vec::new(),
    };
    for (storey, generated) in storey_questions(seeds, house, config) {
        if save_houses {
            let path = out.join("houses").join(storey_file(&storey));
            write(&path, storey.to_json().as_bytes())?;
        }
        set.questions.extend(generated.questions);
        set.starts.push(generated.start);
    }
    write(
        &out.join("questions.csv"),
        write_questions(&set.questions).as_bytes(),
    )?;
    write(
        &out.join("scene_init_poses.csv"),
        write_start_poses(&set.starts).as_bytes(),
    )?;
    Ok(set)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

    use super::*;

    fn small_camera() -> CameraConfig {
        CameraConfig {
            resolution: [80, 60],
            ..CameraConfig::default()
        }
    }

    #[test]
    fn a_render_is_a_one_frame_record_written_identically_twice() {
        let dir = tempfile::tempdir().unwrap();
        let house = House::generate(4);
        let pose = viewpoint(&house, None, 3).unwrap();
        for name in ["a", "b"] {
            let labels = write_render(&house, pose, &small_camera(), &dir.path().join(name));
            assert!(labels.unwrap() > 0);
        }
        for file in ["rgb.png", "depth.png", "segmentation.png", "frame.json"] {
            let a = std::fs::read(dir.path().join("a/frames/00000").join(file)).unwrap();
            let b = std::fs::read(dir.path().join("b/frames/00000").join(file)).unwrap();
            assert!(!a.is_empty());
            assert_eq!(a, b, "{file}");
        }
        let frame_dir = dir.path().join("a/frames/00000");
        let json = std::fs::read(frame_dir.join("frame.json")).unwrap();
        let frame = grapheqa_core::decode_frame(&json, |name| std::fs::read(frame_dir.join(name)));
        assert_eq!(frame.unwrap().place.floor_z_m, Some(0.0));
    }

    #[test]
    fn viewpoints_off_the_route_or_the_floor_are_refused_naming_the_flag() {
        let house = House::generate(4);
        let route = house.coverage_route().len();
        let past = viewpoint(&house, None, route).unwrap_err().to_string();
        assert!(
            past.contains("--view") && past.contains(&route.to_string()),
            "{past}"
        );
        // Far outside the house is not its floor.
        let outside = BasePose::new(1000.0, 1000.0, 0.0);
        let refused = viewpoint(&house, Some(outside), 0).unwrap_err().to_string();
        assert!(
            refused.contains("--pose") && refused.contains("not free floor"),
            "{refused}"
        );
    }

    #[test]
    fn a_capture_is_the_tum_layout_one_line_and_two_pngs_per_frame() {
        let dir = tempfile::tempdir().unwrap();
        let house = House::generate(4);
        write_capture(&house, &small_camera(), 3, dir.path()).unwrap();
        let poses = std::fs::read_to_string(dir.path().join("poses.txt")).unwrap();
        let lines: Vec<&str> = poses.lines().filter(|l| !l.starts_with('#')).collect();
        assert_eq!(lines.len(), 3, "{poses}");
        assert!(lines[1].starts_with("0.100000 "), "{poses}");
        assert_eq!(lines[2].split(' ').count(), 8, "{poses}");
        for index in 0..3 {
            for dir_name in ["rgb", "depth"] {
                let png = dir.path().join(dir_name).join(format!("{index:06}.png"));
                assert!(png.is_file(), "{}", png.display());
            }
        }
        let camera: serde_json::Value =
            serde_json::from_slice(&std::fs::read(dir.path().join("camera.json")).unwrap())
                .unwrap();
        assert_eq!(camera["depth_scale"], 1000.0);
        assert_eq!(camera["intrinsics"]["width"], 80);
        let refused = write_capture(&house, &small_camera(), 0, dir.path());
        assert!(refused.unwrap_err().to_string().contains("--frames 0"));
    }

    #[test]
    fn a_question_set_has_one_start_per_storey_and_saves_each_storey() {
        let dir = tempfile::tempdir().unwrap();
        let house = HouseConfig {
            floors: 2,
            ..HouseConfig::default()
        };
        let config = QuestionConfig {
            per_house: 3,
            ..QuestionConfig::default()
        };
        let set = write_question_set(3..=3, &house, &config, true, dir.path()).unwrap();
        let scene_floors: Vec<&str> = set.starts.iter().map(|s| s.scene_floor.as_str()).collect();
        assert_eq!(scene_floors, ["sim-00003_0", "sim-00003_1"]);
        assert_eq!(set.questions.len(), 6);
        assert_eq!(set.by_label().values().sum::<usize>(), 6);
        for file in ["houses/sim-00003.json", "houses/sim-00003-f1.json"] {
            assert!(dir.path().join(file).is_file(), "{file}");
        }
        let csv = std::fs::read_to_string(dir.path().join("questions.csv")).unwrap();
        assert_eq!(crate::read_questions(&csv).unwrap(), set.questions);
    }
}
