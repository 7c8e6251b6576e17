//! The margins to the requirements, and the synthesis re-analysed: every
//! design it returns is checked by routes the search does not take (the
//! drive simulation, the loop function in closed form), and its worst margin
//! against what the first-feasible rule it replaced would have picked.

use super::*;
use crate::loop_design::report::{worst_margin, Bound, Check};
use crate::loop_design::synthesis::at_search_bound;
use crate::speed_controller::Lag;

#[test]
fn margin_is_the_slack_relative_to_the_bound() {
    // By hand: 0.96 % against at most 1 %, 0.197 s against 0.2 s, 16.55 dB
    // against at least 15.15 dB, 9.4 rad/s against at least 12.9 rad/s.
    assert_close(Bound::AtMost(1.0).margin(0.96), 0.04, 1e-15);
    assert_close(Bound::AtMost(0.2).margin(0.197), 0.003 / 0.2, 1e-15);
    assert_close(Bound::AtLeast(15.15).margin(16.55), 1.4 / 15.15, 1e-15);
    assert_close(Bound::AtLeast(12.9).margin(9.4), -3.5 / 12.9, 1e-15);
    assert_eq!(Bound::AtMost(0.2).margin(f64::INFINITY), f64::NEG_INFINITY);
    // On the bound: margin 0, and it passes.
    assert_eq!(Bound::AtMost(0.5).margin(0.5), 0.0);
    assert!(Bound::AtMost(0.5).passes(0.5) && !Bound::AtMost(0.5).passes(0.5001));
    let check = |name, bound, value| Check { name, unit: "", bound, value };
    let checks = [
        check("stability", Some(Bound::Positive), Some(0.1)),
        check("information", None, Some(-7.0)),
        check("overshoot", Some(Bound::AtMost(1.0)), Some(0.96)),
        check("rise", Some(Bound::AtMost(0.2)), Some(0.197)),
        check("undefined", Some(Bound::AtMost(0.2)), None),
    ];
    // Stability has no scale, information no bound.
    assert_eq!(checks[0].margin(), None);
    assert_eq!(checks[1].margin(), None);
    let (m, name) = worst_margin(&checks).unwrap();
    assert_eq!(name, "rise");
    assert_close(m, 0.015, 1e-15);
    assert_eq!(worst_margin(&checks[..2]), None);
}

/// `(value, margin)` of the sampled column of `row` (`| figure | bound |
/// value unit | mark | margin % | value unit | mark | margin % |`).
fn sampled_cells(row: &str) -> (f64, f64) {
    let cells: Vec<&str> = row.split('|').map(str::trim).collect();
    let number = |cell: &str| cell.split(' ').next().unwrap().parse::<f64>().unwrap();
    (number(cells[6]), number(cells[8]) / 100.0)
}

#[test]
fn report_table_gives_each_figure_its_margin() {
    // Eq. 7.30 sampled at 50 ms: each margin by hand from the printed figure
    // and its limit (both rounded to four digits, hence the tolerance).
    let r =
        LoopReport::new(Plant::default(), Controller::eq7_30(), Specification::default()).unwrap();
    let table = r.table();
    let q = &r.requirements;
    // (figure, limit, whether the limit is an upper bound)
    let expected = [
        ("overshoot", 1.0, true),
        ("settling time", 0.5, true),
        ("steady ramp error", 1.0, true),
        ("crossover", q.omega_c, false),
        ("gain margin", dB(q.GM), false),
        ("phase margin", q.PM_deg, false),
        ("S peak", dB(q.S_p), true),
        ("T peak", dB(q.T_p), true),
    ];
    let mut worst = (f64::INFINITY, "");
    for (name, limit, upper) in expected {
        let row = table.lines().find(|l| l.starts_with(&format!("| {name} |"))).unwrap();
        let (value, printed) = sampled_cells(row);
        let by_hand = if upper { (limit - value) / limit } else { (value - limit) / limit };
        let tolerance = 1e-4 + 6e-4 * (value / limit).abs();
        assert_close(printed, by_hand, tolerance);
        if printed < worst.0 {
            worst = (printed, name);
        }
    }
    // The rise time 0-100 %: 0.2 s against the sampled loop's.
    let row = table.lines().find(|l| l.starts_with("| rise time 0-100 % |")).unwrap();
    let (value, printed) = sampled_cells(row);
    assert_close(printed, (0.2 - value) / 0.2, 1e-4 + 6e-4 * value / 0.2);
    // The worst is the overshoot's (27 % against 1 %), and the summary line
    // says so.
    assert_eq!(worst.1, "overshoot");
    let line = format!("sampled {:+.2} % (overshoot)", 100.0 * worst.0);
    assert!(table.contains(&line), "{line} in\n{table}");
    assert!(table.contains("| slowest closed-loop decay rate | > 0 (stable) |"), "{table}");
}

/// The margins of the sampled loop of `c` at `Ts`, each read without the
/// analysis: the step figures from the drive simulation between samples
/// (`drive_trace`), the steady ramp error from the final value theorem, and
/// the frequency figures on a dense grid of `L(e^{jωTs}) = C(j (2/Ts)
/// tan(ωTs/2)) G(e^{jωTs})`: Tustin is that warping of the continuous `C`,
/// and the held plant `G(z) = k + Σ_p k/(p D'(p)) (z − 1)/(z − e^{p Ts})` is
/// the zero-order hold of `k/D(s)` by partial fractions. Each margin is then
/// `(limit − value)/limit`, or the mirror, by hand.
fn direct_margins(c: &Controller, Ts: f64) -> Vec<(&'static str, f64)> {
    let spec = Specification { Ts, ..Default::default() };
    let plant = Plant::default();
    let r = Requirements::new(&spec, &plant).unwrap();
    // Step response: settled within 2 s (every design here settles in < 0.5 s).
    let samples = (2.0 / Ts).ceil() as usize;
    let trace = drive_trace(c, Ts, samples, DRIVE_SUBSTEPS);
    let y_max = trace.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    let overshoot = 100.0 * (y_max - 1.0);
    let reach = trace.windows(2).find(|w| w[1].1 >= 1.0).expect("reaches the final value");
    let [(t0, y0), (t1, y1)] = [reach[0], reach[1]];
    let t_100 = t0 + (1.0 - y0) / (y1 - y0) * (t1 - t0);
    let last_out = trace.iter().rposition(|p| (p.1 - 1.0).abs() > spec.alpha).unwrap();
    let t_s = trace[last_out + 1].0;
    assert!(last_out + 1 < trace.len() - 1, "not settled within {} s", samples as f64 * Ts);
    let e_ss = spec.R0 * plant.K_w / c.K;
    // Loop function.
    let [a2, a1, _] = plant.denominator();
    let k = plant.K_pw();
    let disc = Complex::from(a1 * a1 - 4.0 * a2).sqrt();
    let roots = [(-a1 + disc) / (2.0 * a2), (-a1 - disc) / (2.0 * a2)];
    let held = |z: Complex<f64>| {
        roots.iter().fold(Complex::from(k), |acc, &p| {
            acc + k / (p * (p * 2.0 * a2 + a1)) * (z - 1.0) / (z - (p * Ts).exp())
        })
    };
    // The plant's form is k/D: its response at 1 rad/s says so.
    assert_close(
        (plant.response(1.0) * ((Complex::new(0.0, 1.0) * a2 + a1) * Complex::new(0.0, 1.0) + 1.0))
            .re,
        k,
        1e-12,
    );
    let l = |w: f64| {
        let z = Complex::new(0.0, w * Ts).exp();
        c.response(2.0 / Ts * (w * Ts / 2.0).tan()) * held(z)
    };
    let (lo, hi, n) = (1e-4f64, PI / Ts * (1.0 - 1e-6), 200_000);
    let grid: Vec<(f64, Complex<f64>)> = (0..=n)
        .map(|i| {
            let w = lo * (hi / lo).powf(i as f64 / n as f64);
            (w, l(w))
        })
        .collect();
    let s_peak = grid.iter().map(|p| 1.0 / (1.0 + p.1).norm()).fold(0.0, f64::max);
    let t_peak = grid.iter().map(|p| (p.1 / (1.0 + p.1)).norm()).fold(0.0, f64::max);
    // Crossings, refined by linear interpolation in ln ω.
    let crossing = |f: &dyn Fn(Complex<f64>) -> f64| -> Vec<f64> {
        grid.windows(2)
            .filter(|w| f(w[0].1).signum() != f(w[1].1).signum())
            .map(|w| {
                let (f0, f1) = (f(w[0].1), f(w[1].1));
                (w[0].0.ln() + f0 / (f0 - f1) * (w[1].0.ln() - w[0].0.ln())).exp()
            })
            .collect()
    };
    let (omega_c, pm) = crossing(&|x| x.norm().ln())
        .into_iter()
        .map(|w| (w, 180.0 + l(w).arg().to_degrees()))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .expect("a gain crossover");
    let gm_dB = crossing(&|x| x.im)
        .into_iter()
        .filter(|&w| l(w).re < 0.0)
        .map(|w| -dB(l(w).norm()))
        .fold(f64::INFINITY, f64::min);
    let upper = |limit: f64, v: f64| (limit - v) / limit;
    let lower = |limit: f64, v: f64| (v - limit) / limit;
    vec![
        ("overshoot", upper(spec.overshoot_pct, overshoot)),
        ("rise time 0-100 %", upper(spec.t_r, t_100)),
        ("settling time", upper(spec.t_s, t_s)),
        ("steady ramp error", upper(spec.e_bar, e_ss)),
        ("crossover", lower(r.omega_c, omega_c)),
        ("gain margin", lower(dB(r.GM), gm_dB)),
        ("phase margin", lower(r.PM_deg, pm)),
        ("S peak", upper(dB(r.S_p), dB(s_peak))),
        ("T peak", upper(dB(r.T_p), dB(t_peak))),
    ]
}

/// Re-analyses `c` at `Ts` and asserts every requirement, by the analysis
/// and by [`direct_margins`], whose margins must agree with the report's.
/// Returns the report.
fn assert_meets(c: &Controller, Ts: f64) -> LoopReport {
    let spec = Specification { Ts, ..Default::default() };
    let r = LoopReport::new(Plant::default(), c.clone(), spec).unwrap();
    assert!(r.sampled_failures().is_empty(), "{c:?} at {Ts}:\n{}", r.table());
    assert!(c.K >= r.requirements.K_cw);
    let reported = r.sampled_checks();
    for (name, margin) in direct_margins(c, Ts) {
        assert!(margin >= 0.0, "{name}: margin {margin} at {Ts} s for {c:?}");
        let check = reported.iter().find(|k| k.name == name).unwrap();
        // The drive simulation's sub-steps and the grid's interpolation
        // err by well under 0.01 % of a bound.
        assert_close(check.margin().unwrap(), margin, 1e-4);
    }
    r
}

/// The worst sampled margin of a report.
fn worst(r: &LoopReport) -> f64 {
    r.sampled_worst_margin().unwrap().0
}

/// The first controller of a plain scan that meets every requirement at
/// `Ts` (the rule the search followed before it widened the worst margin),
/// and the scan's widest worst margin. The family is a PI with one lag `K/s
/// (1 + s/z)/(1 + s/p)`, `K` from 1.2 `K_cw`, the lag lowering the crossover
/// from `K K_pw` to `ω_t` (`p/z = ω_t/(K K_pw)`) with `z = ω_t/below`.
fn scan(Ts: f64) -> (LoopReport, f64) {
    let (plant, spec) = (Plant::default(), Specification { Ts, ..Default::default() });
    let K_cw = Requirements::new(&spec, &plant).unwrap().K_cw;
    let mut first = None;
    let mut widest = f64::NEG_INFINITY;
    for gain in [1.2, 2.0, 3.0, 4.0] {
        for omega_t in [14.0, 18.0, 22.0, 27.0] {
            for below in [20.0, 50.0, 100.0] {
                let (K, z) = (gain * K_cw, omega_t / below);
                let lag = Lag { z, p: z * omega_t / (K * plant.K_pw()) };
                let r = LoopReport::new(plant, Controller { K, lags: vec![lag] }, spec).unwrap();
                if r.sampled_failures().is_empty() {
                    widest = widest.max(worst(&r));
                    first.get_or_insert(r);
                }
            }
        }
    }
    (first.expect("a feasible controller in the scan"), widest)
}

#[test]
fn synthesis_meets_every_requirement_where_ts_allows_with_the_widest_margin() {
    let spec = Specification { Ts: 0.01, ..Default::default() };
    let s = synthesise(&Plant::default(), &spec).unwrap();
    assert!(s.met(), "{:?}", s.failing);
    assert!(s.feasible.is_none());
    let best = assert_meets(&s.best.unwrap().controller, 0.01);
    // At least the margin of the first feasible controller of a plain scan,
    // and of the scan's best.
    let (first, widest) = scan(0.01);
    assert!(worst(&best) >= worst(&first), "{} < {}", worst(&best), worst(&first));
    assert!(worst(&best) >= widest, "{} < {widest}", worst(&best));
}

#[test]
fn synthesis_at_50_ms_reports_the_failures_and_the_largest_ts() {
    // At the thesis's Ts no controller of this form meets the S peak with the
    // crossover (synthesis module doc); the largest Ts found is about 21 ms.
    let s = synthesise(&Plant::default(), &Specification::default()).unwrap();
    assert!(!s.met());
    let best = s.best.as_ref().unwrap();
    assert_eq!(best.sampled_failures().len(), s.failing.len());
    assert!(s.failing.iter().any(|f| f == "S peak"), "{:?}", s.failing);
    let feasible = s.feasible.unwrap();
    let Ts = feasible.spec.Ts;
    assert!((0.0125..0.025).contains(&Ts), "{Ts}");
    let widest = assert_meets(&feasible.controller, Ts);
    // The design the first-feasible rule returned here (commit 15cd6da's
    // controller.toml: worst margin 1.60 %, on the rise time) is narrower at
    // the same Ts: the widest search must beat it, not merely match it.
    let first = Controller {
        K: 25.59155293820614,
        lags: vec![
            Lag { z: 0.15887437978096125, p: 0.010222397226861892 },
            Lag { z: 119.14851845801198, p: 1e4 },
        ],
    };
    let first = LoopReport::new(Plant::default(), first, feasible.spec).unwrap();
    assert!(worst(&widest) > worst(&first), "{} <= {}", worst(&widest), worst(&first));
    // Deterministic.
    let again = synthesise(&Plant::default(), &Specification::default()).unwrap();
    assert_eq!(again.feasible.unwrap().controller, feasible.controller);
}

#[test]
fn synthesis_at_an_absurd_ts_names_the_crossover() {
    let spec = Specification { Ts: 1.0, ..Default::default() };
    let s = synthesise(&Plant::default(), &spec).unwrap();
    assert!(s.best.is_none());
    assert_eq!(s.failing.len(), 1);
    assert!(s.failing[0].starts_with("crossover") && s.failing[0].contains("Nyquist"));
    let feasible = s.feasible.unwrap();
    assert!(feasible.spec.Ts < 0.025, "{}", feasible.spec.Ts);
    assert_meets(&feasible.controller, feasible.spec.Ts);
}

#[test]
fn parameters_at_the_edge_of_the_search_are_named() {
    // The search range is [1e-4, 1e4] rad/s; exp(ln 1e4) is 1e4 to rounding.
    let c = Controller {
        K: 30.0,
        lags: vec![Lag { z: 0.2, p: 1e4f64.ln().exp() }, Lag { z: 1e-4, p: 9_999.0 }],
    };
    let named = |c: &Controller| -> Vec<String> {
        at_search_bound(c).into_iter().map(|(n, _)| n).collect()
    };
    assert_eq!(named(&c), ["p1", "z2"]);
    // Eq. 7.30's second lag pole, 1e-4 rad/s, is the range's lower edge.
    assert_eq!(named(&Controller::eq7_30()), ["p2"]);
    assert!(named(&Controller::eq7_29()).is_empty());
}
