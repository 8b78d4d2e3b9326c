// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// The renderer's effects of the nudge and the tilt (private to src/view): the table's shake
// in whole pixels, and the tilt bob's panel (a plumb bob swinging in its ring, with WARNING,
// DANGER or TILT under it), drawn over the playfield.
#include <cairo.h>

#include <vector>

#include "pinball/view/draw_types.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/session.hpp"

namespace pinball::view::effects {

// The playfield's displacement now, whole pixels (x right, y down), from Session::shake().
struct Shift {
  int x = 0, y = 0;
  bool none() const { return x == 0 && y == 0; }
};
Shift shake_pixels(const Layout& l, const Session& s);

// Whether the tilt bob's panel shows, and the box it covers (the renderer's damage).
bool tilt_bob_showing(const Session& s);
PixelBox tilt_bob_box(const Layout& l, const TableSpec& t);
// The panel: the bob at Session::tilt_bob_angle(), its ring, and the warning's word (logged
// as "tilt").
void draw_tilt_bob(cairo_t* cr, const Layout& l, const Session& s, std::vector<DrawnText>* log);

}  // namespace pinball::view::effects
