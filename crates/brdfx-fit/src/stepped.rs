//! A model's errors on a grid over measured data ([`Reference::measured`] and
//! [`Reference::errors`]) computed in bounded pieces, for a caller that has no threads and must
//! keep each piece short (the explorer in a browser does one piece per frame; on the report
//! grid the whole is about 2 s natively).
//!
//! Three stages, each a piece at a time: the data sampled on `rows_per_step` rows of `θi`;
//! the metrics' columns of as many points, in whole [`CHUNK`]s; and the sums of squares of as
//! many chunks. The chunks are the whole reference's, and their sums are added in the grid's
//! order from where the last piece stopped ([`crate::metric::add_in_order`]), so the result is
//! [`Reference::errors`]'s, bit for bit.

use crate::grid::{Grid, Pair, Reference, relative_weight, sample_pairs};
use crate::metric::{CHUNK, Errors, MetricColumns, add_in_order};
use brdfx_core::Brdf;
use brdfx_core::glam::Vec3;
use brdfx_core::measured::Measured;
use rayon::prelude::*;
use std::sync::Arc;

/// Where a [`SteppedErrors`] has got to.
enum Stage {
    /// Rows of `θi` from `next_row` on are to be sampled.
    Sample {
        next_row: usize,
        pairs: Vec<Pair>,
        values: Vec<Vec3>,
    },
    /// The columns of the chunks from `columns.len()` on are to be made.
    Columns {
        pairs: Vec<Pair>,
        values: Vec<Vec3>,
        relative_weight: f32,
        columns: Vec<MetricColumns>,
    },
    /// The chunks from `next_chunk` on are to be added to `sums`.
    Sum {
        reference: Reference,
        next_chunk: usize,
        sums: [f64; 4],
    },
}

/// `model`'s errors on `grid` over the measured bins of `data`, a piece per [`Self::step`].
pub struct SteppedErrors {
    data: Arc<Measured>,
    model: Box<dyn Brdf>,
    grid: Grid,
    rows_per_step: usize,
    chunks_per_step: usize,
    stage: Option<Stage>,
}

impl SteppedErrors {
    /// The errors of `model` on `grid` over `data`, `rows_per_step` rows of `θi` a step (at
    /// least 1), and as many points a step in the later stages.
    pub fn new(
        data: Arc<Measured>,
        model: Box<dyn Brdf>,
        grid: Grid,
        rows_per_step: usize,
    ) -> Self {
        let rows_per_step = rows_per_step.max(1);
        let points_per_row = grid.rows() * grid.phi;
        Self {
            data,
            model,
            grid,
            rows_per_step,
            chunks_per_step: (rows_per_step * points_per_row).div_ceil(CHUNK).max(1),
            stage: Some(Stage::Sample {
                next_row: 0,
                pairs: Vec::new(),
                values: Vec::new(),
            }),
        }
    }

    /// Does the next piece; the errors once the last is done, or an error when no grid point
    /// is measured. After the result, `None` again.
    pub fn step(&mut self) -> Option<Result<Errors, String>> {
        let stage = match self.stage.take()? {
            Stage::Sample {
                next_row,
                mut pairs,
                mut values,
            } => {
                let end = (next_row + self.rows_per_step).min(self.grid.rows());
                let data = self.data.as_ref();
                let (mut row_pairs, mut row_values) = sample_pairs(
                    data,
                    &|l, v| data.is_measured(l, v),
                    self.grid.row_pairs(next_row..end),
                );
                pairs.append(&mut row_pairs);
                values.append(&mut row_values);
                if end < self.grid.rows() {
                    Stage::Sample {
                        next_row: end,
                        pairs,
                        values,
                    }
                } else if pairs.is_empty() {
                    return Some(Err("the data have no measured bin on the grid".to_string()));
                } else {
                    Stage::Columns {
                        relative_weight: relative_weight(&pairs),
                        pairs,
                        values,
                        columns: Vec::new(),
                    }
                }
            }
            Stage::Columns {
                pairs,
                values,
                relative_weight,
                mut columns,
            } => {
                let first = columns.len() * CHUNK;
                let end = (first + self.chunks_per_step * CHUNK).min(pairs.len());
                columns.par_extend(
                    pairs[first..end]
                        .par_chunks(CHUNK)
                        .zip(values[first..end].par_chunks(CHUNK))
                        .map(|(pairs, values)| MetricColumns::new(pairs, values, relative_weight)),
                );
                if end < pairs.len() {
                    Stage::Columns {
                        pairs,
                        values,
                        relative_weight,
                        columns,
                    }
                } else {
                    Stage::Sum {
                        reference: Reference::from_columns(pairs, values, columns),
                        next_chunk: 0,
                        sums: [0.0; 4],
                    }
                }
            }
            Stage::Sum {
                reference,
                next_chunk,
                sums,
            } => {
                let columns = reference.columns();
                let end = (next_chunk + self.chunks_per_step).min(columns.len());
                let model = self.model.as_ref();
                let chunks: Vec<[f64; 4]> = columns[next_chunk..end]
                    .par_iter()
                    .map(|c| c.squared_sums(model))
                    .collect();
                let sums = add_in_order(sums, &chunks);
                if end < columns.len() {
                    Stage::Sum {
                        reference,
                        next_chunk: end,
                        sums,
                    }
                } else {
                    return Some(Ok(Errors::from_squared_sums(sums)));
                }
            }
        };
        self.stage = Some(stage);
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::measured::{Interpolation, tabulate};
    use brdfx_core::models::lookup;

    #[test]
    fn the_pieces_give_the_whole_bit_for_bit() {
        let truth = lookup("ggx").unwrap().default_model();
        let data = Arc::new(Measured::new(
            Arc::new(tabulate(truth.as_ref())),
            Interpolation::Trilinear,
        ));
        let mut values = lookup("ggx").unwrap().defaults();
        values.set_text("alpha", "0.31").unwrap();
        values.set_text("diffuse", "0.2,0.1,0.3").unwrap();
        let model = || lookup("ggx").unwrap().instantiate(&values).unwrap();
        // 21 rows of 21 · 48 points below the cut-off.
        let grid = Grid::new(24, 48, Grid::DEFAULT_CUTOFF_DEGREES).unwrap();
        let reference = Reference::measured(&data, &grid).unwrap();
        let chunks = reference.len().div_ceil(CHUNK);
        assert!(chunks > 5, "{chunks}");
        let whole = reference.errors(model().as_ref());
        for rows_per_step in [1, 4, 21, 100] {
            let mut stepped = SteppedErrors::new(Arc::clone(&data), model(), grid, rows_per_step);
            let mut steps = 1;
            let errors = loop {
                if let Some(result) = stepped.step() {
                    break result.unwrap();
                }
                steps += 1;
            };
            assert_eq!(
                errors.0.map(f64::to_bits),
                whole.0.map(f64::to_bits),
                "{rows_per_step} rows a step: {errors:?} against {whole:?}"
            );
            assert!(stepped.step().is_none());
            // Sampling: ⌈21 / rows⌉ steps; columns and sums: ⌈chunks / chunks a step⌉ each.
            let chunks_per_step = (rows_per_step * 21 * 48).div_ceil(CHUNK);
            let pieces = 21usize.div_ceil(rows_per_step) + 2 * chunks.div_ceil(chunks_per_step);
            assert_eq!(steps, pieces, "{rows_per_step} rows a step");
        }
    }
}
