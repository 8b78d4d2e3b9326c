# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""The build step of `pip install .` (pyproject.toml's [tool.setuptools.cmdclass]).

The extension pinball._core is built by the project's own CMake (python/CMakeLists.txt, target
pinball_python), not by setuptools: the same sources, flags and static libraries as the
`pinball` binary. This module only runs CMake and puts its output, the shipped tables and the
trained agent files into the wheel beside the pure-Python files:

    pinball/__init__.py ... _core.cpython-311-x86_64-linux-gnu.so _core.pyi py.typed
    pinball/tables/*.toml, pinball/tables/agents/*.agent   (tables_dir() finds them there)

Offline with Debian 12's packages (docs/python.md, "Installing"): setuptools and wheel
(python3-setuptools, python3-wheel), cmake, g++ and the project's build dependencies
(pybind11-dev, python3-dev, Eigen, toml++, cairo, ...). Environment:
    PINBALL_CMAKE_BUILD_DIR  an existing CMake build of the project to build the target in
                             (and take it from) instead of a fresh one under build/
    PINBALL_CMAKE_ARGS       more arguments for the fresh configure (split like a shell)
    CMAKE_BUILD_PARALLEL_LEVEL  build jobs (default: the CPU count)
"""

import importlib.machinery
import os
import pathlib
import shlex
import shutil
import subprocess
import sys

from setuptools.command.build_py import build_py

try:  # the `wheel` package (python3-wheel) provides bdist_wheel for setuptools < 70.1
    from wheel.bdist_wheel import bdist_wheel as _bdist_wheel
except ImportError:  # pragma: no cover - newer setuptools have their own
    from setuptools.command.bdist_wheel import bdist_wheel as _bdist_wheel

ROOT = pathlib.Path(__file__).resolve().parent.parent


def _run(cmd):
    print("pinball_build:", " ".join(map(str, cmd)), flush=True)
    subprocess.run([str(c) for c in cmd], check=True)


def _built_module(build_dir):
    """The _core extension CMake built for this interpreter, or a clear error."""
    suffix = importlib.machinery.EXTENSION_SUFFIXES[0]
    path = build_dir / "python" / "pinball" / f"_core{suffix}"
    if not path.exists():
        found = sorted(p.name for p in (build_dir / "python" / "pinball").glob("_core*"))
        raise RuntimeError(
            f"CMake did not build {path.name} for {sys.executable} (found: "
            f"{', '.join(found) or 'nothing'}); a build made for another Python cannot be "
            "installed into this one: unset PINBALL_CMAKE_BUILD_DIR or configure that build with "
            f"-DPython3_EXECUTABLE={sys.executable}")
    return path


class BuildPy(build_py):
    """build_py, then the extension (CMake) and the tables into the build's pinball/."""

    def run(self):
        super().run()
        if not (ROOT / "CMakeLists.txt").exists():
            raise RuntimeError(f"no CMakeLists.txt in {ROOT}: build from the repository")
        cmake = shutil.which("cmake")
        if cmake is None:
            raise RuntimeError("building pinball needs cmake (Debian: apt-get install cmake)")
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        given = os.environ.get("PINBALL_CMAKE_BUILD_DIR")
        if given:
            build_dir = pathlib.Path(given).resolve()
            if not (build_dir / "CMakeCache.txt").exists():
                raise RuntimeError(f"PINBALL_CMAKE_BUILD_DIR={given} is not a CMake build")
        else:
            build_dir = pathlib.Path(self.get_finalized_command("build").build_temp).resolve() \
                / "cmake"
            _run([cmake, "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                  "-DPINBALL_BUILD_TESTS=OFF", "-DPINBALL_BUILD_BENCH=OFF", "-DPINBALL_PYTHON=ON",
                  f"-DPython3_EXECUTABLE={sys.executable}",
                  *shlex.split(os.environ.get("PINBALL_CMAKE_ARGS", ""))])
        _run([cmake, "--build", build_dir, "--target", "pinball_python", "--parallel", jobs])
        module = _built_module(build_dir)
        package = pathlib.Path(self.build_lib) / "pinball"
        package.mkdir(parents=True, exist_ok=True)
        shutil.copy2(module, package / module.name)
        # The tables the module finds beside itself (tables_dir(), src/physics/table_paths.cpp),
        # and the shipped trained agents (tables/agents, found by agent_by_name).
        tables = package / "tables"
        if tables.is_symlink() or tables.is_file():
            tables.unlink()
        (tables / "agents").mkdir(parents=True, exist_ok=True)
        for toml in sorted((ROOT / "tables").glob("*.toml")):
            shutil.copy2(toml, tables / toml.name)
        for agent in sorted((ROOT / "tables" / "agents").iterdir()):
            if agent.is_file():
                shutil.copy2(agent, tables / "agents" / agent.name)


class BdistWheel(_bdist_wheel):
    """A platform wheel (cp311-cp311-linux_x86_64): the package holds a compiled module, which
    setuptools cannot see (no ext_modules: CMake builds it)."""

    def finalize_options(self):
        super().finalize_options()
        self.root_is_pure = False
