#include "pinball/physics/table.hpp"

#include "pinball/core/hash.hpp"

namespace pinball {

std::uint64_t TableSpec::fingerprint() const {
  Hasher h;
  for (double x : {width, height, gravity, time_step, max_ball_time, jitter, rest_speed, hit_speed,
                   ball_radius, stuck_time, stuck_distance, drain_y, control.x0, control.y0,
                   control.x1, control.y1, decision_interval}) {
    h.add(x);
  }
  for (const auto& w : walls) {
    for (const auto& p : w.points) h.add(p.x()), h.add(p.y());
    h.add(w.restitution), h.add(w.thickness), h.add(static_cast<std::uint64_t>(w.one_way));
  }
  for (const auto& a : arcs) {
    for (double x :
         {a.centre.x(), a.centre.y(), a.radius, a.start, a.end, a.restitution, a.thickness}) {
      h.add(x);
    }
  }
  for (const auto& o : obstacles) {
    for (double x : {o.centre.x(), o.centre.y(), o.radius, o.restitution, o.kick}) h.add(x);
    h.add(static_cast<std::uint64_t>(o.points));
    h.add(o.group);
  }
  for (const auto& f : flippers) {
    h.add(f.side);
    for (double x : {f.pivot.x(), f.pivot.y(), f.length, f.base_radius, f.tip_radius, f.rest_angle,
                     f.up_angle, f.omega, f.restitution}) {
      h.add(x);
    }
  }
  for (double x : {launcher.position.x(), launcher.position.y(), launcher.direction, launcher.speed,
                   launcher.random}) {
    h.add(x);
  }
  for (const auto& b : bonuses) h.add(b.group), h.add(static_cast<std::uint64_t>(b.points));
  return h.value();
}

}  // namespace pinball
