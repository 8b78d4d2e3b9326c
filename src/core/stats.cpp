#include "pinball/core/stats.hpp"

#include <algorithm>
#include <cmath>

namespace pinball {

void RunningStats::add(double x) {
  ++n_;
  const double d = x - mean_;
  mean_ += d / static_cast<double>(n_);
  m2_ += d * (x - mean_);
}

double RunningStats::stddev() const {
  return n_ < 2 ? 0.0 : std::sqrt(m2_ / static_cast<double>(n_ - 1));
}

double RunningStats::ci95_half_width() const {
  if (n_ < 2) return 0.0;
  return student_t975(n_ - 1) * stddev() / std::sqrt(static_cast<double>(n_));
}

PairedDifference paired_difference(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  RunningStats sa, sb, d;
  for (std::size_t i = 0; i < n; ++i) {
    sa.add(a[i]);
    sb.add(b[i]);
    d.add(a[i] - b[i]);
  }
  PairedDifference p;
  p.n = static_cast<std::int64_t>(n);
  p.mean_a = sa.mean();
  p.mean_b = sb.mean();
  p.mean_diff = d.mean();
  p.sd_diff = d.stddev();
  p.has_ci = n >= 2;
  p.ci95_half_width = d.ci95_half_width();
  return p;
}

double student_t975(std::int64_t dof) {
  // Table for small dof; beyond 30 the Cornish-Fisher expansion around the normal quantile
  // is accurate to better than 1e-4.
  static constexpr double kTable[] = {0,     12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365,
                                      2.306, 2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
                                      2.120, 2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069,
                                      2.064, 2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) dof = 1;
  if (dof <= 30) return kTable[dof];
  const double z = 1.959963984540054;
  const double n = static_cast<double>(dof);
  const double z3 = z * z * z, z5 = z3 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n);
}

}  // namespace pinball
