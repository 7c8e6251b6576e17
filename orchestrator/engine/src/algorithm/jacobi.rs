//! Jacobi: every unit steps from the outputs of the previous communication
//! point. All inputs are gathered before any unit steps, so the units are
//! independent within a step and may step on a thread pool, with the same
//! result as serial.
use super::Master;
use crate::coupling::Coupling;
use crate::execution::Halt;
use crate::unit::Unit;

pub struct Jacobi {
    units: usize,
    /// `None`: the units step on the calling thread.
    pool: Option<rayon::ThreadPool>,
}

impl Jacobi {
    /// Stepping `units` units on `threads` worker threads (1: serially).
    pub fn new(units: usize, threads: usize) -> Result<Self, String> {
        let pool = (threads > 1)
            .then(|| rayon::ThreadPoolBuilder::new().num_threads(threads).build())
            .transpose()
            .map_err(|e| format!("thread pool: {e}"))?;
        Ok(Self { units, pool })
    }
}

impl Master for Jacobi {
    #[inline]
    fn step(&mut self, coupling: &mut Coupling, _k: u64, t: f64) -> Result<(), Halt> {
        for u in 0..coupling.len() {
            if coupling.schedule[u].is_some() {
                coupling.gather(u);
            }
        }
        type Work<'a> = (((&'a mut Unit, &'a Vec<f64>), &'a Vec<String>), &'a Option<f64>);
        let work = |(((unit, input), texts), h): Work| match h {
            Some(h) => unit.advance(input, texts, t, *h),
            None => Ok(()),
        };
        let Coupling { units, inputs, text_inputs, schedule, .. } = coupling;
        match &self.pool {
            Some(pool) => {
                use rayon::prelude::*;
                pool.install(|| {
                    units
                        .par_iter_mut()
                        .zip(inputs.par_iter())
                        .zip(text_inputs.par_iter())
                        .zip(schedule.par_iter())
                        .try_for_each(work)
                })
            }
            None => units
                .iter_mut()
                .zip(inputs.iter())
                .zip(text_inputs.iter())
                .zip(schedule.iter())
                .try_for_each(work),
        }
    }

    fn order(&self) -> Vec<usize> {
        (0..self.units).collect()
    }
}
