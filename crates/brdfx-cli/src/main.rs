//! `brdfx`: the command-line front end. It parses arguments and calls the libraries; every
//! computation lives in the `brdfx-*` crates.

mod args;
mod bench;
mod catalogue;
mod evaluate;

use args::{Cli, Command};
use clap::Parser;
use std::process::ExitCode;

/// A failure reported as one line on standard error, with a non-zero exit.
pub type CliResult = Result<(), String>;

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Models(a) => catalogue::models(&a),
        Command::Eval(a) => evaluate::eval(&a),
        Command::Bench(a) => bench::bench(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("brdfx: error: {message}");
            ExitCode::FAILURE
        }
    }
}
