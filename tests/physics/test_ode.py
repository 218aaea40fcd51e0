"""RK4, the run-until-stop driver and event location (physics/ode.py)."""

import itertools
import math

import numpy as np
import pytest

from physics.ode import hermite, integrate, locate_crossing, rk4_step
from physics.projectile import VZ, Drag, Projectile, Spin, Z, gravity_state_at, state
from physics.spring import Spring


def test_rk4_is_exact_for_gravity_only() -> None:
    """RK4 integrates constant acceleration exactly: compare with the closed form."""
    model = Projectile()
    q = state((0.0, 0.0, 0.0), (31.0, 2.0, 35.0))
    t = 0.0
    for _ in range(100):
        q = rk4_step(model.rhs, t, q, 0.07)
        t += 0.07
    pos, vel = gravity_state_at(t, (0.0, 0.0, 0.0), (31.0, 2.0, 35.0))
    np.testing.assert_allclose(q[[1, 3, 5]], pos, rtol=1e-9)
    np.testing.assert_allclose(q[[0, 2, 4]], vel, rtol=1e-9)


def test_rk4spring_first_step_matches_book() -> None:
    """RK4Spring (m 1, mu 1.5, k 20, x0 -0.2, dt 0.1, gravity on) prints x(0.1) = -0.2271678."""
    spring = Spring()
    q = rk4_step(spring.rhs, 0.0, np.array([0.0, -0.2]), 0.1)
    assert q[1] == pytest.approx(-0.2271678, abs=5e-8)


def _spring_error(dt: float, t_end: float = 2.0) -> float:
    spring = Spring(mass=1.0, damping=1.5, stiffness=20.0)
    steps = round(t_end / dt)
    q = np.array([0.0, -0.2])
    for i in range(steps):
        q = rk4_step(spring.rhs, i * dt, q, dt)
    v, x = spring.exact(steps * dt, -0.2, 0.0)
    return math.hypot(q[0] - v, q[1] - x)


def test_rk4_converges_at_fourth_order_on_damped_spring() -> None:
    errors = [_spring_error(dt) for dt in (0.04, 0.02, 0.01)]
    orders = [math.log2(a / b) for a, b in itertools.pairwise(errors)]
    for order in orders:
        assert 3.8 <= order <= 4.2, orders


@pytest.mark.parametrize("damping", [0.0, 1.5, 2.0 * math.sqrt(20.0), 20.0])
def test_spring_exact_solution_satisfies_the_ode(damping: float) -> None:
    """The analytic solution used as reference obeys dv/dt = G - (mu v + k x)/m (all regimes)."""
    spring = Spring(damping=damping)
    h = 1e-5
    for t in (0.3, 1.1, 2.7):
        v, x = spring.exact(t, -0.2, 0.7)
        v_plus, x_plus = spring.exact(t + h, -0.2, 0.7)
        v_minus, x_minus = spring.exact(t - h, -0.2, 0.7)
        assert (x_plus - x_minus) / (2 * h) == pytest.approx(v, abs=1e-6)
        accel = spring.rhs(t, np.array([v, x]))[0]
        assert (v_plus - v_minus) / (2 * h) == pytest.approx(accel, abs=1e-5)
    assert spring.exact(0.0, -0.2, 0.7) == pytest.approx((0.7, -0.2))


def test_batch_step_equals_single_steps() -> None:
    """A batch of N states advances exactly as N separate single-state steps."""
    rng = np.random.default_rng(7)
    model = Projectile(drag=Drag(), wind=(4.0, -3.0), spin=Spin(axis=(0.3, 1.0, -0.2)))
    batch = np.zeros((50, 6))
    batch[:, [0, 2, 4]] = rng.uniform(-60.0, 60.0, size=(50, 3))
    batch[:, [1, 3, 5]] = rng.uniform(-5.0, 5.0, size=(50, 3))
    qb = batch.copy()
    singles = [row.copy() for row in batch]
    for tick in range(40):
        qb = model.step(tick * 0.01, qb, 0.01)
        singles = [model.step(tick * 0.01, q, 0.01) for q in singles]
    np.testing.assert_array_equal(qb, np.array(singles))
    # and the float fast path agrees with the generic numpy RK4 on one state
    one = rk4_step(model.rhs, 0.0, batch[0], 0.01)
    np.testing.assert_array_equal(model.step(0.0, batch[0], 0.01), one)


def test_batch_gravity_step_equals_single_steps() -> None:
    model = Projectile()
    batch = np.arange(24, dtype=float).reshape(4, 6)
    np.testing.assert_array_equal(model.step(0.0, batch, 0.05),
                                  np.array([model.step(0.0, q, 0.05) for q in batch]))


def test_integrate_stops_on_first_sample_and_counts_ticks() -> None:
    traj = integrate(lambda t, q, h: q + h, np.array([0.0]), 0.25, lambda t, q: q[0] >= 1.0)
    assert traj.stopped and traj.steps == 4
    assert traj.q[-1, 0] == 1.0 and traj.t[-1] == 1.0
    capped = integrate(lambda t, q, h: q, np.array([0.0]), 0.1, lambda t, q: False, max_steps=3)
    assert not capped.stopped and capped.steps == 3


def test_integrate_rejects_bad_dt() -> None:
    for dt in (0.0, -0.1, math.nan, math.inf):
        with pytest.raises(ValueError, match="dt"):
            integrate(lambda t, q, h: q, np.array([0.0]), dt, lambda t, q: True)


def test_hermite_reproduces_a_cubic() -> None:
    def f(t: float) -> np.ndarray:
        return np.array([2 * t**3 - t**2 + 3 * t - 1])

    def df(t: float) -> np.ndarray:
        return np.array([6 * t**2 - 2 * t + 3])

    for t in (0.5, 0.77, 1.2):
        got = hermite(0.4, f(0.4), df(0.4), 1.3, f(1.3), df(1.3), t)
        assert got[0] == pytest.approx(f(t)[0], rel=1e-13)


def test_locate_crossing_finds_the_ground_between_samples() -> None:
    model = Projectile()
    q0 = state((0.0, 0.0, 1.0), (10.0, 0.0, -2.0))
    q1 = model.step(0.0, q0, 0.5)
    t, q = locate_crossing(model.rhs, 0.0, q0, 0.5, q1, Z, 0.0)
    # z = 1 - 2 t - 4.905 t^2 = 0
    exact = (-2.0 + math.sqrt(4.0 + 4 * 4.905)) / (2 * 4.905)
    assert t == pytest.approx(exact, rel=1e-12)
    assert q[Z] == pytest.approx(0.0, abs=1e-12)
    assert q[VZ] == pytest.approx(-2.0 - 9.81 * exact, rel=1e-12)


def test_locate_crossing_rejects_no_crossing() -> None:
    model = Projectile()
    q0 = state((0.0, 0.0, 5.0), (1.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="does not cross"):
        locate_crossing(model.rhs, 0.0, q0, 0.1, model.step(0.0, q0, 0.1), Z, 0.0)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"mass": 0.0}, "mass"),
        ({"damping": -1.0}, "damping"),
        ({"stiffness": math.nan}, "stiffness"),
        ({"gravity": math.inf}, "gravity"),
    ],
)
def test_spring_rejects_bad_parameters(kwargs: dict[str, float], name: str) -> None:
    with pytest.raises(ValueError, match=name):
        Spring(**kwargs)
