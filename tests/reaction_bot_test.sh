#!/bin/sh
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# tools/reaction_bot.cpp, the person stand-in of docs/results.md: whole games on arcade are 3
# balls or more (extra balls add to them) and score, one-ball games are one ball each, and the
# same seed gives the same line.
set -eu
bot=$1
tables=$2
a=$("$bot" "$tables/arcade.toml" 40 7 10 0.15 0.25 0.45 1)
b=$("$bot" "$tables/arcade.toml" 40 7 10 0.15 0.25 0.45 1)
echo "$a"
[ "$a" = "$b" ] || { echo "FAIL: the same seed gave two lines:"; echo "$b"; exit 1; }
per_game=$(echo "$a" | sed -n 's/.*mean score per game \([0-9.]*\).*/\1/p')
balls=$(echo "$a" | sed -n 's/.*, \([0-9.]*\) balls per game.*/\1/p')
[ -n "$per_game" ] && [ -n "$balls" ] || { echo "FAIL: no figures in the line"; exit 1; }
awk -v g="$per_game" -v b="$balls" 'BEGIN { exit !(g > 0 && b >= 3.0) }' ||
  { echo "FAIL: $per_game a game over $balls balls"; exit 1; }
one=$("$bot" "$tables/arcade.toml" 40 7)
echo "$one"
echo "$one" | grep -q ": 40 balls, .*mean score per ball [1-9]" ||
  { echo "FAIL: one-ball games"; exit 1; }
echo "ok"
