# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
"""Table-only pixels: ``make(..., hud=False)`` renders the table alone (no HUD strip, no key
hints, no prompts), at the size asked for."""
import copy
import pickle

import numpy as np
import pytest

import pinball

# view/layout.hpp: the HUD strip on top and the key footer below, in metres of table scale.
HUD_HEIGHT, FOOTER_HEIGHT, FIELD_MARGIN = 0.092, 0.034, 0.012
FLIPPER_ORANGE = [255, 138, 61]  # view/renderer.hpp kFlipperColour
HUD_BG = [11, 16, 32]  # view/renderer.cpp kHudBg (0.043, 0.063, 0.125)
TABLE_HEIGHT = 1.067  # metres, every shipped table (tables/*.toml)


def frames(table, **options):
    env = pinball.make(table, seed=3, **options)
    env.reset()
    return env, env.render()


@pytest.mark.parametrize("table", ["single", "composite", "arcade"])
def test_a_table_only_frame_has_the_size_asked_for(table):
    for width, height in ((84, 84), (160, 210), (300, 120)):
        env, frame = frames(table, render_width=width, render_height=height, hud=False)
        assert env.hud is False
        assert frame.dtype == np.uint8 and frame.shape == (height, width, 3)
    # Width 0: the table's own aspect, wider than the window's frame (which adds the HUD
    # strip and the footer above and below it) at the same height.
    _, with_hud = frames(table, render_height=400)
    _, alone = frames(table, render_height=400, hud=False)
    assert alone.shape[0] == with_hud.shape[0] == 400
    assert alone.shape[1] > with_hud.shape[1]


def hud_background(frame):
    """Which pixels have the HUD strip's and footer's background (renderer.cpp kHudBg)."""
    return np.all(np.abs(frame.astype(int) - HUD_BG) <= 2, axis=2)


@pytest.mark.parametrize("table", ["single", "composite", "arcade"])
def test_the_hud_and_key_hint_strips_are_the_table_instead(table):
    _, with_hud = frames(table, render_height=480)
    _, alone = frames(table, render_height=480, hud=False)
    assert pinball.make(table).hud is True  # the default: the window's frame
    # At its natural width the window's frame has no letterbox: the HUD strip is its top
    # kHudHeight / (table height + margins + HUD + footer), the key footer its bottom.
    total = TABLE_HEIGHT + 2 * FIELD_MARGIN + HUD_HEIGHT + FOOTER_HEIGHT
    hud_rows = int(480 * HUD_HEIGHT / total)  # 36
    footer_rows = int(480 * FOOTER_HEIGHT / total)  # 13
    top = slice(2, hud_rows - 2)
    bottom = slice(480 - footer_rows + 2, 478)
    assert hud_background(with_hud[top]).mean() > 0.5
    assert hud_background(with_hud[bottom]).mean() > 0.5
    # In the table-only frame those rows are the table's top and bottom: no HUD, no key hints.
    assert hud_background(alone[top]).mean() < 0.05
    assert hud_background(alone[bottom]).mean() < 0.05
    w = min(with_hud.shape[1], alone.shape[1])
    for rows in (top, bottom):
        diff = np.abs(with_hud[rows, :w].astype(int) - alone[rows, :w].astype(int))
        assert diff.mean() > 3, rows
    # The table-only frame is the playfield, larger: the flippers take more pixels.
    def orange(f):
        return np.all(np.abs(f.astype(int) - FLIPPER_ORANGE) <= 3, axis=2).sum()
    assert orange(alone) > orange(with_hud) > 50


def test_hud_goes_with_pickle_and_deepcopy():
    env = pinball.make("composite", seed=2, render_width=100, render_height=150, hud=False)
    env.reset()
    env.step(1)
    want = env.render()
    for other in (copy.deepcopy(env), pickle.loads(pickle.dumps(env))):
        assert other.hud is False
        assert np.array_equal(other.render(), want)


def test_hud_must_be_a_bool():
    with pytest.raises(TypeError, match="hud must be a bool"):
        pinball.make("single", hud="no")
    with pytest.raises(TypeError, match="hud must be a bool"):
        pinball.make("single", hud=0)
    assert pinball.make("single", hud=np.bool_(False)).hud is False


def test_gymnasium_make_passes_hud_through():
    gym = pytest.importorskip("gymnasium")
    env = gym.make("pinball/Single-v0", render_mode="rgb_array", render_width=64,
                   render_height=64, hud=False)
    env.reset(seed=1)
    assert env.render().shape == (64, 64, 3)
    assert env.unwrapped.hud is False
