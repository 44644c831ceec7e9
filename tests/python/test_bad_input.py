"""Bad input gives a Python exception whose message names the problem (for a scenario, the
same message mapcomm-simulate prints), never a crash of the interpreter."""
import os
import subprocess

import pytest

import mapcomm
from conftest import EARTH, SIMULATE


def cli_error(tmp_path, *arguments):
    """What mapcomm-simulate prints for the same input (it exits 2)."""
    done = subprocess.run([SIMULATE, *arguments, "--out", str(tmp_path / "out")], capture_output=True, text=True)
    assert done.returncode == 2, done.stderr
    return done.stderr


def test_a_missing_scenario_file(tmp_path):
    missing = str(tmp_path / "nowhere.yaml")
    with pytest.raises(FileNotFoundError) as e:
        mapcomm.simulate(missing)
    assert str(e.value) == missing + ": scenario file does not exist"
    assert str(e.value) in cli_error(tmp_path, missing)
    with pytest.raises(FileNotFoundError):
        mapcomm.Mission(missing)
    with pytest.raises(FileNotFoundError):
        mapcomm.load_scenario(missing)


@pytest.mark.parametrize("overrides,exception,message", [
    ({"map.file": "missing.png"}, FileNotFoundError, "missing.png: map file does not exist"),
    ({"templates": "/none.txt"}, FileNotFoundError, "/none.txt: template codebook file does not exist"),
    ({"actor.speed": 3}, ValueError, "--set: unknown scenario key 'actor.speed'"),
    ({"actor.noise_variance": 0}, ValueError, "actor.noise_variance must be positive"),
    ({"actor.noise_variance": float("nan")}, ValueError, "actor.noise_variance"),
    ({"actor.start": [500, 0]}, ValueError, "actor.start [500, 0] is off the map"),
    ({"actor.start": 3}, ValueError, "actor.start must be a pair"),
    (["noequals"], ValueError, "must be key=value"),
])
def test_a_bad_override_names_the_key_as_the_cli_does(tmp_path, overrides, exception, message):
    with pytest.raises(exception) as e:
        mapcomm.simulate(EARTH, overrides=overrides)
    assert message in str(e.value)
    with pytest.raises(exception):
        mapcomm.Mission(EARTH, overrides=overrides)
    sets = overrides if isinstance(overrides, list) else [f"{k}={mapcomm._yaml_value(v, k)}" for k, v in overrides.items()]
    assert str(e.value) in cli_error(tmp_path, EARTH, *[a for o in sets for a in ("--set", o)])


def test_an_override_value_python_cannot_write_as_yaml():
    with pytest.raises(TypeError, match=r"actor.noise_variance: a dict is not a scenario value"):
        mapcomm.simulate(EARTH, overrides={"actor.noise_variance": {}})
    with pytest.raises(TypeError, match="not a string"):
        mapcomm.simulate(EARTH, overrides={1: 2})
    with pytest.raises(TypeError, match="not one string"):
        mapcomm.simulate(EARTH, overrides="actor.noise_variance=1e-5")
    with pytest.raises(ValueError, match="pass them to load_scenario"):
        mapcomm.simulate(mapcomm.load_scenario(EARTH), overrides={"actor.noise_variance": 1e-5})
    with pytest.raises(TypeError, match="a file path or a mapcomm.Scenario"):
        mapcomm.simulate(42)


def test_an_override_is_applied_as_the_cli_applies_it():
    a = mapcomm.load_scenario(EARTH, {"actor.noise_variance": 1e-5, "actor.goal_moves": False})
    b = mapcomm.load_scenario(EARTH, ["actor.noise_variance=1e-5", "actor.goal_moves=false"])
    assert a.actor_noise_variance == 1e-5 and a.hash == b.hash != mapcomm.load_scenario(EARTH).hash


def test_an_unknown_framework(tmp_path):
    with pytest.raises(ValueError) as e:
        mapcomm.simulate(EARTH, framework="xs")
    assert str(e.value) == "--framework must be one of u, as, fi, asw, got 'xs'"
    assert str(e.value) in cli_error(tmp_path, EARTH, "--framework", "xs")
    with pytest.raises(ValueError, match="got 'xs'"):
        mapcomm.Mission(EARTH, framework="xs")


@pytest.mark.parametrize("seed", [-1, 2**32, 1.5, "1", True, None])
def test_a_bad_seed(seed):
    with pytest.raises(ValueError, match=r"seed must be an integer in 0..4294967295, got "):
        mapcomm.simulate(EARTH, seed=seed)
    with pytest.raises(ValueError, match="seed must be"):
        mapcomm.Mission(EARTH, seed=seed)


def test_the_largest_seed_runs():
    assert mapcomm.Mission(EARTH, seed=2**32 - 1).seed == 2**32 - 1


def test_bad_cells_and_measurements_for_the_decoder():
    d = mapcomm.Decoder(4, 5)
    with pytest.raises(IndexError, match=r"cell \[4, 0\] is off the 4 x 5 map"):
        d.add_direct((4, 0), 0.5, 1e-3)
    with pytest.raises(IndexError, match="cell index 20 is off the 4 x 5 map"):
        d.add_direct(20, 0.5, 1e-3)
    with pytest.raises(TypeError, match=r"must be \[row, col\] or a cell index"):
        d.add_direct("a1", 0.5, 1e-3)
    with pytest.raises(ValueError, match="variance must be a positive finite number"):
        d.add_direct(0, 0.5, 0.0)
    with pytest.raises(ValueError, match="finite"):
        d.add_direct(0, float("inf"), 1e-3)
    with pytest.raises(ValueError, match=r"cell \[0, 1\] is given twice"):
        d.add_average([(0, 1), 1], 0.5, 1e-3)
    with pytest.raises(ValueError, match="no cells"):
        d.add_average([], 0.5, 1e-3)
    with pytest.raises(ValueError, match="'kalman' or 'kalman-sparse'"):
        mapcomm.Decoder(4, 5, decoder="qp")
    with pytest.raises(ValueError):
        mapcomm.Decoder(0, 5)
    assert d.touched_cell_count == 0  # nothing was added by the refused calls


def test_bad_payloads_and_bit_layouts():
    codebook = mapcomm.load_scenario(EARTH).codebook
    with pytest.raises(ValueError, match="abstraction rejected: payload has 1 bytes, template 0"):
        mapcomm.decode_abstraction(b"\x00", (60, 60), (128, 128), codebook, "as", 12, 4)
    with pytest.raises(ValueError, match="theta 16 does not fit in index_bits = 4"):
        mapcomm.encode_payload(16, [1], "as", 12, 4)
    with pytest.raises(ValueError, match="code 4096 does not fit in value_bits = 12"):
        mapcomm.encode_payload(0, [4096], "as", 12, 4)
    with pytest.raises(ValueError, match="value_bits must be in 1..16"):
        mapcomm.encode_payload(0, [1], "as", 17, 4)
    with pytest.raises(ValueError, match="only asw sends an interval"):
        mapcomm.encode_payload(0, [1], "as", 12, 4, interval=2)
    with pytest.raises(IndexError, match="template 99 is not in the codebook"):
        codebook.labels(99)
    with pytest.raises(TypeError, match=r"shape must be \(rows, cols\)"):
        codebook.rows(1, (0, 0), "ab")
    with pytest.raises(ValueError, match="both positive"):
        codebook.rows(1, (0, 0), [0, 5])
    with pytest.raises(IndexError, match=r"centre \[9, 0\] is off the 9 x 9 map"):
        codebook.rows(1, (9, 0), [9, 9])
    with pytest.raises(ValueError, match="bits must be in 1..16"):
        mapcomm.Quantizer(0)
    with pytest.raises(ValueError, match="exceeds"):
        mapcomm.Quantizer(4).decode(16)
