# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""The package as installed: its version, its type stubs, and `pip install .` (pyproject.toml,
python/pinball_build.py) into a venv, imported from / (docs/python.md, "Installing")."""
import ast
import os
import pathlib
import re
import shutil
import subprocess
import sys
import textwrap

import pytest

import pinball
from pinball import _core

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_version_is_the_projects():
    m = re.search(r"project\(pinball VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    assert m, "no project(pinball VERSION ...) in CMakeLists.txt"
    assert pinball.__version__ == _core.__version__ == m.group(1)
    # pyproject.toml takes the version from this literal (setuptools reads it without importing).
    src = (ROOT / "python" / "pinball" / "__init__.py").read_text()
    assert f'__version__ = "{m.group(1)}"' in src
    assert 'version = {attr = "pinball.__version__"}' in (ROOT / "pyproject.toml").read_text()


def _stub():
    tree = ast.parse((ROOT / "python" / "pinball" / "_core.pyi").read_text())
    names, members, bases = set(), {}, {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
            bases[node.name] = [ast.unparse(b) for b in node.bases]
    return names, members, bases


def test_the_stubs_name_everything_the_module_has_and_nothing_else():
    names, members, bases = _stub()
    public = {n for n in dir(_core) if not n.startswith("__")} | {"__version__"}
    assert names - {"_Seed", "_Array"} == public
    special = {"__copy__", "__deepcopy__", "__getstate__", "__setstate__"}
    for cls in ("_EnvSpaces", "Env", "VectorEnv", "Agent"):
        have = {n for n in vars(getattr(_core, cls))
                if (not n.startswith("__") or n in special) and not n.startswith("_pybind11")}
        assert members[cls] - {"__init__"} == have, cls
        # A base class in the stubs is one in the module (the members it holds are its own).
        runtime_bases = [b.__name__ for b in getattr(_core, cls).__bases__
                         if b.__module__ == _core.__name__]
        assert bases[cls] == runtime_bases, cls
    # The package marks itself typed, and the stubs are installed beside the module.
    here = pathlib.Path(_core.__file__).parent
    assert (here / "_core.pyi").exists() and (here / "py.typed").exists()


def _cmake_build_dir():
    """The CMake build the module under test comes from (build/<preset>/python/pinball)."""
    build = pathlib.Path(_core.__file__).resolve().parents[2]
    return build if (build / "CMakeCache.txt").exists() else None


def test_pip_install_into_a_venv_and_import_from_root(tmp_path):
    build = os.environ.get("PINBALL_CMAKE_BUILD_DIR") or _cmake_build_dir()
    if build is None:
        pytest.skip("the module under test is not from a CMake build tree (an installed one?)")
    for mod in ("venv", "ensurepip", "setuptools", "wheel"):
        probe = subprocess.run([sys.executable, "-c", f"import {mod}"], capture_output=True)
        if probe.returncode != 0:
            pytest.skip(f"{sys.executable} has no {mod} (Debian 12: apt-get install python3-venv "
                        "python3-pip python3-setuptools python3-wheel)")
    # The source as pip sees it (a copy: pip builds in the tree it is given); the extension is
    # built in the existing CMake build (PINBALL_CMAKE_BUILD_DIR), so this takes seconds.
    src = tmp_path / "src"
    (src / "python").mkdir(parents=True)
    for f in ("pyproject.toml", "CMakeLists.txt"):
        shutil.copy2(ROOT / f, src / f)
    shutil.copytree(ROOT / "python" / "pinball", src / "python" / "pinball",
                    ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy2(ROOT / "python" / "pinball_build.py", src / "python" / "pinball_build.py")
    shutil.copytree(ROOT / "tables", src / "tables")
    shutil.copy2(ROOT / "docs" / "python.md", (src / "docs").mkdir() or src / "docs" / "python.md")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)],
                   check=True, timeout=120)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PINBALL_TABLES_DIR")}
    env["PINBALL_CMAKE_BUILD_DIR"] = str(build)
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    out = subprocess.run([str(venv / "bin" / "pip"), "install", "--no-build-isolation",
                          "--no-index", str(src)], env=env, capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    code = textwrap.dedent('''
        import pathlib, sys
        import pinball
        here = pathlib.Path(pinball.__file__).parent
        assert str(here).startswith(sys.prefix), (here, sys.prefix)
        assert (here / "_core.pyi").exists() and (here / "py.typed").exists()
        assert pathlib.Path(pinball._core.tables_dir()) == here / "tables"
        assert sorted(pinball.shipped_tables()) == ["arcade", "comet", "composite", "single"]
        assert (here / "tables" / "agents" / "arcade-dqn.agent").exists()
        env = pinball.make("arcade", seed=1, actions="player")
        obs, info = env.reset()
        assert info["launch"]
        dqn = pinball.agent("dqn", "arcade")   # the shipped trained agent file, found beside
        print(pinball.__version__, len(pinball.ENV_IDS), dqn.parameters.get("hidden"))
    ''')
    run = subprocess.run([str(venv / "bin" / "python"), "-c", code], cwd="/", env=env,
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert run.stdout.split()[0] == pinball.__version__
    # The wheel is a platform wheel (it holds a compiled module), not py3-none-any.
    assert re.search(r"pinball-[0-9.]+-cp3\d+-cp3\d+-linux_\w+\.whl", out.stdout), out.stdout
