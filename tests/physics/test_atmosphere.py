"""The 1976 standard atmosphere against its published table, and the book's variant."""

import math

import pytest

from physics.atmosphere import BOOK, USSA76, atmosphere, geometric, geopotential

# Published USSA76 values at layer bases (geopotential km): T (K), p (Pa), rho (kg/m^3).
PUBLISHED = {
    0: (288.15, 101325.0, 1.2250),
    11: (216.65, 22632.1, 0.36392),
    20: (216.65, 5474.89, 0.088035),
    32: (228.65, 868.019, 0.013225),
    47: (270.65, 110.906, 0.0014275),
    51: (270.65, 66.9389, 8.6160e-4),
    71: (214.65, 3.95642, 6.4211e-5),
}


@pytest.mark.parametrize("h_km", PUBLISHED)
def test_published_ussa76_values(h_km: int) -> None:
    air = atmosphere(geometric(h_km * 1000.0))
    t, p, rho = PUBLISHED[h_km]
    assert air.geopotential_altitude_m == pytest.approx(h_km * 1000.0, abs=1e-6)
    assert air.temperature_K == pytest.approx(t, rel=1e-3)
    assert air.pressure_Pa == pytest.approx(p, rel=1e-3)
    assert air.density_kgpm3 == pytest.approx(rho, rel=1e-3)


def test_standard_base_pressures_match_the_published_digits() -> None:
    published = (101325.0, 22632.06, 5474.889, 868.0187, 110.9063, 66.93887, 3.956420)
    for layer, p in zip(USSA76.layers, published, strict=True):
        assert layer.base_pressure_Pa == pytest.approx(p, rel=1e-6)
    # and the top of the model (84.852 km', 86 km geometric)
    top = atmosphere(86000.0)
    assert top.temperature_K == pytest.approx(186.946, abs=2e-3)
    assert top.pressure_Pa == pytest.approx(0.3733836, rel=1e-4)


def test_standard_is_continuous_across_layer_boundaries() -> None:
    for layer in USSA76.layers[1:]:
        z = geometric(layer.base_m)
        below, above = atmosphere(z - 1e-6), atmosphere(z + 1e-6)
        assert above.pressure_Pa == pytest.approx(below.pressure_Pa, rel=1e-9)
        assert above.temperature_K == pytest.approx(below.temperature_K, abs=1e-6)


def test_sea_level_derived_quantities() -> None:
    air = atmosphere(0.0)
    assert air.speed_of_sound_mps == pytest.approx(340.294, abs=1e-3)
    assert air.viscosity_Pas == pytest.approx(1.7894e-5, rel=1e-4)


def test_book_variant_sample_outputs() -> None:
    """book-models.md section 6.3 sample outputs of the book's USatm76."""
    assert atmosphere(0.0, book=True).density_kgpm3 == pytest.approx(1.224799, abs=5e-7)
    a = atmosphere(11019.1, book=True)
    assert a.geopotential_altitude_m == pytest.approx(11000.03, abs=5e-3)
    assert a.temperature_K == pytest.approx(216.650, abs=5e-4)
    assert a.pressure_Pa == pytest.approx(22631.786, abs=5e-4)
    b = atmosphere(20000.0, book=True)
    assert b.pressure_Pa == pytest.approx(5530.546, abs=5e-4)
    assert b.density_kgpm3 == pytest.approx(8.891522e-2, abs=5e-9)
    c = atmosphere(50000.0, book=True)
    assert c.temperature_K == pytest.approx(270.650, abs=5e-4)
    assert c.pressure_Pa == pytest.approx(79.779, abs=5e-4)
    # 0.0265888 Pa here; the reference prints 0.026590 (a difference in the 6th digit)
    assert atmosphere(100000.0, book=True).pressure_Pa == pytest.approx(0.026590, rel=1e-4)


def test_book_variant_quirks() -> None:
    # the rounded base pressure makes a jump at 11 km'
    z11 = geometric(11000.0)
    assert atmosphere(z11 - 1e-3, book=True).pressure_Pa == pytest.approx(22637.61, abs=0.01)
    assert atmosphere(z11 + 1e-3, book=True).pressure_Pa == pytest.approx(22631.90, abs=0.01)
    # the last layer starts at 84 km' (z = 85124.86 m): T and p drop
    below, above = atmosphere(85124.85, book=True), atmosphere(85124.87, book=True)
    assert below.temperature_K == pytest.approx(188.65, abs=5e-3)
    assert above.temperature_K == pytest.approx(186.90, abs=5e-3)
    assert below.pressure_Pa == pytest.approx(0.43653, abs=5e-5)
    assert above.pressure_Pa == pytest.approx(0.37300, abs=5e-5)
    # and it goes on above 86 km, where the standard stops
    assert atmosphere(150000.0, book=True).temperature_K == 186.9
    assert BOOK.gas_constant == 287.1
    assert USSA76.gas_constant == pytest.approx(287.053, abs=1e-3)


def test_geopotential_round_trip() -> None:
    for z in (0.0, 1234.5, 86000.0):
        assert geometric(geopotential(z)) == pytest.approx(z, abs=1e-6)


@pytest.mark.parametrize("z", [86000.1, -5000.1, math.nan, math.inf])
def test_standard_rejects_altitudes_outside_its_range(z: float) -> None:
    with pytest.raises(ValueError, match="altitude"):
        atmosphere(z)


def test_the_lean_path_gives_the_full_records_bits() -> None:
    """pressure_density and lean (the rockets' right-hand sides) are the same arithmetic as
    at(): the same floats at every layer boundary, either side of it, and in between."""
    for model in (BOOK, USSA76):
        zs = [z for layer in model.layers for base in (geometric(layer.base_m),)
              for z in (base - 1e-7, base, base + 1e-7)]
        zs += [i * 997.3 - 4000.0 for i in range(90)]
        for z in zs:
            if not model.min_altitude_m <= z <= model.max_altitude_m:
                continue
            air = model.at(z)
            assert model.pressure_density(z) == (air.pressure_Pa, air.density_kgpm3), z
            p, rho, t = model.lean(z)  # the improved rocket's: the temperature too
            assert (p, rho, t) == (air.pressure_Pa, air.density_kgpm3, air.temperature_K), z
            assert model.speed_of_sound(t) == air.speed_of_sound_mps, z
    with pytest.raises(ValueError, match="altitude"):
        USSA76.pressure_density(86000.1)
    with pytest.raises(ValueError, match="altitude"):
        BOOK.pressure_density(math.nan)
