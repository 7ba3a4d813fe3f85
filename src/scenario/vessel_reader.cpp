// The scenario's vessel section: hull, mass, centre of gravity, inertia, added mass, damping.
#include "src/scenario/section_readers.h"

#include <cmath>
#include <filesystem>
#include <string>

#include <Eigen/Cholesky>

#include "src/core/output_files.h"
#include "src/scenario/input_checks.h"

namespace shipmotion::scenario_input {

namespace {

// the largest products of the dimensions the hydrostatics form (the volume L B D, the
// waterplane's second moments B L^3 / 12 and L B^3 / 12, the hull's inertia rho L B D L^2)
// must be finite numbers: a dimension that overflows them fails at its key.
void checkHullSize(const InputNode& node, const HullSpec& h) {
  const double L = h.length, B = h.beam, D = h.depth;
  const double rho = 2000.0;  // the densest water allowed (kg/m^3)
  const double products[] = {L * B * D, B * L * L * L, L * B * B * B, rho * L * B * D * L * L,
                             rho * L * B * D * (B * B + D * D)};
  for (double product : products) {
    if (std::isfinite(product)) continue;
    const char* key = L >= B && L >= D ? "length" : B >= D ? "beam" : "depth";
    node.child(key, "").fail(
        "the hull's volume, waterplane moments and inertia (up to rho L^3 B D = " +
        formatNumber(product) + ") must be finite numbers: the dimension is too large");
  }
}

HullSpec readHull(const InputNode& node) {
  node.requireMap("hull: {type: box|wigley|stl, ...}");
  HullSpec hull;
  const std::string type =
      node.child("type", "hull type").asChoice({"box", "wigley", "stl", "sphere"});
  if (type == "sphere") {
    node.checkKeys({"type", "radius", "resolution"});
    hull.type = HullSpec::Type::kSphere;
    hull.radius = rangedNumber(node, "radius", positive("m"));
    hull.length = hull.beam = hull.depth = 2.0 * hull.radius;
    if (const auto r = node.optionalChild("resolution"))
      hull.resolution = static_cast<int>(wholeNumber(*r, 0, 1000, " (default)"));
    checkHullSize(node, hull);
    return hull;
  }
  if (type == "stl") {
    node.checkKeys({"type", "file", "length"});
    hull.type = HullSpec::Type::kStl;
    const InputNode file = node.child("file", "STL file, relative to the scenario file");
    hull.file = resolvePath(node, file.asString());
    if (!std::filesystem::is_regular_file(hull.file)) file.fail("no such file: " + hull.file);
    // the resistance's length; 0: the waterline length from the mesh at the current pose
    hull.length = rangedNumberOr(node, "length", positive("m, waterline length"), 0.0);
    return hull;
  }
  if (type == "box") {
    node.checkKeys({"type", "length", "beam", "depth", "resolution"});
  } else {
    node.checkKeys({"type", "length", "beam", "depth", "draft", "resolution"});
    hull.type = HullSpec::Type::kWigley;
  }
  hull.length = rangedNumber(node, "length", positive("m"));
  hull.beam = rangedNumber(node, "beam", positive("m"));
  hull.depth = rangedNumber(node, "depth", positive("m, keel to deck"));
  if (hull.type == HullSpec::Type::kWigley) {
    const InputNode draft = node.child("draft", "design draft in m, > 0 and <= depth");
    hull.draft = checked(draft, {0.0, hull.depth, true, false, "m, at most the depth"});
  }
  if (const auto r = node.optionalChild("resolution"))
    hull.resolution = static_cast<int>(wholeNumber(*r, 0, 10000, " (default)"));
  checkHullSize(node, hull);
  return hull;
}

// box and Wigley hulls: G within the hull's length and beam, above the keel, below 3 x depth
void checkCentreOfGravity(const InputNode& g, const Vector3& p, const HullSpec& h) {
  if (h.type == HullSpec::Type::kStl) return;
  if (std::fabs(p.x()) > h.length / 2 || std::fabs(p.y()) > h.beam / 2 || p.z() < 0.0 ||
      p.z() > 3.0 * h.depth)
    g.fail("must lie within the hull's length and beam, above the keel and below 3 x depth");
}

Vector3 readRadiiOfGyration(const InputNode& radii) {
  const Vector3 r = radii.asVector3("[r_xx, r_yy, r_zz] m about G");
  radii.check(r.minCoeff() > 0.0, "radii of gyration must be > 0 (m)");
  radii.check(r[0] <= std::hypot(r[1], r[2]) && r[1] <= std::hypot(r[0], r[2]) &&
                  r[2] <= std::hypot(r[0], r[1]),
              "radii violate the triangle inequality r_xx^2 <= r_yy^2 + r_zz^2 (...)");
  return r;
}

// the inertia about G: given, from the radii of gyration, or estimated from the hull
Matrix3 readVesselInertia(const InputNode& node, double mass, const HullSpec& hull) {
  const bool has_radii = node.has("radii_of_gyration"), has_inertia = node.has("inertia");
  if (has_radii && has_inertia)
    node.child("inertia", "").fail("give either radii_of_gyration or inertia, not both");
  if (has_inertia) return readInertia(node.child("inertia", ""));
  Vector3 r;
  if (has_radii) {
    r = readRadiiOfGyration(node.child("radii_of_gyration", "[r_xx, r_yy, r_zz] in m"));
  } else {
    // common estimates: 0.35 B in roll, 0.25 L in pitch and yaw (STL: unknown, required)
    if (hull.type == HullSpec::Type::kStl)
      node.child("radii_of_gyration", "[r_xx, r_yy, r_zz] in m; required for an STL hull");
    r = {0.35 * hull.beam, 0.25 * hull.length, 0.25 * hull.length};
  }
  Matrix3 inertia = Matrix3::Zero();
  for (int i = 0; i < 3; ++i) inertia(i, i) = mass * r[i] * r[i];
  if (!inertia.allFinite()) {
    // blame the radii when given, else the hull's length behind the default radii
    const InputNode at = has_radii ? node.child("radii_of_gyration", "")
                                   : node.child("hull", "").child("length", "");
    at.fail("the inertia m r^2 = " + formatNumber(inertia.maxCoeff()) +
            " kg m^2 (m = " + formatNumber(mass) + " kg, r = " + formatNumber(r.maxCoeff()) +
            " m) is not a finite number" +
            (has_radii ? "" : "; the default radii are 0.35 B, 0.25 L, 0.25 L"));
  }
  return inertia;
}

Vector6 readDofMap(const InputNode& node, const std::string& unit) {
  node.requireMap("per degree of freedom: {surge, sway, heave, roll, pitch, yaw}");
  node.checkKeys(kDofNames);
  Vector6 out = Vector6::Zero();
  for (int i = 0; i < 6; ++i) out[i] = rangedNumberOr(node, kDofNames[i], nonNegative(unit), 0.0);
  return out;
}

DampingSpec readDamping(const InputNode& node) {
  node.requireMap("damping {linear, quadratic, roll_damping_ratio}");
  node.checkKeys({"linear", "quadratic", "roll_damping_ratio"});
  DampingSpec damping;
  if (const auto l = node.optionalChild("linear"))
    damping.linear = readDofMap(*l, "N s/m; N m s/rad for roll, pitch, yaw");
  if (const auto q = node.optionalChild("quadratic"))
    damping.quadratic = readDofMap(*q, "N s^2/m^2; N m s^2/rad^2 for roll, pitch, yaw");
  if (const auto z = node.optionalChild("roll_damping_ratio"))
    damping.roll_damping_ratio = checked(*z, {0.0, 1.0, false, true, "fraction of critical"});
  return damping;
}

}  // namespace

Matrix3 readInertia(const InputNode& node) {
  node.requireMap("inertia {xx, yy, zz, xy, xz, yz} in kg m^2");
  node.checkKeys({"xx", "yy", "zz", "xy", "xz", "yz"});
  Matrix3 I;
  I(0, 0) = rangedNumber(node, "xx", positive("kg m^2"));
  I(1, 1) = rangedNumber(node, "yy", positive("kg m^2"));
  I(2, 2) = rangedNumber(node, "zz", positive("kg m^2"));
  I(0, 1) = I(1, 0) = numberOr(node, "xy", 0.0);
  I(0, 2) = I(2, 0) = numberOr(node, "xz", 0.0);
  I(1, 2) = I(2, 1) = numberOr(node, "yz", 0.0);
  // a rigid body's principal moments obey the triangle inequality
  const double a = I(0, 0), b = I(1, 1), c = I(2, 2);
  const double slack = 1e-9 * (a + b + c);
  if (a > b + c + slack || b > a + c + slack || c > a + b + slack)
    node.fail("moments violate the triangle inequality (xx <= yy + zz, ...): not a rigid body");
  if (I.determinant() <= 0.0 || I.llt().info() != Eigen::Success)
    node.fail("inertia matrix must be positive definite");
  return I;
}

VesselSpec readVessel(const InputNode& node) {
  node.requireMap("vessel");
  node.checkKeys({"hull", "mass", "centre_of_gravity", "radii_of_gyration", "inertia", "added_mass",
                  "damping", "surge_form_factor", "hydrodynamics"});
  VesselSpec vessel;
  vessel.hull = readHull(node.child("hull", "hull: {type: box|wigley|stl, ...}"));
  vessel.mass = rangedNumber(node, "mass", positive("kg, lightship"));
  const InputNode g = node.child("centre_of_gravity", "[x, y, z] in m in B");
  vessel.centre_of_gravity = g.asVector3("[x forward of midship, y to port, z above keel] m");
  checkCentreOfGravity(g, vessel.centre_of_gravity, vessel.hull);
  vessel.inertia = readVesselInertia(node, vessel.mass, vessel.hull);
  if (const auto a = node.optionalChild("added_mass"))
    vessel.added_mass = readDofMap(*a, "kg for surge, sway, heave; kg m^2 for roll, pitch, yaw");
  if (const auto d = node.optionalChild("damping")) vessel.damping = readDamping(*d);
  if (const auto h = node.optionalChild("hydrodynamics")) {
    // with BEM data the added mass is A_inf from the file: a constant one as well would
    // count the water twice (README "vessel.hydrodynamics")
    if (node.has("added_mass"))
      node.child("added_mass", "")
          .fail(
              "not allowed with vessel.hydrodynamics, whose data give the added mass (A_inf); "
              "remove added_mass");
    vessel.hydrodynamics = readHydrodynamics(*h);
  }
  vessel.surge_form_factor = rangedNumberOr(
      node, "surge_form_factor", {-1.0, 5.0, false, false, "< 0 turns resistance off"}, 0.0);
  return vessel;
}

}  // namespace shipmotion::scenario_input
