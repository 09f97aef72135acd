//! `grapheqa map build`: drives the simulator's coverage route through a real mapping service
//! (in-process on a loopback port, or `--mapping URL`) and writes the top-down PNG and a JSON
//! summary (timings, map sizes, frontiers, occupancy agreement with the floor plan).

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, bail};
use clap::{Args, Subcommand};
use grapheqa_mapping::MappingConfig;
use grapheqa_proto::v1::{
    CellState, GetOccupancyRequest, GetOccupancyResponse, IntegrateRequest, RenderTopDownRequest,
    mapping_service_client::MappingServiceClient,
};
use grapheqa_sim::{CameraConfig, House, HouseConfig, Renderer};
use serde_json::json;
use tokio::sync::{mpsc, oneshot};
use tokio_stream::wrappers::ReceiverStream;
use tonic::transport::Channel;

#[derive(Debug, Args)]
pub(crate) struct MapArgs {
    #[command(subcommand)]
    command: MapCommand,
}

#[derive(Debug, Subcommand)]
enum MapCommand {
    /// Map a simulator house along its coverage route; writes DIR/map.png and DIR/summary.json.
    Build(BuildArgs),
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
    /// A running mapping service (`http://host:port`); default: one started in-process.
    #[arg(long)]
    mapping: Option<String>,
    /// Integrate every Nth pose of the route.
    #[arg(long, default_value_t = 1)]
    every: usize,
    /// Config file for the in-process service (`[mapping]` table).
    #[arg(long)]
    config: Option<PathBuf>,
}

pub(crate) async fn run(args: MapArgs) -> anyhow::Result<ExitCode> {
    match args.command {
        MapCommand::Build(args) => build(args).await,
    }
}

/// Frames rendered ahead of the service; the stream is back-pressured by its acks.
const FRAMES_IN_FLIGHT: usize = 2;

async fn build(args: BuildArgs) -> anyhow::Result<ExitCode> {
    if args.every == 0 {
        bail!("--every must be at least 1");
    }
    let house = match args.rooms {
        Some(rooms) => House::generate_with(args.seed, &HouseConfig::with_rooms(rooms)),
        None => House::generate(args.seed),
    };
    let route: Vec<_> = house
        .coverage_route()
        .into_iter()
        .step_by(args.every)
        .collect();
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;

    let (url, local) = match &args.mapping {
        Some(url) => (url.clone(), None),
        None => {
            let config: MappingConfig = grapheqa_cli::services::load(args.config.as_deref())?;
            let set = grapheqa_cli::services::mapping(&config)?;
            let listener = grapheqa_runtime::bind(SocketAddr::from(([127, 0, 0, 1], 0))).await?;
            let addr = listener.local_addr()?;
            let (stop, stopped) = oneshot::channel::<()>();
            let task = tokio::spawn(grapheqa_runtime::serve(listener, set, async move {
                let _ = stopped.await;
            }));
            (format!("http://{addr}"), Some((stop, task)))
        }
    };
    let channel = Channel::from_shared(url.clone())?
        .connect()
        .await
        .with_context(|| format!("connecting to the mapping service at {url}"))?;
    let mut client = MappingServiceClient::new(channel)
        .max_decoding_message_size(grapheqa_proto::MAX_MESSAGE_BYTES)
        .max_encoding_message_size(grapheqa_proto::MAX_MESSAGE_BYTES);
    let session_id = format!("map-build-{}", house.scene_name());

    let renderer = Renderer::new(&house, CameraConfig::default())?;
    let (frames, outbound) = mpsc::channel(FRAMES_IN_FLIGHT);
    let producer_session = session_id.clone();
    let producer_route = route.clone();
    let producer = tokio::task::spawn_blocking(move || {
        for (index, pose) in producer_route.into_iter().enumerate() {
            let frame = renderer
                .render(pose)
                .to_proto(index as u64, index as i64 * 100_000_000);
            let request = IntegrateRequest {
                session_id: producer_session.clone(),
                frame: Some(frame),
            };
            if frames.blocking_send(request).is_err() {
                break;
            }
        }
    });
    let mut acks = client
        .integrate(ReceiverStream::new(outbound))
        .await
        .context("Integrate")?
        .into_inner();
    let (mut integrate_ms, mut update_ms) = (Vec::new(), Vec::new());
    let mut blocks = 0;
    while let Some(ack) = acks.message().await.context("Integrate ack")? {
        integrate_ms.push(ack.integrate_ms);
        update_ms.push(ack.update_ms);
        blocks = ack.counts.map_or(0, |c| c.blocks);
    }
    producer.await.context("frame renderer")?;

    let occupancy = client
        .get_occupancy(GetOccupancyRequest {
            session_id: session_id.clone(),
        })
        .await
        .context("GetOccupancy")?
        .into_inner();
    let image = client
        .render_top_down(RenderTopDownRequest {
            session_id: session_id.clone(),
            pixels_per_m: 0.0,
        })
        .await
        .context("RenderTopDown")?
        .into_inner()
        .image
        .context("RenderTopDown returned no image")?;
    let png_path = args.out.join("map.png");
    std::fs::write(&png_path, &image.data)
        .with_context(|| format!("writing {}", png_path.display()))?;

    let summary = summary(
        &house,
        &session_id,
        &occupancy,
        &integrate_ms,
        &update_ms,
        blocks,
    )?;
    let json_path = args.out.join("summary.json");
    std::fs::write(&json_path, serde_json::to_string_pretty(&summary)?)
        .with_context(|| format!("writing {}", json_path.display()))?;
    print_table(&summary, &png_path, &json_path);

    if let Some((stop, task)) = local {
        let _ = stop.send(());
        task.await.context("mapping server task")??;
    }
    Ok(ExitCode::SUCCESS)
}

/// Mean, median, 95th percentile and maximum of `values`.
fn stats(values: &[f64]) -> serde_json::Value {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let at = |q: f64| {
        sorted
            .get(((sorted.len() as f64 - 1.0) * q).round() as usize)
            .copied()
            .unwrap_or(0.0)
    };
    let mean = if sorted.is_empty() {
        0.0
    } else {
        sorted.iter().sum::<f64>() / sorted.len() as f64
    };
    json!({ "mean": mean, "p50": at(0.5), "p95": at(0.95), "max": at(1.0) })
}

fn summary(
    house: &House,
    session_id: &str,
    occupancy: &GetOccupancyResponse,
    integrate_ms: &[f64],
    update_ms: &[f64],
    blocks: u64,
) -> anyhow::Result<serde_json::Value> {
    let grid = occupancy
        .grid
        .as_ref()
        .context("GetOccupancy returned no grid")?;
    let origin = grid.origin.unwrap_or_default();
    let (mut free, mut occupied, mut unexplored, mut agree, mut observed_inside) = (0, 0, 0, 0, 0);
    for (i, &cell) in grid.cells.iter().enumerate() {
        let (x, y) = (
            (i as u32 % grid.width) as f64,
            (i as u32 / grid.width) as f64,
        );
        let centre = glam::Vec2::new(
            (origin.x + (x + 0.5) * grid.cell_size_m) as f32,
            (origin.y + (y + 0.5) * grid.cell_size_m) as f32,
        );
        let is_occupied = cell == CellState::Occupied as u8;
        match cell {
            c if c == CellState::Free as u8 => free += 1,
            c if c == CellState::Occupied as u8 => occupied += 1,
            _ => {
                unexplored += 1;
                continue;
            }
        }
        if !house.is_inside(centre) {
            continue;
        }
        observed_inside += 1;
        let truth = house
            .obstacles()
            .any(|b| b.distance_xy(centre) <= (grid.cell_size_m / 2.0) as f32);
        agree += usize::from(truth == is_occupied);
    }
    let navigable = grid.navigable.iter().filter(|&&n| n == 1).count();
    Ok(json!({
        "seed": house.seed,
        "scene": house.scene_name(),
        "rooms": house.rooms.len(),
        "session_id": session_id,
        "frames": integrate_ms.len(),
        "integrate_ms": stats(integrate_ms),
        "update_ms": stats(update_ms),
        "tsdf_blocks": blocks,
        "grid": {
            "cell_size_m": grid.cell_size_m,
            "width": grid.width,
            "height": grid.height,
            "free_cells": free,
            "occupied_cells": occupied,
            "unexplored_cells": unexplored,
            "navigable_cells": navigable,
        },
        "floor_plan_agreement": if observed_inside == 0 { 0.0 } else { agree as f64 / observed_inside as f64 },
        "frontiers": occupancy.frontiers.iter().map(|f| {
            let p = f.position.unwrap_or_default();
            json!({ "id": f.id, "x": p.x, "y": p.y, "unexplored_area_m2": f.unexplored_area_m2 })
        }).collect::<Vec<_>>(),
    }))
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
