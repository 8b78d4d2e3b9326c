"""The examples run (briefly), and the DQN example says what is missing without PyTorch."""
import importlib.util
import os
import pathlib
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"


def run(args, timeout=120):
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
    return subprocess.run([sys.executable, *args], env=env, capture_output=True, text=True,
                          timeout=timeout)


def test_dqn_without_torch_fails_with_a_clear_message():
    code = ("import sys, runpy; sys.modules['torch'] = None; sys.argv = ['dqn.py']; "
            f"runpy.run_path({str(EXAMPLES / 'dqn.py')!r}, run_name='__main__')")
    out = run(["-c", code])
    assert out.returncode == 1
    assert "needs PyTorch" in out.stderr and "apt-get install python3-torch" in out.stderr


@pytest.mark.skipif(importlib.util.find_spec("torch") is None, reason="python3-torch not installed")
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


def test_speed_script_runs(binary):
    out = run([str(EXAMPLES / "speed.py"), "--runs", "1", "--seconds", "0.05", "--balls", "20",
               "--sizes", "1,4", "--binary", binary])
    assert out.returncode == 0, out.stderr
    assert "VectorEnv n=4" in out.stdout and "decisions/s" in out.stdout
