//! Speed-controller design on the simplified motor model (thesis ch. 7.2-7.4,
//! eq. 7.18-7.30): the plant, the requirement figures of the specification,
//! and the analysis and synthesis of a controller in continuous time and
//! sampled at `Ts`.
