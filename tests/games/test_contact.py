"""The engine's contact module: its normal and time-of-impact convention, one-sided ground,
resting contacts, corners, and a ball that never leaves a closed box whatever its speed."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from games.engine.contact import SKIN, Hit, Hulls, Surfaces, move

R = 0.1


def test_sweep_gives_alpha_center_and_normal_toward_the_ball() -> None:
    world = Surfaces()
    world.segment((0.0, 0.0), (10.0, 0.0), "floor")
    hit = world.sweep((5.0, 1.1), (5.0, -1.0), R)
    assert hit is not None and hit.kind == "floor"
    assert hit.alpha == pytest.approx(1.0 / 2.1)
    assert hit.center == pytest.approx((5.0, R))
    assert hit.normal == pytest.approx((0.0, 1.0))
    from_below = world.sweep((5.0, -1.1), (5.0, 1.0), R)  # a two-sided segment
    assert from_below is not None and from_below.normal == pytest.approx((0.0, -1.0))


def test_one_sided_ground_pushes_a_buried_ball_up_not_through() -> None:
    world = Surfaces()
    world.polyline([(0.0, 0.0), (10.0, 0.0)], "ground")
    hit = world.sweep((5.0, -0.05), (5.0, -0.5), R)  # under the ground, moving down
    assert hit is not None and hit.alpha == 0.0 and hit.normal == pytest.approx((0.0, 1.0))
    assert world.sweep((5.0, -0.05), (5.0, 0.5), R) is None  # moving out: free to go
    assert world.push_out((5.0, -0.05), R) == pytest.approx((5.0, R + SKIN))


def test_a_resting_ball_leaves_its_wall_but_stops_at_the_other_in_a_v() -> None:
    world = Surfaces()
    world.polyline([(-1.0, 1.0), (0.0, 0.0), (1.0, 1.0)], "ground")
    at = (0.0, R * math.sqrt(2.0) - 1e-6)  # resting on both faces of the V
    right = world.sweep(at, (1.0, at[1]), R)
    assert right is not None and right.alpha == 0.0
    assert right.normal == pytest.approx((-math.sqrt(0.5), math.sqrt(0.5)))
    assert world.sweep(at, (at[0], 2.0), R) is None  # straight up leaves both


@settings(max_examples=200)
@given(x=st.floats(-4.5, 4.5), y=st.floats(-4.5, 4.5), speed=st.floats(0.0, 2000.0),
       angle=st.floats(0.0, 2 * math.pi), e=st.floats(0.0, 1.0))
def test_a_ball_never_leaves_a_closed_box(x: float, y: float, speed: float, angle: float,
                                          e: float) -> None:
    world = Surfaces()
    corners = [(-5.0, -5.0), (5.0, -5.0), (5.0, 5.0), (-5.0, 5.0), (-5.0, -5.0)]
    world.polyline(corners, "wall")  # counter-clockwise: the inside is on the left
    world.box((0.0, 0.0), (1.0, 1.0), "block")
    if abs(x) < 0.5 + R and abs(y) < 0.5 + R:
        x = 2.0  # start clear of the block
    velocity = (speed * math.cos(angle), speed * math.sin(angle))
    count = 0

    def bounce(hit: Hit) -> tuple[float, float]:
        nonlocal count
        count += 1
        vn = velocity[0] * hit.normal[0] + velocity[1] * hit.normal[1]
        return (velocity[0] - (1 + e) * vn * hit.normal[0],
                velocity[1] - (1 + e) * vn * hit.normal[1])

    center = (x, y)
    for _ in range(60):
        center, velocity = move(world, center, velocity, 1 / 60, R, bounce)
        assert -5.0 + R - 1e-6 <= center[0] <= 5.0 - R + 1e-6
        assert -5.0 + R - 1e-6 <= center[1] <= 5.0 - R + 1e-6
        gap = math.hypot(max(abs(center[0]) - 0.5, 0.0), max(abs(center[1]) - 0.5, 0.0))
        assert gap >= R - 1e-6, f"{R - gap:.2e} m inside the block"


HULL = ((-2.5, -1.0), (1.2, -1.0), (2.8, 0.0), (1.2, 1.0), (-2.5, 1.0))


@settings(max_examples=150)
@given(y=st.floats(-1.2, 1.2), angle=st.floats(-0.6, 0.6), length=st.floats(12.0, 500.0))
def test_a_hull_never_passes_a_thin_wall_or_a_post_in_one_long_move(
        y: float, angle: float, length: float) -> None:
    world = Surfaces()
    world.segment((10.0, -20.0), (10.0, 20.0), "wall")
    world.circle((6.0, y), 0.5, "post")
    hulls = Hulls(world)
    start = (0.0, 0.0, angle)
    end = (length, 0.0, angle + 0.2)
    hit = hulls.sweep(HULL, start, end, 0.4)
    assert hit is not None
    x, hy, a = hit.pose
    assert x < 10.0 and 0.0 <= hit.depth < 0.4 / 1000
    assert hulls.touching(HULL, (x + hit.normal[0] * (hit.depth + SKIN),
                                 hy + hit.normal[1] * (hit.depth + SKIN), a)) == [] or \
        hit.kind == "post"  # pushed out along the normal it is clear (of a wall)
    if abs(y) < 0.8:
        assert hit.kind == "post"  # the post in its path comes first


def test_a_hull_leaving_a_wall_it_touches_is_free_and_turning_into_a_post_hits() -> None:
    world = Surfaces()
    world.segment((-10.0, 1.0), (10.0, 1.0), "dock")
    hulls = Hulls(world)
    touching = (0.0, 0.0 + 1e-3, 0.0)  # its side 1 mm into the dock
    assert hulls.touching(HULL, touching)
    assert hulls.sweep(HULL, touching, (0.0, -1.0, 0.0), 0.3) is None  # leaving: free
    assert hulls.sweep(HULL, touching, (5.0, 0.0 + 1e-3, 0.0), 0.3) is None  # along it
    into = hulls.sweep(HULL, touching, (0.0, 0.5, 0.0), 0.3)
    assert into is not None and into.alpha == 0.0 and into.normal == pytest.approx((0, -1))
    world.circle((2.5, -4.2), 0.3, "post")
    turned = hulls.sweep(HULL, (0.0, -3.0, 0.0), (0.0, -3.0, -0.6), 0.2)  # turning on the spot
    assert turned is not None and turned.kind == "post" and 0.0 < turned.alpha < 1.0
    with pytest.raises(ValueError, match="max_step"):
        hulls.sweep(HULL, touching, touching, 0.0)
    with pytest.raises(ValueError, match="3 or more"):
        hulls.sweep(((0.0, 0.0), (1.0, 0.0)), touching, touching, 0.1)
