// WAMIT's numeric output files (WAMIT User Manual v7, section 4.2 "numeric output files"):
//   .1    PER I J Abar(I,J) Bbar(I,J)          added mass and damping; PER = -1 is the
//                                              infinite period (omega = 0) and PER = 0 the
//                                              zero period (omega = infinity): A only
//   .3/.2 PER BETA I Mod Pha Re Im             diffraction (.3) or Haskind (.2) excitation
//   .hst  I J Cbar(I,J)                        hydrostatic restoring
// made dimensional with ULEN = L, rho and g (PHYSICS.md section 5):
//   A = rho L^k Abar, B = rho L^k omega Bbar, k = 3, 4, 5 for (trans, trans), (trans, rot)
//   and (rot, rot); X = rho g L^m Xbar, m = 2 for forces, 3 for moments; C = rho g L^n Cbar,
//   n = 2, 3, 4 likewise. WAMIT's time factor is e^(+i omega t): X is conjugated to
//   shipmotion's e^(-i omega t) (bem_data.h). Modes 6 (b - 1) + 1 .. 6 b belong to body b.
// Numeric files carry neither rho, g nor ULEN: they are given (rho and g are the
// scenario's water). The .pot file beside them, when present, names the bodies (their .gdf
// files without the extension) and gives each body's origin XBODY, the reference point.
#pragma once

#include <string>

#include "src/hydrodynamics/bem_data.h"

namespace shipmotion {

struct WamitReadOptions {
  BemBodySelector body;
  double water_density = kDefaultWaterDensity;  // kg/m^3
  double gravity = kDefaultGravity;             // m/s^2
  double ulen = 1.0;                            // m, WAMIT's length scale ULEN
  double water_depth = INFINITY;                // m (the numeric files do not say)
};

// path: the .1 file, or the files' common stem (rm3 for rm3.1, rm3.3, rm3.hst). The .3
// file is used when present, else the .2; .hst when present. throws std::invalid_argument
// "FILE:LINE: what is wrong" for a malformed or truncated line, a NaN, periods that do not
// give strictly increasing frequencies, an incomplete table or an unknown body.
BemData readWamit(const std::string& path, const WamitReadOptions& options);

}  // namespace shipmotion
