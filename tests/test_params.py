"""Scenario parameters: the paper's defaults, TOML round trip, overrides, validation."""

import math

import pytest

from vbi import params
from vbi.errors import InputError


def test_defaults_are_the_papers_section_3():
    s = params.Scenario()
    assert s.bridge.L == 100.0 and s.bridge.rho == 20000.0 and s.bridge.c == 1750.0
    assert math.isclose(s.bridge.EI, 3.6018e10, rel_tol=1e-12)  # E = 207 GPa, I = 0.174 m^4
    assert s.bridge.modes == 4
    v = s.vehicle
    assert (v.m_a, v.J, v.m_t1, v.m_t2, v.m_s1, v.m_s2) == (1794.4, 3443.05, 87.15, 140.4, 75, 75)
    assert (v.b1, v.b2, v.d1, v.d2) == (1.271, 1.716, 0.481, 1.313)
    assert (v.k1, v.k2, v.k_t1, v.k_t2, v.k_s1, v.k_s2) == (
        66824.4, 18615.0, 101115.0, 101115.0, 14000.0, 14000.0)
    assert (v.c1, v.c2, v.c_t1, v.c_t2, v.c_s1, v.c_s2) == (1190, 1000, 14.6, 14.6, 50.2, 62.1)
    assert v.speed_kmh == 72.0 and v.g == 9.81


def test_toml_round_trip_keeps_every_field(tmp_path):
    s = params.Scenario().replace(**{"bridge.EI": 4e9, "road.class": "C", "road.seed": 7,
                                     "run.surface_velocity": "partial", "vehicle.k1": 1.5e5})
    path = tmp_path / "s.toml"
    path.write_text(params.dumps(s))
    back = params.load(path)
    assert back.to_dict() == s.to_dict()


def test_set_overrides_every_field_type(tmp_path):
    s = params.load(None, ["bridge.modes=8", "road.class=D", "vehicle.acceleration=-0.5",
                           "road.amplitude=variance", "run.dt=5e-4"])
    assert s.bridge.modes == 8 and s.road.class_ == "D" and s.vehicle.acceleration == -0.5
    assert s.road.amplitude == "variance" and s.run.dt == 5e-4
    # every field of every section can be set by its TOML key
    for section, values in params.Scenario().to_dict().items():
        for key, value in values.items():
            params.Scenario().replace(**{f"{section}.{key}": value})


def test_unknown_key_suggests_the_closest(tmp_path):
    with pytest.raises(InputError, match=r"bridge\.EJ: unknown parameter; did you mean"):
        params.load(None, ["bridge.EJ=1e9"])
    path = tmp_path / "bad.toml"
    path.write_text("[vehicle]\nspeed_kph = 50\n")
    with pytest.raises(InputError, match="did you mean 'vehicle.speed_kmh'"):
        params.load(path)
    path.write_text("[bridg]\nL = 50\n")
    with pytest.raises(InputError, match=r"did you mean \[bridge\]"):
        params.load(path)


@pytest.mark.parametrize("override, message", [
    ("vehicle.m_a=0", r"vehicle\.m_a: 0\.0 kg is not allowed; it must be > 0"),
    ("vehicle.k_t1=-1", r"vehicle\.k_t1: -1\.0 N/m is not allowed; it must be > 1"),
    ("bridge.EI=0", r"bridge\.EI: 0\.0 N m\^2 is not allowed; it must be >= 1 and "
                    r"<= 1e\+16"),
    ("bridge.L=-5", r"bridge\.L: -5\.0 m is not allowed"),
    ("vehicle.speed_kmh=0", r"vehicle\.speed_kmh: 0\.0 km/h is not allowed"),
    ("run.dt=0", r"run\.dt: 0\.0 s is not allowed"),
    ("vehicle.c1=-1", r"vehicle\.c1: -1\.0 N s/m is not allowed; it must be >= 0"),
    ("road.class=Z", r"road\.class: 'Z' is not one of smooth, A, B"),
    ("bridge.modes=0", r"bridge\.modes: 0 is not allowed; it must be an integer >= 1"),
    ("bridge.modes=2.5", r"bridge\.modes: '2\.5' is not allowed; it must be an integer"),
    ("vehicle.m_a=heavy", r"vehicle\.m_a: 'heavy' is not allowed; it must be a number"),
    ("bridge.EI=nan", r"bridge\.EI: nan N m\^2 is not allowed; it must be finite"),
])
def test_bad_values_name_the_field_the_value_and_the_rule(override, message):
    with pytest.raises(InputError, match=message):
        params.load(None, [override])


def test_integer_fields_keep_every_digit():
    # seeds spawned by numpy.random.SeedSequence exceed 2^53: no detour through float
    big = 2**64 - 1
    assert params.load(None, [f"road.seed={big}"]).road.seed == big
    assert params.Scenario().replace(**{"road.seed": big}).road.seed == big
    assert params.load(None, ["bridge.modes=1e1"]).bridge.modes == 10


def test_a_section_reads_and_sets_its_fields_as_attributes_and_copies_apart():
    """Section: fields read and set as attributes, `_values` a copy, an unknown name an
    AttributeError naming section.field, no private names settable; a scenario's copy
    (replace, with_road_seed) changes apart from the original; pickling keeps it."""
    import pickle

    s = params.Scenario()
    assert s.bridge.EI == s.bridge._values["EI"] and s.bridge._values is not s.bridge._values
    with pytest.raises(AttributeError, match=r"bridge\.no_such_field"):
        s.bridge.no_such_field  # noqa: B018
    with pytest.raises(AttributeError, match="not a field"):
        s.bridge._hidden = 1
    copy = s.with_road_seed(99)
    copy.bridge.EI = 1.0
    assert s.bridge.EI != 1.0 and s.road.seed != 99 and copy.road.seed == 99
    again = pickle.loads(pickle.dumps(copy))
    assert again == copy and again.bridge.EI == 1.0 and again.bridge._name == "bridge"
    assert params.Scenario().replace(**{"bridge.EI": 1.0}).bridge == copy.bridge
