//! `grapheqa sim`: simulator tools (floor plans, single frames, camera recordings, question
//! sets). What they render and write is `grapheqa-sim`'s ([`grapheqa_sim::write_render`],
//! [`grapheqa_sim::write_capture`], [`grapheqa_sim::write_question_set`]); this module parses
//! arguments and reports.

use std::ops::RangeInclusive;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;
use clap::{Args, Subcommand};

use crate::args::{self, CameraArgs, StoreyArgs};
use grapheqa_sim::{
    BasePose, House, HouseConfig, QuestionConfig, topdown_png, viewpoint, write_capture,
    write_question_set, write_render,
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
    Topdown(TopdownArgs),
    /// Render one frame as a one-frame record (`OUT/frames/00000/`: frame.json, rgb.png,
    /// depth.png, segmentation.png; docs/records.md), which `grapheqa.env.ReplayEnvironment`
    /// replays.
    Render(RenderArgs),
    /// Record a camera directory without segmentation, as an RGB-D camera would: `rgb/` and
    /// `depth/` PNGs (16-bit, `depth_scale` units per metre), `poses.txt` (TUM format:
    /// `timestamp tx ty tz qx qy qz qw`, camera-to-world, optical convention, z-up world) and
    /// `camera.json` (intrinsics, depth_scale). Frames are the house's coverage route. The
    /// Python `grapheqa.env.CameraEnvironment` serves it.
    Capture(CaptureArgs),
    /// Write a synthetic HM-EQA: questions.csv and scene_init_poses.csv for a range of seeds.
    Questions(QuestionsArgs),
}

#[derive(Debug, Args)]
struct TopdownArgs {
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
}

#[derive(Debug, Args)]
struct RenderArgs {
    #[command(flatten)]
    house: HouseArgs,
    /// Base pose `x,y,yaw_rad` (metres, radians); default: the first coverage viewpoint.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "view")]
    pose: Option<BasePose>,
    /// Instead of --pose: the N-th pose of the house's coverage route.
    #[arg(long, default_value_t = 0)]
    view: usize,
    /// Output directory.
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    camera: CameraArgs,
}

#[derive(Debug, Args)]
struct CaptureArgs {
    #[command(flatten)]
    house: HouseArgs,
    /// Frames: the first N poses of the coverage route.
    #[arg(long, default_value_t = 20)]
    frames: usize,
    /// Output directory.
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    camera: CameraArgs,
}

#[derive(Debug, Args)]
struct QuestionsArgs {
    /// Seeds as `A..B`, both included, e.g. `0..49`.
    #[arg(long, default_value = "0..49", value_parser = args::seeds)]
    seeds: RangeInclusive<u64>,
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
}

#[allow(clippy::print_stdout, reason = "a command-line tool reports on stdout")]
pub(crate) fn run(args: SimArgs) -> anyhow::Result<ExitCode> {
    match args.command {
        SimCommand::Topdown(args) => {
            let house = args.house.load()?;
            std::fs::write(&args.out, topdown_png(&house, args.px_per_m)?)
                .with_context(|| format!("writing {}", args.out.display()))?;
            if let Some(json) = &args.json {
                std::fs::write(json, house.to_json())
                    .with_context(|| format!("writing {}", json.display()))?;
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
                args.out.display()
            );
        }
        SimCommand::Render(args) => {
            let house = args.house.load()?;
            let pose = viewpoint(&house, args.pose, args.view)?;
            let labels = write_render(&house, pose, &args.camera.camera(), &args.out)?;
            println!(
                "{} at ({:.2}, {:.2}, {:.2} rad): {labels} labels -> {}",
                house.scene_name(),
                pose.x,
                pose.y,
                pose.yaw_rad,
                args.out.display()
            );
        }
        SimCommand::Capture(args) => {
            let house = args.house.load()?;
            write_capture(&house, &args.camera.camera(), args.frames, &args.out)?;
            println!(
                "{}: {} frames without segmentation -> {}",
                house.scene_name(),
                args.frames,
                args.out.display()
            );
        }
        SimCommand::Questions(args) => {
            let mut house = HouseConfig::default();
            args.storeys.apply(&mut house)?;
            let config = QuestionConfig {
                per_house: args.per_house,
                ..QuestionConfig::default()
            };
            let set = write_question_set(args.seeds, &house, &config, args.save_houses, &args.out)?;
            println!(
                "{} questions over {} houses x {} storey(s) {:?} -> {}",
                set.questions.len(),
                set.starts.len() / house.floors as usize,
                house.floors,
                set.by_label(),
                args.out.display()
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}
