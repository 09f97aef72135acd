//! `grapheqa bench`: the developer benchmarks of [`grapheqa_eval::bench`], each printing the
//! table it returns.

use std::{path::PathBuf, process::ExitCode};

use clap::{Args, Subcommand};
use grapheqa_eval::bench::{episodes, render, wire};

use crate::args::CameraArgs;

#[derive(Debug, Args)]
pub(crate) struct BenchArgs {
    #[command(subcommand)]
    command: BenchCommand,
}

#[derive(Debug, Subcommand)]
enum BenchCommand {
    /// Frames per second of RGB-D-semantic rendering along a coverage route, on one thread and
    /// on every core.
    Render {
        #[arg(long, default_value_t = 1)]
        seed: u64,
        #[arg(long, default_value_t = 10)]
        rooms: usize,
        #[arg(long, default_value_t = 100)]
        frames: usize,
        #[command(flatten)]
        camera: CameraArgs,
    },
    /// Stream a house's frames into mapping with gzip off and on, over the loopback or a
    /// paced link: wire bytes per frame and Integrate latency.
    Wire {
        /// House seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Frames of the coverage route streamed per run (the route's first ones).
        #[arg(long, default_value_t = 40)]
        frames: usize,
        /// Link rates to hold the relay to, Mbit/s, comma-separated; 0 is the bare loopback.
        #[arg(long, value_delimiter = ',', default_value = "0,100")]
        link_mbps: Vec<f64>,
    },
    /// Whole episodes that must go right (the heuristic planner at 640x480, 8 steps, in this
    /// process): easy generated questions answered right and confident, and the agent walking
    /// on both storeys of a raised two-storey house. Prints a row per case; exits 1 if any
    /// case fails its check.
    Episodes {
        /// Results directory, one benchmark per group of cases (replaced on every run).
        #[arg(long, default_value = "results/bench-episodes")]
        out: PathBuf,
        /// Episodes in flight at once (1: each wall time is the episode's own).
        #[arg(long, default_value_t = 1)]
        workers: usize,
    },
}

#[allow(clippy::print_stdout, reason = "the command's report")]
pub(crate) async fn run(args: BenchArgs) -> anyhow::Result<ExitCode> {
    let table = match args.command {
        BenchCommand::Render {
            seed,
            rooms,
            frames,
            camera,
        } => render::run(&render::RenderOptions {
            seed,
            rooms,
            frames,
            width: camera.width,
            height: camera.height,
        })?,
        BenchCommand::Wire {
            seed,
            frames,
            link_mbps,
        } => {
            wire::run(&wire::WireOptions {
                seed,
                frames,
                link_mbps,
            })
            .await?
        }
        BenchCommand::Episodes { out, workers } => {
            let progress = crate::eval::progress_bar();
            let options = episodes::EpisodesOptions { out, workers };
            let outcome = episodes::run(&episodes::groups(), &options, &progress).await;
            progress.finish_and_clear();
            let report = outcome?;
            print!("{}", report.table());
            return Ok(match report.failed() {
                0 => ExitCode::SUCCESS,
                _ => ExitCode::FAILURE,
            });
        }
    };
    print!("{table}");
    Ok(ExitCode::SUCCESS)
}
