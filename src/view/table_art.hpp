// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The pinball authors
#pragma once
// Playfield art for the tables made for people (tables/arcade.toml): a painted playfield,
// chrome rails, slingshots, pop bumpers, drop targets, rollover buttons with their labels,
// lamps (inserts), the shooter lane with its plunger and an apron. The paper's tables, which
// have none of these toys, keep their plain drawing (renderer.cpp).
//
// The art has two halves: draw_static() paints everything that never changes into the
// renderer's static layer (lamps off, targets down, bumpers unlit), and the "parts" are the
// things that change, each with a fixed pixel box and a small integer state (lit, blink
// phase, flash level, standing, plunger pull). A part's drawing depends on its state alone, so
// the renderer redraws a part only when its state changed or something else damaged its box,
// and incremental drawing stays equal to a full redraw. table_art.cpp holds the parts and their
// states, table_art_static.cpp the static passes, table_art_parts.cpp the parts' drawing.
#include <cairo.h>

#include <cstdint>
#include <string>
#include <vector>

#include "lamp_roles.hpp"
#include "paint.hpp"
#include "pinball/view/draw_types.hpp"
#include "pinball/view/layout.hpp"
#include "pinball/view/session.hpp"

namespace pinball::view {

// Where the renderer writes on the table, as fractions of the table's height: the launch /
// game-over prompt (and the bonus count), big messages, small messages.
struct TextZones {
  double prompt_y = 0.36, big_y = 0.42, small_y = 0.86;
};

class TableArt {
 public:
  // A table with any toy (a kicker, drop target, rollover or lamp) gets the art.
  static bool wanted(const TableSpec& t);
  // `cr` is used to measure text only.
  TableArt(const Session& s, const Layout& l, cairo_t* cr);

  // Everything that never changes, under the moving parts; cairo's matrix is left as found.
  void draw_static(cairo_t* cr) const;

  // The apron's texts as draw_static() drew them (for the tests' layout checks, as the HUD's).
  const std::vector<DrawnText>& texts() const { return texts_; }

  // The parts that change.
  std::size_t parts() const { return parts_.size(); }
  const PixelBox& box(std::size_t i) const { return parts_[i].box; }
  // Each part's state now (out is resized to parts()).
  void states(const Session& s, std::vector<std::uint32_t>& out) const;
  // Draws part i as `state` shows it (model-space matrix expected).
  void draw_part(cairo_t* cr, std::size_t i, std::uint32_t state) const;

  // A table with a person's plunger ([launcher].min_speed < speed).
  bool has_plunger() const { return plunger_; }
  // Where the ball waiting in the lane is drawn: on the plunger's tip, pulled back with it.
  Vec2 waiting_ball(const Session& s) const;
  // How far (m) the plunger's full pull takes the waiting ball back.
  double plunger_travel() const { return plunger_ ? travel_ : 0; }
  // When (session wall time) a part next changes by itself (a blink) while nothing else moves;
  // a large number if never.
  double next_change(const Session& s) const;
  static TextZones zones();

 private:
  enum class Kind : std::uint8_t { kLamp, kRollover, kDrop, kSling, kBumper, kPlunger, kShot };
  struct Part {
    Kind kind = Kind::kLamp;
    int index = 0;  // lamp, rollover, drop target, wall or obstacle index; kShot: a ramp, or
                    // ramps + 2 orbit + end (0 entry, 1 exit) for an orbit's arrow
    int body = -1;  // the body whose flash it shows (slingshots, bumpers)
    PixelBox box;
  };
  struct Sling {
    int wall = -1;            // the kicking wall
    std::vector<Vec2> shape;  // the triangle (the kicking face and its frame), or empty
  };

  void init_kickers(const std::vector<Body>& bodies);
  void init_drops();
  void init_rollovers();
  void init_lamps(cairo_t* cr);
  void init_lane();
  // Ramps and orbits (table_art_shots.cpp).
  void init_shots();
  Vec2 ramp_arrow(int i, Vec2& dir) const;
  Vec2 orbit_arrow(int i, int end) const;
  std::uint32_t shot_state(const Session& s, int index) const;
  void paint_ramps(cairo_t* cr) const;
  void draw_shot(cairo_t* cr, int index, std::uint32_t state) const;
  double pull_state(const Session& s) const;
  void add_part(Kind kind, int index, int body, Vec2 lo, Vec2 hi, double margin_px = 3);
  std::uint32_t lamp_state(const Session& s, int i) const;
  // Static passes.
  void paint_field(cairo_t* cr) const;
  void paint_corners(cairo_t* cr) const;
  void paint_beds(cairo_t* cr) const;
  void paint_shooter_lane(cairo_t* cr) const;
  void paint_apron(cairo_t* cr) const;
  void paint_rails(cairo_t* cr) const;
  void paint_slings(cairo_t* cr) const;
  void paint_bumper(cairo_t* cr, const ObstacleSpec& o) const;
  void paint_post(cairo_t* cr, const ObstacleSpec& o) const;
  void paint_rollover(cairo_t* cr, int i) const;
  void paint_drop_slot(cairo_t* cr, int i) const;
  void paint_saucer(cairo_t* cr, const SaucerSpec& sc) const;
  void paint_spinner_frame(cairo_t* cr, const RolloverSpec& r) const;
  void paint_texts(cairo_t* cr) const;
  // A rollover's or drop target's insert, unlit (its label dim) or lit (its label dark on it).
  void paint_insert(cairo_t* cr, const Vec2& at, double radius, const std::string& text,
                    double size) const;
  void draw_lit_insert(cairo_t* cr, const Vec2& at, double radius, double glow_radius,
                       const std::string& text, double size) const;
  void paint_apron_texts(cairo_t* cr, double top, double left_end, double right_start) const;
  // Lamps and parts.
  void draw_lamp(cairo_t* cr, int i, bool lit) const;
  void draw_lamp_label(cairo_t* cr, int i, bool lit) const;
  void draw_rollover(cairo_t* cr, int i, std::uint32_t state) const;
  // A spinner's blade at drawn step `step` of its half turn (table_art_shapes.hpp).
  void draw_spinner_blade(cairo_t* cr, const RolloverSpec& r, int step) const;
  void draw_drop(cairo_t* cr, int i, std::uint32_t state) const;
  void draw_sling_face(cairo_t* cr, int i, double level) const;
  void draw_bumper_flash(cairo_t* cr, int i, std::uint32_t state) const;
  void draw_plunger(cairo_t* cr, double pull) const;
  void label(cairo_t* cr, const std::string& s, const Vec2& at, double size, const Rgb& c,
             bool bold = true, double alpha = 1) const;
  // `s` at `at` (table coordinates, vertically centred), logged into texts_ as `where` when
  // that is given. label() is the centred form.
  void text_at(cairo_t* cr, const std::string& s, const Vec2& at, double size, const Rgb& c,
               paint::Align align, double alpha, const char* where = nullptr,
               bool bold = true) const;
  mutable std::vector<DrawnText> texts_;  // draw_static's logged texts

  TableSpec t_;
  Layout l_;
  std::vector<Part> parts_;
  std::vector<Sling> slings_;
  std::vector<bool> sling_frame_;       // per wall: drawn by a slingshot, not as a rail
  std::vector<int> drop_number_;        // per drop target: 1-based within its bank
  std::vector<Vec2> drop_insert_;       // per drop target: its numbered insert
  std::vector<Rgb> lamp_colour_;        // per lamp
  std::vector<bool> lamp_label_below_;  // per lamp: the label does not fit inside
  // The apron's top (model y) and the drain's gap between the flipper tips (model x), set when
  // the apron is painted: a lamp label below them must fit in the gap (draw_lamp_label).
  mutable double apron_top_ = -1e9, apron_gap0_ = 0, apron_gap1_ = 0;
  LampRoles lamps_;  // what the lamps show (skill lanes, the ball saver, multipliers)
  bool plunger_ = false;
  double travel_ = 0;                 // plunger pull (m)
  double lane_x0_ = 0, lane_x1_ = 0;  // the shooter lane
};

}  // namespace pinball::view
