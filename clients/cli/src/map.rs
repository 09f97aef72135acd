//! `grapheqa map build` and `grapheqa map eval`: a simulator house's coverage route through a
//! mapping service (the library in this process, or `--mapping URL`), as
//! [`grapheqa_eval::map`] drives and scores it; this module parses arguments and prints.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Duration;

use anyhow::{Context, bail};
use clap::{Args, Subcommand};
use grapheqa_eval::map::{self, Aggregate, EVAL_NOISE_SEED, HouseScores};
use grapheqa_mapping::MappingConfig;
use grapheqa_proto::service::Mapping;
use grapheqa_runtime::{
    client::{Connection, MappingClient},
    security::ClientSecurity,
};
use grapheqa_sim::{CameraConfig, House, HouseConfig, SensorNoiseConfig};

use crate::house::StoreyArgs;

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
    /// A running mapping service (`http://host:port`); default: the library in this process.
    #[arg(long)]
    mapping: Option<String>,
    /// Integrate every Nth pose of the route.
    #[arg(long, default_value_t = 1)]
    every: usize,
    /// Config file for the in-process service (`[mapping]` table).
    #[arg(long)]
    config: Option<PathBuf>,
    #[command(flatten)]
    house: StoreyArgs,
    /// Which storey to map (0 = the ground floor; below `--floors`).
    #[arg(long, default_value_t = 0)]
    floor: u32,
}

#[derive(Debug, Args)]
struct EvalArgs {
    /// House seeds, A..B with both included (0..19 is twenty houses).
    #[arg(long, default_value = "0..19")]
    seeds: String,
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
    #[arg(long, default_value_t = 640)]
    width: u32,
    /// Integrate every Nth pose of the route.
    #[arg(long, default_value_t = 1)]
    every: usize,
    /// A running mapping service (`http://host:port`); default: the library in this process.
    #[arg(long)]
    mapping: Option<String>,
    /// Config file for the in-process service (`[mapping]` table).
    #[arg(long)]
    config: Option<PathBuf>,
    #[command(flatten)]
    house: StoreyArgs,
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

/// The service at `url`, or the library in this process configured from `config`.
async fn mapping(url: Option<&str>, config: Option<&Path>) -> anyhow::Result<Arc<dyn Mapping>> {
    Ok(match url {
        Some(url) => {
            let connection = Connection::connect(url, &ClientSecurity::default())
                .await
                .with_context(|| format!("connecting to the mapping service at {url}"))?;
            Arc::new(MappingClient::new(&connection, Duration::from_secs(60)))
        }
        None => {
            let config: MappingConfig = grapheqa_stack::wiring::load(config)?;
            grapheqa_stack::in_process::mapping(&config)
        }
    })
}

async fn build(args: BuildArgs) -> anyhow::Result<ExitCode> {
    if args.every == 0 {
        bail!("--every must be at least 1");
    }
    let house_config = args.house.config_with_rooms(args.rooms)?;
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
    let mapping = mapping(args.mapping.as_deref(), args.config.as_deref()).await?;
    let built = map::build(&*mapping, &house, args.every).await?;
    let png_path = args.out.join("map.png");
    std::fs::write(&png_path, &built.top_down_png)
        .with_context(|| format!("writing {}", png_path.display()))?;
    let json_path = args.out.join("summary.json");
    std::fs::write(&json_path, serde_json::to_string_pretty(&built.summary)?)
        .with_context(|| format!("writing {}", json_path.display()))?;
    print_table(&built.summary, &png_path, &json_path);
    Ok(ExitCode::SUCCESS)
}

async fn eval(args: EvalArgs) -> anyhow::Result<ExitCode> {
    if args.every == 0 {
        bail!("--every must be at least 1");
    }
    if args.width < 16 {
        bail!("--width must be at least 16 pixels");
    }
    let seeds = crate::sim::parse_seeds(&args.seeds)?;
    let noise = if args.noise {
        SensorNoiseConfig {
            reshuffle_ids: true,
            label_flip: args.label_flip,
            seed: EVAL_NOISE_SEED,
            ..SensorNoiseConfig::default()
        }
    } else {
        SensorNoiseConfig::default()
    };
    noise.validate()?;
    let camera = CameraConfig {
        width: args.width,
        height: args.width * 3 / 4,
        ..CameraConfig::default()
    };
    let house_config = args.house.config_with_rooms(args.rooms)?;
    let mapping = mapping(args.mapping.as_deref(), args.config.as_deref()).await?;
    let mut all = Vec::new();
    for seed in seeds {
        // Each storey is its own episode, scored against that storey's truth.
        for floor in 0..house_config.floors {
            let house = House::generate_storey(seed, floor, &house_config);
            let floor_z_m = (!args.estimate_floor).then_some(f64::from(house.floor_z_m));
            let scores =
                map::eval_house(&*mapping, &house, &camera, &noise, args.every, floor_z_m).await?;
            print_house(&house, &scores);
            all.push(scores);
        }
    }
    print_aggregate(
        &Aggregate::of(&all),
        args.noise,
        &house_config,
        args.estimate_floor,
    );
    Ok(ExitCode::SUCCESS)
}

/// Two decimals, space separated.
fn join(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| format!("{v:.2}"))
        .collect::<Vec<_>>()
        .join(" ")
}

#[allow(clippy::print_stdout, reason = "the command's report")]
fn print_house(house: &House, scores: &HouseScores) {
    let (objects, frames, scene_graph_ms) = (&scores.objects, scores.frames, scores.scene_graph_ms);
    // Upper storeys are named with their floor; ground floors as single-storey houses were.
    let seed = match house.floor {
        0 => house.seed.to_string(),
        floor => format!("{} floor {floor}", house.seed),
    };
    println!(
        "seed {seed}: {} ({} rooms, {frames} frames), objects {} matched of {} mapped and {} true, GetSceneGraph {scene_graph_ms:.1} ms",
        house.scene_name(),
        house.rooms.len(),
        objects.matched,
        objects.predicted,
        objects.truth,
    );
    println!("seed {seed}: object precision {:.2}", objects.precision);
    println!("seed {seed}: object recall {:.2}", objects.recall);
    println!("seed {seed}: rooms matched {:.2}", scores.rooms_matched);
    println!(
        "seed {seed}: room count {}/{}",
        scores.rooms_found, scores.rooms_true
    );
    println!("seed {seed}: room iou {}", join(&scores.room_iou));
    println!("seed {seed}: frontiers {}", scores.frontiers);
    if house.floor_z_m != 0.0 || scores.floor_error_m != 0.0 {
        println!(
            "seed {seed}: floor at {:.2} m, map's floor off by {:.3} m",
            house.floor_z_m, scores.floor_error_m
        );
    }
}

/// Means over houses (room count summed), in the same line forms without the seed prefix.
#[allow(clippy::print_stdout, reason = "the command's report")]
fn print_aggregate(all: &Aggregate, noisy: bool, house: &HouseConfig, estimated: bool) {
    println!(
        "houses {} ({})",
        all.houses,
        if noisy {
            "id reshuffling + label noise"
        } else {
            "clean"
        }
    );
    println!("object precision {:.2}", all.precision);
    println!("object recall {:.2}", all.recall);
    println!("rooms matched {:.2}", all.rooms_matched);
    println!("room count {}/{}", all.rooms_found, all.rooms_true);
    println!("room iou mean {:.2}", all.room_iou_mean);
    println!("frontiers {:.1}", all.frontiers);
    if house.floors > 1 || house.floor_z_m != 0.0 || estimated {
        println!(
            "storeys {} per house, ground floor at {} m, floor {} (worst error {:.3} m)",
            house.floors,
            house.floor_z_m,
            if estimated { "estimated" } else { "given" },
            all.worst_floor_error_m
        );
    }
}

#[allow(clippy::print_stdout, reason = "the command's report")]
fn print_table(summary: &serde_json::Value, png: &Path, json: &Path) {
    let ms = |key: &str, stat: &str| summary[key][stat].as_f64().unwrap_or(0.0);
    println!(
        "{} ({} rooms), {} frames",
        summary["scene"].as_str().unwrap_or(""),
        summary["rooms"],
        summary["frames"]
    );
    println!(
        "{:<28} {:>8} {:>8} {:>8} {:>8}",
        "stage (ms per frame)", "mean", "p50", "p95", "max"
    );
    for (name, key) in [
        ("TSDF integration", "integrate_ms"),
        ("occupancy + frontiers", "update_ms"),
    ] {
        println!(
            "{name:<28} {:>8.2} {:>8.2} {:>8.2} {:>8.2}",
            ms(key, "mean"),
            ms(key, "p50"),
            ms(key, "p95"),
            ms(key, "max")
        );
    }
    println!(
        "TSDF blocks {}, frontiers {}, floor-plan agreement {:.3}",
        summary["tsdf_blocks"],
        summary["frontiers"].as_array().map_or(0, Vec::len),
        summary["floor_plan_agreement"].as_f64().unwrap_or(0.0)
    );
    println!("wrote {} and {}", png.display(), json.display());
}
