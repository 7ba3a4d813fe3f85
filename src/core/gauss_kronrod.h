// Adaptive Gauss-Kronrod (G7-K15) quadrature, the fallback of the analytical models when
// the integrand of paper eqs. (2)-(3) has no closed form (continuously varying mass).
// Nodes and weights of QUADPACK's qk15 (Piessens et al. 1983).
//
// Why not Boost.Math's gauss_kronrod (libboost-dev, checked with Boost 1.74 for issue 16):
// model A integrates twelve components at once (a(tau) and (t2 - tau) a(tau) of six axes,
// src/analytic/paper_model.cpp) from one evaluation of the right-hand side, each with its
// own absolute tolerance (rad/s and rad: units that a common norm would mix, and axes
// without load whose integral is zero). Boost's rule is scalar with a relative tolerance
// on the L1 norm only, so it needs one call per component; on model A's integrands the two
// agree to 1e-9 and Boost needs several times the evaluations
// (tests/core/gauss_kronrod_boost_test.cpp).
#pragma once

#include <functional>
#include <vector>

namespace shipmotion {

struct QuadratureResult {
  std::vector<double> value;  // K15 estimate of each component of int_a^b f
  std::vector<double> error;  // estimated absolute error of each component (|K15 - G7| per panel)
  int evaluations = 0;        // integrand calls
};

// vector integrand: f(t, out) writes `dimension` values to out.
using VectorIntegrand = std::function<void(double t, double* out)>;

// int_a^b f, bisecting the panel with the largest error until every component satisfies
// error <= max(abs_tol[i], rel_tol |value[i]|) or max_evaluations is reached (the result then
// carries the achieved error estimate). abs_tol has one entry per component.
QuadratureResult integrateAdaptive(const VectorIntegrand& f, int dimension, double a, double b,
                                   const std::vector<double>& abs_tol, double rel_tol,
                                   int max_evaluations = 200000);

// scalar convenience form.
QuadratureResult integrateAdaptive(const std::function<double(double)>& f, double a, double b,
                                   double abs_tol, double rel_tol, int max_evaluations = 200000);

// fixed rule on `panels` equal panels: the K15 value, and the embedded G7 value (an order-14
// rule, exact for degree 13) for convergence checks.
struct FixedRuleResult {
  double kronrod15 = 0.0;
  double gauss7 = 0.0;
};
FixedRuleResult integrateFixed(const std::function<double(double)>& f, double a, double b,
                               int panels);

}  // namespace shipmotion
