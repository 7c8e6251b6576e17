//! The `agvsim` command line over the engine ([`agvsim_engine`]) and the
//! models ([`agv_models`]).
//!
//! - [`run`]: `agvsim run` and `agvsim check`, through the engine, with
//!   the progress bar; [`plot`] draws the plots (the engine hands it the
//!   rows it collected) and the domain commands' charts; [`sweep`]:
//!   `agvsim sweep`, families of runs in parallel; [`interrupt`]: the
//!   signals both stop on;
//! - the domain commands, on [`agv_models`] directly, without FMUs:
//!   [`inverse`] (`agvsim inverse`, the inverse dynamics along a profile),
//!   [`envelope`] (`agvsim envelope`, the safe limits), [`design`]
//!   (`agvsim design`, the speed controller of ch. 7) and [`fit`] (`agvsim
//!   fit`, the friction lines of ch. 6.1), [`plan`] (`agvsim plan`, the
//!   fastest safe speed along a path), with the options they share in
//!   [`options`].
pub mod design;
pub mod envelope;
pub mod fit;
pub mod interrupt;
pub mod inverse;
pub mod options;
pub mod plan;
pub mod plot;
pub mod report;
pub mod run;
pub mod sweep;
