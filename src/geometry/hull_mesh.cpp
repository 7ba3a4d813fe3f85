#include "src/geometry/hull_mesh.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace shipmotion {
namespace {

std::string formatPoint(const Vector3& p) {
  std::ostringstream out;
  out.precision(9);
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

void requirePositive(double value, const char* name, const char* unit) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream out;
    out << name << " " << value << " " << unit << " is invalid; it must be finite and > 0";
    throw std::invalid_argument(out.str());
  }
}

void requireCount(int value, const char* name, int lo, int hi) {
  if (value < lo || value > hi) {
    std::ostringstream out;
    out << name << " " << value << " is invalid; it must be in [" << lo << ", " << hi << "]";
    throw std::invalid_argument(out.str());
  }
}

}  // namespace

HullMesh makeBoxHull(double length, double beam, double depth, int divisions) {
  requirePositive(length, "box length", "m");
  requirePositive(beam, "box beam", "m");
  requirePositive(depth, "box depth", "m");
  requireCount(divisions, "box divisions", 1, 1000);
  const int n = divisions;
  const Vector3 lo(-0.5 * length, -0.5 * beam, 0.0);
  const Vector3 size(length, beam, depth);
  HullMesh mesh;
  {
    std::ostringstream out;
    out << "box " << length << " x " << beam << " x " << depth << " m";
    if (n > 1) out << " (" << n << " divisions)";
    mesh.source = out.str();
  }
  // surface lattice points (i, j, k) in [0, n]^3 share one vertex each, so faces meeting
  // at an edge use the same vertices and the surface is closed
  const int m = n + 1;
  std::vector<int> index_of(static_cast<size_t>(m) * m * m, -1);
  const auto vertex = [&](const std::array<int, 3>& ijk) {
    int& index = index_of[(static_cast<size_t>(ijk[0]) * m + ijk[1]) * m + ijk[2]];
    if (index < 0) {
      index = static_cast<int>(mesh.vertices.size());
      Vector3 p;
      for (int d = 0; d < 3; ++d) {
        // the far side exactly at lo + size, not lo + n (size / n)
        p[d] = ijk[d] == n ? lo[d] + size[d] : lo[d] + size[d] * ijk[d] / n;
      }
      mesh.vertices.push_back(p);
    }
    return index;
  };
  mesh.triangles.reserve(12 * static_cast<size_t>(n) * n);
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      // in-plane axes (u, v) with u x v along the outward normal: cyclic for +axis
      int u = (axis + 1) % 3;
      int v = (axis + 2) % 3;
      if (side == 0) std::swap(u, v);
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          std::array<int, 3> c00{}, c10{}, c11{}, c01{};
          c00[axis] = c10[axis] = c11[axis] = c01[axis] = side * n;
          c00[u] = a, c00[v] = b;
          c10[u] = a + 1, c10[v] = b;
          c11[u] = a + 1, c11[v] = b + 1;
          c01[u] = a, c01[v] = b + 1;
          const int i00 = vertex(c00), i10 = vertex(c10), i11 = vertex(c11), i01 = vertex(c01);
          mesh.triangles.push_back({i00, i10, i11});
          mesh.triangles.push_back({i00, i11, i01});
        }
      }
    }
  }
  return mesh;
}

HullMesh makeWigleyHull(double length, double beam, double draft, double depth, int n_length,
                        int n_draft) {
  requirePositive(length, "Wigley length", "m");
  requirePositive(beam, "Wigley beam", "m");
  requirePositive(draft, "Wigley draft", "m");
  requirePositive(depth, "Wigley depth", "m");
  if (depth < draft) {
    std::ostringstream out;
    out << "Wigley depth " << depth << " m is invalid; it must be >= the draft " << draft << " m";
    throw std::invalid_argument(out.str());
  }
  requireCount(n_length, "Wigley n_length", 2, 100000);
  requireCount(n_draft, "Wigley n_draft", 1, 100000);
  HullMesh mesh;
  {
    std::ostringstream out;
    out << "Wigley hull " << length << " x " << beam << " x " << draft << " (depth " << depth
        << ") m, " << n_length << " x " << n_draft << " panels";
    mesh.source = out.str();
  }
  // panel levels: n_draft over the draft, proportionally many over the freeboard
  const int n_above =
      depth > draft ? std::max(1, static_cast<int>(std::lround(n_draft * (depth - draft) / draft)))
                    : 0;
  const int n_z = n_draft + n_above;
  const auto z_of = [&](int j) {
    if (j <= n_draft) return j == n_draft ? draft : draft * j / n_draft;
    return j == n_z ? depth : draft + (depth - draft) * (j - n_draft) / n_above;
  };
  const auto x_of = [&](int i) {
    return i == n_length ? 0.5 * length : -0.5 * length + length * i / n_length;
  };
  // half-breadth y = (B/2)(1 - (2x/L)^2)(1 - (zd/T)^2), zd = T - z below the waterline
  const auto half_breadth = [&](int i, int j) {
    if (i == 0 || i == n_length || j == 0) return 0.0;
    const double xi = 2.0 * x_of(i) / length;
    const double zeta = j >= n_draft ? 0.0 : (draft - z_of(j)) / draft;
    return 0.5 * beam * (1.0 - xi * xi) * (1.0 - zeta * zeta);
  };
  const auto on_centreline = [&](int i, int j) { return i == 0 || i == n_length || j == 0; };
  // vertex indices of each side, [i][j] flattened; the stems and the keel are shared
  const int m = n_z + 1;
  std::vector<int> port((n_length + 1) * m), starboard((n_length + 1) * m);
  for (int i = 0; i <= n_length; ++i) {
    for (int j = 0; j <= n_z; ++j) {
      const double y = half_breadth(i, j);
      port[i * m + j] = static_cast<int>(mesh.vertices.size());
      mesh.vertices.emplace_back(x_of(i), y, z_of(j));
      if (on_centreline(i, j)) {
        starboard[i * m + j] = port[i * m + j];
      } else {
        starboard[i * m + j] = static_cast<int>(mesh.vertices.size());
        mesh.vertices.emplace_back(x_of(i), -y, z_of(j));
      }
    }
  }
  const auto add = [&](int a, int b, int c) {
    if (a != b && b != c && c != a) mesh.triangles.push_back({a, b, c});
  };
  for (int i = 0; i < n_length; ++i) {
    for (int j = 0; j < n_z; ++j) {
      // quad corners (a, b) in in-plane axes (u, v) with u x v outward: (z, x) on the port
      // side (outward +y), (x, z) on the starboard side
      for (int side = 0; side < 2; ++side) {
        const std::vector<int>& index = side == 0 ? port : starboard;
        const int i00 = index[i * m + j];
        const int i11 = index[(i + 1) * m + j + 1];
        const int i10 = side == 0 ? index[i * m + j + 1] : index[(i + 1) * m + j];
        const int i01 = side == 0 ? index[(i + 1) * m + j] : index[i * m + j + 1];
        // diagonals mirrored about midship keep the mesh symmetric fore and aft; a
        // diagonal joining two centreline points would lie in y = 0 on both sides
        bool diagonal_00_11 = 2 * i + 1 < n_length;
        if (diagonal_00_11 && on_centreline(i, j) && on_centreline(i + 1, j + 1)) {
          diagonal_00_11 = false;
        }
        if (!diagonal_00_11 && on_centreline(i + 1, j) && on_centreline(i, j + 1)) {
          diagonal_00_11 = true;
        }
        if (!diagonal_00_11) {
          add(i00, i10, i01);
          add(i10, i11, i01);
        } else {
          add(i00, i10, i11);
          add(i00, i11, i01);
        }
      }
    }
    // flat deck at z = depth, outward +z: starboard edge forward, port edge aft
    const int s0 = starboard[i * m + n_z], s1 = starboard[(i + 1) * m + n_z];
    const int p0 = port[i * m + n_z], p1 = port[(i + 1) * m + n_z];
    add(s0, s1, p1);
    add(s0, p1, p0);
  }
  return mesh;
}

double enclosedVolume(const HullMesh& mesh) {
  // divergence theorem: V = (1/6) sum p0 . (p1 x p2)
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    six_volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return six_volume / 6.0;
}

void validateHullMesh(const HullMesh& mesh) {
  const auto fail = [&](const std::string& message) {
    throw std::invalid_argument("hull mesh '" + mesh.source + "': " + message);
  };
  if (mesh.triangles.empty()) fail("has no triangles; a closed hull needs at least 4");
  const int n_vertices = static_cast<int>(mesh.vertices.size());
  for (int i = 0; i < n_vertices; ++i) {
    if (!mesh.vertices[i].allFinite()) {
      fail("vertex " + std::to_string(i) + " has a NaN or infinite coordinate " +
           formatPoint(mesh.vertices[i]));
    }
  }
  Vector3 lo = Vector3::Constant(HUGE_VAL), hi = Vector3::Constant(-HUGE_VAL);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= n_vertices) {
        std::ostringstream out;
        out << "triangle " << (&t - mesh.triangles.data()) << " has vertex index " << t[k]
            << " out of range [0, " << n_vertices - 1 << "]";
        fail(out.str());
      }
      lo = lo.cwiseMin(mesh.vertices[t[k]]);
      hi = hi.cwiseMax(mesh.vertices[t[k]]);
    }
  }
  const double diagonal = (hi - lo).norm();
  // degenerate: area below 1e-12 times the squared bounding-box diagonal
  const double min_area = 1e-12 * diagonal * diagonal;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const Vector3& p0 = mesh.vertices[t[0]];
    const Vector3& p1 = mesh.vertices[t[1]];
    const Vector3& p2 = mesh.vertices[t[2]];
    const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    if (!(area >= min_area)) {
      std::ostringstream out;
      out << "triangle " << f << " is degenerate: area " << area << " m^2 is below the tolerance "
          << min_area << " m^2 (1e-12 times the squared bounding-box diagonal); vertices " << t[0]
          << " " << formatPoint(p0) << ", " << t[1] << " " << formatPoint(p1) << ", " << t[2] << " "
          << formatPoint(p2);
      fail(out.str());
    }
  }
  // every undirected edge must be used exactly twice, once in each direction
  struct Edge {
    int lo, hi;
    bool forward;  // lo -> hi
    int triangle;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), a < b, static_cast<int>(f)});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& e1, const Edge& e2) {
    return std::tie(e1.lo, e1.hi, e1.triangle) < std::tie(e2.lo, e2.hi, e2.triangle);
  });
  const auto describe = [&](const Edge& e) {
    return "edge " + std::to_string(e.lo) + " " + formatPoint(mesh.vertices[e.lo]) + " - " +
           std::to_string(e.hi) + " " + formatPoint(mesh.vertices[e.hi]);
  };
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    const size_t uses = j - i;
    if (uses == 1) {
      fail("open " + describe(edges[i]) + " is used by triangle " +
           std::to_string(edges[i].triangle) + " only; the surface must be closed");
    }
    if (uses > 2) {
      fail("non-manifold " + describe(edges[i]) + " is shared by " + std::to_string(uses) +
           " triangles (" + std::to_string(edges[i].triangle) + ", " +
           std::to_string(edges[i + 1].triangle) + ", " + std::to_string(edges[i + 2].triangle) +
           (uses > 3 ? ", ..." : "") + "); each edge must join exactly 2");
    }
    if (edges[i].forward == edges[i + 1].forward) {
      fail("inconsistent orientation: triangles " + std::to_string(edges[i].triangle) + " and " +
           std::to_string(edges[i + 1].triangle) + " traverse " + describe(edges[i]) +
           " in the same direction; neighbours must traverse a shared edge in opposite directions");
    }
    i = j;
  }
  const double volume = enclosedVolume(mesh);
  const double min_volume = 1e-12 * diagonal * diagonal * diagonal;
  if (volume < -min_volume) {
    std::ostringstream out;
    out << "normals point inward: enclosed volume " << volume
        << " m^3 is negative; triangles must be counter-clockwise seen from outside";
    fail(out.str());
  }
  if (volume <= min_volume) {
    std::ostringstream out;
    out << "zero volume: enclosed volume " << volume << " m^3 is not above " << min_volume
        << " m^3 (1e-12 times the cubed bounding-box diagonal)";
    fail(out.str());
  }
}

}  // namespace shipmotion
