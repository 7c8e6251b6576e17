//! The units of a run and how they are coupled: where each input's value
//! comes from, and which units step in the current macro step. The
//! masters ([`crate::algorithm`]) decide when values are gathered; the
//! coupling knows how.
use crate::execution::Halt;
use crate::unit::Unit;

/// Where an input's value comes from: `factor * values[slot] + offset` of
/// another unit.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Source {
    pub unit: usize,
    pub slot: usize,
    pub factor: f64,
    pub offset: f64,
}

/// Where a String input's value comes from: `texts[slot]` of another unit.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TextSource {
    pub unit: usize,
    pub slot: usize,
}

pub struct Coupling {
    pub(crate) units: Vec<Unit>,
    /// Per unit, the sources of its inputs (Real, Integer, Boolean order)…
    pub(crate) sources: Vec<Vec<Source>>,
    /// …and their gathered values; the same for its String inputs.
    pub(crate) inputs: Vec<Vec<f64>>,
    pub(crate) text_sources: Vec<Vec<TextSource>>,
    pub(crate) text_inputs: Vec<Vec<String>>,
    /// Whether any input is a String: without, gathering skips them.
    texts: bool,
    /// Per unit, its communication step in the current macro step; `None`
    /// while it holds its outputs (see [`crate::algorithm::MultiRate`]).
    pub(crate) schedule: Vec<Option<f64>>,
}

impl Coupling {
    /// Every unit stepping every macro step of `h`.
    pub(crate) fn new(
        units: Vec<Unit>,
        sources: Vec<Vec<Source>>,
        text_sources: Vec<Vec<TextSource>>,
        h: f64,
    ) -> Self {
        Self {
            inputs: sources.iter().map(|s| vec![0.0; s.len()]).collect(),
            text_inputs: text_sources.iter().map(|s| vec![String::new(); s.len()]).collect(),
            schedule: vec![Some(h); units.len()],
            texts: text_sources.iter().any(|s| !s.is_empty()),
            units,
            sources,
            text_sources,
        }
    }

    pub fn len(&self) -> usize {
        self.units.len()
    }

    pub fn is_empty(&self) -> bool {
        self.units.is_empty()
    }

    /// The input values of unit `u` from the current outputs.
    #[inline]
    pub(crate) fn gather(&mut self, u: usize) {
        for (x, s) in self.inputs[u].iter_mut().zip(&self.sources[u]) {
            *x = s.factor * self.units[s.unit].values[s.slot] + s.offset;
        }
        if self.texts {
            for (x, s) in self.text_inputs[u].iter_mut().zip(&self.text_sources[u]) {
                x.clone_from(&self.units[s.unit].texts[s.slot]);
            }
        }
    }

    /// Unit `u`'s gathered inputs set, and `u` stepped from `t` over `h`.
    #[inline]
    pub(crate) fn advance(&mut self, u: usize, t: f64, h: f64) -> Result<(), Halt> {
        self.units[u].advance(&self.inputs[u], &self.text_inputs[u], t, h)
    }
}
