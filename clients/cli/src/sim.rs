//! `grapheqa sim`: simulator tools (floor plans, single frames, camera recordings, question
//! sets). All logic lives in `grapheqa-sim`; this module parses arguments and writes files.

use std::ops::RangeInclusive;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, bail};
use clap::{Args, Subcommand};

use crate::house::StoreyArgs;
use grapheqa_core::{FramePlace, encode_frame};
use grapheqa_sim::{
    BasePose, CameraConfig, Census, House, HouseConfig, QuestionConfig, Renderer,
    generate_questions, topdown_png, write_questions, write_start_poses,
};

#[derive(Debug, Args)]
pub(crate) struct SimArgs {
    #[command(subcommand)]
    command: SimCommand,
}

/// A house: `--seed` generates one, `--house` loads a saved one.
#[derive(Debug, Args)]
struct HouseArgs {
    /// House seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// A house saved as JSON (overrides --seed).
    #[arg(long)]
    house: Option<PathBuf>,
    /// Exactly this many rooms (4-10) instead of the seed's choice.
    #[arg(long)]
    rooms: Option<usize>,
}

impl HouseArgs {
    fn load(&self) -> anyhow::Result<House> {
        if let Some(path) = &self.house {
            let json = std::fs::read_to_string(path)
                .with_context(|| format!("reading {}", path.display()))?;
            return House::from_json(&json).with_context(|| format!("loading {}", path.display()));
        }
        let config = self
            .rooms
            .map_or_else(HouseConfig::default, HouseConfig::with_rooms);
        Ok(House::generate_with(self.seed, &config))
    }
}

#[derive(Debug, Subcommand)]
enum SimCommand {
    /// Draw a house's floor plan (rooms, walls, objects, doors) to PNG; optionally save its JSON.
    Topdown {
        #[command(flatten)]
        house: HouseArgs,
        /// Output PNG.
        #[arg(long)]
        out: PathBuf,
        /// Also write the house as JSON here.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Pixels per metre; default: the plan's long side is 1024 px.
        #[arg(long)]
        px_per_m: Option<f32>,
    },
    /// Render one frame as a one-frame record (`OUT/frames/00000/`: frame.json, rgb.png,
    /// depth.png, segmentation.png; docs/records.md), which `grapheqa.env.ReplayEnvironment`
    /// replays.
    Render {
        #[command(flatten)]
        house: HouseArgs,
        /// Base pose `x,y,yaw_rad` (metres, radians); default: the first coverage viewpoint.
        #[arg(long, allow_hyphen_values = true, conflicts_with = "view")]
        pose: Option<String>,
        /// Instead of --pose: the N-th pose of the house's coverage route.
        #[arg(long)]
        view: Option<usize>,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
        #[arg(long, default_value_t = 640)]
        width: u32,
        #[arg(long, default_value_t = 480)]
        height: u32,
    },
    /// Record a camera directory without segmentation, as an RGB-D camera would: `rgb/` and
    /// `depth/` PNGs (16-bit, `depth_scale` units per metre), `poses.txt` (TUM format:
    /// `timestamp tx ty tz qx qy qz qw`, camera-to-world, optical convention, z-up world) and
    /// `camera.json` (intrinsics, depth_scale). Frames are the house's coverage route. The
    /// Python `grapheqa.env.CameraEnvironment` serves it.
    Capture {
        #[command(flatten)]
        house: HouseArgs,
        /// Frames: the first N poses of the coverage route.
        #[arg(long, default_value_t = 20)]
        frames: usize,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
        #[arg(long, default_value_t = 640)]
        width: u32,
        #[arg(long, default_value_t = 480)]
        height: u32,
    },
    /// Write a synthetic HM-EQA: questions.csv and scene_init_poses.csv for a range of seeds.
    Questions {
        /// Seeds as `A..B`, both included, e.g. `0..49`.
        #[arg(long, default_value = "0..49")]
        seeds: String,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
        /// Questions per house.
        #[arg(long, default_value_t = 10)]
        per_house: usize,
        /// Also save every house's JSON under OUT/houses/.
        #[arg(long)]
        save_houses: bool,
        #[command(flatten)]
        storeys: StoreyArgs,
    },
}

fn parse_pose(text: &str) -> anyhow::Result<BasePose> {
    let parts: Vec<f32> = text
        .split(',')
        .map(|p| p.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .with_context(|| format!("--pose {text:?}: expected x,y,yaw_rad"))?;
    match parts[..] {
        [x, y, yaw] if parts.iter().all(|v| v.is_finite()) => Ok(BasePose::new(x, y, yaw)),
        _ => bail!("--pose {text:?}: expected three finite numbers x,y,yaw_rad"),
    }
}

/// `--seeds A..B`, both ends included.
pub(crate) fn parse_seeds(text: &str) -> anyhow::Result<RangeInclusive<u64>> {
    grapheqa_eval::datasets::seed_range(text)
        .with_context(|| format!("--seeds {text:?}: expected A..B with A <= B (both included)"))
}

fn write(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
}

pub(crate) fn run(args: SimArgs) -> anyhow::Result<ExitCode> {
    match args.command {
        SimCommand::Topdown {
            house,
            out,
            json,
            px_per_m,
        } => topdown(&house, &out, json.as_deref(), px_per_m)?,
        SimCommand::Render {
            house,
            pose,
            view,
            out,
            width,
            height,
        } => render(&house, pose.as_deref(), view, &out, width, height)?,
        SimCommand::Capture {
            house,
            frames,
            out,
            width,
            height,
        } => capture(&house, frames, &out, width, height)?,
        SimCommand::Questions {
            seeds,
            out,
            per_house,
            save_houses,
            storeys,
        } => questions(&seeds, &out, per_house, save_houses, &storeys)?,
    }
    Ok(ExitCode::SUCCESS)
}

#[allow(clippy::print_stdout, reason = "a command-line tool reports on stdout")]
fn topdown(
    house: &HouseArgs,
    out: &Path,
    json: Option<&Path>,
    px_per_m: Option<f32>,
) -> anyhow::Result<()> {
    let house = house.load()?;
    write(out, &topdown_png(&house, px_per_m)?)?;
    if let Some(json) = json {
        write(json, house.to_json().as_bytes())?;
    }
    let rooms: Vec<String> = house
        .rooms
        .iter()
        .map(|r| format!("{} {}", r.id, r.room_type))
        .collect();
    println!(
        "{}: {} rooms ({}), {} objects -> {}",
        house.scene_name(),
        house.rooms.len(),
        rooms.join(", "),
        house.objects.len(),
        out.display()
    );
    Ok(())
}

#[allow(clippy::print_stdout, reason = "a command-line tool reports on stdout")]
fn render(
    house: &HouseArgs,
    pose: Option<&str>,
    view: Option<usize>,
    out: &Path,
    width: u32,
    height: u32,
) -> anyhow::Result<()> {
    let house = house.load()?;
    let pose = match pose {
        Some(text) => parse_pose(text)?,
        None => {
            let route = house.coverage_route();
            let n = view.unwrap_or(0);
            *route.get(n).with_context(|| {
                format!("--view {n}: the coverage route has {} poses", route.len())
            })?
        }
    };
    if !house.is_free(pose.x, pose.y) {
        bail!(
            "--pose ({}, {}) is not free floor in {}",
            pose.x,
            pose.y,
            house.scene_name()
        );
    }
    let camera = CameraConfig {
        width,
        height,
        ..CameraConfig::default()
    };
    let frame = Renderer::new(&house, camera)?.render(pose);
    let place = FramePlace {
        floor_z_m: Some(f64::from(house.floor_z_m)),
        ..FramePlace::default()
    };
    std::fs::create_dir_all(out.join(grapheqa_core::record::frame_dir(0)))?;
    for (name, bytes) in encode_frame(&frame.to_proto(0, 0), &place, 1)? {
        write(&out.join(name), &bytes)?;
    }
    println!(
        "{} at ({:.2}, {:.2}, {:.2} rad): {} labels -> {}",
        house.scene_name(),
        pose.x,
        pose.y,
        pose.yaw_rad,
        frame.labels.len(),
        out.display()
    );
    Ok(())
}

/// Seconds between captured frames, as the simulator's default frame period.
const CAPTURE_PERIOD_S: f64 = 0.1;
/// Depth PNG units per metre: millimetres, as the simulator's depth.png.
const CAPTURE_DEPTH_SCALE: f64 = 1000.0;

#[allow(clippy::print_stdout, reason = "a command-line tool reports on stdout")]
fn capture(
    house: &HouseArgs,
    frames: usize,
    out: &Path,
    width: u32,
    height: u32,
) -> anyhow::Result<()> {
    let house = house.load()?;
    let route = house.coverage_route();
    if frames == 0 || frames > route.len() {
        bail!(
            "--frames {frames}: the coverage route has {} poses",
            route.len()
        );
    }
    let camera = CameraConfig {
        width,
        height,
        ..CameraConfig::default()
    };
    let renderer = Renderer::new(&house, camera)?;
    std::fs::create_dir_all(out.join("rgb"))?;
    std::fs::create_dir_all(out.join("depth"))?;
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
    write(
        &out.join("camera.json"),
        &serde_json::to_vec_pretty(&camera)?,
    )?;
    println!(
        "{}: {frames} frames without segmentation -> {}",
        house.scene_name(),
        out.display()
    );
    Ok(())
}

#[allow(clippy::print_stdout, reason = "a command-line tool reports on stdout")]
fn questions(
    seeds: &str,
    out: &Path,
    per_house: usize,
    save_houses: bool,
    storeys: &StoreyArgs,
) -> anyhow::Result<()> {
    let seeds = parse_seeds(seeds)?;
    let mut house_config = HouseConfig::default();
    storeys.apply(&mut house_config)?;
    std::fs::create_dir_all(out)?;
    if save_houses {
        std::fs::create_dir_all(out.join("houses"))?;
    }
    let config = QuestionConfig {
        per_house,
        ..QuestionConfig::default()
    };
    let census = Census::of(&house_config);
    let (mut questions, mut starts) = (Vec::new(), Vec::new());
    // One start pose per storey, as HM-EQA has one per (scene, floor).
    for (seed, floor) in seeds.flat_map(|seed| (0..house_config.floors).map(move |f| (seed, f))) {
        let house = House::generate_storey(seed, floor, &house_config);
        let generated = generate_questions(&house, &census, &config);
        if save_houses {
            let name = match floor {
                0 => house.scene_name(),
                _ => format!("{}-f{floor}", house.scene_name()),
            };
            let path = out.join("houses").join(format!("{name}.json"));
            write(&path, house.to_json().as_bytes())?;
        }
        questions.extend(generated.questions);
        starts.push(generated.start);
    }
    write(
        &out.join("questions.csv"),
        write_questions(&questions).as_bytes(),
    )?;
    write(
        &out.join("scene_init_poses.csv"),
        write_start_poses(&starts).as_bytes(),
    )?;
    let mut by_label = std::collections::BTreeMap::<&str, usize>::new();
    for q in &questions {
        *by_label.entry(q.label.as_str()).or_default() += 1;
    }
    println!(
        "{} questions over {} houses x {} storey(s) {by_label:?} -> {}",
        questions.len(),
        starts.len() / house_config.floors as usize,
        house_config.floors,
        out.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poses_and_seed_ranges_parse_or_name_the_flag() {
        let p = parse_pose("1.5,-2,0.5").unwrap();
        assert_eq!((p.x, p.y, p.yaw_rad), (1.5, -2.0, 0.5));
        assert!(
            parse_pose("1,2")
                .unwrap_err()
                .to_string()
                .contains("--pose")
        );
        assert!(parse_pose("1,nan,2").is_err());
        assert_eq!(parse_seeds("0..49").unwrap(), 0..=49);
        assert_eq!(parse_seeds("5..5").unwrap(), 5..=5);
        assert!(parse_seeds("5..4").is_err());
    }

    #[test]
    fn render_writes_identical_files_twice() {
        let dir = tempfile::tempdir().unwrap();
        let render = |name: &str| {
            let args = SimArgs {
                command: SimCommand::Render {
                    house: HouseArgs {
                        seed: 4,
                        house: None,
                        rooms: None,
                    },
                    pose: None,
                    view: Some(3),
                    out: dir.path().join(name),
                    width: 80,
                    height: 60,
                },
            };
            run(args).unwrap();
        };
        render("a");
        render("b");
        for file in ["rgb.png", "depth.png", "segmentation.png", "frame.json"] {
            let a = std::fs::read(dir.path().join("a/frames/00000").join(file)).unwrap();
            let b = std::fs::read(dir.path().join("b/frames/00000").join(file)).unwrap();
            assert!(!a.is_empty());
            assert_eq!(a, b, "{file}");
        }
    }
}
