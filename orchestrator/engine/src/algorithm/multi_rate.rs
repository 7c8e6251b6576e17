//! Multi-rate stepping around another master: a unit with `every = N`
//! steps at every N-th macro step with communication step N h, and holds
//! its outputs in between (the units reading them see the held values).
//! When the step does not divide the span, it also shortens each unit's
//! last step so that it ends at the stop time.
use super::Master;
use crate::coupling::Coupling;
use crate::execution::Halt;

pub struct MultiRate {
    inner: Box<dyn Master>,
    /// Per unit, its rate: it steps every `every` macro steps…
    every: Vec<u64>,
    /// …of this length…
    h: f64,
    /// …and no step goes past this time (`None`: steps divide the span).
    end: Option<f64>,
}

impl MultiRate {
    /// `inner` stepping the units at the rates `every` (per unit, in macro
    /// steps of `h`), none past `end`.
    pub fn new(inner: Box<dyn Master>, every: Vec<u64>, h: f64, end: Option<f64>) -> Self {
        Self { inner, every, h, end }
    }
}

impl Master for MultiRate {
    #[inline]
    fn step(&mut self, coupling: &mut Coupling, k: u64, t: f64) -> Result<(), Halt> {
        for (due, every) in coupling.schedule.iter_mut().zip(&self.every) {
            let h = *every as f64 * self.h;
            let h = self.end.map_or(h, |end| h.min(end - t));
            *due = k.is_multiple_of(*every).then_some(h);
        }
        self.inner.step(coupling, k, t)
    }

    fn order(&self) -> Vec<usize> {
        self.inner.order()
    }
}
