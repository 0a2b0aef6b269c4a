#pragma once

namespace emtrust {

// The χ² distribution with `dof` degrees of freedom (1 ≤ dof ≤ 12): P(X ≤ x), through the
// regularised lower incomplete gamma function P(dof/2, x/2) by its recurrence from P(1/2) (erf)
// or P(1) (1 − e^(−y)).
double ChiSquareCdf(int dof, double x);

// The x with ChiSquareCdf(dof, x) = probability (0 < probability < 1), by bisection to 1e-12
// relative: what a test at false-rejection rate α compares against, with probability 1 − α.
double ChiSquareQuantile(int dof, double probability);

}  // namespace emtrust
