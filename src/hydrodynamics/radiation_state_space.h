// A state-space realisation of the radiation impulse response, K_ij(t) ~ C e^(A t) B, so
// that the convolution int_0^t K(t - s) x'(s) ds becomes y = C z with z' = A z + B x'
// (Kristiansen, Egeland and Fossen 2005; WEC-Sim and SEA-Stack fit it the same way).
//
// Fit, per element (i, j) of K: (1) poles by the eigensystem realisation algorithm (ERA,
// Kung 1978): the Hankel matrix of 2m samples of K spanning the kernel's duration, its SVD
// truncated to order r, A_d = S^(-1/2) U^T H_1 V S^(-1/2), poles s = log(lambda) / dT;
// (2) stable by construction: a pole with Re s >= 0 is mirrored into the left half plane;
// (3) residues by linear least squares on every sample of K with the poles fixed. The order
// r grows from 1 until max_t |K_fit - K| <= tolerance max_t |K| (the stated tolerance),
// else the fit fails (std::runtime_error naming the element, the order and the error).
// Real realisation: a real pole sigma is one state (A = sigma, B = 1, C = c); a pair
// sigma +- i omega is two, A = [sigma omega; -omega sigma], B = [1; 0], C = [c1 c2], giving
// c1 e^(sigma t) cos(omega t) - c2 e^(sigma t) sin(omega t).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "src/hydrodynamics/radiation_kernel.h"

namespace shipmotion {

struct StateSpaceFitOptions {
  double tolerance = 0.005;  // max |K_fit - K| / max |K| over the kernel's samples, > 0
  int max_order = 24;        // states per element, >= 1
  int hankel_size = 60;      // m, rows and columns of the Hankel matrix, >= 2
};

struct ScalarStateSpace {
  Eigen::MatrixXd A;            // r x r, eigenvalues in the left half plane
  Eigen::VectorXd B;            // r
  Eigen::RowVectorXd C;         // r
  double relative_error = 0.0;  // max |K_fit - K| / max |K| achieved
  // C e^(A t) B
  double evaluate(double t) const;
  int order() const { return static_cast<int>(A.rows()); }
};

// K sampled at k dt, k = 0 .. n - 1 (n >= 4)
ScalarStateSpace fitScalarStateSpace(const std::vector<double>& K, double dt,
                                     const StateSpaceFitOptions& options);

struct RadiationStateSpace {
  struct Element {
    int i = 0;  // force dof
    int j = 0;  // velocity dof
    ScalarStateSpace fit;
  };
  std::vector<Element> elements;  // the non-zero elements of K
  int order() const;              // total states
};

RadiationStateSpace fitRadiationStateSpace(const RadiationKernel& kernel,
                                           const StateSpaceFitOptions& options);

}  // namespace shipmotion
