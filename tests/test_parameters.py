"""Parameter table: validation messages, TOML round trip."""
import math

import pytest

from flatwagon import TABLE, ParameterError, Parameters


@pytest.mark.parametrize("name, value, fragment", [
    ("cargo.mass", -1.0, "[1, 100000] kg"),
    ("speed", 0.0, "[1, 60] m/s"),
    ("speed", -5.0, "[1, 60] m/s"),
    ("wheel.conicity", 1.0, "[0.01, 0.5] 1"),
    ("wheel.conicity", 0.0, "[0.01, 0.5] 1"),
    ("body.mass", math.nan, "[1000, 100000] kg"),
    ("body.inertia_x", math.inf, "[1000, 1e+06] kg*m2"),
    ("central.friction_z", 1e300, "[0, 200000] N"),
    ("track.stiffness_z", "stiff", "not a number"),
])
def test_invalid_value_names_parameter_value_and_range(name, value, fragment):
    with pytest.raises(ParameterError) as err:
        Parameters({name: value})
    msg = str(err.value)
    assert name in msg and fragment in msg


def test_unknown_parameter_is_refused():
    with pytest.raises(ParameterError, match="unknown parameter 'cargo.weight'"):
        Parameters({"cargo.weight": 1.0})


def test_every_default_is_inside_its_own_range():
    for p in TABLE:
        assert p.check(p.default) == p.default, p.name


def test_every_range_is_finite_and_closed():
    # FMI 2.0 min/max are closed bounds: both ends are accepted, just outside is not
    for p in TABLE:
        assert math.isfinite(p.minimum) and math.isfinite(p.maximum) and p.minimum < p.maximum, p.name
        assert p.check(p.minimum) == p.minimum and p.check(p.maximum) == p.maximum, p.name
        for x in (math.nextafter(p.minimum, -math.inf), math.nextafter(p.maximum, math.inf)):
            with pytest.raises(ParameterError, match=p.name.replace(".", r"\.")):
                p.check(x)


def test_toml_round_trip(tmp_path):
    p = Parameters({"cargo.shift_x": 0.5, "speed": 20.0, "central.stiffness_z": 4.1e6})
    path = tmp_path / "wagon.toml"
    p.to_toml(path)
    assert Parameters.from_toml(path) == p
    assert "[cargo]" in path.read_text()


def test_toml_error_names_key(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[cargo]\nmass = -3.0\n")
    with pytest.raises(ParameterError, match="cargo.mass = -3.0"):
        Parameters.from_toml(path)


def test_profile_parameters_put_the_paper_formula_on_carters_law():
    """A profile pair keeps the creep law of the defaults (Polach); the paper's formula has no
    contact-point curvatures for it, so choosing it chooses Carter's law, and the model runs."""
    from flatwagon import WagonModel
    from flatwagon.parameters import profile_parameters
    assert profile_parameters("gost_hollow4_r65") == {"contact.profile": "gost_hollow4_r65"}
    paper = Parameters(profile_parameters("paper"))
    assert paper["contact.profile"] == 0.0 and paper["contact.creep_law"] == 0.0
    WagonModel(paper)
    with pytest.raises(ParameterError, match=r"contact\.profile = 'gost' is not one of 0 \(paper\)"):
        profile_parameters("gost")
