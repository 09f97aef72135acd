//! Map evaluation: a simulator house's coverage route rendered and streamed through any
//! [`Mapping`] (the library in-process, or a deployed service through its gRPC client), then
//! the map scored against the house's ground truth. [`eval_house`] scores the scene graph
//! (object precision and recall, rooms matched, frontiers, the floor's height); [`build`]
//! returns the top-down image and a summary of timings, map sizes, frontiers and occupancy
//! agreement with the floor plan. [`eval_houses`] scores every storey of a range of seeds.
//! Nothing here prints: the report lines are returned ([`HouseScores::report`],
//! [`Aggregate::report`], [`Built::table`]) and `grapheqa map` prints them.

use std::fmt::Write as _;
use std::ops::RangeInclusive;
use std::time::Instant;

use anyhow::Context as _;
use grapheqa_core::FreeSpaceGrid;
use grapheqa_proto::{
    service::Mapping,
    v1::{
        CellState, DeleteMapSessionRequest, GetOccupancyRequest, GetOccupancyResponse,
        GetSceneGraphRequest, IntegrateRequest, IntegrateResponse, RenderTopDownRequest,
    },
};
use grapheqa_scene_graph::accuracy::{
    ObjectScores, TruthObject, TruthRoom, room_of_cell_from_polygons, score_objects, score_rooms,
};
use grapheqa_sim::{BasePose, CameraConfig, House, HouseConfig, Renderer, SensorNoiseConfig};
use serde_json::json;
use tokio::sync::mpsc;
use tokio_stream::{StreamExt as _, wrappers::ReceiverStream};

/// Frames rendered ahead of the service; the stream is back-pressured by its acks.
const FRAMES_IN_FLIGHT: usize = 2;

/// Objects (true and mapped) whose largest side is below this are not scored, metres.
const EVAL_MIN_OBJECT_SIZE_M: f32 = 0.2;
/// A mapped object matches a true one of its label with centres this close, metres.
const EVAL_MATCH_DISTANCE_M: f32 = 0.5;
/// A true room counts as found when a mapped room overlaps it with at least this IoU.
const EVAL_ROOM_IOU: f64 = 0.5;
/// Seed of the simulator's noise under `--noise` (mixed with each frame's index).
pub const EVAL_NOISE_SEED: u64 = 7;

/// Renders `route` (with `noise` applied to every frame) and streams it through `Integrate`
/// as session `session_id`; returns the service's acks, one per frame. The first frame
/// carries `floor_z_m`, as the orchestrator passes the environment's on.
async fn integrate_route(
    mapping: &dyn Mapping,
    session_id: &str,
    renderer: Renderer,
    route: Vec<BasePose>,
    noise: SensorNoiseConfig,
    floor_z_m: Option<f64>,
) -> anyhow::Result<Vec<IntegrateResponse>> {
    let (frames, outbound) = mpsc::channel(FRAMES_IN_FLIGHT);
    let producer_session = session_id.to_owned();
    let producer = tokio::task::spawn_blocking(move || {
        for (index, pose) in route.into_iter().enumerate() {
            let mut frame = renderer.render(pose);
            noise.apply(&mut frame, index as u64);
            let request = IntegrateRequest {
                session_id: producer_session.clone(),
                frame: Some(frame.to_proto(index as u64, index as i64 * 100_000_000)),
                floor_z_m: floor_z_m.filter(|_| index == 0),
            };
            if frames.blocking_send(request).is_err() {
                break;
            }
        }
    });
    let mut stream = mapping
        .integrate(Box::pin(ReceiverStream::new(outbound)))
        .await
        .context("Integrate")?;
    let mut acks = Vec::new();
    while let Some(ack) = stream.next().await {
        acks.push(ack.context("Integrate ack")?);
    }
    producer.await.context("frame renderer")?;
    Ok(acks)
}

/// One house's scores.
#[derive(Debug, Clone, PartialEq)]
pub struct HouseScores {
    pub frames: usize,
    pub objects: ObjectScores,
    pub rooms_matched: f64,
    pub rooms_found: usize,
    pub rooms_true: usize,
    pub room_iou: Vec<f64>,
    pub frontiers: usize,
    /// How far the map's floor is from the storey's, metres.
    pub floor_error_m: f64,
    /// The time `GetSceneGraph` took at the end, milliseconds.
    pub scene_graph_ms: f64,
}

/// Maps `house` along its coverage route (every `every`-th pose) through `mapping` and
/// scores the final graph. `floor_z_m` goes with the first frame; `None` leaves mapping to
/// estimate the floor.
pub async fn eval_house(
    mapping: &dyn Mapping,
    house: &House,
    camera: &CameraConfig,
    noise: &SensorNoiseConfig,
    every: usize,
    floor_z_m: Option<f64>,
) -> anyhow::Result<HouseScores> {
    anyhow::ensure!(every > 0, "every: at least 1");
    let route: Vec<_> = house.coverage_route().into_iter().step_by(every).collect();
    let session_id = format!("map-eval-{}-{}", house.scene_name(), house.floor);
    let renderer = Renderer::new(house, camera.clone())?;
    let acks = integrate_route(
        mapping,
        &session_id,
        renderer,
        route,
        noise.clone(),
        floor_z_m,
    )
    .await?;
    let started = Instant::now();
    let graph = mapping
        .get_scene_graph(GetSceneGraphRequest {
            session_id: session_id.clone(),
            ..GetSceneGraphRequest::default()
        })
        .await
        .context("GetSceneGraph")?
        .graph
        .context("GetSceneGraph returned no graph")?;
    let scene_graph_ms = started.elapsed().as_secs_f64() * 1e3;
    let occupancy = mapping
        .get_occupancy(GetOccupancyRequest {
            session_id: session_id.clone(),
        })
        .await
        .context("GetOccupancy")?;
    let mapped_floor_z_m = occupancy.floor.map_or(0.0, |f| f.z_m);
    let grid = FreeSpaceGrid::from_proto(
        occupancy
            .grid
            .as_ref()
            .context("GetOccupancy returned no grid")?,
    )?;
    mapping
        .delete_map_session(DeleteMapSessionRequest { session_id })
        .await
        .context("DeleteMapSession")?;

    let truth_objects: Vec<TruthObject> = house
        .objects
        .iter()
        .map(|o| {
            let b = o.bounds();
            TruthObject {
                label: o.category.label().to_string(),
                center_m: b.centre(),
                size_m: b.size(),
            }
        })
        .collect();
    let objects = score_objects(
        &graph,
        &truth_objects,
        EVAL_MIN_OBJECT_SIZE_M,
        EVAL_MATCH_DISTANCE_M,
    );
    let truth_rooms: Vec<TruthRoom> = house
        .rooms
        .iter()
        .map(|r| TruthRoom {
            min_m: r.min,
            max_m: r.max,
        })
        .collect();
    let rooms = score_rooms(
        &grid,
        &room_of_cell_from_polygons(&grid, &graph),
        &truth_rooms,
    );
    Ok(HouseScores {
        frames: acks.len(),
        objects,
        rooms_matched: rooms.matched_fraction(EVAL_ROOM_IOU),
        rooms_found: graph.rooms.len(),
        rooms_true: house.rooms.len(),
        room_iou: rooms.iou,
        frontiers: graph.frontiers.len(),
        floor_error_m: (mapped_floor_z_m - f64::from(house.floor_z_m)).abs(),
        scene_graph_ms,
    })
}

/// The means over houses (room counts summed).
#[derive(Debug, Clone, PartialEq)]
pub struct Aggregate {
    pub houses: usize,
    pub precision: f64,
    pub recall: f64,
    pub rooms_matched: f64,
    pub rooms_found: usize,
    pub rooms_true: usize,
    pub room_iou_mean: f64,
    pub frontiers: f64,
    pub worst_floor_error_m: f64,
}

impl Aggregate {
    pub fn of(all: &[HouseScores]) -> Self {
        let n = all.len().max(1) as f64;
        let mean = |f: fn(&HouseScores) -> f64| all.iter().map(f).sum::<f64>() / n;
        let ious: Vec<f64> = all
            .iter()
            .flat_map(|s| s.room_iou.iter().copied())
            .collect();
        Self {
            houses: all.len(),
            precision: mean(|s| s.objects.precision),
            recall: mean(|s| s.objects.recall),
            rooms_matched: mean(|s| s.rooms_matched),
            rooms_found: all.iter().map(|s| s.rooms_found).sum(),
            rooms_true: all.iter().map(|s| s.rooms_true).sum(),
            room_iou_mean: ious.iter().sum::<f64>() / ious.len().max(1) as f64,
            frontiers: mean(|s| s.frontiers as f64),
            worst_floor_error_m: all.iter().map(|s| s.floor_error_m).fold(0.0, f64::max),
        }
    }
}

/// How [`eval_houses`] maps each house.
#[derive(Debug, Clone)]
pub struct EvalOptions {
    pub camera: CameraConfig,
    pub noise: SensorNoiseConfig,
    /// Integrate every `every`-th pose of the route.
    pub every: usize,
    /// Leave the floor height out of the first frame's request, so mapping estimates it from
    /// the frame (as with an environment that does not report it).
    pub estimate_floor: bool,
}

impl EvalOptions {
    /// The simulator's noise for an evaluation: none, or with `label_flip` per-frame
    /// instance-id reshuffling and that fraction of instances given a wrong label, seeded by
    /// [`EVAL_NOISE_SEED`]; checked.
    pub fn noise(label_flip: Option<f32>) -> anyhow::Result<SensorNoiseConfig> {
        let noise = match label_flip {
            Some(label_flip) => SensorNoiseConfig {
                reshuffle_ids: true,
                label_flip,
                seed: EVAL_NOISE_SEED,
                ..SensorNoiseConfig::default()
            },
            None => SensorNoiseConfig::default(),
        };
        noise.validate()?;
        Ok(noise)
    }
}

/// Maps and scores every storey of each seed's building built with `house`, each storey its
/// own session scored against that storey's truth; `each` gets every storey's scores as they
/// come (a 20-house run takes minutes), and the aggregate is returned.
pub async fn eval_houses(
    mapping: &dyn Mapping,
    seeds: RangeInclusive<u64>,
    house: &HouseConfig,
    options: &EvalOptions,
    mut each: impl FnMut(&House, &HouseScores),
) -> anyhow::Result<Aggregate> {
    let mut all = Vec::new();
    for seed in seeds {
        for floor in 0..house.floors {
            let storey = House::generate_storey(seed, floor, house);
            let floor_z_m = (!options.estimate_floor).then_some(f64::from(storey.floor_z_m));
            let scores = eval_house(
                mapping,
                &storey,
                &options.camera,
                &options.noise,
                options.every,
                floor_z_m,
            )
            .await?;
            each(&storey, &scores);
            all.push(scores);
        }
    }
    Ok(Aggregate::of(&all))
}

/// Two decimals, space separated.
fn join(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| format!("{v:.2}"))
        .collect::<Vec<_>>()
        .join(" ")
}

impl HouseScores {
    /// The report lines of `house` (`seed S: <figure> <value>`, a fixed form that scripts and
    /// the committed results grep), each ending in a newline.
    pub fn report(&self, house: &House) -> String {
        let (objects, frames, scene_graph_ms) = (&self.objects, self.frames, self.scene_graph_ms);
        // Upper storeys are named with their floor; ground floors as single-storey houses were.
        let seed = match house.floor {
            0 => house.seed.to_string(),
            floor => format!("{} floor {floor}", house.seed),
        };
        let mut lines = format!(
            "seed {seed}: {} ({} rooms, {frames} frames), objects {} matched of {} mapped and {} true, GetSceneGraph {scene_graph_ms:.1} ms\n",
            house.scene_name(),
            house.rooms.len(),
            objects.matched,
            objects.predicted,
            objects.truth,
        );
        let _ = writeln!(
            lines,
            "seed {seed}: object precision {:.2}",
            objects.precision
        );
        let _ = writeln!(lines, "seed {seed}: object recall {:.2}", objects.recall);
        let _ = writeln!(
            lines,
            "seed {seed}: rooms matched {:.2}",
            self.rooms_matched
        );
        let _ = writeln!(
            lines,
            "seed {seed}: room count {}/{}",
            self.rooms_found, self.rooms_true
        );
        let _ = writeln!(lines, "seed {seed}: room iou {}", join(&self.room_iou));
        let _ = writeln!(lines, "seed {seed}: frontiers {}", self.frontiers);
        if house.floor_z_m != 0.0 || self.floor_error_m != 0.0 {
            let _ = writeln!(
                lines,
                "seed {seed}: floor at {:.2} m, map's floor off by {:.3} m",
                house.floor_z_m, self.floor_error_m
            );
        }
        lines
    }
}

impl Aggregate {
    /// The means over houses in the per-house line forms without the seed prefix, each line
    /// ending in a newline; `noisy` and `estimated` say how the houses were mapped.
    pub fn report(&self, noisy: bool, house: &HouseConfig, estimated: bool) -> String {
        let noise = if noisy {
            "id reshuffling + label noise"
        } else {
            "clean"
        };
        let mut lines = format!("houses {} ({noise})\n", self.houses);
        let _ = writeln!(lines, "object precision {:.2}", self.precision);
        let _ = writeln!(lines, "object recall {:.2}", self.recall);
        let _ = writeln!(lines, "rooms matched {:.2}", self.rooms_matched);
        let _ = writeln!(lines, "room count {}/{}", self.rooms_found, self.rooms_true);
        let _ = writeln!(lines, "room iou mean {:.2}", self.room_iou_mean);
        let _ = writeln!(lines, "frontiers {:.1}", self.frontiers);
        if house.floors > 1 || house.floor_z_m != 0.0 || estimated {
            let _ = writeln!(
                lines,
                "storeys {} per house, ground floor at {} m, floor {} (worst error {:.3} m)",
                house.floors,
                house.floor_z_m,
                if estimated { "estimated" } else { "given" },
                self.worst_floor_error_m
            );
        }
        lines
    }
}

/// What [`build`] made: the service's top-down PNG and the summary.
#[derive(Debug, Clone)]
pub struct Built {
    pub top_down_png: Vec<u8>,
    pub summary: serde_json::Value,
}

impl Built {
    /// The summary as the table `grapheqa map build` prints: per-frame stage times, then the
    /// map's size, frontiers and agreement with the floor plan.
    pub fn table(&self) -> String {
        let summary = &self.summary;
        let ms = |key: &str, stat: &str| summary[key][stat].as_f64().unwrap_or(0.0);
        let mut table = format!(
            "{} ({} rooms), {} frames\n",
            summary["scene"].as_str().unwrap_or(""),
            summary["rooms"],
            summary["frames"]
        );
        let _ = writeln!(
            table,
            "{:<28} {:>8} {:>8} {:>8} {:>8}",
            "stage (ms per frame)", "mean", "p50", "p95", "max"
        );
        for (name, key) in [
            ("TSDF integration", "integrate_ms"),
            ("occupancy + frontiers", "update_ms"),
        ] {
            let _ = writeln!(
                table,
                "{name:<28} {:>8.2} {:>8.2} {:>8.2} {:>8.2}",
                ms(key, "mean"),
                ms(key, "p50"),
                ms(key, "p95"),
                ms(key, "max")
            );
        }
        let _ = writeln!(
            table,
            "TSDF blocks {}, frontiers {}, floor-plan agreement {:.3}",
            summary["tsdf_blocks"],
            summary["frontiers"].as_array().map_or(0, Vec::len),
            summary["floor_plan_agreement"].as_f64().unwrap_or(0.0)
        );
        table
    }
}

/// Maps `house` along its coverage route (every `every`-th pose) through `mapping` at the
/// default camera and keeps the session (`map-build-<scene>`), for a person to look at.
pub async fn build(mapping: &dyn Mapping, house: &House, every: usize) -> anyhow::Result<Built> {
    anyhow::ensure!(every > 0, "every: at least 1");
    let route: Vec<_> = house.coverage_route().into_iter().step_by(every).collect();
    let session_id = format!("map-build-{}", house.scene_name());
    let renderer = Renderer::new(house, CameraConfig::default())?;
    let acks = integrate_route(
        mapping,
        &session_id,
        renderer,
        route,
        SensorNoiseConfig::default(),
        Some(f64::from(house.floor_z_m)),
    )
    .await?;
    let integrate_ms: Vec<f64> = acks.iter().map(|a| a.integrate_ms).collect();
    let update_ms: Vec<f64> = acks.iter().map(|a| a.update_ms).collect();
    let blocks = acks
        .last()
        .and_then(|a| a.counts.as_ref())
        .map_or(0, |c| c.blocks);
    let occupancy = mapping
        .get_occupancy(GetOccupancyRequest {
            session_id: session_id.clone(),
        })
        .await
        .context("GetOccupancy")?;
    let image = mapping
        .render_top_down(RenderTopDownRequest {
            session_id: session_id.clone(),
            pixels_per_m: 0.0,
        })
        .await
        .context("RenderTopDown")?
        .image
        .context("RenderTopDown returned no image")?;
    let summary = summary(
        house,
        &session_id,
        &occupancy,
        &integrate_ms,
        &update_ms,
        blocks,
    )?;
    Ok(Built {
        top_down_png: image.data.to_vec(),
        summary,
    })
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

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "a failed step fails the test")]

    use super::*;

    fn scores(precision: f64, rooms_found: usize, floor_error_m: f64) -> HouseScores {
        HouseScores {
            frames: 12,
            objects: ObjectScores {
                precision,
                recall: 0.5,
                predicted: 4,
                truth: 6,
                matched: 3,
            },
            rooms_matched: 0.75,
            rooms_found,
            rooms_true: 4,
            room_iou: vec![1.0, 0.5],
            frontiers: 2,
            floor_error_m,
            scene_graph_ms: 1.3,
        }
    }

    #[test]
    fn a_house_reports_every_figure_in_its_fixed_line_form() {
        let house = House::generate_with(1, &HouseConfig::with_rooms(4));
        let lines = scores(0.75, 3, 0.0).report(&house);
        let expected = [
            "seed 1: sim-00001 (4 rooms, 12 frames), objects 3 matched of 4 mapped and 6 true, GetSceneGraph 1.3 ms",
            "seed 1: object precision 0.75",
            "seed 1: object recall 0.50",
            "seed 1: rooms matched 0.75",
            "seed 1: room count 3/4",
            "seed 1: room iou 1.00 0.50",
            "seed 1: frontiers 2",
        ];
        assert_eq!(lines.lines().collect::<Vec<_>>(), expected);
        // A storey off the ground says where its floor is and how far the map's is.
        let upper = House::generate_storey(
            1,
            1,
            &HouseConfig {
                floors: 2,
                ..HouseConfig::default()
            },
        );
        let lines = scores(0.75, 3, 0.02).report(&upper);
        assert!(lines.starts_with("seed 1 floor 1: "), "{lines}");
        assert!(lines.ends_with("map's floor off by 0.020 m\n"), "{lines}");
    }

    #[test]
    fn the_aggregate_is_the_mean_over_houses_with_room_counts_summed() {
        let all = Aggregate::of(&[scores(1.0, 3, 0.0), scores(0.5, 4, 0.03)]);
        assert_eq!((all.houses, all.rooms_found, all.rooms_true), (2, 7, 8));
        assert!((all.precision - 0.75).abs() < 1e-12);
        assert!((all.room_iou_mean - 0.75).abs() < 1e-12);
        assert!((all.worst_floor_error_m - 0.03).abs() < 1e-12);
        let report = all.report(false, &HouseConfig::default(), false);
        assert!(
            report.starts_with("houses 2 (clean)\nobject precision 0.75\n"),
            "{report}"
        );
        assert!(!report.contains("storeys"), "{report}");
        let report = all.report(true, &HouseConfig::default(), true);
        assert!(
            report.contains("houses 2 (id reshuffling + label noise)"),
            "{report}"
        );
        assert!(
            report.contains("floor estimated (worst error 0.030 m)"),
            "{report}"
        );
        assert_eq!(Aggregate::of(&[]).houses, 0);
    }

    #[test]
    fn evaluation_noise_is_off_or_seeded_and_checked() {
        assert_eq!(
            EvalOptions::noise(None).unwrap(),
            SensorNoiseConfig::default()
        );
        let noisy = EvalOptions::noise(Some(0.05)).unwrap();
        assert!(noisy.reshuffle_ids);
        assert_eq!(noisy.seed, EVAL_NOISE_SEED);
        assert!(EvalOptions::noise(Some(2.0)).is_err());
    }

    #[test]
    fn a_built_map_s_table_reads_its_summary() {
        let built = Built {
            top_down_png: Vec::new(),
            summary: json!({
                "scene": "sim-00000", "rooms": 8, "frames": 3, "tsdf_blocks": 40,
                "integrate_ms": {"mean": 1.0, "p50": 1.0, "p95": 2.0, "max": 3.0},
                "update_ms": {"mean": 0.5, "p50": 0.5, "p95": 0.5, "max": 0.5},
                "frontiers": [{"id": "frontier_0"}], "floor_plan_agreement": 0.9876,
            }),
        };
        let table = built.table();
        let lines: Vec<&str> = table.lines().collect();
        assert_eq!(lines[0], "sim-00000 (8 rooms), 3 frames");
        assert!(lines[2].starts_with("TSDF integration") && lines[2].ends_with("3.00"));
        assert_eq!(
            lines[4],
            "TSDF blocks 40, frontiers 1, floor-plan agreement 0.988"
        );
    }
}
