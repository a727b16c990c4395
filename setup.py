"""The build step of the Python package (pyproject.toml names setuptools):
the extension fcregions._core is built by the project's own CMake, the
pure-Python files come from python/fcregions/. See docs/python.md,
"Install with pip".

Which CMake build directory (environment variables):

FCREGIONS_CMAKE_BUILD_DIR  an existing build directory to reuse, e.g. the
                           Release build of .ci/setup (build/): only the
                           module's target is built in it, a no-op when it
                           is up to date. Configured first if it holds no
                           CMakeCache.txt.
(unset)                    a private one, build/python-package/ in the
                           source tree, configured without the tests (for
                           the running interpreter) and built incrementally.

CMAKE_BUILD_PARALLEL_LEVEL (CMake's own) limits the build's jobs.
"""

from __future__ import annotations

import glob
import importlib.machinery
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
TARGET = "fcregions_python"  # python/CMakeLists.txt


def project_version() -> str:
    """The version of project(fcregions VERSION ...) in CMakeLists.txt, the CLI's too."""
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    match = re.search(r"project\(\s*fcregions\s+VERSION\s+([0-9][0-9.]*)", text)
    if not match:
        raise RuntimeError("CMakeLists.txt: no project(fcregions VERSION ...) to read the version from")
    return match.group(1)


def run(command: list) -> None:
    print("fcregions:", " ".join(map(str, command)), flush=True)
    subprocess.run([str(c) for c in command], check=True)


def configure(build_dir: pathlib.Path) -> None:
    """A Release build of only what the module needs, for this interpreter."""
    command = ["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release", "-DFCREGIONS_BUILD_TESTS=OFF",
               "-DFCREGIONS_BUILD_BENCH=OFF", "-DFCREGIONS_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}"]
    if shutil.which("ninja"):
        command += ["-G", "Ninja"]
    if shutil.which("ccache"):
        command += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
    run(command)


class CMakeExtension(Extension):
    def __init__(self, name: str) -> None:
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    """Builds the module's CMake target and copies the module where setuptools packs it."""

    def build_extension(self, ext: Extension) -> None:
        reused = os.environ.get("FCREGIONS_CMAKE_BUILD_DIR")
        build_dir = pathlib.Path(reused).resolve() if reused else ROOT / "build" / "python-package"
        # The private directory is configured each time (a second), for the interpreter running
        # this build, which may be another virtual environment's than last time's.
        if not reused or not (build_dir / "CMakeCache.txt").exists():
            configure(build_dir)
        run(["cmake", "--build", build_dir, "--target", TARGET])
        suffix = importlib.machinery.EXTENSION_SUFFIXES[0]
        built = build_dir / "python" / "fcregions" / f"_core{suffix}"
        if not built.exists():
            found = glob.glob(str(build_dir / "python" / "fcregions" / "_core*"))
            raise RuntimeError(f"{build_dir} has no {built.name} for this interpreter ({sys.executable}); "
                               f"it has {found or 'no module'}: it was configured for another Python")
        destination = pathlib.Path(self.get_ext_fullpath(ext.name))
        destination.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, destination)


# setuptools' own build files under build/setuptools/, beside CMake's, not in the source tree.
(ROOT / "build" / "setuptools").mkdir(parents=True, exist_ok=True)
setup(
    version=project_version(),
    packages=["fcregions"],
    package_dir={"fcregions": "python/fcregions"},
    package_data={"fcregions": ["__init__.pyi", "py.typed"]},
    ext_modules=[CMakeExtension("fcregions._core")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build/setuptools"}, "egg_info": {"egg_base": "build/setuptools"}},
    zip_safe=False,
)
