//! CSV output: a header row, then one row per line, through [`brdfx_io::csv::record`].

use crate::error::PaperError;
use brdfx_io::csv::record;
use std::path::{Path, PathBuf};

/// Writes `header` and `rows` to `path` as comma-separated values. Numbers are written in
/// Rust's shortest round-trip form (`4` for an integer-valued `4.0`); a text cell that holds a
/// comma, a quote or a line break is quoted (RFC 4180, [`brdfx_io::csv`]).
pub fn write_csv<R: AsRef<[Cell]>>(
    path: &Path,
    header: &[&str],
    rows: impl IntoIterator<Item = R>,
) -> Result<PathBuf, PaperError> {
    let mut out = record(header);
    for row in rows {
        out.push_str(&record(row.as_ref().iter().map(|cell| match cell {
            Cell::Number(v) => v.to_string(),
            Cell::Text(t) => t.clone(),
        })));
    }
    crate::error::write_file(path, out.as_bytes())?;
    Ok(path.to_path_buf())
}

/// One CSV cell.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    Number(f64),
    Text(String),
}

impl From<f64> for Cell {
    fn from(v: f64) -> Self {
        Self::Number(v)
    }
}

impl From<u32> for Cell {
    fn from(v: u32) -> Self {
        Self::Number(f64::from(v))
    }
}

impl From<String> for Cell {
    fn from(t: String) -> Self {
        Self::Text(t)
    }
}

/// A row of numbers.
pub fn numbers(values: impl IntoIterator<Item = f64>) -> Vec<Cell> {
    values.into_iter().map(Cell::Number).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_header_and_rows() {
        let path = std::env::temp_dir().join(format!("brdfx-paper-csv-{}.csv", std::process::id()));
        write_csv(
            &path,
            &["n", "v"],
            [
                numbers([4.0, 0.5]),
                vec![Cell::from(5u32), Cell::from("x".to_string())],
                vec![Cell::from(6u32), Cell::from("a, \"b\"".to_string())],
            ],
        )
        .unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "n,v\n4,0.5\n5,x\n6,\"a, \"\"b\"\"\"\n"
        );
        std::fs::remove_file(path).unwrap();
    }
}
