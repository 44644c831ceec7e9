"""cmake --install puts the package where the interpreter finds it under the prefix."""
import os
import subprocess
import sys

from conftest import BUILD


def test_cmake_install_gives_an_importable_package(tmp_path):
    prefix = tmp_path / "prefix"
    done = subprocess.run(["cmake", "--install", BUILD, "--prefix", str(prefix), "--component", "python"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    packages = [os.path.join(root) for root, dirs, files in os.walk(prefix) if "__init__.py" in files]
    assert len(packages) == 1 and packages[0].endswith(os.path.join("-packages", "mapcomm"))
    site = os.path.dirname(packages[0])
    env = dict(os.environ, PYTHONPATH=site)
    probe = subprocess.run([sys.executable, "-c", "import mapcomm; print(mapcomm.__file__); print(len(mapcomm.step_columns()))"],
                           capture_output=True, text=True, env=env, cwd=str(tmp_path))
    assert probe.returncode == 0, probe.stderr
    file, columns = probe.stdout.split()
    assert file.startswith(str(prefix)) and int(columns) == 18
