"""Gearbox under FMPy: its outputs are the ideal gearbox with the friction
of thesis eq. 6.6, point by point outside the regularised zone."""
import numpy as np
import pytest

from slave import Slave

N = 25.0


def friction(omega_m, f_visc, f_coul, omega_t):
    """Eq. 6.6 outside the stiction zone |omega_m| >= omega_t."""
    return np.sign(omega_m) * (f_coul + f_visc * (np.abs(omega_m) - omega_t))


# Motor speeds over the thesis's validity range (+-166.4 rad/s, ch. 6.1),
# all outside the zone of half-width omega_t = 0.01 rad/s.
SPEEDS = np.concatenate([-np.geomspace(166.4, 0.0101, 40), np.geomspace(0.0101, 166.4, 40)])


@pytest.mark.parametrize(
    "f_visc, f_coul",
    [(0.0042, 0.207), (0.0043, 0.2065), (0.0029, 0.207)],  # eq. 6.5, 6.4 left, 6.9 left
)
def test_outputs_equal_eq_6_6_on_a_grid_of_speeds(gearbox, f_visc, f_coul):
    # The left line's friction (the default wheel); the names are the robot file's.
    g = Slave(gearbox, "gear").start(
        **{"transmission.left.f_visc": f_visc, "transmission.left.f_coul": f_coul}
    )
    tau_m = 0.5
    for omega_m in SPEEDS:
        g.set(tau_m=tau_m, omega_w=omega_m / N)
        g.step(1e-3)
        tau_w, speed, tau_f = g.get("tau_w", "omega_m", "tau_f")
        expected_f = friction(omega_m, f_visc, f_coul, 0.01)
        assert speed == pytest.approx(omega_m, rel=1e-15)
        assert tau_f == pytest.approx(expected_f, rel=1e-12)
        assert tau_w == pytest.approx(N * (tau_m - expected_f), rel=1e-12)
    g.close()


def test_friction_inside_the_zone_is_the_stiction_line(gearbox):
    g = Slave(gearbox, "zone").start()
    for omega_m in [-0.009, -0.001, 0.0, 0.004]:
        g.set(omega_w=omega_m / N)
        assert g.get("tau_f")[0] == pytest.approx(20.7 * omega_m, rel=1e-12, abs=1e-15)
    g.close()
