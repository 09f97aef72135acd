//! `grapheqa map build` and `grapheqa map eval`: a simulator house's coverage route through a
//! mapping service (the library in this process, or `--mapping URL`), as
//! [`grapheqa_eval::map`] drives, scores and reports it; this module parses arguments and prints.

use std::ops::RangeInclusive;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Duration;

use anyhow::{Context, bail};
use clap::{Args, Subcommand, builder::RangedU64ValueParser};
use grapheqa_eval::map::{self, EvalOptions};
use grapheqa_mapping::MappingConfig;
use grapheqa_proto::service::Mapping;
use grapheqa_runtime::security::ClientSecurity;
use grapheqa_sim::{CameraConfig, House};

use crate::args::{self, StoreyArgs};

#[derive(Debug, Args)]
pub(crate) struct MapArgs {
    #[command(subcommand)]
    command: MapCommand,
}

#[derive(Debug, Subcommand)]
enum MapCommand {
    /// Map a simulator house along its coverage route; writes DIR/map.png and DIR/summary.json.
    Build(BuildArgs),
    /// Map simulator houses along their coverage routes and score the scene graph against
    /// their ground truth: object precision/recall, rooms, frontiers.
    Eval(EvalArgs),
}

/// The mapping service and how much of the route it gets, shared by both commands.
#[derive(Debug, Args)]
struct MappingArgs {
    /// Integrate every Nth pose of the route.
    #[arg(long, default_value_t = 1, value_parser = RangedU64ValueParser::<usize>::new().range(1..))]
    every: usize,
    /// A running mapping service (`http://host:port`); default: the library in this process.
    #[arg(long)]
    mapping: Option<String>,
    /// Config file for the in-process service (`[mapping]` table).
    #[arg(long)]
    config: Option<PathBuf>,
    #[command(flatten)]
    house: StoreyArgs,
}

impl MappingArgs {
    /// The service at `--mapping`, or the library in this process configured from `--config`.
    async fn connect(&self) -> anyhow::Result<Arc<dyn Mapping>> {
        match &self.mapping {
            Some(url) => {
                let deadline = Duration::from_secs(60);
                grapheqa_stack::remote::mapping(url, &ClientSecurity::default(), deadline).await
            }
            None => {
                let config: MappingConfig = grapheqa_stack::wiring::load(self.config.as_deref())?;
                Ok(grapheqa_stack::in_process::mapping(&config))
            }
        }
    }
}

#[derive(Debug, Args)]
struct BuildArgs {
    /// House seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Exactly this many rooms (4-10) instead of the seed's choice.
    #[arg(long)]
    rooms: Option<usize>,
    /// Output directory (created if missing).
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    mapping: MappingArgs,
    /// Which storey to map (0 = the ground floor; below `--floors`).
    #[arg(long, default_value_t = 0)]
    floor: u32,
}

#[derive(Debug, Args)]
struct EvalArgs {
    /// House seeds, A..B with both included (0..19 is twenty houses).
    #[arg(long, default_value = "0..19", value_parser = args::seeds)]
    seeds: RangeInclusive<u64>,
    /// Exactly this many rooms (4-10) instead of each seed's choice.
    #[arg(long)]
    rooms: Option<usize>,
    /// Turn on the simulator's per-frame instance-id reshuffling and label flips.
    #[arg(long)]
    noise: bool,
    /// With --noise: fraction of object instances per frame given a wrong label.
    #[arg(long, default_value_t = 0.05)]
    label_flip: f32,
    /// Camera image width, pixels (height is 3/4 of it); the paper's camera is 640.
    #[arg(long, default_value_t = 640, value_parser = clap::value_parser!(u32).range(16..))]
    width: u32,
    #[command(flatten)]
    mapping: MappingArgs,
    /// Leave the floor height out of the first frame's request, so mapping estimates it from
    /// the frame (as with an environment that does not report it).
    #[arg(long)]
    estimate_floor: bool,
}

pub(crate) async fn run(args: MapArgs) -> anyhow::Result<ExitCode> {
    match args.command {
        MapCommand::Build(args) => build(args).await,
        MapCommand::Eval(args) => eval(args).await,
    }
}

fn write(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
}

#[allow(clippy::print_stdout, reason = "the command's report")]
async fn build(args: BuildArgs) -> anyhow::Result<ExitCode> {
    let house_config = args.mapping.house.config_with_rooms(args.rooms)?;
    if args.floor >= house_config.floors {
        bail!(
            "--floor {}: the house has {} storey(s) (--floors)",
            args.floor,
            house_config.floors
        );
    }
    let house = House::generate_storey(args.seed, args.floor, &house_config);
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mapping = args.mapping.connect().await?;
    let built = map::build(&*mapping, &house, args.mapping.every).await?;
    let (png, json) = (args.out.join("map.png"), args.out.join("summary.json"));
    write(&png, &built.top_down_png)?;
    write(
        &json,
        serde_json::to_string_pretty(&built.summary)?.as_bytes(),
    )?;
    print!("{}", built.table());
    println!("wrote {} and {}", png.display(), json.display());
    Ok(ExitCode::SUCCESS)
}

#[allow(clippy::print_stdout, reason = "the command's report")]
async fn eval(args: EvalArgs) -> anyhow::Result<ExitCode> {
    let options = EvalOptions {
        camera: CameraConfig {
            resolution: [args.width, args.width * 3 / 4],
            ..CameraConfig::default()
        },
        noise: EvalOptions::noise(args.noise.then_some(args.label_flip))?,
        every: args.mapping.every,
        estimate_floor: args.estimate_floor,
    };
    let house = args.mapping.house.config_with_rooms(args.rooms)?;
    let mapping = args.mapping.connect().await?;
    let all = map::eval_houses(&*mapping, args.seeds, &house, &options, |storey, scores| {
        print!("{}", scores.report(storey));
    })
    .await?;
    print!("{}", all.report(args.noise, &house, args.estimate_floor));
    Ok(ExitCode::SUCCESS)
}
