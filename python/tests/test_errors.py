# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Bad arguments raise clear Python exceptions, never crash the interpreter."""
import numpy as np
import pytest

import pinball


def test_unknown_table_names_the_shipped_ones():
    with pytest.raises(pinball.UserError, match=r"no table 'nope'.*composite, single"):
        pinball.make("nope")
    with pytest.raises(ValueError):  # UserError is a ValueError
        pinball.VectorEnv(2, "nope")
    with pytest.raises(pinball.UserError, match="no table"):
        pinball.agent("flail", "nope")


def test_bad_table_files_raise_table_error(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[table]\nwidth = 'wide'\n")
    with pytest.raises(pinball.TableError, match="bad.toml"):
        pinball.make(str(bad))
    with pytest.raises(pinball.TableError, match="missing.toml"):
        pinball.make(str(tmp_path / "missing.toml"))
    assert issubclass(pinball.TableError, pinball.UserError)
    with pytest.raises(TypeError, match="table must be a str"):
        pinball.make(3)


@pytest.mark.parametrize("action, error, message", [
    (2, ValueError, r"0 \(wait\) or 1 \(flip\), got 2"),
    (-1, ValueError, "got -1"),
    (2**70, ValueError, "got"),
    (1.0, TypeError, "not float"),
    ("flip", TypeError, "not str"),
    (None, TypeError, "not NoneType"),
])
def test_bad_actions(action, error, message):
    env = pinball.make("single", seed=1)
    env.reset()
    with pytest.raises(error, match=message):
        env.step(action)
    env.step(np.int64(1))  # numpy integers are fine, and the env still works
    env.step(True)


def test_step_before_reset():
    with pytest.raises(pinball.ResetNeeded, match="before reset"):
        pinball.make("single", seed=1).step(0)
    with pytest.raises(pinball.ResetNeeded, match="before reset"):
        pinball.VectorEnv(2, "single", seed=1).step([0, 0])
    assert issubclass(pinball.ResetNeeded, RuntimeError)


@pytest.mark.parametrize("seed, error, message", [
    ("1", TypeError, "seed must be an int.*not str"),
    (1.5, TypeError, "not float"),
    (True, TypeError, "not bool"),
    (-1, ValueError, r"\[0, 2\*\*64 - 1\], got -1"),
    (2**64, ValueError, "got 18446744073709551616"),
])
def test_bad_seeds(seed, error, message):
    with pytest.raises(error, match=message):
        pinball.make("single", seed=seed)
    env = pinball.make("single", seed=1)
    with pytest.raises(error, match=message):
        env.reset(seed=seed)
    with pytest.raises(error, match=message):
        pinball.VectorEnv(2, "single", seed=seed)


def test_good_seeds():
    assert pinball.make("single", seed=np.uint64(2**64 - 1)).base_seed == 2**64 - 1
    assert pinball.make("single", seed=0).base_seed == 0


def test_bad_options():
    with pytest.raises(TypeError, match="unknown option.*'speed'"):
        pinball.make("single", speed=2)
    with pytest.raises(ValueError, match="render_mode must be 'rgb_array'"):
        pinball.make("single", render_mode="human")
    with pytest.raises(ValueError, match="render_height"):
        pinball.make("single", render_height=0)
    with pytest.raises(pinball.UserError, match="render size"):
        pinball.make("single", render_width=100000).render()
    with pytest.raises(ValueError, match=r"unknown option\(s\) 'x' \(known: ball\)"):
        pinball.make("single").reset(options={"x": 1})
    with pytest.raises(ValueError, match="'reset_mask'.*'x'.*known: ball"):
        pinball.make("single").reset(options={"x": 1, "reset_mask": None, "ball": 2})
    with pytest.raises(TypeError, match="options must be a dict"):
        pinball.make("single").reset(options=[("ball", 1)])
    with pytest.raises(TypeError, match=r"options\['ball'\] must be an int"):
        pinball.make("single").reset(options={"ball": 1.5})
    with pytest.raises(ValueError, match="unknown option.*'ball'.*known: reset_mask"):
        pinball.VectorEnv(2, "single").reset(options={"ball": 1})
    with pytest.raises(ValueError, match="unknown autoreset_mode 'later'"):
        pinball.VectorEnv(2, "single", autoreset_mode="later")


def test_bad_vector_arguments():
    with pytest.raises(ValueError, match="n must be at least 1"):
        pinball.VectorEnv(0, "single")
    with pytest.raises(TypeError, match="n must be an int"):
        pinball.VectorEnv("3", "single")
    with pytest.raises(ValueError, match="num_threads"):
        pinball.VectorEnv(2, "single", num_threads=-1)
    with pytest.raises(ValueError, match="sequence of 2 ints, got a sequence of 3"):
        pinball.VectorEnv(2, "single", seed=[1, 2, 3])
    vec = pinball.VectorEnv(2, "single", seed=1)
    vec.reset()
    with pytest.raises(ValueError, match=r"shape \(2,\), got \(3\)"):
        vec.step([0, 1, 1])
    with pytest.raises(ValueError, match=r"shape \(2,\), got \(\)"):
        vec.step(1)
    with pytest.raises(TypeError, match="dtype float64"):
        vec.step(np.array([0.0, 1.0]))
    with pytest.raises(ValueError, match=r"actions\[1\] must be 0 \(wait\) or 1 \(flip\), got 2"):
        vec.step([0, 2])
    with pytest.raises(TypeError, match="integers"):
        vec.step(["a", "b"])
    vec.step(np.array([True, False]))  # still usable


def test_bad_agents(tmp_path):
    with pytest.raises(pinball.UserError, match=r"unknown agent 'best'.*cheat"):
        pinball.agent("best", "single")
    with pytest.raises(pinball.UserError):
        pinball.agent("q", "single", no_such_parameter=1)
    with pytest.raises(pinball.UserError, match="no parameters"):
        pinball.agent("flail", "single", epsilon=0.1)
    cheat = pinball.agent("cheat", "single")
    with pytest.raises(ValueError, match=r"shape \(7,\)"):
        cheat.act(np.zeros(10))
    with pytest.raises(ValueError, match=r"shape \(n, 7\)"):
        cheat.act_batch(np.zeros((2, 10)))
    with pytest.raises(pinball.UserError, match="missing.agent"):
        pinball.load_agent(tmp_path / "missing.agent", "single")
    junk = tmp_path / "junk.agent"
    junk.write_bytes(b"not an agent file\n")
    with pytest.raises(pinball.UserError, match="junk.agent"):
        pinball.load_agent(junk, "single")
    with pytest.raises(ValueError, match="balls must be at least 1"):
        cheat.evaluate(0)


def test_the_module_finds_the_shipped_tables_without_being_told(tmp_path):
    # No PINBALL_TABLES_DIR and another working directory: the module looks beside itself
    # (src/physics/table_paths.cpp), as the pinball binary does.
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k != "PINBALL_TABLES_DIR"}
    env["XDG_DATA_DIRS"] = str(tmp_path)  # not /usr/share: an installed copy must not help
    env["XDG_DATA_HOME"] = str(tmp_path)
    code = "import pinball; e = pinball.make('arcade'); print(e.reset(seed=1)[0].shape)"
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env,
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    env["PINBALL_TABLES_DIR"] = str(tmp_path)  # an empty folder first: still found beside
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env,
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
