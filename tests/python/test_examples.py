"""The examples run (small): the sweep writes its plot, the policy loop prints its comparison."""
import os
import subprocess
import sys

from conftest import BUILD, ROOT


def run_example(name, *arguments, cwd):
    env = dict(os.environ, PYTHONPATH=os.path.join(BUILD, "python"))
    done = subprocess.run([sys.executable, os.path.join(ROOT, "examples", name), *arguments], capture_output=True, text=True,
                          env=env, cwd=cwd, timeout=600)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_the_sweep_writes_its_plot(tmp_path):
    out = tmp_path / "sweep.png"
    printed = run_example("sweep.py", "--seeds", "1-2", "--out", str(out), cwd=str(tmp_path))
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "sweep: 8 runs" in printed
    for f in ("u", "as", "fi", "asw"):
        assert any(line.split()[:2] == [f, "2"] for line in printed.splitlines()), printed


def test_the_policy_loop_compares_with_the_framework(tmp_path):
    printed = run_example("mission_policy.py", "--seed", "1", cwd=str(tmp_path))
    lines = printed.splitlines()
    assert any(line.strip().startswith("policy:") for line in lines)
    assert any(line.strip().startswith("as:") for line in lines)
    assert "overruled AS's own template at" in printed
