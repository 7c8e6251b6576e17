//! The cases of a sweep: every dimension's values (a grid's list, or
//! samples drawn from a seeded generator), zipped within a zip label and
//! crossed between groups, in a deterministic order, each with its index
//! and a hash of its inputs.
//!
//! Order: the groups in the order their first dimension is written, the
//! first varying slowest (nested loops as written); within a group, the
//! values in order. Random samples: ChaCha8 seeded with the sweep's `seed`,
//! one stream per dimension (its position in the file), a uniform u in
//! [0, 1) from 53 random bits, then `low + u (high - low)`, `exp` of that
//! over the logarithms (log-uniform), or a standard normal (rand_distr's
//! ziggurat). Latin hypercube: the n strata of [0, 1) shuffled with the
//! same stream, a uniform point in each, through the distribution's
//! inverse CDF; zipped Latin dimensions make one joint design.
//!
//! A case's hash is the first 16 hex digits of the SHA-256 of its canonical
//! text: the system, robot, `set` and `stop` lines as the sweep file writes them,
//! then `target=value` per dimension, numbers in Rust's shortest
//! round-trip form. It does not depend on the metrics or the file's other
//! contents, so `--resume` after changing a metric keeps the finished runs.
use super::spec::{Distribution, Sweep, Values};
use agvsim_engine::system::Value;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sha2::{Digest, Sha256};

/// One run of the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub index: usize,
    pub hash: String,
    /// One value per dimension, in the file's order.
    pub values: Vec<Value>,
}

/// Every case of `sweep`, in index order; the error names the file, the
/// line and the dimension when zipped dimensions differ in length.
pub fn cases(sweep: &Sweep) -> Result<Vec<Case>, String> {
    let columns: Vec<Vec<Value>> = (sweep.dimensions.iter().enumerate())
        .map(|(i, d)| samples(&d.values, sweep.seed, i))
        .collect();
    // Groups: (dimensions, length), in order of first appearance.
    let mut groups: Vec<(Option<&str>, Vec<usize>)> = Vec::new();
    for (i, d) in sweep.dimensions.iter().enumerate() {
        match groups.iter_mut().find(|(z, _)| z.is_some() && *z == d.zip.as_deref()) {
            Some((_, members)) => {
                let first = members[0];
                if columns[first].len() != columns[i].len() {
                    return Err(format!(
                        "{}: dimension '{}' (zip = {:?}) has {} values, '{}' of the same zip has {}",
                        d.at,
                        d.name,
                        d.zip.as_deref().unwrap_or_default(),
                        columns[i].len(),
                        sweep.dimensions[first].name,
                        columns[first].len()
                    ));
                }
                members.push(i);
            }
            None => groups.push((d.zip.as_deref(), vec![i])),
        }
    }
    let lengths: Vec<usize> = groups.iter().map(|(_, m)| columns[m[0]].len()).collect();
    let total: usize = lengths.iter().product();
    let mut cases = Vec::with_capacity(total);
    for index in 0..total {
        let mut values = vec![Value::Boolean(false); columns.len()];
        let mut rest = index;
        for ((_, members), &n) in groups.iter().zip(&lengths).rev() {
            let k = rest % n;
            rest /= n;
            for &m in members {
                values[m] = columns[m][k].clone();
            }
        }
        let hash = hash(&canonical(sweep, &values));
        cases.push(Case { index, hash, values });
    }
    Ok(cases)
}

/// The canonical text of a case's inputs (see the module doc).
pub fn canonical(sweep: &Sweep, values: &[Value]) -> String {
    let mut text = format!("system={}\n", sweep.system_written);
    if let Some(robot) = &sweep.robot_written {
        text += &format!("robot={robot}\n");
    }
    for s in &sweep.set {
        text += &format!("set={s}\n");
    }
    if let Some(stop) = sweep.stop {
        text += &format!("stop={stop}\n");
    }
    for (d, v) in sweep.dimensions.iter().zip(values) {
        text += &format!("{}={}\n", d.target.key(), v);
    }
    text
}

/// The first 16 hex digits of the SHA-256 of `text`.
pub fn hash(text: &str) -> String {
    Sha256::digest(text.as_bytes()).iter().take(8).map(|b| format!("{b:02x}")).collect()
}

/// The values of one dimension, the `stream`-th of the file.
fn samples(values: &Values, seed: u64, stream: usize) -> Vec<Value> {
    let (distribution, n, latin) = match values {
        Values::Grid(list) => return list.clone(),
        Values::Random { distribution, samples, latin } => (*distribution, *samples, *latin),
    };
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream as u64);
    let points: Vec<f64> = if latin {
        let mut strata: Vec<usize> = (0..n).collect();
        strata.shuffle(&mut rng);
        strata
            .iter()
            .map(|&s| quantile(distribution, (s as f64 + unit(&mut rng)) / n as f64))
            .collect()
    } else {
        (0..n).map(|_| draw(distribution, &mut rng)).collect()
    };
    points.into_iter().map(Value::Real).collect()
}

/// A uniform number in [0, 1) from 53 random bits.
fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.random::<u64>() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

fn draw(d: Distribution, rng: &mut ChaCha8Rng) -> f64 {
    match d {
        Distribution::Normal { mean, sd } => {
            mean + sd * rng.sample::<f64, _>(rand_distr::StandardNormal)
        }
        _ => quantile(d, unit(rng)),
    }
}

/// The value of cumulative probability `u` in [0, 1).
fn quantile(d: Distribution, u: f64) -> f64 {
    match d {
        Distribution::Uniform(a, b) => a + u * (b - a),
        Distribution::LogUniform(a, b) => (a.ln() + u * (b.ln() - a.ln())).exp(),
        // u = 0 is a stratum's edge with probability 2^-53; keep it finite.
        Distribution::Normal { mean, sd } => mean + sd * normal_quantile(u.max(f64::EPSILON)),
    }
}

/// The standard normal quantile (P. J. Acklam's rational approximation,
/// relative error below 1.2e-9), for the Latin strata.
fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e1,
        2.209460984245205e2,
        -2.759285104469687e2,
        1.38357751867269e2,
        -3.066479806614716e1,
        2.506628277459239,
    ];
    const B: [f64; 5] = [
        -5.447609879822406e1,
        1.615858368580409e2,
        -1.556989798598866e2,
        6.680131188771972e1,
        -1.328068155288572e1,
    ];
    const C: [f64; 6] = [
        -7.784894002430293e-3,
        -3.223964580411365e-1,
        -2.400758277161838,
        -2.549732539343734,
        4.374664141464968,
        2.938163982698783,
    ];
    const D: [f64; 4] =
        [7.784695709041462e-3, 3.224671290700398e-1, 2.445134137142996, 3.754408661907416];
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < 0.02425 {
        tail((-2.0 * p.ln()).sqrt())
    } else if p > 1.0 - 0.02425 {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_normal_quantile_matches_tabulated_values() {
        // Abramowitz & Stegun table 26.1: z of 0.975, 0.95, 0.999, 0.5.
        for (p, z) in [(0.975, 1.959963985), (0.95, 1.644853627), (0.999, 3.090232306), (0.5, 0.0)]
        {
            assert!((normal_quantile(p) - z).abs() < 1e-8, "{p}: {}", normal_quantile(p));
            assert!((normal_quantile(1.0 - p) + z).abs() < 1e-8, "{p}");
        }
    }

    #[test]
    fn the_hash_is_sha256_of_the_text() {
        // sha256("abc") = ba7816bf8f01cfea414140de5dae2223b00361a3...
        assert_eq!(hash("abc"), "ba7816bf8f01cfea");
    }
}
