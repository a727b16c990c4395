"""The package where its users get it: `cmake --install` puts it where the
interpreter finds it under the prefix (Debian: lib/python3.X/dist-packages),
and `pip install` (pyproject.toml, run by .ci/python-install) into an
environment's site-packages; it works from there."""

import importlib.machinery
import importlib.metadata
import os
import pathlib
import re
import subprocess
import sys

import pytest

import fcregions
from conftest import ROOT, run_cli

# What the package holds, however it was installed (python/CMakeLists.txt, setup.py).
FILES = ["__init__.py", "__init__.pyi", "_core" + importlib.machinery.EXTENSION_SUFFIXES[0], "_outline.py", "_plot.py",
         "dask.py", "outline.py", "py.typed"]


def project_version() -> str:
    return re.search(r"project\(fcregions VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text()).group(1)


@pytest.mark.skipif("FCREGIONS_BUILD_DIR" not in os.environ, reason="run by ctest (python/CMakeLists.txt)")
def test_installed_package_imports_and_solves(tmp_path):
    build, where = os.environ["FCREGIONS_BUILD_DIR"], os.environ["FCREGIONS_PYTHON_INSTALL_DIR"]
    done = subprocess.run([os.environ["CMAKE_COMMAND"], "--install", build, "--prefix", tmp_path],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    package = tmp_path / where / "fcregions"
    assert sorted(p.name for p in package.iterdir()) == FILES
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(tmp_path / where)
    square = ROOT / "problems" / "square-friction-mu0.5.json"
    done = subprocess.run(
        [sys.executable, "-c", f"import fcregions; print(fcregions.__file__); print(fcregions.solve({str(square)!r}, 'lp').min_length)"],
        capture_output=True, text=True, timeout=60, env=env, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == [str(package / "__init__.py"), "1.5"]


@pytest.mark.skipif("FCREGIONS_INSTALLED" not in os.environ, reason="run by .ci/python-install")
def test_the_tests_run_against_the_pip_installed_package():
    """FCREGIONS_INSTALLED is the site-packages pip installed into: the
    package these tests import is that one, not the source tree's nor a build
    directory's, whole, and of the version CMakeLists.txt says (the CLI's)."""
    package = pathlib.Path(fcregions.__file__).parent
    assert package == pathlib.Path(os.environ["FCREGIONS_INSTALLED"]) / "fcregions"
    assert ROOT not in package.resolve().parents
    assert sorted(p.name for p in package.iterdir() if p.name != "__pycache__") == FILES
    assert fcregions.__version__ == importlib.metadata.version("fcregions") == project_version()


@pytest.mark.skipif("FCREGIONS_INSTALLED_TWIN" not in os.environ, reason="run by .ci/python-install")
def test_the_pip_install_and_the_wheel_hold_the_same_bytes():
    """.ci/python-install --split shares the suite's files between the pip
    install and the wheel's: that is the suite passing against each because
    their packages are the same files, byte for byte (the module too)."""
    mine = pathlib.Path(fcregions.__file__).parent
    twin = pathlib.Path(os.environ["FCREGIONS_INSTALLED_TWIN"]) / "fcregions"
    assert twin != mine
    for name in FILES:
        assert (mine / name).read_bytes() == (twin / name).read_bytes(), name


def test_the_version_is_the_projects_and_the_clis():
    assert fcregions.__version__ == project_version()
    assert run_cli("--version").stdout.split()[:2] == ["fcregions", fcregions.__version__]
