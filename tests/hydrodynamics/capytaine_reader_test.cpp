// ctest-labels: unit
#include "src/hydrodynamics/capytaine_reader.h"

#include <netcdf.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/deliberate_skip.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

const std::string kSphereDir = SHIPMOTION_SOURCE_DIR "/../shared/reference/bem/capytaine-sphere";

// A small Capytaine-shaped file made by the test: two bodies "a" and "b" (12 dofs), three
// frequencies, one heading; A_ij = 1000 i + 10 j + omega, B_ij = -(...) in dof order, so
// that every element says where it came from. What each case breaks is set by `defect`.
enum class Defect { kNone, kMissingDamping, kNaN, kNotIncreasing };

void check(int status) { ASSERT_EQ(status, NC_NOERR) << nc_strerror(status); }

std::string writeSmallFile(const std::string& name, Defect defect) {
  const std::string path = (testing::testTempRoot() / name).string();
  int nc = 0;
  check(nc_create(path.c_str(), NC_CLOBBER | NC_64BIT_OFFSET, &nc));
  int d_omega, d_rad, d_inf, d_str, d_dir, d_cplx, d_two;
  check(nc_def_dim(nc, "omega", 3, &d_omega));
  check(nc_def_dim(nc, "radiating_dof", 12, &d_rad));
  check(nc_def_dim(nc, "influenced_dof", 12, &d_inf));
  check(nc_def_dim(nc, "string8", 8, &d_str));
  check(nc_def_dim(nc, "wave_direction", 1, &d_dir));
  check(nc_def_dim(nc, "complex", 2, &d_cplx));
  check(nc_def_dim(nc, "string2", 2, &d_two));
  int v_omega, v_rad, v_inf, v_a, v_b, v_dif, v_fk, v_dir, v_rho, v_g, v_h, v_c, v_cplx;
  check(nc_def_var(nc, "omega", NC_DOUBLE, 1, &d_omega, &v_omega));
  int dims_rad[2] = {d_rad, d_str};
  int dims_inf[2] = {d_inf, d_str};
  check(nc_def_var(nc, "radiating_dof", NC_CHAR, 2, dims_rad, &v_rad));
  check(nc_def_var(nc, "influenced_dof", NC_CHAR, 2, dims_inf, &v_inf));
  int dims_m[3] = {d_omega, d_rad, d_inf};
  check(nc_def_var(nc, "added_mass", NC_DOUBLE, 3, dims_m, &v_a));
  if (defect != Defect::kMissingDamping)
    check(nc_def_var(nc, "radiation_damping", NC_DOUBLE, 3, dims_m, &v_b));
  // stored in another dimension order than Capytaine's: the reader goes by names
  int dims_f[4] = {d_omega, d_inf, d_dir, d_cplx};
  check(nc_def_var(nc, "diffraction_force", NC_DOUBLE, 4, dims_f, &v_dif));
  check(nc_def_var(nc, "Froude_Krylov_force", NC_DOUBLE, 4, dims_f, &v_fk));
  check(nc_def_var(nc, "wave_direction", NC_DOUBLE, 1, &d_dir, &v_dir));
  check(nc_def_var(nc, "rho", NC_DOUBLE, 0, nullptr, &v_rho));
  check(nc_def_var(nc, "g", NC_DOUBLE, 0, nullptr, &v_g));
  check(nc_def_var(nc, "water_depth", NC_DOUBLE, 0, nullptr, &v_h));
  int dims_c[2] = {d_cplx, d_two};
  check(nc_def_var(nc, "complex", NC_CHAR, 2, dims_c, &v_cplx));
  int d_three;
  check(nc_def_dim(nc, "point", 3, &d_three));
  check(nc_def_var(nc, "rotation_center", NC_DOUBLE, 1, &d_three, &v_c));
  check(nc_enddef(nc));

  std::vector<double> omega = {0.5, 1.0, 1.5};
  if (defect == Defect::kNotIncreasing) omega = {0.5, 1.5, 1.0};
  check(nc_put_var_double(nc, v_omega, omega.data()));
  const char* dofs[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  std::string names(12 * 8, '\0');
  for (int b = 0; b < 2; ++b)
    for (int d = 0; d < 6; ++d) {
      const std::string n = std::string(b == 0 ? "a" : "b") + "__" + dofs[d];
      names.replace(static_cast<std::size_t>((6 * b + d) * 8), n.size(), n);
    }
  check(nc_put_var_text(nc, v_rad, names.data()));
  check(nc_put_var_text(nc, v_inf, names.data()));
  std::vector<double> a(3 * 12 * 12);
  for (int w = 0; w < 3; ++w)
    for (int r = 0; r < 12; ++r)    // radiating (motion) dof j
      for (int i = 0; i < 12; ++i)  // influenced (force) dof i
        a[static_cast<std::size_t>((w * 12 + r) * 12 + i)] = 1000.0 * i + 10.0 * r + omega[w];
  if (defect == Defect::kNaN) a[5] = NAN;
  check(nc_put_var_double(nc, v_a, a.data()));
  if (defect != Defect::kMissingDamping) {
    for (auto& x : a) x = -x;
    check(nc_put_var_double(nc, v_b, a.data()));
  }
  std::vector<double> f(3 * 12 * 2);
  for (int w = 0; w < 3; ++w)
    for (int i = 0; i < 12; ++i) {
      f[static_cast<std::size_t>((w * 12 + i) * 2 + 0)] = 100.0 * i + w;  // re
      f[static_cast<std::size_t>((w * 12 + i) * 2 + 1)] = -1.0 * i;       // im
    }
  check(nc_put_var_double(nc, v_dif, f.data()));
  for (auto& x : f) x *= 2.0;
  check(nc_put_var_double(nc, v_fk, f.data()));
  const double zero = 0.0, rho = 1025.0, g = 9.81, depth = INFINITY;
  const double centre[3] = {1.0, 2.0, -3.0};
  check(nc_put_var_double(nc, v_dir, &zero));
  check(nc_put_var_double(nc, v_rho, &rho));
  check(nc_put_var_double(nc, v_g, &g));
  check(nc_put_var_double(nc, v_h, &depth));
  check(nc_put_var_double(nc, v_c, centre));
  check(nc_put_var_text(nc, v_cplx, "reim"));
  check(nc_close(nc));
  return path;
}

std::string readError(const std::string& path, const CapytaineReadOptions& options = {}) {
  try {
    readCapytaine(path, options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(CapytaineReader, PicksTheNamedBodyAndDropsTheCouplingWithAWarning) {
  const std::string path = writeSmallFile("two_bodies.nc", Defect::kNone);
  CapytaineReadOptions options;
  options.body.name = "b";
  const BemData data = readCapytaine(path, options);
  EXPECT_EQ(data.body_name, "b");
  ASSERT_EQ(data.omega.size(), 3u);
  EXPECT_EQ(data.water_density, 1025.0);
  EXPECT_TRUE(std::isinf(data.water_depth));
  EXPECT_EQ(data.reference_point, Vector3(1.0, 2.0, -3.0));
  // element (i, j) = force in dof i of body b (file index 6 + i) due to motion j (6 + j)
  EXPECT_EQ(data.added_mass[1](2, 4), 1000.0 * 8 + 10.0 * 10 + 1.0);
  EXPECT_EQ(data.radiation_damping[2](5, 0), -(1000.0 * 11 + 10.0 * 6 + 1.5));
  EXPECT_EQ(data.diffraction[0][1](3), std::complex<double>(100.0 * 9 + 1, -9.0));
  EXPECT_EQ(data.excitation[0][1](3), std::complex<double>(3 * (100.0 * 9 + 1), -27.0));
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_NE(data.warnings[0].find("coupling to the other bodies is dropped"), std::string::npos);

  options.body.name.clear();
  options.body.index = 1;
  EXPECT_EQ(readCapytaine(path, options).body_name, "a");
  EXPECT_EQ(readCapytaine(path, options).added_mass[0](2, 4), 1000.0 * 2 + 10.0 * 4 + 0.5);
}

TEST(CapytaineReader, UnknownBodyNamesTheBodiesInTheFile) {
  const std::string path = writeSmallFile("bodies.nc", Defect::kNone);
  CapytaineReadOptions options;
  options.body.name = "c";
  const std::string message = readError(path, options);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("no body named \"c\"; bodies: a, b"), std::string::npos) << message;
  options.body.name.clear();
  options.body.index = 3;
  EXPECT_NE(readError(path, options).find("body index 3 is outside 1..2"), std::string::npos);
}

TEST(CapytaineReader, MissingVariableNamesFileAndVariable) {
  const std::string path = writeSmallFile("missing.nc", Defect::kMissingDamping);
  EXPECT_EQ(readError(path), path + ": radiation_damping: variable missing");
}

TEST(CapytaineReader, NaNNamesFileAndVariable) {
  const std::string path = writeSmallFile("nan.nc", Defect::kNaN);
  const std::string message = readError(path);
  EXPECT_EQ(message.rfind(path + ": added_mass: not a finite number at frequency index 0", 0), 0u)
      << message;
}

TEST(CapytaineReader, FrequenciesNotIncreasingNamesFileAndVariable) {
  const std::string path = writeSmallFile("order.nc", Defect::kNotIncreasing);
  const std::string message = readError(path);
  EXPECT_EQ(message.rfind(path + ": omega: frequencies not strictly increasing", 0), 0u) << message;
}

TEST(CapytaineReader, TruncatedOrMalformedFileIsAClearError) {
  const std::string good = writeSmallFile("whole.nc", Defect::kNone);
  const std::string cut = (testing::testTempRoot() / "cut.nc").string();
  std::filesystem::copy_file(good, cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, std::filesystem::file_size(good) / 2);
  const std::string message = readError(cut);
  EXPECT_EQ(message.rfind(cut + ": ", 0), 0u) << message;
  EXPECT_NE(message, "no error");

  const std::string text = (testing::testTempRoot() / "text.nc").string();
  std::ofstream(text) << "not a netCDF file\n";
  EXPECT_EQ(readError(text).rfind(text + ": cannot be read as netCDF", 0), 0u) << readError(text);
  EXPECT_EQ(readError("/nonexistent/x.nc").rfind("/nonexistent/x.nc: cannot be read", 0), 0u);
}

TEST(CapytaineReader, WithoutRotationCentreAReferencePointIsRequired) {
  if (!std::filesystem::exists(kSphereDir)) {
    SHIPMOTION_SKIP() << kSphereDir << " is absent";
  }
  const std::string path = kSphereDir + "/sphere_hydrodynamics.nc";
  EXPECT_NE(readError(path).find("rotation_center: variable missing"), std::string::npos);
}

// The sphere (radius 5 m, centre on the free surface; SOURCES.md): what the file says, and
// the phase convention. Long waves lift the body with the water: a freely floating body
// (M = rho V) follows them, RAO -> 1, so X3 -> C33 - omega^2 (M + A33) - i omega B33 in the
// e^(-i omega t) form (X3 = (C33 - omega^2 (M + A33) - i omega B33) * 1 from the equation of
// motion with radiation force (omega^2 A + i omega B) xi). Im X3 < 0 with |Im X3| = omega
// B33 tells e^(-i omega t) from e^(+i omega t) (which gives Im X3 > 0); corrections are
// O((k r)^2) = 3e-4 at omega = 0.12 rad/s. C33 = rho g pi r^2 of the exact waterplane is
// 770,475 N/m; the file's mesh gives 769,966 (its waterline polygon).
TEST(CapytaineReader, SphereLongWaveHeaveExcitationFollowsTheWaveWithCapytainesPhase) {
  if (!std::filesystem::exists(kSphereDir)) {
    SHIPMOTION_SKIP() << kSphereDir << " is absent";
  }
  CapytaineReadOptions options;
  options.reference_point = Vector3(0.0, 0.0, -2.0);
  const BemData data = readCapytaine(kSphereDir + "/sphere_hydrodynamics.nc", options);
  EXPECT_EQ(data.body_name, "floating_sphere");
  // Capytaine did not solve 0.02, 0.04, 0.06 rad/s (NaN): dropped with a warning
  ASSERT_EQ(data.omega.size(), 417u);
  EXPECT_DOUBLE_EQ(data.omega.front(), 0.08);
  EXPECT_DOUBLE_EQ(data.omega.back(), 8.4);
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_NE(data.warnings[0].find("omega = 0.02, 0.04, 0.06 rad/s"), std::string::npos)
      << data.warnings[0];
  EXPECT_EQ(data.water_density, 1000.0);
  EXPECT_EQ(data.gravity, 9.81);
  EXPECT_EQ(data.water_depth, 50.0);
  ASSERT_TRUE(data.hydrostatic_stiffness.has_value());
  const double c33 = (*data.hydrostatic_stiffness)(2, 2);
  EXPECT_NEAR(c33, 1000.0 * 9.81 * kPi * 25.0, 0.001 * c33);  // mesh waterline within 0.1 %
  const double mass = 1000.0 * 261.364;  // rho V, V from Hydrostatics.dat (the mesh)
  for (std::size_t i : {2u, 4u, 7u}) {   // omega = 0.12, 0.16, 0.22 rad/s
    const double w = data.omega[i];
    const std::complex<double> x3 = data.excitation[0][i](2);
    const double b33 = data.radiation_damping[i](2, 2);
    const double a33 = data.added_mass[i](2, 2);
    EXPECT_NEAR(x3.real(), c33 - w * w * (mass + a33), 0.002 * c33) << "omega " << w;
    EXPECT_LT(x3.imag(), 0.0) << "omega " << w;
    EXPECT_NEAR(x3.imag(), -w * b33, 0.002 * w * b33) << "omega " << w;
  }
  // excitation is Froude-Krylov + diffraction; FK alone also tends to C33 a
  EXPECT_NEAR(std::abs(data.froude_krylov[0][0](2)), c33, 0.01 * c33);
  // radiation damping is positive (energy leaves)
  for (std::size_t i = 0; i < data.omega.size(); ++i)
    EXPECT_GE(data.radiation_damping[i](2, 2), 0.0);
}

}  // namespace
}  // namespace shipmotion
