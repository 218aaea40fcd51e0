"""Rocket launch, drawn: the build card; in flight a side view that zooms out with the
altitude, from the pad to the curve of the Earth, the sky darkening with the air's density,
the HUD, propellant per stage, live plots, and the flight summary at the end."""

from __future__ import annotations

import math

import numpy as np
import pygame

from games.engine import widgets as w
from games.engine.camera import Camera
from games.engine.game import View
from physics import rocket as rk
from physics.atmosphere import atmosphere

from .model import LANDING_SPEED, MISSIONS, RocketLaunch

SKY_LOW, SKY_HIGH = (110, 165, 230), (4, 6, 18)
GROUND, PAD = (70, 110, 60), (160, 160, 165)
BODY, NOSE, FLAME = (235, 235, 240), (210, 60, 50), (255, 170, 60)
PLOT_POINTS = 150
TRAIL_POINTS = 400
"""the most points of the path drawn (of one a tick: an orbit's is thousands)"""


def sky_color(altitude: float) -> w.Color:
    """Blue at sea level to black where the air has gone (by its density)."""
    rho = atmosphere(min(max(altitude, 0.0), 86000.0)).density_kgpm3 if altitude < 86000 \
        else 0.0
    f = min(max(rho / 1.225, 0.0), 1.0) ** 0.35
    r, g, b = (round(h + (lo - h) * f) for lo, h in zip(SKY_LOW, SKY_HIGH, strict=True))
    return (r, g, b)


class RocketView(View):
    game: RocketLaunch

    @property
    def banner_top(self) -> float:
        return 0.3  # under the HUD, above the summary card

    def __init__(self, game: RocketLaunch) -> None:
        super().__init__(game)
        self.alt_plot = w.LinePlot("altitude", "km", capacity=PLOT_POINTS)
        self.speed_plot = w.LinePlot("speed", "m/s", capacity=PLOT_POINTS)
        self._still = self.retained()
        """the build card, and the last frame of a flight that has ended: screens that only
        change when a key is pressed (the flight itself moves all over each tick: the camera
        turns with the rocket and zooms with its altitude, and the sky darkens)"""

    def draw(self, surface: pygame.Surface, alpha: float = 1.0) -> None:
        g = self.game
        if g.phase == "build" or g.sim is None:
            rows = self._build_rows()
            self._still.begin(surface, ("build", surface.get_size(), w.px(100), tuple(rows)),
                              lambda layer: self._build(layer, rows))
        elif g.phase == "done":
            sim, last = g.sim, g.sim.flight.samples[-1]
            self._still.begin(surface, ("done", surface.get_size(), w.px(100), id(sim),
                                        len(sim.flight.samples), last.t, last.altitude_m,
                                        last.downrange_m, last.speed_mps, g.result),
                              self._flight)
        else:
            self._still.invalidate()
            self._flight(surface)

    def _flight(self, surface: pygame.Surface) -> None:
        """The sky at the rocket's altitude, the scene, the HUD, the summary once it is done."""
        g = self.game
        assert g.sim is not None
        surface.fill(sky_color(g.sim.flight.samples[-1].altitude_m))
        self._scene(surface)
        self._hud(surface)
        if g.phase == "done":
            self._summary(surface)

    # --- the build card ---------------------------------------------------------------
    def _build(self, surface: pygame.Surface, rows: list[tuple[str, str]]) -> None:
        surface.fill((14, 18, 30))
        w.table(surface, rows, (surface.get_width() // 2, surface.get_height() // 2), 18,
                title=f"Build: {self.game.mission.name}")

    def _build_rows(self) -> list[tuple[str, str]]:
        """What the build card shows: the mission, the vehicle, its numbers, the keys."""
        g = self.game
        m = g.mission
        n = g.build_numbers()
        rows: list[tuple[str, str]] = [("mission", f"{m.name}: {m.goal}")]
        if g.model:
            motor = g.motor()
            rows += [("motor", f"{motor.name} ({motor.maker}), {motor.total_impulse:.1f} N*s"
                      f" in {motor.burn_time:.2f} s (M: next)"),
                     ("rocket", f"{rk.MODEL_ROCKET_MASS * 1000:.0f} g with the motor,"
                      f" {rk.MODEL_ROCKET_DIAMETER * 1000:.0f} mm, Cd {rk.MODEL_ROCKET_CD}"),
                     ("ejection delay", f"{g.delay:.0f} s after burnout (W/S)")]
        elif g.mission_key == "landing":
            rows += [("booster", "one RD-180, 25 t of propellant, 110 t dry, falling at"
                      " 120 m/s from 2,500 m over the pad")]
        else:
            rows += [("engines", f"{g.engine_count} x {g.engine_name} (E: the type, W/S:"
                      " how many)"),
                     ("payload", f"{g.payload / 1000:.0f} t (A/D)"),
                     ("stages", f"{g.stage_count} (T)"
                      + (": the second one RD-180" if g.stage_count == 2 else ""))]
        rows += [("lift-off mass", f"{n['mass_kg']:,.1f} kg"),
                 ("thrust-to-weight", f"{n['thrust_to_weight']:.2f}"
                  + ("  (below 1: it stays on the pad)" if n["thrust_to_weight"] < 1 else ""))]
        if n["delta_v_mps"]:
            rows.append(("ideal delta-v", f"{n['delta_v_mps']:,.0f} m/s (the rocket"
                         " equation, vacuum Isp)"))
        rows.append(("", "Space: launch    F1: help"))
        return rows

    # --- the flight ------------------------------------------------------------------------
    def _scene(self, surface: pygame.Surface) -> None:
        """The rocket and the Earth around it, in the plane of the flight, rotated so that up
        at the rocket is up on the screen; the scale follows the altitude."""
        g = self.game
        sim = g.sim
        assert sim is not None
        width, height = surface.get_size()
        s = sim.s
        r = math.hypot(s.x, s.y)
        alt = r - rk.EARTH_R
        span = max(60.0 if g.model or g.mission_key == "landing" else 300.0, 2.4 * alt)
        scale = height * 0.8 / span
        phi = math.atan2(s.x, s.y)
        ground_px = height * 0.85
        lift = 0.0 if alt * scale < height * 0.5 else alt * scale - height * 0.5
        # turned by phi so that up at the rocket is up; the rocket at 42 % across, over
        # the ground line at 85 % down until it climbs past half the view
        cam = Camera.placing(surface.get_rect(), scale, (s.x, s.y),
                             (width * 0.42, ground_px - alt * scale - lift), angle=phi)
        to = cam.to_screen

        # the Earth: the arc of its surface across the view
        half = (width / scale) / rk.EARTH_R + 1e-4
        arc = phi + np.linspace(-1.2 * half, 1.2 * half, 65)  # 64 chords, in one numpy pass
        pts = cam.project(rk.EARTH_R * np.sin(arc), rk.EARTH_R * np.cos(arc))
        poly = [*pts, (width + 10, height + 10), (-10, height + 10)]
        pygame.draw.polygon(surface, GROUND, poly)
        pad = [to(rk.EARTH_R * math.sin(a), rk.EARTH_R * math.cos(a))
               for a in (-15.0 / rk.EARTH_R, 15.0 / rk.EARTH_R)]
        pygame.draw.line(surface, PAD, pad[0], pad[1], max(3, round(1.0 * scale)))
        # the trail
        w.draw_trails(surface, cam, g.track, (0, 1), color=(240, 220, 160), width=1,
                      most=TRAIL_POINTS)
        # the rocket, pointing where it thrusts (or flies)
        pos = to(s.x, s.y)
        a = math.radians(g.pointing_deg())
        ux, uy = math.cos(a), -math.sin(a)  # screen: right and up
        length = min(max(28.0, 10.0 * sim.rocket.diameter * scale), 160.0)
        wide = length * 0.16
        nose = (pos[0] + ux * length * 0.5, pos[1] + uy * length * 0.5)
        tail = (pos[0] - ux * length * 0.5, pos[1] - uy * length * 0.5)
        px, py = -uy, ux
        body = [(nose[0] - ux * wide * 2 + px * wide, nose[1] - uy * wide * 2 + py * wide),
                (tail[0] + px * wide, tail[1] + py * wide),
                (tail[0] - px * wide, tail[1] - py * wide),
                (nose[0] - ux * wide * 2 - px * wide, nose[1] - uy * wide * 2 - py * wide)]
        thrust = sim.burning and (sim.throttle > 0.0 or sim.stage.motor is not None)
        if thrust:
            flame = length * (0.3 + 0.5 * (sim.throttle if sim.stage.motor is None else 1.0))
            pygame.draw.polygon(surface, FLAME, [
                (tail[0] + px * wide * 0.8, tail[1] + py * wide * 0.8),
                (tail[0] - ux * flame, tail[1] - uy * flame),
                (tail[0] - px * wide * 0.8, tail[1] - py * wide * 0.8)])
        pygame.draw.polygon(surface, BODY, body)
        pygame.draw.polygon(surface, NOSE, [nose, body[0], body[3]])
        if g.model and sim.flight.ejection is not None:  # the parachute
            pygame.draw.arc(surface, (240, 80, 80), pygame.Rect(pos[0] - 18, pos[1] - 44, 36,
                                                                36), 0, math.pi, 3)
        w.text(surface, f"1 km = {1000 * scale:.1f} px" if scale < 1.0 else
               f"10 m = {10 * scale:.0f} px", (10, height - 8), 13, anchor="bottomleft")

    def _hud(self, surface: pygame.Surface) -> None:
        g = self.game
        sim = g.sim
        assert sim is not None
        f = sim.flight
        s = f.samples[-1]
        r = math.hypot(sim.s.x, sim.s.y)
        weight = s.mass_kg * rk.MU / (r * r)
        thrust = sim.thrust_now()
        max_q = f.max_q
        lines = [f"{g.mission.name}: {g.mission.goal}",
                 f"t {sim.t:.1f} s   altitude {s.altitude_m / 1000:.2f} km   downrange"
                 f" {s.downrange_m / 1000:.1f} km",
                 f"speed {s.speed_mps:.1f} m/s (Mach {s.mach:.2f})   flight path"
                 f" {s.pitch_deg:.1f} deg",
                 f"dynamic pressure {s.q_pa / 1000:.2f} kPa (max-Q {max_q.q_pa / 1000:.1f} kPa"
                 f" at {max_q.t:.0f} s)",
                 f"mass {f'{s.mass_kg:,.1f}' if s.mass_kg >= 10 else f'{s.mass_kg:.4g}'} kg"
                 "   thrust/weight"
                 f" {thrust / weight if weight else 0:.2f}",
                 f"throttle {100 * sim.throttle:.0f} %   pitch"
                 f" {'auto' if sim.pitch_deg is None else f'{sim.pitch_deg:.1f} deg (manual)'}"
                 + ("   WARP x100" if g.warp else "")]
        orbit = f.orbit()
        if orbit is not None and s.altitude_m > 50e3:
            apo = "escape" if math.isinf(orbit[1]) else f"{orbit[1] / 1000:.0f} km"
            lines.append(f"orbit: perigee {orbit[0] / 1000:.0f} km, apogee {apo}")
        if g.mission_key == "landing":
            up = (sim.s.vx * sim.s.x + sim.s.vy * sim.s.y) / r
            lines.append(f"vertical speed {up:.1f} m/s (touch down below {LANDING_SPEED:g})")
        rect = w.panel(surface, lines, (10, 10), 15, live=True)
        # propellant per stage
        y = rect.bottom + 8
        for i, st in enumerate(sim.stages):
            if i < sim.index:
                frac = 0.0
            elif i > sim.index:
                frac = 1.0
            elif st.motor is not None:
                total = st.motor.total_kg - st.motor.propellant_kg
                frac = (st.motor.mass(sim.t - sim.lit_at) - total) / st.motor.propellant_kg
            else:
                frac = sim.left / st.propellant
            w.power_meter(surface, pygame.Rect(10, y + 16, 220, 14), frac,
                          f"{st.name}: {100 * frac:.0f} % propellant")
            y += 36
        width = surface.get_width()
        samples = f.samples[::max(1, len(f.samples) // PLOT_POINTS)]
        self.alt_plot.draw(surface, pygame.Rect(width - 330, 10, 320, 110),
                           series=[x.altitude_m / 1000 for x in samples])
        self.speed_plot.draw(surface, pygame.Rect(width - 330, 128, 320, 110),
                             (240, 170, 90), series=[x.speed_mps for x in samples])

    def _summary(self, surface: pygame.Surface) -> None:
        g = self.game
        sim = g.sim
        assert sim is not None
        f = sim.flight
        rows: list[tuple[str, str]] = [("result", ("done: " if g.success else "failed: ")
                                        + g.result)]
        if f.apogee is not None:
            rows.append(("apogee", f"{f.apogee.altitude_m / 1000:.2f} km at {f.apogee.t:.1f} s"))
        rows += [("max speed", f"{f.max_speed_mps:.1f} m/s"),
                 ("max acceleration", f"{f.max_accel_mps2:.1f} m/s^2"
                  f" ({f.max_accel_mps2 / rk.G0:.1f} g)"),
                 ("max-Q", f"{f.max_q.q_pa / 1000:.2f} kPa at {f.max_q.t:.1f} s,"
                  f" {f.max_q.altitude_m / 1000:.1f} km")]
        if f.burnout is not None:
            b = f.burnout
            rows.append(("burnout", f"{b.t:.1f} s, {b.altitude_m / 1000:.1f} km,"
                         f" {b.speed_mps:.0f} m/s"))
        for i, stage in enumerate(sim.stages):  # each stage: its engines, burn and fate
            kind = (f"{stage.motor.name} motor" if stage.motor is not None else
                    f"{stage.engines} engine{'s' if stage.engines > 1 else ''},"
                    f" {stage.propellant / 1000:,.1f} t")
            drop = f.stagings[i] if i < len(f.stagings) else None
            fate = (f"dropped at {drop.t:.1f} s, {drop.altitude_m / 1000:.1f} km,"
                    f" {drop.speed_mps:.0f} m/s" if drop is not None else "still on")
            rows.append((stage.name, f"{kind}, {stage.burn_time:.0f} s at full: {fate}"))
        if f.rod_exit_speed_mps is not None:
            rows.append(("off the rod", f"{f.rod_exit_speed_mps:.1f} m/s"))
        rows.append(("", "Space: build again   R: restart   Esc: back"))
        w.table(surface, rows, (surface.get_width() // 2, round(surface.get_height() * 0.55)),
                17, title=f"Flight summary: {MISSIONS[g.mission_key].name}")
