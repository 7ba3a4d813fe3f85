#include "src/simulation/merson_stepper.h"

#include <algorithm>
#include <cmath>

namespace shipmotion {

void MersonStepper::attempt(double t0, double h, const Eigen::VectorXd& y0,
                            const Eigen::VectorXd& f0, Eigen::VectorXd* y1,
                            Eigen::VectorXd* error) {
  const Eigen::VectorXd k2 = stage(t0 + h / 3, y0 + (h / 3) * f0);
  const Eigen::VectorXd k3 = stage(t0 + h / 3, y0 + (h / 6) * (f0 + k2));
  const Eigen::VectorXd k4 = stage(t0 + h / 2, y0 + (h / 8) * (f0 + 3 * k3));
  const Eigen::VectorXd y5 = y0 + (h / 2) * (f0 - 3 * k3 + 4 * k4);
  const Eigen::VectorXd k5 = stage(t0 + h, y5);
  *y1 = y0 + (h / 6) * (f0 + 4 * k4 + k5);
  *error = 0.2 * (*y1 - y5);
}

double MersonStepper::nextStep(double h, double norm) const {
  constexpr double kSafety = 0.9, kMinShrink = 0.1, kMaxGrow = 5.0;
  constexpr double kHysteresisLow = 0.9, kHysteresisHigh = 1.2;
  if (!std::isfinite(norm)) return kMinShrink * h;
  double next = norm == 0.0 ? kMaxGrow * h : kSafety * h * std::pow(1.0 / norm, 0.25);
  if (next > h && next < kHysteresisHigh * h) next = h;  // not worth a change
  if (next < h && norm <= 1.0) next = h;                 // accepted: kept
  next = std::clamp(next, kMinShrink * h, kMaxGrow * h);
  if (next < h) next = std::min(next, kHysteresisLow * h);
  return next;
}

}  // namespace shipmotion
