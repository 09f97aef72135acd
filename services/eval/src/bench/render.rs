//! `grapheqa bench render`: frames per second of RGB-D-semantic rendering along a simulator
//! house's coverage route, on one thread and on every core.

use std::fmt::Write as _;

use grapheqa_sim::{CameraConfig, House, HouseConfig, bench_renderer};

/// What to render.
#[derive(Debug, Clone)]
pub struct RenderOptions {
    pub seed: u64,
    /// Rooms of the house (4-10).
    pub rooms: usize,
    pub frames: usize,
    pub width: u32,
    pub height: u32,
}

/// Renders the route on 1 thread and on every core; returns the Markdown table.
pub fn run(options: &RenderOptions) -> anyhow::Result<String> {
    let house = House::generate_with(options.seed, &HouseConfig::with_rooms(options.rooms));
    let camera = CameraConfig {
        resolution: [options.width, options.height],
        ..CameraConfig::default()
    };
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads: Vec<usize> = if cores > 1 { vec![1, cores] } else { vec![1] };
    let rows = bench_renderer(&house, &camera, options.frames, &threads)?;
    let mut table = String::new();
    writeln!(
        table,
        "{}: {} rooms, {} objects; {}x{} RGB + depth + instance ids",
        house.scene_name(),
        house.rooms.len(),
        house.objects.len(),
        options.width,
        options.height,
    )?;
    writeln!(
        table,
        "| threads | frames | seconds | frames/s | vs 1 thread |"
    )?;
    writeln!(
        table,
        "|--------:|-------:|--------:|---------:|------------:|"
    )?;
    let base = rows.first().map_or(1.0, |r| r.frames_per_s);
    for r in &rows {
        writeln!(
            table,
            "| {} | {} | {:.2} | {:.1} | {:.2}x |",
            r.threads,
            r.frames,
            r.seconds,
            r.frames_per_s,
            r.frames_per_s / base
        )?;
    }
    Ok(table)
}
