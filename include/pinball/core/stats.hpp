#pragma once
// Small statistics: running mean/variance (Welford) and a 95% confidence interval.
#include <cstdint>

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

// Two-sided 97.5% quantile of Student's t with `dof` degrees of freedom (dof >= 1).
double student_t975(std::int64_t dof);

}  // namespace pinball
