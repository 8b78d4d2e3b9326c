# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""The examples run (briefly), and the torch examples say what is missing without PyTorch."""
import os
import pathlib
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"


def _have_torch():
    # An import, not importlib.util.find_spec: a torch that is found but does not import (a
    # broken install, or a stand-in that raises ImportError) counts as missing.
    try:
        import torch  # noqa: F401
    except ImportError:
        return False
    return True


needs_torch = pytest.mark.skipif(not _have_torch(), reason="python3-torch not installed")


def run(args, timeout=120):
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
    return subprocess.run([sys.executable, *args], env=env, capture_output=True, text=True,
                          timeout=timeout)


@pytest.mark.parametrize("script", ["dqn.py", "dqn_torch.py"])
def test_dqn_example_without_torch_fails_with_a_clear_message(script):
    code = ("import sys, runpy; sys.modules['torch'] = None; "
            f"sys.argv = [{script!r}]; "
            f"runpy.run_path({str(EXAMPLES / script)!r}, run_name='__main__')")
    out = run(["-c", code])
    assert out.returncode == 1
    assert "needs PyTorch" in out.stderr and "apt-get install python3-torch" in out.stderr


@needs_torch
def test_dqn_trains_briefly_and_reports_against_flail_and_cheat(run_pinball):
    out = run([str(EXAMPLES / "dqn.py"), "--decisions", "3000", "--envs", "4", "--eval-balls",
               "5", "--eval-seed", "3"])
    assert out.returncode == 0, out.stderr
    means = {}
    for line in out.stdout.splitlines():
        words = line.split()
        if len(words) > 5 and words[1:5] == ["mean", "score", "per", "ball"]:
            means[words[0]] = float(words[5])
    assert set(means) == {"dqn", "flail", "cheat"}
    # Flail's line is pinball eval's mean for the same balls.
    cli = run_pinball("eval", "--agent", "flail", "--balls", "5", "--seed", "3")
    assert means["flail"] == pytest.approx(cli["mean_score"], abs=0.005)


@needs_torch
def test_dqn_torch_trains_briefly_exports_and_the_game_plays_the_file(tmp_path, binary,
                                                                      run_pinball):
    path = tmp_path / "t.agent"
    out = run([str(EXAMPLES / "dqn_torch.py"), "--decisions", "2000", "--envs", "4",
               "--hidden", "16", "--learn-start", "200", "--eval-balls", "4", "--eval-seed", "3",
               "--out", str(path)])
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert f"  pinball watch --table arcade --agent dqn --load {path}" in lines
    diff = [ln for ln in lines if "differ from torch's by at most" in ln]
    assert len(diff) == 1 and float(diff[0].split()[-1]) <= 1e-5
    means = {}
    for line in lines:
        words = line.split()
        if len(words) > 5 and words[1:5] == ["mean", "score", "per", "ball"]:
            means[words[0]] = float(words[5])
    assert set(means) == {"dqn-torch", "untrained", "flail"}
    # The file is a dqn agent the CLI plays, and its line is pinball eval --load's mean.
    cli = run_pinball("eval", "--load", str(path), "--table", "arcade", "--balls", "4",
                      "--seed", "3")
    assert means["dqn-torch"] == pytest.approx(cli["mean_score"], abs=0.05)
    assert pinball_network_sizes(path) == [57, 16, 16, 10]


def pinball_network_sizes(path):
    import pinball
    return pinball.load_agent(path, "arcade", kind="dqn").network_sizes


def test_speed_script_runs(binary):
    out = run([str(EXAMPLES / "speed.py"), "--runs", "1", "--seconds", "0.05", "--balls", "20",
               "--sizes", "1,4", "--binary", binary])
    assert out.returncode == 0, out.stderr
    assert "VectorEnv n=4" in out.stdout and "decisions/s" in out.stdout
