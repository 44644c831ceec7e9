"""Shared by the Python module's tests: where the source tree and the build are, and
mapcomm-simulate's result files as the reference."""
import csv
import json
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("MAPCOMM_BUILD_DIR", os.path.join(ROOT, "build"))
SIMULATE = os.path.join(BUILD, "bin", "mapcomm-simulate")
EARTH = os.path.join(ROOT, "scenarios", "earth", "scenario.yaml")
MARS = os.path.join(ROOT, "scenarios", "mars", "scenario.yaml")
TIMING_COLUMNS = {"decoder_ms", "encoder_ms", "planner_ms"}
TIMING_KEYS = {"decoder_ms", "encoder_ms", "planner_ms"}


def start_simulate(scenario, framework, seed, folder, overrides=()):
    """mapcomm-simulate in the background (it runs beside the Python run: two cores)."""
    command = [SIMULATE, scenario, "--framework", framework, "--seed", str(seed), "--out", folder, "--log-level", "error"]
    for o in overrides:
        command += ["--set", o]
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def finish_simulate(process):
    out, err = process.communicate(timeout=900)
    assert process.returncode in (0, 4), f"mapcomm-simulate exited {process.returncode}: {err}"


def read_files(folder):
    """steps.csv as (header, rows of text), estimate.csv as rows of text, summary.json."""
    with open(os.path.join(folder, "steps.csv"), newline="") as f:
        rows = list(csv.reader(f))
    with open(os.path.join(folder, "estimate.csv"), newline="") as f:
        estimate = list(csv.reader(f))
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    return rows[0], rows[1:], estimate, summary


def without_timing(summary):
    return {k: v for k, v in summary.items() if k not in TIMING_KEYS}


def assert_same_run(a, b):
    """Two Results are the same run: every step column but the timings, the summary but its
    timing percentiles, the final estimate, the Actor's cells and the Sensor's positions, exactly."""
    assert list(a.steps) == list(b.steps)
    for name in a.steps:
        if name not in TIMING_COLUMNS:
            assert a.steps[name].tolist() == b.steps[name].tolist(), name
    assert without_timing(a.summary) == without_timing(b.summary)
    assert a.estimate.tolist() == b.estimate.tolist()
    assert a.traversed.tolist() == b.traversed.tolist()
    assert a.sensor_positions.tolist() == b.sensor_positions.tolist()
