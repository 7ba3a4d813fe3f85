#include <cmath>
#include <sstream>
#include <stdexcept>

#include "src/geometry/hull_mesh.h"

namespace shipmotion {

HullMesh makeSphereHull(double radius, int n_around, int n_up) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw std::invalid_argument("sphere hull: radius " + std::to_string(radius) + " must be > 0 m");
  if (n_around < 3 || n_up < 2)
    throw std::invalid_argument("sphere hull: needs >= 3 panels around and >= 2 from pole to pole");
  HullMesh mesh;
  std::ostringstream source;
  source << "sphere of radius " << radius << " m";
  mesh.source = source.str();
  // bottom pole (the keel, Bo), rings of latitude, top pole; centre at z = radius
  mesh.vertices.emplace_back(0.0, 0.0, 0.0);
  for (int r = 1; r < n_up; ++r) {
    const double polar = kPi * r / n_up;  // from the bottom pole
    for (int a = 0; a < n_around; ++a) {
      const double azimuth = 2.0 * kPi * a / n_around;
      mesh.vertices.emplace_back(radius * std::sin(polar) * std::cos(azimuth),
                                 radius * std::sin(polar) * std::sin(azimuth),
                                 radius * (1.0 - std::cos(polar)));
    }
  }
  const int top = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.0, 0.0, 2.0 * radius);
  const auto ring = [&](int r, int a) { return 1 + (r - 1) * n_around + (a % n_around); };
  // counter-clockwise seen from outside: the outward normal points away from the centre
  for (int a = 0; a < n_around; ++a) mesh.triangles.push_back({0, ring(1, a + 1), ring(1, a)});
  for (int r = 1; r < n_up - 1; ++r) {
    for (int a = 0; a < n_around; ++a) {
      mesh.triangles.push_back({ring(r, a), ring(r, a + 1), ring(r + 1, a + 1)});
      mesh.triangles.push_back({ring(r, a), ring(r + 1, a + 1), ring(r + 1, a)});
    }
  }
  for (int a = 0; a < n_around; ++a)
    mesh.triangles.push_back({top, ring(n_up - 1, a), ring(n_up - 1, a + 1)});
  validateHullMesh(mesh);
  return mesh;
}

}  // namespace shipmotion
