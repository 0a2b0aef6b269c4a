#include "Core/Tracking/ChiSquare.h"

#include <cmath>

namespace emtrust {

double ChiSquareCdf(int dof, double x) {
  if (!(x > 0.0)) return 0.0;
  const double y = 0.5 * x;
  // P(s + 1, y) = P(s, y) − y^s e^(−y) / Γ(s + 1).
  double s = dof % 2 == 1 ? 0.5 : 1.0;
  double p = dof % 2 == 1 ? std::erf(std::sqrt(y)) : 1.0 - std::exp(-y);
  for (; s < 0.5 * dof; s += 1.0) p -= std::exp(s * std::log(y) - y - std::lgamma(s + 1.0));
  return p;
}

double ChiSquareQuantile(int dof, double probability) {
  double low = 0.0, high = 1.0;
  while (ChiSquareCdf(dof, high) < probability) high *= 2.0;
  while (high - low > 1e-12 * high) {
    const double middle = 0.5 * (low + high);
    (ChiSquareCdf(dof, middle) < probability ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

}  // namespace emtrust
