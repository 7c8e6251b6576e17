//! Gauss-Seidel: the units step one after the other, each from the newest
//! outputs of the units before it.
use super::Master;
use crate::coupling::Coupling;
use crate::execution::Halt;

pub struct GaussSeidel {
    order: Vec<usize>,
}

impl GaussSeidel {
    /// Stepping in `order` (unit indices, each once).
    pub fn new(order: Vec<usize>) -> Self {
        Self { order }
    }
}

impl Master for GaussSeidel {
    #[inline]
    fn step(&mut self, coupling: &mut Coupling, _k: u64, t: f64) -> Result<(), Halt> {
        for &u in &self.order {
            if let Some(h) = coupling.schedule[u] {
                coupling.gather(u);
                coupling.advance(u, t, h)?;
            }
        }
        Ok(())
    }

    fn order(&self) -> Vec<usize> {
        self.order.clone()
    }
}
