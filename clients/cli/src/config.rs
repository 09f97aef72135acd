//! `grapheqa config`: the configuration in effect, or the reference of every key.

use std::{path::PathBuf, process::ExitCode};

use clap::Args;
use grapheqa_stack::{StackConfig, reference};

/// Print the configuration in effect as TOML: the file, the environment and every inherited
/// table resolved, each service's table in full (deprecated keys the file uses are named on
/// stderr). With --reference, print every key with its default and doc line instead (the text
/// of docs/configuration.md).
#[derive(Debug, Args)]
pub(crate) struct ConfigArgs {
    /// TOML config file with a table per service (`[planner]`, `[memory]`, ...).
    #[arg(long, env = "GRAPHEQA_CONFIG")]
    config: Option<PathBuf>,
    /// Print the reference of every key instead.
    #[arg(long)]
    reference: bool,
}

#[allow(clippy::print_stdout, reason = "the command's output")]
pub(crate) fn run(args: &ConfigArgs) -> anyhow::Result<ExitCode> {
    if args.reference {
        print!("{}", reference::markdown());
        return Ok(ExitCode::SUCCESS);
    }
    let effective = StackConfig::effective(args.config.as_deref())?;
    for warning in &effective.warnings {
        eprintln!("warning: {warning}");
    }
    print!("{}", effective.toml);
    Ok(ExitCode::SUCCESS)
}
