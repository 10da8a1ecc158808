//! Standard output for the commands: a closed pipe ends the program quietly instead of panicking.

use std::io::Write;

/// Writes one line to standard output; exits with success if the reader has gone away.
pub fn line(text: std::fmt::Arguments<'_>) {
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = writeln!(stdout, "{text}") {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("brdfx: error: cannot write to standard output: {e}");
        std::process::exit(1);
    }
}
