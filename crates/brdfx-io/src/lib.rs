//! # brdfx-io
//!
//! The one way brdfx reads and writes files, so every reader and writer fails the same way:
//!
//! * [`read`]: [`read_capped`] and [`read_text_capped`] refuse a file larger than the caller's
//!   cap (a scene, a mesh, a `.brdf` file each have their own), a device such as `/dev/zero`,
//!   and (for text) a binary file, each with one line that names the file;
//! * [`write`]: [`write_atomic`] writes to a temporary file in the destination's folder and
//!   renames it over the destination, so a failed write (a full disk, a killed process) leaves
//!   the old file as it was and never a truncated one;
//! * [`csv`]: CSV records with RFC 4180 quoting, for every CSV file brdfx writes.

pub mod csv;
pub mod read;
pub mod write;

pub use read::{ReadError, ReadProblem, read_capped, read_text_capped};
pub use write::{WriteError, write_atomic, write_atomic_with};
