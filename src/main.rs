//! The `hopf` command-line program: parses arguments, runs a subcommand, writes its output in
//! one piece and maps errors to exit codes.

mod cli;
mod commands;
mod convert;
mod failure;
mod files;
mod inputs;
mod output;
mod panel_config;
mod panel_curves;
mod progress;
mod range;
mod shard;
mod threads;

use std::process::ExitCode;

use clap::Parser;

use crate::cli::{Cli, Command};
use crate::failure::Outcome;

fn run(command: Command) -> Outcome {
    match command {
        Command::Paper(args) => commands::paper::run(&args),
        Command::Hurwitz(args) => commands::hurwitz::run(&args),
        Command::Derive(args) => commands::derive::run(&args),
        Command::Flutter(args) => commands::flutter::run(&args),
        Command::Codegen(args) => commands::codegen::run(&args),
        Command::Converge(args) => commands::converge::run(&args),
        Command::Sweep(args) => commands::sweep::run(&args),
        Command::Model(args) => commands::model::run(&args),
        Command::Lco(args) => commands::lco::run(&args),
        Command::Regions(args) => commands::regions::run(&args),
        Command::Curves(args) => commands::curves::run(&args),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    files::remove_temporaries_on_signal();
    let result = threads::configure_threads().and_then(|note| {
        if let Some(note) = note {
            output::write_stderr(&note);
        }
        run(cli.command).and_then(|text| output::write_stdout(&text))
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            output::write_stderr(&format!("error: {}\n", failure.message()));
            ExitCode::from(failure.exit_code())
        }
    }
}
