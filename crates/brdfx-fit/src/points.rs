//! Which points a fit to a MERL table sums over: the table's own bin centres ([`crate::bins`],
//! the default: the values as measured) or a regular grid of directions over the table read by
//! trilinear interpolation ([`crate::grid`]). Errors are reported on [`Grid::REPORT`] either way.

use crate::bins::Bins;
use crate::grid::{Grid, Reference};
use brdfx_core::measured::Measured;

/// The points of a fit to a table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FitPoints {
    /// The table's bins, as [`Bins`] keeps them.
    Bins(Bins),
    /// A regular grid over the interpolated table.
    Grid(Grid),
}

impl Default for FitPoints {
    /// [`Bins::DEFAULT`].
    fn default() -> Self {
        FitPoints::Bins(Bins::DEFAULT)
    }
}

impl FitPoints {
    /// The points named by `text` with the grazing cut-off `cutoff_degrees`: `bins` (the
    /// default strides), `bins:DxP` (one `θd` bin in `D`, one `φd` bin in `P`), or `THETAxPHI`
    /// (a regular grid of that many cells); an error names the forms.
    pub fn parse(text: &str, cutoff_degrees: f32) -> Result<Self, String> {
        let bad = || {
            format!(
                "--grid expects bins, bins:DxP (θd and φd strides, e.g. bins:3x5) or THETAxPHI cells (e.g. 30x60), got '{text}'"
            )
        };
        let pair = |text: &str| -> Result<(usize, usize), String> {
            let (a, b) = text.split_once('x').ok_or_else(bad)?;
            Ok((
                a.trim().parse().map_err(|_| bad())?,
                b.trim().parse().map_err(|_| bad())?,
            ))
        };
        let text = text.trim();
        if text == "bins" {
            let defaults = Bins::DEFAULT;
            return Bins::new(
                defaults.theta_d_stride,
                defaults.phi_d_stride,
                cutoff_degrees,
            )
            .map(FitPoints::Bins);
        }
        if let Some(strides) = text.strip_prefix("bins:") {
            let (d, p) = pair(strides)?;
            return Bins::new(d, p, cutoff_degrees).map(FitPoints::Bins);
        }
        let (theta, phi) = pair(text)?;
        Grid::new(theta, phi, cutoff_degrees).map(FitPoints::Grid)
    }

    /// `data`'s reference on these points, or an error when no point is measured.
    pub fn reference(&self, data: &Measured) -> Result<Reference, String> {
        match self {
            FitPoints::Bins(bins) => Reference::bins(data.table(), bins),
            FitPoints::Grid(grid) => Reference::measured(data, grid),
        }
    }

    /// The points in words, for a fit's output: `MERL bins (θd 1 in 3, φd 1 in 5)` or
    /// `30x60 grid`.
    pub fn describe(&self) -> String {
        match self {
            FitPoints::Bins(b) => format!(
                "MERL bins (θd 1 in {}, φd 1 in {})",
                b.theta_d_stride, b.phi_d_stride
            ),
            FitPoints::Grid(g) => format!("{}x{} grid", g.theta, g.phi),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_every_form_and_names_them_when_wrong() {
        assert_eq!(
            FitPoints::parse("bins", 80.0).unwrap(),
            FitPoints::Bins(Bins::DEFAULT)
        );
        assert_eq!(
            FitPoints::parse("bins:1x9", 70.0).unwrap(),
            FitPoints::Bins(Bins::new(1, 9, 70.0).unwrap())
        );
        assert_eq!(
            FitPoints::parse("30x60", 80.0).unwrap(),
            FitPoints::Grid(Grid::FIT)
        );
        for bad in ["", "bins:", "bins:2x5", "bins:3x7", "30", "ax60", "1x60"] {
            let error = FitPoints::parse(bad, 80.0).unwrap_err();
            assert!(!error.is_empty(), "{bad}");
        }
        assert!(
            FitPoints::parse("bins", 95.0)
                .unwrap_err()
                .contains("cut-off")
        );
    }
}
