# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""The built-in agents and trained agent files, called from Python."""
import numpy as np
import pytest

import pinball
from helpers import play_ball


def test_every_cli_agent_is_available():
    assert pinball.agent_names() == ["do-nothing", "flail", "cheat", "planner", "q",
                                     "directed-q", "switched-q", "cq-l", "tile-q", "dqn"]
    for name in pinball.agent_names():
        a = pinball.agent(name, "composite")
        assert a.name == name and a.table_name == "composite"
        assert pinball.agent_description(name)


def test_flail_and_do_nothing_act_as_documented():
    env = pinball.make("single", seed=1)
    obs, _ = env.reset()
    assert obs[4] == 1.0
    assert pinball.agent("flail").act(obs) == 1
    assert pinball.agent("do-nothing").act(obs) == 0
    out = obs.copy()
    out[4] = 0.0
    assert pinball.agent("flail").act(out) == 0


def test_act_batch_equals_act_row_by_row():
    vec = pinball.VectorEnv(16, "composite", seed=2)
    obs, _ = vec.reset()
    cheat = pinball.agent("cheat", "composite")
    for _ in range(5):
        a = cheat.act_batch(obs)
        assert a.dtype == np.int64
        assert list(a) == [cheat.act(o) for o in obs]
        obs, *_ = vec.step(a)


def test_parameters_are_set_like_the_cli_set():
    pinball.agent("q", "single", epsilon=0.5, gamma=0.999)
    pinball.agent("cheat", "composite", composite_state=0)


def test_cheat_beats_flail_in_cpp_evaluation():
    flail = pinball.agent("flail", "single").evaluate(200, seed=11)
    cheat = pinball.agent("cheat", "single").evaluate(200, seed=11)
    assert cheat["mean_score"] > flail["mean_score"] + 3
    assert flail["balls"] == 200 and len(flail["ball_scores"]) == 200
    assert flail["drain"] + flail["timeout"] + flail["stuck"] + flail["escaped"] == 200


def test_a_trained_agent_file_plays_as_pinball_eval_load(tmp_path, binary, run_pinball):
    import subprocess

    path = tmp_path / "q.agent"
    subprocess.run([binary, "train", "--agent", "q", "--table", "single", "--balls", "300",
                    "--seed", "1", "--save", str(path)], check=True, capture_output=True,
                   timeout=120)
    cli = run_pinball("eval", "--load", str(path), "--table", "single", "--balls", "30",
                      "--seed", "2")
    q = pinball.load_agent(path, "single")
    assert q.name == "q"
    env = pinball.make("single", seed=2)
    scores = [play_ball(env, q.act)[0] for _ in range(30)]
    assert np.mean(scores) == pytest.approx(cli["mean_score"], rel=1e-12, abs=1e-12)
    assert np.array_equal(q.evaluate(30, seed=2)["ball_scores"], scores)
    with pytest.raises(pinball.UserError):
        pinball.load_agent(path, "composite")  # trained for another table
    with pytest.raises(pinball.UserError):
        pinball.load_agent(path, "single", kind="tile-q")


def test_an_agent_busy_in_evaluate_on_another_thread_refuses_to_act():
    import threading

    flail = pinball.agent("flail")
    t = threading.Thread(target=flail.evaluate, args=(1000,))
    obs = np.zeros(7)
    seen = None
    t.start()
    while t.is_alive() and seen is None:
        try:
            flail.act(obs)
        except RuntimeError as e:
            seen = str(e)
    t.join()
    assert seen is not None and "busy" in seen
    assert flail.act(obs) == 0  # usable again
