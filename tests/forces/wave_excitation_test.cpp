// ctest-labels: analytic
// Linear BEM excitation against the wave field's own elevation: for a real coefficient X
// the load is X zeta_O(t), for an imaginary one i Y it is -Y zeta_O(t + T/4) (e^(-i w t):
// Re(i Y c e^(-i w t)) = -Y Im(c e^(-i w t)) = -Y zeta(t + T/4)), zeta_O the elevation at
// the BEM origin O wherever the hull is; and the sphere's long-wave heave excitation tends
// to C33 zeta in phase with the elevation (the convention check of issue 13).
#include "forces/wave_excitation.h"

#include <cmath>
#include <complex>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "src/hydrodynamics/capytaine_reader.h"
#include "tests/support/deliberate_skip.h"

namespace shipmotion {
namespace {

std::shared_ptr<BemData> constantExcitation(const std::complex<double>& X3) {
  auto data = std::make_shared<BemData>();
  data->omega = {0.2, 2.0};
  data->headings = {0.0, kPi};
  data->excitation.assign(2, std::vector<ComplexVector6>(2, ComplexVector6::Zero()));
  for (auto& per_heading : data->excitation)
    for (auto& x : per_heading) x(kHeave) = X3;
  data->diffraction = data->excitation;
  return data;
}

HullMotion poseAt(const Vector3& p_WBo, double t) {
  HullMotion motion;
  motion.p_WBo = p_WBo;
  motion.time = t;
  return motion;
}

TEST(LinearWaveExcitation, RealAndImaginaryCoefficientsFollowTheElevationAtTheOrigin) {
  RegularWave wave;
  wave.amplitude = 0.7;
  wave.period = 7.0;
  wave.heading = degToRad(30.0);
  wave.phase = 0.4;
  auto field = std::make_shared<WaveField>(makeRegularWaveField(wave));
  const Vector3 p_BO(2.0, -1.0, 4.0), p_WBo(13.0, 5.0, -4.0);
  const Vector3 p_WO = p_WBo + p_BO;
  const LinearWaveExcitationLoad real_load(constantExcitation({3.0e5, 0.0}), field,
                                           ExcitationPart::kTotal, p_BO);
  const LinearWaveExcitationLoad imag_load(constantExcitation({0.0, 2.0e5}), field,
                                           ExcitationPart::kDiffraction, p_BO);
  for (double t : {0.0, 1.3, 4.4, 11.0}) {
    const double zeta = field->calcElevation(p_WO.x(), p_WO.y(), t);
    const double zeta_quarter = field->calcElevation(p_WO.x(), p_WO.y(), t + 7.0 / 4.0);
    // round-off of sums of order 3e5 x 0.7
    EXPECT_NEAR(real_load.calcLoad(poseAt(p_WBo, t))(kHeave), 3.0e5 * zeta, 1e-6);
    EXPECT_NEAR(imag_load.calcLoad(poseAt(p_WBo, t))(kHeave), -2.0e5 * zeta_quarter, 1e-6);
    EXPECT_EQ(real_load.calcLoad(poseAt(p_WBo, t))(kSurge), 0.0);
  }
}

TEST(LinearWaveExcitation, SphereLongWaveHeaveTendsToTheHydrostaticForceInPhase) {
  const std::string file =
      SHIPMOTION_SOURCE_DIR "/../shared/reference/bem/capytaine-sphere/sphere_hydrodynamics.nc";
  if (!std::filesystem::exists(file)) SHIPMOTION_SKIP() << file << " is absent";
  CapytaineReadOptions options;
  options.reference_point = Vector3(0.0, 0.0, -2.0);
  auto data = std::make_shared<BemData>(readCapytaine(file, options));
  RegularWave wave;
  wave.amplitude = 1.0;
  wave.period = 60.0;  // omega = 0.105 rad/s, k R = 0.006
  wave.heading = 0.0;
  auto field = std::make_shared<WaveField>(makeRegularWaveField(wave, 50.0));
  const LinearWaveExcitationLoad load(data, field, ExcitationPart::kTotal, Vector3(0, 0, 5));
  const double C33 = 1000.0 * 9.81 * kPi * 25.0;  // rho g pi R^2
  // at the crest (t = 0) the full force, at the zero crossing (T/4) almost none: long-wave
  // limit X3 = C33 - w^2 (M + A33) - i w B33, within 1 % of C33 at w = 0.105 rad/s
  EXPECT_NEAR(load.calcLoad(poseAt(Vector3(0, 0, -5), 0.0))(kHeave), C33, 0.01 * C33);
  EXPECT_NEAR(load.calcLoad(poseAt(Vector3(0, 0, -5), 15.0))(kHeave), 0.0, 0.01 * C33);
}

}  // namespace
}  // namespace shipmotion
