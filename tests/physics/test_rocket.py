"""Rockets (physics/rocket.py): the book's RocketSimulator to its own numbers (R1-R3 of
book-models.md section 10.6), the improved rocket against the rocket equation and a circular
orbit, staging, the pad, the .eng reader and a model rocket against a published flight."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from physics import rocket as rk
from physics.atmosphere import atmosphere

MOTORS = Path(__file__).resolve().parents[2] / "assets" / "motors"


def near(value: float, printed: float, decimals: int) -> bool:
    return abs(value - printed) <= 0.5 * 10.0 ** -decimals + 1e-12


# --- the book: R1-R3 ---------------------------------------------------------------------------

def test_r1_one_f1_stops_one_second_after_its_burn() -> None:
    f = rk.book_flight("F1")
    assert f.liftoff_mass_kg == 424771.0 and near(f.thrust_to_weight, 1.6012, 4)
    assert len(f.samples) == 151
    end = f.samples[-1]
    assert near(end.t, 151.0, 9) and near(end.altitude_m, 118797.041, 3)
    assert near(end.downrange_m, 180589.796, 3) and near(end.speed_mps, 6381.2940, 4)
    assert near(end.pitch_deg, 9.4667, 4) and near(end.mass_kg, 29755.0, 6)
    assert end.mass_kg < rk.ENGINES["F1"].mass + rk.book_structure(1)  # below its dry mass


def test_r1_at_exactly_the_burn_time() -> None:
    s = rk.book_flight("F1").samples[149]
    assert s.t == 150.0
    assert s.altitude_m == pytest.approx(116627.694179, rel=1e-9)
    assert s.downrange_m == pytest.approx(174721.206256, rel=1e-9)
    assert s.speed_mps == pytest.approx(6135.672966, rel=1e-9)
    assert s.mass_kg == pytest.approx(32371.0, rel=1e-12)


@pytest.mark.parametrize(("t", "shown"), [(25, (2046, 405, 176, 76, 359371)),
                                          (50, (8602, 3371, 413, 63, 293971)),
                                          (100, (40195, 33253, 1582, 36, 163171))])
def test_r1_display_values(t: int, shown: tuple[int, ...]) -> None:
    s = rk.book_flight("F1").samples[t - 1]
    assert (int(s.altitude_m), int(s.downrange_m), int(s.speed_mps), int(s.pitch_deg),
            int(s.mass_kg)) == shown


def test_r2_one_rd180() -> None:
    f = rk.book_flight("RD-180")
    end = f.samples[-1]
    assert f.liftoff_mass_kg == 314138.0 and len(f.samples) == 228
    assert near(end.altitude_m, 115674.725, 3) and near(end.downrange_m, 274426.356, 3)
    assert near(end.speed_mps, 5980.3622, 4) and near(end.pitch_deg, 9.6476, 4)
    assert near(end.mass_kg, 28226.0, 6)


def test_r3_five_f1_and_a_payload() -> None:
    f = rk.book_flight("F1", 5, 50000.0)
    end = f.samples[-1]
    assert f.liftoff_mass_kg == 2093855.0 and len(f.samples) == 151
    assert near(end.altitude_m, 147001.978, 3) and near(end.downrange_m, 201751.455, 3)
    assert near(end.speed_mps, 7215.9512, 4) and near(end.mass_kg, 118775.0, 6)


# --- the improved rocket --------------------------------------------------------------------------

def test_a_book_rocket_whose_drag_blows_it_underground_lands_instead_of_raising() -> None:
    """A 30 m body: drag along the body axis (the book's) throws it ever faster downward until
    a step ends millions of metres underground, past the book's air; the run is a landing."""
    run = rk.book_flight("F1", 1, 0.0, 30.0)
    assert run.landed is not None and run.burnout is None
    assert run.samples[-1].altitude_m < -3.0e6 and run.landed.altitude_m == 0.0


def test_in_vacuum_without_gravity_the_burnout_speed_is_the_rocket_equation() -> None:
    stage = rk.Stage("test", 1, 1e6, 1e6, 300.0, 90000.0, 10000.0)
    rocket = rk.Rocket((stage,), 0.0, 1.0)
    f = rk.fly(rocket, air=False, gravity=False, pitch=rk.Pitch("vertical"), dt=1.0,
               max_time=400.0)
    assert f.burnout is not None
    want = 1e6 / 300.0 * math.log(100000.0 / 10000.0)  # Isp*g0*ln(m0/mf)
    assert f.burnout.speed_mps == pytest.approx(want, rel=1e-6)
    assert f.burnout.t == pytest.approx(300.0, abs=1e-9)
    assert rocket.ideal_delta_v() == pytest.approx(want, rel=1e-12)


def test_mass_never_falls_below_dry_mass() -> None:
    f = rk.fly(rk.book_rocket(), max_time=400.0)
    dry = rk.book_rocket().stages[0].dry
    assert min(s.mass_kg for s in f.samples) == pytest.approx(dry)
    assert f.burnout is not None and f.burnout.t == pytest.approx(150.0, abs=1e-9)


def test_thrust_to_weight_below_one_stays_on_the_pad() -> None:
    heavy = rk.book_rocket(payload=500000.0)
    f = rk.fly(heavy, max_time=30.0)
    assert f.thrust_to_weight < 1.0
    assert max(s.altitude_m for s in f.samples) == 0.0
    assert f.samples[-1].mass_kg < heavy.liftoff_mass  # it burns all the same


def test_a_body_at_circular_speed_keeps_its_altitude_for_an_orbit() -> None:
    r = rk.EARTH_R + 200e3
    v = math.sqrt(rk.MU / r)
    period = 2.0 * math.pi * r / v
    f = rk.fly(rk.book_rocket(), start=(200e3, v, 0.0), max_time=period, dt=1.0)
    assert all(abs(s.altitude_m - 200e3) < 1000.0 for s in f.samples)
    assert f.in_orbit and f.samples[-1].t == pytest.approx(period, abs=1.0)
    escape = rk.fly(rk.book_rocket(), start=(200e3, math.sqrt(2.0) * v * 1.001, 0.0),
                    max_time=10.0)
    orbit = escape.orbit()
    assert orbit is not None and math.isinf(orbit[1])  # beyond sqrt(2*mu/r): it escapes


def test_a_second_stage_lights_after_its_delay_once_the_first_is_dropped() -> None:
    first = rk.Stage.of(rk.ENGINES["F1"], 5, name="first")
    second = rk.Stage.of(rk.ENGINES["RD-180"], 1, delay=2.0, name="second")
    rocket = rk.Rocket((first, second), 5000.0)
    f = rk.fly(rocket, max_time=500.0)
    assert len(f.stagings) == 1 and f.stagings[0].t == pytest.approx(first.burn_time, abs=1e-9)
    after = [s for s in f.samples if s.t > first.burn_time]
    coast = [s for s in after if s.t < first.burn_time + 2.0 - 1e-9]
    assert coast and all(s.mass_kg == pytest.approx(second.mass + 5000.0) for s in coast)
    assert f.burnout is not None
    assert f.burnout.t == pytest.approx(first.burn_time + 2.0 + second.burn_time, abs=1e-6)
    assert f.burnout.mass_kg == pytest.approx(second.dry + 5000.0)


def test_a_coast_reaches_an_apogee_and_falls_back() -> None:
    f = rk.fly(rk.book_rocket(), max_time=3000.0)
    assert f.apogee is not None and f.landed is not None
    assert f.apogee.altitude_m > max(s.altitude_m for s in f.samples) - 1.0
    assert f.landed.t > f.apogee.t > 150.0


def test_drag_peaks_past_mach_one() -> None:
    assert rk.cd_at(0.5) == 0.5 and rk.cd_at(1.2) > 1.8 * rk.cd_at(0.5)
    assert rk.cd_at(3.0) < rk.cd_at(1.5) and rk.cd_at(50.0) == rk.CD_MACH[-1][1]


# --- motors and model rockets ---------------------------------------------------------------

def c6() -> rk.Motor:
    return rk.parse_eng((MOTORS / "Estes_C6.eng").read_text(), "Estes_C6.eng")


def test_the_shipped_motors_read_and_have_their_class_impulse() -> None:
    classes = {"A": (1.26, 2.5), "C": (5.01, 10.0), "D": (10.01, 20.0)}
    for path in sorted(MOTORS.glob("*.eng")):
        motor = rk.parse_eng(path.read_text(), path.name)
        low, high = classes[motor.name[0]]
        assert low <= motor.total_impulse <= high, path.name
        assert motor.mass(0.0) == motor.total_kg
        assert motor.mass(motor.burn_time) == pytest.approx(motor.total_kg - motor.propellant_kg)


def test_a_motors_impulse_from_its_running_totals_is_the_walk_along_its_curve() -> None:
    """The impulse to a time comes from totals kept at the curve's points and a bisection;
    it must be the plain walk along the curve (trapezoids from (0, 0), in order) to the
    bit, at the points, either side of them, between them and past the end."""
    def walked(motor: rk.Motor, t: float) -> float:
        total, prev = 0.0, (0.0, 0.0)
        for point in motor.curve:
            if point[0] >= t:
                return total + 0.5 * (prev[1] + motor.thrust(t)) * (t - prev[0])
            total += 0.5 * (prev[1] + point[1]) * (point[0] - prev[0])
            prev = point
        return total

    for path in sorted(MOTORS.glob("*.eng")):
        motor = rk.parse_eng(path.read_text(), path.name)
        times = [motor.burn_time * k / 997 for k in range(1, 1100)]
        times += [t + d for t, _ in motor.curve for d in (-1e-9, 0.0, 1e-9)]
        for t in times:
            assert motor._impulse_to(t) == walked(motor, t), (path.name, t)
        assert motor.total_impulse == walked(motor, motor.burn_time)


def test_the_model_rocket_on_a_c6_5_reaches_the_published_apogee() -> None:
    flight = rk.model_flight(rk.model_rocket(c6()), delay=5.0)
    assert flight.apogee is not None and flight.burnout is not None
    # OpenRocket's example: 316.6 m, vmax 95.3 m/s, burnout 1.86 s
    assert flight.apogee.altitude_m == pytest.approx(316.6, rel=0.10)
    assert flight.max_speed_mps == pytest.approx(95.3, rel=0.10)
    assert flight.burnout.t == pytest.approx(1.86, abs=1e-9)
    assert flight.rod_exit_speed_mps is not None and 10.0 < flight.rod_exit_speed_mps < 30.0
    assert flight.ejection is not None
    assert flight.ejection.t == pytest.approx(1.86 + 5.0, abs=0.01)


@pytest.mark.parametrize(("text", "line", "message"), [
    ("C6 18 70 0-3-5-7 0.0108\n0.1 1\n", 1, "7 fields"),
    ("; c\nC6 18 70 0-3-5-7 x 0.0231 Estes\n", 2, "numbers"),
    ("C6 18 70 0-3-5-7 0.0108 0.0231 Estes\n0.1 5\n0.05 3\n0.2 0\n", 3, "increase"),
    ("C6 18 70 0-3-5-7 0.0108 0.0231 Estes\n0.1 5\n0.2\n", 3, "two numbers"),
    ("C6 18 70 0-3-5-7 0.0108 0.0231 Estes\n0.1 -5\n", 2, ">= 0 N"),
    ("C6 18 70 0-3-5-7 0.05 0.0231 Estes\n0.1 5\n", 1, "less than the motor"),
])
def test_a_malformed_eng_file_is_one_line_naming_the_file_and_line(text: str, line: int,
                                                                   message: str) -> None:
    with pytest.raises(rk.EngFileError) as caught:
        rk.parse_eng(text, "bad.eng")
    error = str(caught.value)
    assert error.startswith(f"bad.eng: line {line}:") and message in error
    assert "\n" not in error


def test_an_eng_file_must_end_its_curve_at_zero() -> None:
    with pytest.raises(rk.EngFileError, match=r"bad\.eng: the thrust curve must end at 0 N"):
        rk.parse_eng("C6 18 70 0-3-5-7 0.0108 0.0231 Estes\n0.1 5\n0.2 4\n", "bad.eng")


# --- the calculator ---------------------------------------------------------------------------

def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "physics", "rocket", *args],
                          capture_output=True, text=True, timeout=60)


KEYS = {"liftoff_mass_kg", "thrust_to_weight", "burnout", "max_q_pa", "max_q_t_s",
        "max_speed_mps", "max_accel_mps2", "apogee_m", "apogee_t_s",
        "lifted_off", "crashed", "impact_t_s", "impact_speed_mps"}


def test_cli_book_json() -> None:
    record = json.loads(run_cli("--book", "--json").stdout)
    assert set(record) == KEYS and record["apogee_m"] is None
    assert record["liftoff_mass_kg"] == 424771.0
    assert near(record["burnout"]["altitude_m"], 118797.041, 3)
    assert set(record["burnout"]) == {"t_s", "altitude_m", "speed_mps", "downrange_m",
                                      "mass_kg"}


def test_cli_model_rocket_and_stages() -> None:
    record = json.loads(run_cli("--motor", str(MOTORS / "Estes_C6.eng"), "--delay", "5",
                                "--json").stdout)
    assert set(record) == KEYS | {"rod_exit_speed_mps", "ejection_altitude_m"}
    assert record["apogee_m"] == pytest.approx(316.6, rel=0.10)
    stages = Path(__file__).resolve().parents[2] / "assets" / "rockets" / "two_stage.json"
    record = json.loads(run_cli("--stages", str(stages), "--json").stdout)
    assert record["burnout"]["mass_kg"] == pytest.approx(rk.ENGINES["RD-180"].mass
                                                         + rk.book_structure(1) + 5000.0)


@pytest.mark.parametrize(("args", "option"), [
    (["--engine", "J2"], "--engine"), (["--engines", "9"], "--engines"),
    (["--book", "--motor", "x.eng"], "--book"), (["--mass", "0.1"], "--mass"),
    (["--motor", "README.md"], "--motor"),
])
def test_cli_bad_input_is_one_line(args: list[str], option: str) -> None:
    done = run_cli(*args)
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and option in done.stderr


def test_cli_a_bad_stage_file_names_the_field(tmp_path: Path) -> None:
    bad = tmp_path / "stages.json"
    bad.write_text(json.dumps({"stages": [{"engine": "F1", "engines": 0}]}))
    done = run_cli("--stages", str(bad))
    assert done.returncode == 2 and "stages[0].engines" in done.stderr
    bad.write_text(json.dumps({"stages": [{"engine": "F1", "thrust": 5}]}))
    done = run_cli("--stages", str(bad))
    assert done.returncode == 2 and "unknown field 'thrust'" in done.stderr


def test_the_sim_steps_with_a_throttle_and_an_early_separation() -> None:
    half = rk.RocketSim(rk.book_rocket(), pitch=rk.Pitch("vertical"))  # straight up: no crash
    half.throttle = 0.5
    while half.flight.burnout is None and half.t < 400.0:
        half.step(1.0)
    assert half.flight.burnout is not None
    assert half.flight.burnout.t == pytest.approx(2 * rk.ENGINES["F1"].burn_time, abs=1e-6)
    first = rk.Stage.of(rk.ENGINES["F1"], 5)
    second = rk.Stage.of(rk.ENGINES["RD-180"], 1, delay=1.0)
    sim = rk.RocketSim(rk.Rocket((first, second)))
    for _ in range(20):
        sim.step(1.0)
    mass = sim.mass(sim.t)
    assert sim.separate() and sim.index == 1
    assert sim.mass(sim.t) == pytest.approx(second.mass)
    assert mass > second.mass + first.dry  # it still had propellant, dropped with it
    sim.step(1.0)
    assert not sim.burning or sim.t >= sim.lit_at  # lit after its delay
    assert not sim.separate()  # nothing left to drop


def test_cli_a_stage_file_with_a_field_twice_is_refused(tmp_path: Path) -> None:
    bad = tmp_path / "stages.json"
    bad.write_text('{"stages": [{"engine": "F1"}], "payload_kg": 1, "payload_kg": 2}')
    done = run_cli("--stages", str(bad))
    assert done.returncode == 2 and "duplicate key 'payload_kg'" in done.stderr
    assert done.stderr.count("\n") == 1


def _plain_book_flight(engine_name: str, engines: int, payload: float, diameter: float,
                       dt: float) -> list[tuple[float, float, float, float, float]]:
    """The book's RK4 on its ten-component state, written plainly: every stage through the
    full atmosphere() record. (t, z, x, speed, mass) after each step, to the burn's end."""
    eng = rk.engine(engine_name)
    m0 = rk.book_liftoff_mass(eng, engines, payload)
    area = 0.25 * math.pi * diameter * diameter
    rate = -80.0 * math.pi / (180.0 * eng.burn_time)

    def rhs(q: list[float]) -> list[float]:
        v = math.sqrt(q[0] * q[0] + q[2] * q[2] + q[4] * q[4])
        air = atmosphere(q[5], book=True)
        thrust = engines * (eng.thrust_vac - (eng.thrust_vac - eng.thrust_sl)
                            * (air.pressure_Pa / rk.P0))
        drag = 0.5 * 0.5 * air.density_kgpm3 * v * v * area
        g = 9.80665 * rk.BOOK_RE * rk.BOOK_RE / (rk.BOOK_RE + q[5]) ** 2.0
        fx = (thrust - drag) * math.cos(q[9])
        fz = (thrust - drag) * math.sin(q[9]) - q[7] * g
        return [fx / q[7], q[0], 0.0, 0.0, fz / q[7], q[4], 0.0, -(q[6] * engines), 0.0, q[8]]

    q = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, eng.mdot, m0, rate, 0.5 * math.pi]
    out, t = [], 0.0
    while t <= eng.burn_time and q[5] >= 0.0:
        d1 = [dt * f for f in rhs(q)]
        d2 = [dt * f for f in rhs([a + 0.5 * b for a, b in zip(q, d1, strict=True)])]
        d3 = [dt * f for f in rhs([a + 0.5 * b for a, b in zip(q, d2, strict=True)])]
        d4 = [dt * f for f in rhs([a + b for a, b in zip(q, d3, strict=True)])]
        q = [a + (b + 2.0 * c + 2.0 * d + e) / 6.0
             for a, b, c, d, e in zip(q, d1, d2, d3, d4, strict=True)]
        t += dt
        out.append((t, q[5], q[1], math.hypot(q[0], q[4]), q[7]))
    return out


@pytest.mark.parametrize(("engine_name", "engines", "payload", "diameter", "dt"), [
    ("F1", 1, 0.0, 10.0, 1.0), ("RD-180", 1, 0.0, 10.0, 1.0), ("F1", 5, 1.0e5, 10.0, 1.0),
    ("F1", 3, 0.0, 4.0, 0.5), ("RD-180", 2, 2.0e4, 6.0, 0.25), ("F1", 1, 0.0, 18.0, 1.0),
    ("RD-180", 9, 3.0e5, 12.0, 0.1), ("F1", 1, 2.0e5, 10.0, 1.0), ("F1", 1, 0.0, 30.0, 1.0)])
def test_the_book_rocket_is_the_plain_rk4_of_its_equations_bit_for_bit(
        engine_name: str, engines: int, payload: float, diameter: float, dt: float) -> None:
    """book_flight's lean path (six components, the air's two numbers, one evaluation a step
    reused) is the book's RK4 written plainly, to the last bit: climbs, steps of 0.1-1 s, a
    heavy, slow rocket, and a wide one that its drag throws underground."""
    plain = _plain_book_flight(engine_name, engines, payload, diameter, dt)
    run = rk.book_flight(engine_name, engines, payload, diameter, dt)
    got = [(s.t, s.altitude_m, s.downrange_m, s.speed_mps, s.mass_kg) for s in run.samples]
    assert got == plain[:len(got)] and len(got) >= min(len(plain), 3)
