//! `grapheqa`: one binary for every GraphEQA-rs service and tool.

mod args;
mod ask;
mod bench;
mod config;
mod demo;
mod eval;
mod health;
mod map;
mod serve;
mod sim;
mod variant;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Debug, Parser)]
#[command(
    name = "grapheqa",
    version,
    about = "GraphEQA: embodied question answering on 3D scene graphs"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    Ask(ask::AskArgs),
    /// Developer benchmarks: the renderer, frames on the wire, whole episodes' accuracy.
    Bench(bench::BenchArgs),
    Config(config::ConfigArgs),
    Demo(demo::DemoArgs),
    Eval(eval::EvalArgs),
    Serve(serve::ServeArgs),
    Health(health::HealthArgs),
    /// Mapping tools: build a map of a simulator house through the mapping service.
    Map(map::MapArgs),
    /// Simulator tools: floor plans, frames, camera recordings, question sets.
    Sim(sim::SimArgs),
}

#[tokio::main]
async fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Ask(args) => ask::run(args).await,
        Command::Bench(args) => bench::run(args).await,
        Command::Config(args) => config::run(&args),
        Command::Demo(args) => demo::run(args).await,
        // The eval future holds every worker's in-process services: on the heap, not the stack.
        Command::Eval(args) => Box::pin(eval::run(args)).await,
        Command::Serve(args) => serve::run(args).await,
        Command::Health(args) => health::run(args).await,
        Command::Map(args) => map::run(args).await,
        Command::Sim(args) => sim::run(args),
    };
    match result {
        Ok(code) => code,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::FAILURE
        }
    }
}
