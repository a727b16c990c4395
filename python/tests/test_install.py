"""`cmake --install` puts the package where the interpreter finds it under
the prefix (Debian: lib/python3.X/dist-packages), and it works from there."""

import os
import subprocess
import sys

import pytest


@pytest.mark.skipif("FCREGIONS_BUILD_DIR" not in os.environ, reason="run by ctest (python/CMakeLists.txt)")
def test_installed_package_imports_and_solves(tmp_path):
    build, where = os.environ["FCREGIONS_BUILD_DIR"], os.environ["FCREGIONS_PYTHON_INSTALL_DIR"]
    done = subprocess.run([os.environ["CMAKE_COMMAND"], "--install", build, "--prefix", tmp_path],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    package = tmp_path / where / "fcregions"
    assert sorted(p.name.split(".")[0] for p in package.iterdir()) == [
        "__init__", "__init__", "_core", "_plot", "dask", "py"]
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(tmp_path / where)
    square = os.path.join(os.path.dirname(__file__), "..", "..", "problems", "square-friction-mu0.5.json")
    done = subprocess.run(
        [sys.executable, "-c", f"import fcregions; print(fcregions.__file__); print(fcregions.solve({square!r}, 'lp').min_length)"],
        capture_output=True, text=True, timeout=60, env=env, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == [str(package / "__init__.py"), "1.5"]
