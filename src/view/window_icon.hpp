// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The window's icon, drawn with cairo as data/pinball.svg draws it (internal to src/view; no
// X11: the window sets the property).
#include <initializer_list>
#include <vector>

namespace pinball::view {

// _NET_WM_ICON's value: for each size, width, height, then width x height pixels as ARGB
// (alpha in the high byte, not premultiplied), one per CARDINAL; Xlib takes format-32 data as
// longs.
std::vector<long> icon_property(std::initializer_list<int> sizes);

}  // namespace pinball::view
