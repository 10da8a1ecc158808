//! A `.brdf` file's values from the GPU for the views' sets of direction pairs, where a
//! read-back may finish after the frame that asked for it (in a browser, WebGPU's mapping
//! resolves from the page's event loop; on the desktop it is done at once).
//!
//! Each set of pairs (a plot's abscissae, the image slice, an albedo estimate's directions) is
//! known by a hash of its bits and keeps the latest values read back for it with the
//! parameter block they were made with. While the values of the current parameters are on
//! their way, a view is given the latest ones of that set (a slider drag lags a frame or two)
//! or, before any arrived, zeros; the finished read-back asks the page to repaint.

use crate::platform::{self, Job};
use brdfx_gpu::{EvalKernel, GpuContext};
use glam::Vec3;
use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::sync::{Arc, Mutex, PoisonError};

/// Sets of pairs remembered at most (then forgotten, all but the one asked for).
pub const MAX_SETS: usize = 32;

/// A finished evaluation: the values, or why the GPU refused.
type Evaluation = Result<Vec<Vec3>, String>;

/// What [`GpuValues::current`] says while the values of the current parameters are on their
/// way (a caller that must not show older ones tries again in a later frame).
pub const ON_THEIR_WAY: &str = "the values are on their way from the GPU";

/// Values given to a view: those of the current parameters, or the latest of these pairs
/// (or zeros) while those are on their way.
#[derive(Debug, PartialEq)]
pub enum Values {
    Current(Vec<Vec3>),
    Latest(Vec<Vec3>),
}

impl Values {
    /// The values, current or not.
    pub fn into_inner(self) -> Vec<Vec3> {
        match self {
            Values::Current(v) | Values::Latest(v) => v,
        }
    }
}

/// The latest values of every set of pairs (see the module documentation).
#[derive(Debug, Default)]
pub struct GpuValues {
    sets: Mutex<HashMap<u64, PairSet>>,
}

#[derive(Debug, Default)]
struct PairSet {
    /// The parameter block `values` were made with.
    uniform: Option<Arc<Vec<u8>>>,
    values: Vec<Vec3>,
    /// An evaluation on its way, and the block it was started with.
    in_flight: Option<(Arc<Vec<u8>>, Job<Evaluation>)>,
}

/// What identifies a set of pairs: a hash of every coordinate's bits and of the count.
fn pairs_key(pairs: &[(Vec3, Vec3)]) -> u64 {
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    pairs.len().hash(&mut hasher);
    for (l, v) in pairs {
        for x in l.to_array().into_iter().chain(v.to_array()) {
            x.to_bits().hash(&mut hasher);
        }
    }
    hasher.finish()
}

impl GpuValues {
    /// `f(L, V)` of `kernel` with `uniform` for every pair: the values read back for them, or
    /// (while those are on their way) the latest values of these pairs, or zeros.
    pub fn evaluate(
        &self,
        gpu: &Arc<GpuContext>,
        kernel: &Arc<EvalKernel>,
        uniform: &Arc<Vec<u8>>,
        pairs: &[(Vec3, Vec3)],
    ) -> Result<Values, String> {
        let key = pairs_key(pairs);
        let mut sets = self.sets.lock().unwrap_or_else(PoisonError::into_inner);
        if sets.len() >= MAX_SETS && !sets.contains_key(&key) {
            sets.clear();
        }
        let set = sets.entry(key).or_default();
        set.collect()?;
        let current = |set: &PairSet| set.uniform.as_ref() == Some(uniform);
        if !current(set) && set.in_flight.is_none() {
            let (gpu, kernel, block, owned) = (
                Arc::clone(gpu),
                Arc::clone(kernel),
                Arc::clone(uniform),
                pairs.to_vec(),
            );
            let job = platform::run(async move {
                kernel
                    .evaluate_async(&gpu, &block, &owned)
                    .await
                    .map_err(|e| e.to_string())
            });
            set.in_flight = Some((Arc::clone(uniform), job));
            // On the desktop the values are there already.
            set.collect()?;
        }
        if current(set) {
            Ok(Values::Current(set.values.clone()))
        } else if set.values.len() == pairs.len() {
            Ok(Values::Latest(set.values.clone()))
        } else {
            Ok(Values::Latest(vec![Vec3::ZERO; pairs.len()]))
        }
    }
}

impl PairSet {
    /// Takes in the evaluation on its way if it has finished; its error if the GPU refused.
    fn collect(&mut self) -> Result<(), String> {
        let Some((uniform, job)) = &self.in_flight else {
            return Ok(());
        };
        let Some(finished) = job.take() else {
            return Ok(());
        };
        let uniform = Arc::clone(uniform);
        self.in_flight = None;
        self.values = finished?;
        self.uniform = Some(uniform);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_of_pairs_is_known_by_every_bit() {
        let a = [(Vec3::Z, Vec3::Z), (Vec3::X, Vec3::Z)];
        let mut b = a;
        b[1].0.x = f32::from_bits(1.0f32.to_bits() + 1);
        assert_eq!(pairs_key(&a), pairs_key(&a));
        assert_ne!(pairs_key(&a), pairs_key(&b));
        assert_ne!(pairs_key(&a), pairs_key(&a[..1]));
    }

    #[test]
    fn a_late_evaluation_hands_over_the_latest_values_then_the_new_ones() {
        let old = Arc::new(vec![1u8]);
        let new = Arc::new(vec![2u8]);
        let (job, slot) = Job::pending();
        let mut set = PairSet {
            uniform: Some(Arc::clone(&old)),
            values: vec![Vec3::ONE],
            in_flight: Some((Arc::clone(&new), job)),
        };
        set.collect().unwrap();
        assert_eq!(set.uniform.as_ref(), Some(&old), "nothing has arrived yet");
        *slot.lock().unwrap() = Some(Ok(vec![Vec3::X]));
        set.collect().unwrap();
        assert_eq!(set.uniform.as_ref(), Some(&new));
        assert_eq!(set.values, [Vec3::X]);
        assert!(set.in_flight.is_none());
    }

    #[test]
    fn a_refused_evaluation_is_an_error_once() {
        let (job, slot) = Job::pending();
        let mut set = PairSet {
            in_flight: Some((Arc::new(vec![0u8]), job)),
            ..PairSet::default()
        };
        *slot.lock().unwrap() = Some(Err("device lost".to_string()));
        assert_eq!(set.collect(), Err("device lost".to_string()));
        assert_eq!(set.collect(), Ok(()));
    }
}
