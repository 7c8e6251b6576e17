//! Path geometry against hand-derived values: a circle's end point, a
//! clothoid's end heading and its Fresnel series, the thesis's paths
//! against their profiles' poses, waypoint corners, and the file's errors.

use super::*;
use crate::testing::assert_close;
use std::f64::consts::{FRAC_PI_2, TAU};

#[test]
fn an_arc_ends_on_its_circle() {
    // Radius 2 m, 100 deg, from the origin heading along x: the centre is
    // at (0, 2), so the end is (R sin θ, R (1 − cos θ)).
    let (r, theta) = (2.0, 100f64.to_radians());
    let path = Path::new(Pose::default(), &[Segment::arc(r * theta, 1.0 / r)]).unwrap();
    let end = path.pose(path.length());
    assert_close(end.x, r * theta.sin(), 1e-14);
    assert_close(end.y, r * (1.0 - theta.cos()), 1e-14);
    assert_close(end.psi, theta, 1e-15);
}

#[test]
fn a_clothoid_matches_its_fresnel_series() {
    // κ = σ / A², A² = L / κ_end: ψ(L) = L² / (2 A²) = κ_end L / 2, and
    // x + i y = ∫ exp(i σ²/(2A²)) dσ term by term:
    // x = Σ (−1)^n L^(4n+1) / ((4n+1) (2n)! (2A²)^(2n)),
    // y = Σ (−1)^n L^(4n+3) / ((4n+3) (2n+1)! (2A²)^(2n+1)).
    let (length, kappa_end) = (3.0, 0.8);
    let a2 = length / kappa_end;
    let path = Path::new(Pose::default(), &[Segment::clothoid(length, 0.0, kappa_end)]).unwrap();
    let end = path.pose(length);
    assert_close(end.psi, length * length / (2.0 * a2), 1e-15);
    assert_close(end.psi, kappa_end * length / 2.0, 1e-15);
    let fact = |n: u32| (1..=n).map(f64::from).product::<f64>();
    let (mut x, mut y) = (0.0, 0.0);
    for n in 0..12 {
        let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
        let k = 2.0 * a2;
        x += sign * length.powi(4 * n as i32 + 1)
            / ((4 * n + 1) as f64 * fact(2 * n) * k.powi(2 * n as i32));
        y += sign * length.powi(4 * n as i32 + 3)
            / ((4 * n + 3) as f64 * fact(2 * n + 1) * k.powi(2 * n as i32 + 1));
    }
    assert_close(end.x, x, 1e-13);
    assert_close(end.y, y, 1e-13);
    // Half way: κ = κ_end / 2, κ' = κ_end / L.
    assert_close(path.kappa(1.5), 0.4, 1e-15);
    assert_close(path.kappa_prime(1.5), kappa_end / length, 1e-15);
}

#[test]
fn test_4_path_is_the_profiles() {
    // Table 5.1 at v = 1 m/s: straights of 2 m (the ramp, v²/(2a)) + 4.5 m
    // (cruise), clothoids of 1 m (ω ramp of 1 s), κ up to 0.35 1/m, and the
    // arc turning the 90° less the ramps' 0.35 rad. Its end is where the
    // profile's pose ends (trajectory::pose, its own quadrature).
    let path = Path::test4();
    let arc = (FRAC_PI_2 - 0.35) / 0.35;
    assert_close(path.length(), 2.0 * (6.5 + 1.0) + arc, 1e-12);
    assert_eq!(path.segments().count(), 7);
    assert_close(path.kappa(6.5 + 1.0 + 0.5 * arc), 0.35, 1e-15);
    assert_close(path.kappa_prime(7.0), 0.35, 1e-15);
    let profile = Profile::test4();
    let (end, reference) = (path.pose(path.length()), profile.pose(profile.duration()));
    assert_close(end.x, reference.x, 1e-10);
    assert_close(end.y, reference.y, 1e-10);
    assert_close(end.psi, FRAC_PI_2, 1e-14);
}

#[test]
fn the_lap_closes() {
    let path = Path::lap();
    let end = path.pose(path.length());
    assert_close(end.x, 0.0, 1e-9);
    assert_close(end.y, 0.0, 1e-9);
    assert_close(end.psi, TAU, 1e-13);
    // Corners of radius 1 m (Lap::default): κ = ω_c / v_c = 0.3 / 0.3.
    assert!(path.segments().all(|s| s.kappa0.abs() <= 1.0 + 1e-15));
    assert_eq!(path.segments().filter(|s| s.kind() == "arc").count(), 4);
}

#[test]
fn waypoint_corners_are_curvature_continuous_and_end_on_the_last_point() {
    // An L: (0,0) → (6,0) → (6,5), radius 1.5 m, 0.8 m transitions: the
    // corner turns left 90°, so the path leaves heading 0 and arrives at
    // (6, 5) heading 90°, its curvature peaking at 1/1.5.
    let path = Path::from_waypoints(&[[0.0, 0.0], [6.0, 0.0], [6.0, 5.0]], 1.5, 0.8).unwrap();
    let end = path.pose(path.length());
    assert_close(end.x, 6.0, 1e-12);
    assert_close(end.y, 5.0, 1e-12);
    assert_close(end.psi, FRAC_PI_2, 1e-14);
    let kinds: Vec<_> = path.segments().map(|s| s.kind()).collect();
    assert_eq!(kinds, ["straight", "clothoid", "arc", "clothoid", "straight"]);
    let n = 1000;
    let mut max_kappa: f64 = 0.0;
    for k in 1..n {
        let (a, b) =
            (path.length() * (k - 1) as f64 / n as f64, path.length() * k as f64 / n as f64);
        // |Δκ| over a step no more than the steepest sharpness allows.
        assert!((path.kappa(b) - path.kappa(a)).abs() <= (1.0 / 1.5 / 0.8) * (b - a) + 1e-12);
        max_kappa = max_kappa.max(path.kappa(b));
    }
    assert_close(max_kappa, 1.0 / 1.5, 1e-15);
    let e = Path::from_waypoints(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], 1.5, 0.8).unwrap_err();
    assert!(e.contains("waypoints 1 to 2") && e.contains("smaller radius"), "{e}");
}

#[test]
fn a_curvature_jump_is_refused_with_the_segment_and_the_fix() {
    let text = "[[segment]]\nkind = \"straight\"\nlength = 2.0\n\n[[segment]]\nkind = \"arc\"\nradius = 2.0\nangle_deg = 90.0\n";
    let e = Path::from_toml(text, "corner.toml").unwrap_err();
    assert!(e.starts_with("corner.toml: line 5: segment 2 (arc)"), "{e}");
    assert!(e.contains("put a clothoid from 0 to 0.5 1/m"), "{e}");
    let fixed = "[[segment]]\nkind = \"straight\"\nlength = 2.0\n\n[[segment]]\nkind = \"clothoid\"\nlength = 1.0\nkappa_end = 0.5\n\n[[segment]]\nkind = \"arc\"\nradius = 2.0\nangle_deg = 90.0\n";
    let path = Path::from_toml(fixed, "corner.toml").unwrap();
    assert_close(path.length(), 3.0 + 2.0 * FRAC_PI_2, 1e-12);
    assert_close(path.pose(path.length()).psi, 0.25 + FRAC_PI_2, 1e-14);
    let e = Path::from_toml("[[segment]]\nkind = \"arc\"\nradius = 2.0\n", "a.toml").unwrap_err();
    assert!(e.contains("line 1: segment 1 (Arc)") && e.contains("`length` and `angle_deg`"), "{e}");
    let e = Path::from_toml("[[segment]]\nkind = \"spiral\"\n", "b.toml").unwrap_err();
    assert!(e.starts_with("b.toml:") && e.contains("line 2"), "{e}");
}
