//! Operations on single-input single-output state-space models `x' = A x +
//! B u`, `y = C x + D u` (or `x[k+1] = …` in discrete time): frequency
//! response, transfer-function polynomials, unity-feedback closure,
//! zero-order-hold sampling, removal of the states the output cannot see.
//!
//! The model type is [`crate::speed_controller::StateSpace`], the controller's own;
//! here it also holds the plant, the closed loops and discrete models (the
//! caller knows the time domain).
//!
//! The time responses of the loop analysis propagate these models with the
//! matrix exponential (nalgebra's `Matrix::exp`, Padé with scaling and
//! squaring), which is exact for a linear model with piecewise-constant or
//! polynomial inputs: there is no integration error to control.
//!
//! Zero-order hold (exact sampling of a held input over `Ts`):
//!
//! ```text
//!     exp( [A B] Ts )  =  [Φ Γ]        Φ = e^{A Ts},  Γ = ∫₀^Ts e^{A τ} dτ B
//!          [0 0]          [0 1]
//! ```

// A, B, C, D are the standard symbols.
#![allow(non_snake_case)]

use nalgebra::{Complex, DMatrix, DVector, RowDVector};

pub use crate::speed_controller::StateSpace;
use crate::speed_controller::{evaluate, DiscreteStateSpace};

/// Transfer function `C (x I − A)⁻¹ B + D` of `ss` at the complex point `x`
/// (`s = jω`, or `z = e^{jω Ts}` for a discrete model). Infinite at a pole.
pub fn response(ss: &StateSpace, x: Complex<f64>) -> Complex<f64> {
    let n = ss.B.len();
    let m = DMatrix::from_fn(n, n, |i, j| {
        let minus_a = Complex::from(-ss.A[(i, j)]);
        if i == j {
            x + minus_a
        } else {
            minus_a
        }
    });
    match m.lu().solve(&ss.B.map(Complex::from)) {
        Some(v) => (ss.C.map(Complex::from) * v)[0] + ss.D,
        None => Complex::from(f64::INFINITY),
    }
}

/// The transfer function `(num, den)` of `ss`, coefficients highest power
/// first, `den` monic of degree `n`: Faddeev–LeVerrier's recursion for
/// `adj(xI − A) = Σ_k x^{n−1−k} N_k` and `det(xI − A) = Σ_k c_k x^{n−k}`, then
/// `num = Σ_k x^{n−1−k} C N_k B + D den`. Exact in exact arithmetic, fine for
/// a few well-scaled states; polynomials evaluate faster than [`response`]'s
/// linear solve, which matters on frequency grids.
pub fn polynomials(ss: &StateSpace) -> (Vec<f64>, Vec<f64>) {
    let n = ss.B.len();
    let mut den = vec![1.0];
    let mut num = vec![0.0; n + 1];
    let mut N = DMatrix::identity(n, n);
    for (k, coefficient) in num.iter_mut().enumerate().skip(1) {
        *coefficient = (&ss.C * &N * &ss.B)[0];
        let AN = &ss.A * &N;
        let c = -AN.trace() / k as f64;
        den.push(c);
        N = AN + DMatrix::identity(n, n) * c;
    }
    for (x, d) in num.iter_mut().zip(&den) {
        *x += ss.D * d;
    }
    (num, den)
}

/// `num(x)/den(x)` at `x` (coefficients highest power first).
pub fn rational(num: &[f64], den: &[f64], x: Complex<f64>) -> Complex<f64> {
    evaluate(num, x) / evaluate(den, x)
}

/// The loop `r → y` with `plant` acting on the output of `controller`, which
/// acts on `e = r − y` (same time domain for both). The plant must be
/// strictly proper (`D = 0`), so the loop is not algebraic. State `[x_plant;
/// x_controller]`:
///
/// ```text
/// A_cl = [A_p − B_p D_c C_p   B_p C_c]    B_cl = [B_p D_c]    C_cl = [C_p 0]
///        [−B_c C_p            A_c    ]           [B_c    ]
/// ```
pub fn feedback(plant: &StateSpace, controller: &StateSpace) -> Result<StateSpace, String> {
    let (p, c) = (plant, controller);
    if p.D != 0.0 {
        return Err(format!("plant must be strictly proper (D = 0), got D = {}", p.D));
    }
    let (np, nc) = (p.B.len(), c.B.len());
    let mut A = DMatrix::zeros(np + nc, np + nc);
    A.view_mut((0, 0), (np, np)).copy_from(&(&p.A - &p.B * c.D * &p.C));
    A.view_mut((0, np), (np, nc)).copy_from(&(&p.B * &c.C));
    A.view_mut((np, 0), (nc, np)).copy_from(&(-&c.B * &p.C));
    A.view_mut((np, np), (nc, nc)).copy_from(&c.A);
    let mut B = DVector::zeros(np + nc);
    B.rows_mut(0, np).copy_from(&(&p.B * c.D));
    B.rows_mut(np, nc).copy_from(&c.B);
    let mut C = RowDVector::zeros(np + nc);
    C.columns_mut(0, np).copy_from(&p.C);
    Ok(StateSpace { A, B, C, D: 0.0 })
}

/// The zero-order-hold sampling at `Ts` \[s\] of the continuous `ss`: `(Φ, Γ,
/// C, D)` by the augmented matrix exponential (module doc).
pub fn zoh(ss: &StateSpace, Ts: f64) -> Result<StateSpace, String> {
    crate::positive("Ts", Ts)?;
    let n = ss.B.len();
    let mut m = DMatrix::zeros(n + 1, n + 1);
    m.view_mut((0, 0), (n, n)).copy_from(&ss.A);
    m.view_mut((0, n), (n, 1)).copy_from(&ss.B);
    let e = (m * Ts).exp();
    Ok(StateSpace {
        A: e.view((0, 0), (n, n)).into_owned(),
        B: e.column(n).rows(0, n).into_owned(),
        C: ss.C.clone(),
        D: ss.D,
    })
}

/// The sampled controller as a plain discrete model `Φ = I + Ψ`.
pub fn from_discrete(d: &DiscreteStateSpace) -> StateSpace {
    let n = d.order();
    StateSpace { A: DMatrix::identity(n, n) + &d.Psi, B: d.Gamma.clone(), C: d.C.clone(), D: d.D }
}

/// `ss` without the states the output cannot see: those with no path to
/// `C` in the graph of `A` (state `j` feeds state `i` when `A_ij ≠ 0`). What
/// is left has the same transfer function; it is the structurally
/// observable part, which drops neutral states that nothing reads (a
/// position on flat ground, a castor in the air) and their poles at 0.
pub fn without_unseen_states(ss: &StateSpace) -> StateSpace {
    let n = ss.B.len();
    let mut seen: Vec<bool> = ss.C.iter().map(|&c| c != 0.0).collect();
    let mut grew = true;
    while grew {
        grew = false;
        for j in 0..n {
            if !seen[j] && (0..n).any(|i| seen[i] && ss.A[(i, j)] != 0.0) {
                (seen[j], grew) = (true, true);
            }
        }
    }
    let keep: Vec<usize> = (0..n).filter(|&i| seen[i]).collect();
    let m = keep.len();
    StateSpace {
        A: DMatrix::from_fn(m, m, |i, j| ss.A[(keep[i], keep[j])]),
        B: DVector::from_fn(m, |i, _| ss.B[keep[i]]),
        C: RowDVector::from_fn(m, |_, j| ss.C[keep[j]]),
        D: ss.D,
    }
}

/// Eigenvalues of `A`: the poles (of a minimal realisation).
pub fn poles(ss: &StateSpace) -> Vec<Complex<f64>> {
    ss.A.complex_eigenvalues().iter().copied().collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loop_design::plant::Plant;
    use crate::speed_controller::{Controller, Discretisation};
    use crate::testing::assert_close;

    /// `(2s + 3)/(s + 0.5) = 2 + 2/(s + 0.5)`: a controller with feedthrough.
    fn first_order() -> StateSpace {
        StateSpace {
            A: DMatrix::from_element(1, 1, -0.5),
            B: DVector::from_element(1, 1.0),
            C: RowDVector::from_element(1, 2.0),
            D: 2.0,
        }
    }

    #[test]
    fn response_and_polynomials_are_the_transfer_function() {
        let c = first_order();
        let s = Complex::new(0.3, 1.7);
        let expected = (s * 2.0 + 3.0) / (s + 0.5);
        assert_close((response(&c, s) - expected).norm(), 0.0, 1e-15);
        let (num, den) = polynomials(&c);
        assert_eq!((num, den), (vec![2.0, 3.0], vec![1.0, 0.5]));
        // The plant: (1/K_w)/(a2 s² + a1 s + 1), den made monic.
        let p = Plant::default();
        let (num, den) = polynomials(&p.state_space().unwrap());
        let [a2, a1, _] = p.denominator();
        let expected = [(num[2], p.K_pw() / a2), (den[1], a1 / a2), (den[2], 1.0 / a2)];
        for (got, want) in expected {
            assert_close(got, want, 1e-12 * want);
        }
        assert_close(num[0].abs() + num[1].abs(), 0.0, 1e-9);
        // A lower-triangular cascade: the controller of eq. 7.30.
        let (num, den) = polynomials(&Controller::eq7_30().state_space());
        for w in [1e-3, 0.1, 10.0] {
            let s = Complex::new(0.0, w);
            let c = Controller::eq7_30().response(w);
            assert_close((rational(&num, &den, s) / c - 1.0).norm(), 0.0, 1e-9);
        }
    }

    #[test]
    fn feedback_is_l_over_one_plus_l() {
        let plant = Plant::default().state_space().unwrap();
        let controller = first_order();
        let closed = feedback(&plant, &controller).unwrap();
        for w in [0.1, 10.0, 300.0] {
            let s = Complex::new(0.0, w);
            let l = response(&plant, s) * response(&controller, s);
            let expected = l / (l + 1.0);
            assert_close((response(&closed, s) - expected).norm(), 0.0, 1e-12);
        }
        assert!(feedback(&controller, &plant).unwrap_err().contains("strictly proper"));
    }

    #[test]
    fn zoh_of_a_first_order_lag_is_analytic() {
        // 1/(1 + T s): Φ = e^{−Ts/T}; the step response after one sample is 1 − Φ.
        let T = 0.2;
        let lag = StateSpace {
            A: DMatrix::from_element(1, 1, -1.0 / T),
            B: DVector::from_element(1, 1.0 / T),
            C: RowDVector::from_element(1, 1.0),
            D: 0.0,
        };
        let d = zoh(&lag, 0.05).unwrap();
        let phi = (-0.05f64 / T).exp();
        assert_close(d.A[(0, 0)], phi, 1e-15);
        assert_close(d.B[0], 1.0 - phi, 1e-15);
        assert!(zoh(&lag, 0.0).unwrap_err().starts_with("Ts "));
    }

    #[test]
    fn discrete_controller_keeps_its_response() {
        let c = Controller::eq7_30();
        let d = c.sample(Discretisation::Tustin, 0.05).unwrap();
        let ss = from_discrete(&d);
        for w in [0.1, 15.6, 60.0] {
            let z = Complex::new(0.0, w * 0.05).exp();
            assert_close((response(&ss, z) / d.response(w) - 1.0).norm(), 0.0, 1e-9);
        }
    }

    #[test]
    fn unseen_states_go_and_the_transfer_function_stays() {
        // y = x1; x3 feeds x1, x2 only listens to x1 (and has a pole at 0).
        let ss = StateSpace {
            A: DMatrix::from_row_slice(3, 3, &[-1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, -3.0]),
            B: DVector::from_column_slice(&[1.0, 1.0, 2.0]),
            C: RowDVector::from_row_slice(&[1.0, 0.0, 0.0]),
            D: 0.0,
        };
        let seen = without_unseen_states(&ss);
        assert_eq!(seen.A, DMatrix::from_row_slice(2, 2, &[-1.0, 1.0, 0.0, -3.0]));
        for w in [0.1, 1.0, 30.0] {
            let s = Complex::new(0.0, w);
            // y/u = (1 + 2/(s + 3))/(s + 1) by hand.
            let expected = (Complex::from(1.0) + Complex::from(2.0) / (s + 3.0)) / (s + 1.0);
            assert_close((response(&seen, s) - expected).norm(), 0.0, 1e-14);
            assert_close((response(&ss, s) - expected).norm(), 0.0, 1e-14);
        }
    }

    #[test]
    fn poles_are_the_eigenvalues() {
        // The plant's poles: roots of a2 s² + a1 s + 1.
        let p = Plant::default();
        let [a2, a1, _] = p.denominator();
        for pole in poles(&p.state_space().unwrap()) {
            assert_close(((pole * a2 + a1) * pole + 1.0).norm(), 0.0, 1e-12);
        }
    }
}
