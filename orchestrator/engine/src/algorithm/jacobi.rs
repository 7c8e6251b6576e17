//! Jacobi: every unit steps from the outputs of the previous communication
//! point. All inputs are gathered before any unit steps, so the units are
//! independent within a step and may step on a thread pool, with the same
//! result as serial.
//!
//! The pool (`threads` > 1) is an allowance, not an order: handing a step
//! to the pool and waiting for it costs microseconds (waking the workers),
//! more than a whole step of cheap units; measured on 2 cores, 2 threads
//! take 28x the serial time on the 2-unit benchmark, 8x on 11 Gains, 1.5x
//! on 101, and 0.8x on 1001 (`benches/scaling.rs`). So the first
//! [`PROBE_STEPS`] steps alternate between the pool and the calling
//! thread, and the rest run on the pool only if its median step was the
//! faster ([`Probe`]). Either way the results are the same, bit for bit.
use super::Master;
use crate::coupling::Coupling;
use crate::execution::Halt;
use crate::unit::Unit;
use std::time::{Duration, Instant};

/// Steps timed on each side before the choice.
const PROBE_STEPS: usize = 32;

pub struct Jacobi {
    units: usize,
    /// `None`: the units step on the calling thread.
    pool: Option<rayon::ThreadPool>,
    /// While the pool is on trial.
    probe: Option<Probe>,
}

impl Jacobi {
    /// Stepping `units` units on up to `threads` worker threads (1:
    /// serially).
    pub fn new(units: usize, threads: usize) -> Result<Self, String> {
        let pool = (threads > 1)
            .then(|| rayon::ThreadPoolBuilder::new().num_threads(threads).build())
            .transpose()
            .map_err(|e| format!("thread pool: {e}"))?;
        let probe = pool.as_ref().map(|_| Probe::default());
        Ok(Self { units, pool, probe })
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
        let Some(probe) = &mut self.probe else {
            return step_units(coupling, self.pool.as_ref(), t);
        };
        let on_pool = probe.next_on_pool();
        let began = Instant::now();
        let done = step_units(coupling, self.pool.as_ref().filter(|_| on_pool), t);
        probe.record(on_pool, began.elapsed());
        if let Some(keep) = probe.verdict() {
            self.probe = None;
            if !keep {
                self.pool = None;
            }
        }
        done
    }

    fn order(&self) -> Vec<usize> {
        (0..self.units).collect()
    }
}

/// Steps every due unit from its gathered inputs, on `pool` or serially.
fn step_units(
    coupling: &mut Coupling,
    pool: Option<&rayon::ThreadPool>,
    t: f64,
) -> Result<(), Halt> {
    type Work<'a> = (((&'a mut Unit, &'a Vec<f64>), &'a Vec<String>), &'a Option<f64>);
    let work = |(((unit, input), texts), h): Work| match h {
        Some(h) => unit.advance(input, texts, t, *h),
        None => Ok(()),
    };
    let Coupling { units, inputs, text_inputs, schedule, .. } = coupling;
    match pool {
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

/// The pool's trial: steps alternate between the pool and the calling
/// thread (so a slow moment of the machine falls on both), [`PROBE_STEPS`]
/// each, and the pool stays if its median step is shorter.
#[derive(Default)]
struct Probe {
    pool: Vec<Duration>,
    serial: Vec<Duration>,
}

impl Probe {
    /// Whether the next step is the pool's.
    fn next_on_pool(&self) -> bool {
        self.pool.len() <= self.serial.len()
    }

    fn record(&mut self, on_pool: bool, took: Duration) {
        if on_pool { &mut self.pool } else { &mut self.serial }.push(took);
    }

    /// `None` while on trial, then whether the pool stays.
    fn verdict(&self) -> Option<bool> {
        (self.serial.len() >= PROBE_STEPS).then(|| median(&self.pool) < median(&self.serial))
    }
}

fn median(xs: &[Duration]) -> Duration {
    let mut xs = xs.to_vec();
    xs.sort();
    xs[xs.len() / 2]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs a trial whose pool steps take `pool` and serial steps `serial`
    /// (microseconds, cycled); returns the verdict and the steps it took.
    fn trial(pool: &[u64], serial: &[u64]) -> (bool, usize) {
        let mut probe = Probe::default();
        for step in 0.. {
            if let Some(keep) = probe.verdict() {
                return (keep, step);
            }
            let on_pool = probe.next_on_pool();
            let (side, n) =
                if on_pool { (pool, probe.pool.len()) } else { (serial, probe.serial.len()) };
            probe.record(on_pool, Duration::from_micros(side[n % side.len()]));
        }
        unreachable!()
    }

    #[test]
    fn the_pool_stays_only_when_its_steps_are_faster() {
        assert_eq!(trial(&[5], &[10]), (true, 2 * PROBE_STEPS));
        assert_eq!(trial(&[12], &[2]), (false, 2 * PROBE_STEPS));
        // Equal: serial, the pool's hand-off bought nothing.
        assert_eq!(trial(&[7], &[7]), (false, 2 * PROBE_STEPS));
    }

    #[test]
    fn a_few_preempted_steps_do_not_decide() {
        // The pool is faster but every 8th of its steps was preempted (a
        // sum would pick serial: 7 x 5 + 200 > 8 x 10).
        assert_eq!(trial(&[5, 5, 5, 5, 5, 5, 5, 200], &[10]), (true, 2 * PROBE_STEPS));
        // And the other way round.
        assert_eq!(trial(&[10], &[5, 5, 5, 5, 5, 5, 5, 200]), (false, 2 * PROBE_STEPS));
    }

    #[test]
    fn the_steps_alternate() {
        let mut probe = Probe::default();
        let mut sides = Vec::new();
        for _ in 0..4 {
            let on_pool = probe.next_on_pool();
            sides.push(on_pool);
            probe.record(on_pool, Duration::from_micros(1));
        }
        assert_eq!(sides, [true, false, true, false]);
        assert_eq!(probe.verdict(), None);
    }
}
