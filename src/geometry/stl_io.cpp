// STL reading and writing for HullMesh (declared in hull_mesh.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "src/geometry/hull_mesh.h"

namespace shipmotion {
namespace {

// coincident vertices: closer than 1e-9 times the bounding-box diagonal (and never more
// than 1e-6 m), so that a mesh written in single precision still closes
constexpr double kMergeRelativeTolerance = 1e-9;
constexpr double kMergeAbsoluteTolerance = 1e-6;  // m

std::runtime_error readError(const std::string& path, const std::string& message) {
  return std::runtime_error("STL file '" + path + "': " + message);
}

// one vertex per cluster of corner points within the tolerance, found through a grid of
// cells of that size and a look at the 27 cells around each point
HullMesh mergeCorners(const std::vector<Vector3>& corners, const std::string& path) {
  HullMesh mesh;
  mesh.source = path;
  Vector3 lo = Vector3::Constant(HUGE_VAL), hi = Vector3::Constant(-HUGE_VAL);
  for (size_t c = 0; c < corners.size(); ++c) {
    const Vector3& p = corners[c];
    if (!p.allFinite())
      throw readError(path, "triangle " + std::to_string(c / 3 + 1) +
                                " has a NaN or infinite coordinate; every vertex must be finite");
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diagonal = corners.empty() ? 0.0 : (hi - lo).norm();
  const double tol = std::min(kMergeAbsoluteTolerance, kMergeRelativeTolerance * diagonal);
  // cells no smaller than the tolerance (so the 27 cells hold every neighbour within it) and
  // no more than 2^40 of them along the diagonal (so that cell indices cannot overflow)
  const double cell = tol > 0.0 ? std::max(tol, std::ldexp(diagonal, -40)) : 1.0;
  struct KeyHash {
    size_t operator()(const std::array<int64_t, 3>& k) const {
      return static_cast<size_t>(k[0] * 73856093 ^ k[1] * 19349663 ^ k[2] * 83492791);
    }
  };
  std::unordered_map<std::array<int64_t, 3>, std::vector<int>, KeyHash> grid;
  grid.reserve(corners.size());
  std::vector<int> corner_vertex(corners.size());
  for (size_t c = 0; c < corners.size(); ++c) {
    const Vector3& p = corners[c];
    const std::array<int64_t, 3> key = {static_cast<int64_t>(std::floor((p.x() - lo.x()) / cell)),
                                        static_cast<int64_t>(std::floor((p.y() - lo.y()) / cell)),
                                        static_cast<int64_t>(std::floor((p.z() - lo.z()) / cell))};
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx) {
      for (int dy = -1; dy <= 1 && found < 0; ++dy) {
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == grid.end()) continue;
          for (int v : it->second) {
            if ((mesh.vertices[v] - p).norm() <= tol) {
              found = v;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(p);
      grid[key].push_back(found);
    }
    corner_vertex[c] = found;
  }
  mesh.triangles.resize(corners.size() / 3);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    mesh.triangles[f] = {corner_vertex[3 * f], corner_vertex[3 * f + 1], corner_vertex[3 * f + 2]};
  }
  return mesh;
}

std::vector<Vector3> parseBinary(const std::string& bytes) {
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  std::vector<Vector3> corners;
  corners.reserve(3 * static_cast<size_t>(count));
  for (uint32_t f = 0; f < count; ++f) {
    const char* record = bytes.data() + 84 + 50 * static_cast<size_t>(f);
    float xyz[12];
    std::memcpy(xyz, record, sizeof(xyz));
    for (int k = 1; k <= 3; ++k) corners.emplace_back(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]);
  }
  return corners;
}

std::vector<Vector3> parseAscii(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::vector<Vector3> corners;
  std::string word;
  std::string line_of_facet;
  int vertices_in_facet = 0;
  bool in_facet = false;
  // line number of the read position, counted incrementally for messages
  int line = 1;
  std::string::size_type counted = 0;
  const auto here = [&]() {
    const auto upto =
        in.tellg() < 0 ? text.size() : static_cast<std::string::size_type>(in.tellg());
    for (; counted < upto && counted < text.size(); ++counted) {
      if (text[counted] == '\n') ++line;
    }
    return "line " + std::to_string(line);
  };
  while (in >> word) {
    if (word == "facet") {
      if (in_facet) throw readError(path, here() + ": 'facet' before the previous 'endfacet'");
      in_facet = true;
      vertices_in_facet = 0;
      line_of_facet = here();
    } else if (word == "vertex") {
      double x, y, z;
      if (!(in >> x >> y >> z)) {
        in.clear();
        throw readError(path, here() + ": 'vertex' must be followed by three numbers");
      }
      if (!in_facet) {
        throw readError(path, here() + ": 'vertex' outside a facet");
      }
      corners.emplace_back(x, y, z);
      ++vertices_in_facet;
    } else if (word == "endfacet") {
      if (vertices_in_facet != 3) {
        throw readError(path, "facet at " + line_of_facet + " has " +
                                  std::to_string(vertices_in_facet) +
                                  " vertices; STL facets must have exactly 3");
      }
      in_facet = false;
    }
  }
  if (in_facet) throw readError(path, "the last facet has no 'endfacet'");
  if (corners.empty()) throw readError(path, "no facets found");
  return corners;
}

void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("STL file '" + path + "': cannot open for writing");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("STL file '" + path + "': write failed");
}

Vector3 unitNormal(const HullMesh& mesh, const std::array<int, 3>& t) {
  const Vector3 n =
      (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
  const double len = n.norm();
  return len > 0.0 ? Vector3(n / len) : Vector3::Zero();
}

}  // namespace

HullMesh readStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw readError(path, "cannot open for reading");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw readError(path, "read failed");
  // binary when the size matches 84 + 50 n for the count n in the header, even if the
  // 80-byte header starts with "solid" (many exporters write that)
  bool binary = false;
  if (bytes.size() >= 84) {
    uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    binary = bytes.size() == 84 + 50 * static_cast<uint64_t>(count);
  }
  std::vector<Vector3> corners;
  if (binary) {
    corners = parseBinary(bytes);
    if (corners.empty()) throw readError(path, "binary STL with no facets");
  } else {
    const auto first = bytes.find_first_not_of(" \t\r\n");
    if (first == std::string::npos || bytes.compare(first, 5, "solid") != 0) {
      std::ostringstream out;
      out << "neither ASCII STL (no leading 'solid') nor binary STL (size " << bytes.size()
          << " bytes is not 84 + 50 times the facet count in the header)";
      throw readError(path, out.str());
    }
    corners = parseAscii(bytes, path);
  }
  HullMesh mesh = mergeCorners(corners, path);
  validateHullMesh(mesh);
  return mesh;
}

void writeStlAscii(const HullMesh& mesh, const std::string& path) {
  std::ostringstream out;
  out.precision(17);
  out << "solid shipmotion\n";
  for (const auto& t : mesh.triangles) {
    const Vector3 n = unitNormal(mesh, t);
    out << "  facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Vector3& p = mesh.vertices[t[k]];
      out << "      vertex " << p.x() << " " << p.y() << " " << p.z() << "\n";
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid shipmotion\n";
  writeFile(path, out.str());
}

void writeStlBinary(const HullMesh& mesh, const std::string& path) {
  std::string bytes(84 + 50 * mesh.triangles.size(), '\0');
  const std::string header = "shipmotion binary STL, metres";
  std::memcpy(&bytes[0], header.data(), header.size());
  const uint32_t count = static_cast<uint32_t>(mesh.triangles.size());
  std::memcpy(&bytes[80], &count, 4);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const Vector3 n = unitNormal(mesh, t);
    float xyz[12];
    for (int d = 0; d < 3; ++d) xyz[d] = static_cast<float>(n[d]);
    for (int k = 0; k < 3; ++k) {
      for (int d = 0; d < 3; ++d) xyz[3 + 3 * k + d] = static_cast<float>(mesh.vertices[t[k]][d]);
    }
    std::memcpy(&bytes[84 + 50 * f], xyz, sizeof(xyz));
  }
  writeFile(path, bytes);
}

}  // namespace shipmotion
