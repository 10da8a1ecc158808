//! `brdfx`: the command-line front end. It parses arguments and calls the libraries; every
//! computation lives in the `brdfx-*` crates.
//!
//! Standard output is written only through `say!` (`output::line`), never `println!`
//! (which panics on a closed pipe); clippy's `print_stdout` holds every command to that.
#![deny(clippy::print_stdout)]

/// `println!` that ends the program quietly when standard output is closed (piped into `head`).
macro_rules! say {
    () => { $crate::output::line(format_args!("")) };
    ($($arg:tt)*) => { $crate::output::line(format_args!($($arg)*)) };
}

mod albedo;
mod args;
mod bench;
mod catalogue;
mod converge;
mod evaluate;
mod explore;
mod fitting;
mod gpu;
mod output;
mod paper;
mod render;
mod sample;
mod shader;

use args::{Cli, Command};
use clap::Parser;
use std::process::ExitCode;

/// A failure reported as one line on standard error, with a non-zero exit.
pub type CliResult = Result<(), String>;

/// Exit status of every failure, bad command lines included (clap's own default is 2).
const FAILURE: u8 = 1;

fn main() -> ExitCode {
    // No window-system probe on a headless machine (no stray "error: XDG_RUNTIME_DIR" lines
    // from libwayland on a successful run).
    // SAFETY: the first statement of `main`, before any thread is started.
    unsafe { brdfx_gpu::context::quiet_headless_window_probe() };
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // `--help` and `--version` arrive here too, and go to standard output.
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(FAILURE)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    let result = match cli.command {
        Command::Paper(a) => paper::paper(&a),
        Command::Models(a) => catalogue::models(&a),
        Command::Eval(a) => evaluate::eval(&a),
        Command::Sample(a) => sample::sample(&a),
        Command::Bench(a) => bench::bench(&a),
        Command::Render(a) => render::render(&a),
        Command::Converge(a) => converge::converge(&a),
        Command::Shader(a) => shader::shader(&a),
        Command::ExportBrdf(a) => shader::export_brdf(&a),
        Command::Albedo(a) => albedo::albedo(&a),
        Command::Tabulate(a) => fitting::tabulate_command(&a),
        Command::Fit(a) => fitting::fit_command(&a),
        Command::Explore(a) => explore::explore(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("brdfx: error: {message}");
            ExitCode::from(FAILURE)
        }
    }
}
