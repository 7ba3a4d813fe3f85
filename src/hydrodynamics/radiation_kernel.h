// The radiation impulse response (retardation function) of the Cummins equation
//   (M + A_inf) x'' + int_0^t K(t - s) x'(s) ds + C x = F(t)          (Cummins 1962)
//   K(t) = (2 / pi) int_0^inf B(omega) cos(omega t) d omega
//   A(omega) = A_inf - (1 / omega) int_0^inf K(t) sin(omega t) dt     (Ogilvie 1964)
// (PHYSICS.md section 5; Falnes, Ocean Waves and Oscillating Systems (2002) section 5.1).
//
// Quadrature: B(omega) is taken linear between the tabulated frequencies and linear from
// B(0) = 0 to the first one (radiation damping vanishes at omega -> 0 for a body in 3D);
// each segment's integral of (linear) x cos(omega t) is done in closed form (a Filon rule),
// so the result is exact for that interpolant at any t: no aliasing at large t, whatever the
// frequency step. Tail: B is taken as zero above the last tabulated frequency omega_N
// (truncation). If B falls off like omega^-n (n >= 2) above omega_N, the error in K is at
// most (2 / pi) B(omega_N) omega_N / (n - 1): `kernelTailBound` returns it for n = 3, an
// estimate to judge the data by, not a proven bound. The Ogilvie integral over t likewise
// takes K linear between its samples, from t = 0 to the kernel's duration T (K truncated
// after T: choose T where K has decayed).
#pragma once

#include <vector>

#include "src/hydrodynamics/bem_data.h"

namespace shipmotion {

// int_x0^xn f(x) cos(t x) dx (or sin) for f linear between the samples (x_i, f_i)
double integrateLinearTimesCos(const std::vector<double>& x, const std::vector<double>& f,
                               double t);
double integrateLinearTimesSin(const std::vector<double>& x, const std::vector<double>& f,
                               double t);

// K(t_k) for t_k = k dt, k = 0 .. n - 1, each a 6x6 matrix (element (i, j): force in i per
// velocity of j, N/(m/s)/s ...), n = floor(duration / dt) + 1.
struct RadiationKernel {
  double dt = 0.0;         // s
  std::vector<Matrix6> K;  // one per sample
  double duration() const { return dt * static_cast<double>(K.size() - 1); }
};

// duration (s) > 0, dt (s) > 0 with duration / dt <= 1e6.
RadiationKernel computeRadiationKernel(const BemData& data, double duration, double dt);
// K(t) at one time for one element (i, j)
double impulseResponse(const BemData& data, int i, int j, double t);
// the estimate (2 / pi) B(omega_N) omega_N / 2 of the truncation error (see above), 6x6
Matrix6 kernelTailBound(const BemData& data);

// A(omega) - A_inf = -(1 / omega) int_0^T K(t) sin(omega t) dt, omega > 0
Matrix6 ogilvieAddedMassDeficit(const RadiationKernel& kernel, double omega);

// A_inf: the file's when it has one; otherwise Ogilvie's relation solved for A_inf at each
// tabulated omega in [omega_min, omega_max] and averaged (least squares for a constant).
Matrix6 infiniteFrequencyAddedMass(const BemData& data, const RadiationKernel& kernel,
                                   double omega_min, double omega_max);

}  // namespace shipmotion
