#pragma once
// Small statistics: running mean/variance (Welford) and a 95% confidence interval.
#include <cstdint>
#include <vector>

namespace pinball {

class RunningStats {
 public:
  void add(double x);
  std::int64_t count() const { return n_; }
  double mean() const { return n_ > 0 ? mean_ : 0.0; }
  // Sample standard deviation (n - 1 in the denominator); 0 when n < 2.
  double stddev() const;
  // Half width of the 95% confidence interval of the mean (Student t); 0 when n < 2.
  double ci95_half_width() const;

 private:
  std::int64_t n_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;
};

// The paired comparison of two players on the same balls: the per-ball difference a[i] - b[i],
// its mean, sample standard deviation and the 95% t interval of the mean difference (n - 1
// degrees of freedom). With n < 2 there is no interval (ci95_half_width = 0, has_ci false).
struct PairedDifference {
  std::int64_t n = 0;
  double mean_a = 0, mean_b = 0;
  double mean_diff = 0;        // mean of a[i] - b[i] (= mean_a - mean_b)
  double sd_diff = 0;          // sample standard deviation of the differences
  double ci95_half_width = 0;  // t(0.975, n - 1) sd_diff / sqrt(n)
  bool has_ci = false;         // n >= 2
  double low() const { return mean_diff - ci95_half_width; }
  double high() const { return mean_diff + ci95_half_width; }
  // The interval lies wholly above or below 0.
  bool excludes_zero() const { return has_ci && (low() > 0 || high() < 0); }
};
// Paired difference of the first min(a.size(), b.size()) pairs.
PairedDifference paired_difference(const std::vector<double>& a, const std::vector<double>& b);

// Two-sided 97.5% quantile of Student's t with `dof` degrees of freedom (dof >= 1).
double student_t975(std::int64_t dof);

}  // namespace pinball
