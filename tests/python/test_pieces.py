"""The lower-level pieces against references written here: the codebook file read by a parser of
the test's own, the decoder against a dense Kalman posterior in numpy, the quantiser's and the
payload's arithmetic."""
import math
import os

import numpy as np
import pytest

import mapcomm
from conftest import EARTH, ROOT

TEMPLATES = os.path.join(ROOT, "scenarios", "templates", "sensor15x15-16.txt")


def reference_labels(path):
    """The codebook format (Codebook.hpp) read independently: per template, each window cell's
    compressed cell numbered by first appearance in a row-major scan, '#' a cell of its own, '.' -1."""
    templates, window, grid = [], None, None
    for line in open(path).read().splitlines():
        if grid is not None and len(grid[1]) < window[0]:
            grid[1].append(line)
            continue
        if not line.strip() or line.startswith("#"):
            continue
        if line.startswith("window"):
            window = tuple(int(v) for v in line.split()[1:3])
        elif line.startswith("template"):
            grid = (line.split(" ", 1)[1], [])
            templates.append(grid)
    out = []
    for name, rows in templates:
        labels, numbers = [], {}
        for row in rows:
            for ch in row:
                if ch == ".":
                    labels.append(-1)
                elif ch == "#":
                    labels.append(len(numbers))
                    numbers[object()] = None
                else:
                    labels.append(numbers.setdefault(ch, len(numbers)))
        out.append((name, np.array(labels).reshape(window)))
    return window, out


def test_the_codebook_is_the_file():
    codebook = mapcomm.Codebook.load(TEMPLATES)
    window, templates = reference_labels(TEMPLATES)
    assert codebook.window == window and len(codebook) == len(templates) == 16
    assert codebook.names == [name for name, _ in templates]
    for theta, (_, labels) in enumerate(templates):
        assert codebook.labels(theta).tolist() == labels.tolist(), theta
        assert codebook.compressed_cells(theta) == labels.max() + 1
    assert codebook.full_resolution_index == 0
    assert mapcomm.load_scenario(EARTH).codebook.names == codebook.names


def test_abstraction_rows_clip_at_the_edge():
    codebook = mapcomm.Codebook.load(TEMPLATES)
    inside = codebook.rows(1, (60, 60), (128, 128))  # 3 x 3-cell blocks: 25 rows of 9 cells
    assert len(inside) == 25 and all(len(r) == 9 for r in inside)
    assert sorted(map(tuple, np.concatenate(inside).tolist())) == [(r, c) for r in range(53, 68) for c in range(53, 68)]
    corner = codebook.rows(1, (0, 0), (128, 128))  # the window's upper-left part is off the map
    assert sum(len(r) for r in corner) == 8 * 8 and all(r.min() >= 0 for r in corner)


def dense_posterior(n, prior_mean, readings):
    """The Kalman posterior over n cells (prior N(mu0 1, I)) from (cells, value, variance) readings."""
    information = np.eye(n)
    eta = np.full(n, prior_mean)
    for cells, value, variance in readings:
        h = np.zeros(n)
        h[cells] = 1.0 / len(cells)
        information += np.outer(h, h) / variance
        eta += h * value / variance
    covariance = np.linalg.inv(information)
    return covariance @ eta, covariance


@pytest.mark.parametrize("decoder", ["kalman", "kalman-sparse"])
def test_the_decoder_is_the_kalman_posterior(decoder):
    rng = np.random.default_rng(7)  # the seed of this reference's readings
    rows, cols, mu0 = 6, 7, 0.2
    d = mapcomm.Decoder(rows, cols, prior_mean=mu0, decoder=decoder)
    readings = []
    for _ in range(40):
        if rng.random() < 0.4:
            cell = int(rng.integers(rows * cols))
            value, variance = float(rng.random()), float(rng.uniform(1e-3, 1e-1))
            d.add_direct((cell // cols, cell % cols), value, variance)
            readings.append(([cell], value, variance))
        else:
            cells = rng.choice(rows * cols, size=int(rng.integers(2, 6)), replace=False).tolist()
            value, variance = float(rng.random()), float(rng.uniform(1e-3, 1e-1))
            d.add_average(cells, value, variance)
            readings.append((cells, value, variance))
    d.add_direct(5, 0.9, 1e-2, count=3)
    readings += [([5], 0.9, 1e-2)] * 3
    changed = d.update()
    mean, covariance = dense_posterior(rows * cols, mu0, readings)
    got = np.array([d.mean(j) for j in range(rows * cols)])
    np.testing.assert_allclose(got, mean, rtol=0, atol=1e-10)
    np.testing.assert_allclose(d.projected_mean(), np.clip(mean, 0, 1).reshape(rows, cols), rtol=0, atol=1e-10)
    block = [3, 5, 17, 40]
    np.testing.assert_allclose(d.covariance(block), covariance[np.ix_(block, block)], rtol=0, atol=1e-10)
    moved = {r * cols + c for r, c in changed.tolist()}
    assert moved == {j for j in range(rows * cols) if np.clip(mean[j], 0, 1) != min(max(mu0, 0), 1)}
    assert d.average_count == sum(1 for cells, _, _ in readings if len(cells) > 1)


def test_the_quantiser():
    q = mapcomm.Quantizer(12)
    assert q.max_code == 4095
    assert q.encode(0.0) == 0 and q.encode(1.0) == 4095 and q.encode(2.0) == 4095 and q.encode(-1.0) == 0
    assert q.decode(q.encode(0.5)) == round(0.5 * 4095) / 4095
    assert q.variance == pytest.approx((1 / 4095) ** 2 / 12, rel=1e-12)


@pytest.mark.parametrize("framework", ["as", "fi", "asw"])
def test_payloads_round_trip_with_the_papers_bit_count(framework):
    codebook = mapcomm.Codebook.load(TEMPLATES)
    theta = 0 if framework == "fi" else 3
    centre = (60, 60)
    k = len(codebook.rows(theta, centre, (128, 128)))
    codes = [(7 * i) % 4096 for i in range(k)]
    interval = 5 if framework == "asw" else 1
    payload = mapcomm.encode_payload(theta, codes, framework, 12, 4, interval=interval)
    bits = k * 12 + (0 if framework == "fi" else 4) + (5 if framework == "asw" else 0)  # gamma(5) = 00101
    assert len(payload) == math.ceil(bits / 8)
    decoded = mapcomm.decode_abstraction(payload, centre, (128, 128), codebook, framework, 12, 4)
    assert (decoded["theta"], decoded["interval"], decoded["codes"], decoded["bits"]) == (theta, interval, codes, bits)
    assert [r.tolist() for r in decoded["rows"]] == [r.tolist() for r in codebook.rows(theta, centre, (128, 128))]


def test_the_scenario_as_loaded():
    s = mapcomm.load_scenario(EARTH)
    assert s.name == "earth" and s.shape == (128, 128) and s.map.shape == (128, 128)
    assert not s.map.flags.writeable and 0 <= s.map.min() and s.map.max() <= 1
    assert s.sensor_positions.shape == (s.sensor_horizon, 2) and tuple(s.sensor_positions[0]) == s.sensor_start
    assert (s.value_bits, s.index_bits, s.decoder) == (12, 4, "kalman")
    assert "actor.noise_variance" in mapcomm.scenario_keys()
    assert mapcomm.step_columns()[:3] == ["step", "actor_row", "actor_col"]
