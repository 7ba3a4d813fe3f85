#include "src/hydrostatics/hydrostatics.h"

#include <cmath>

namespace shipmotion {
namespace {

// running sums of the surface integrals over the submerged part of the hull surface.
// every integrand is a polynomial of degree <= 2 in the coordinates, integrated exactly
// over a flat triangle: int_T f dA = A (f0 + f1 + f2) / 3 for linear f, and
// int_T f g dA = A/12 (sum_i f_i g_i + (sum f_i)(sum g_i)) for linear f, g.
struct SurfaceSums {
  double vol = 0.0;     // sum int z n_z dA = V
  double mx = 0.0;      // sum int x z n_z dA = int x dV
  double my = 0.0;      // sum int y z n_z dA = int y dV
  double mz = 0.0;      // sum int z^2/2 n_z dA = int z dV
  double a = 0.0;       // sum int n_z dA = -A_wp
  double ax = 0.0;      // sum int x n_z dA = -int_wp x dA
  double ay = 0.0;      // sum int y n_z dA
  double axx = 0.0;     // sum int x^2 n_z dA
  double ayy = 0.0;     // sum int y^2 n_z dA
  double axy = 0.0;     // sum int x y n_z dA
  double wetted = 0.0;  // sum of triangle areas
};

// adds one submerged triangle (p0, p1, p2 in W, z <= 0, outward counter-clockwise); the
// waterplane's sums (a .. axy) only with kWaterplane
template <bool kWaterplane>
inline void addTriangle(const Vector3& p0, const Vector3& p1, const Vector3& p2, SurfaceSums& s) {
  const Vector3 N = (p1 - p0).cross(p2 - p0);  // 2 A n
  // n_z A = N_z / 2; the quadratic rule brings 1/12, the linear one 1/3
  const double c1 = N.z() / 6.0;
  const double c2 = N.z() / 24.0;
  const double sx = p0.x() + p1.x() + p2.x();
  const double sy = p0.y() + p1.y() + p2.y();
  const double sz = p0.z() + p1.z() + p2.z();
  const double zz = p0.z() * p0.z() + p1.z() * p1.z() + p2.z() * p2.z();
  const double xz = p0.x() * p0.z() + p1.x() * p1.z() + p2.x() * p2.z();
  const double yz = p0.y() * p0.z() + p1.y() * p1.z() + p2.y() * p2.z();
  s.vol += c1 * sz;
  s.mx += c2 * (xz + sx * sz);
  s.my += c2 * (yz + sy * sz);
  s.mz += 0.5 * c2 * (zz + sz * sz);
  s.wetted += 0.5 * N.norm();
  if (!kWaterplane) return;
  const double xx = p0.x() * p0.x() + p1.x() * p1.x() + p2.x() * p2.x();
  const double yy = p0.y() * p0.y() + p1.y() * p1.y() + p2.y() * p2.y();
  const double xy = p0.x() * p0.y() + p1.x() * p1.y() + p2.x() * p2.y();
  s.a += 0.5 * N.z();
  s.ax += c1 * sx;
  s.ay += c1 * sy;
  s.axx += c2 * (xx + sx * sx);
  s.ayy += c2 * (yy + sy * sy);
  s.axy += c2 * (xy + sx * sy);
}

// point on the edge a-b where z = 0 (a and b on opposite sides).
inline Vector3 cutAtWaterline(const Vector3& a, const Vector3& b) {
  const double t = a.z() / (a.z() - b.z());
  return {a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()), 0.0};
}

// the sums over the part of the mesh below z_W = 0 at the pose
template <bool kWaterplane>
SurfaceSums sumSubmerged(const HullMesh& mesh, const HullPose& pose) {
  SurfaceSums s;
  const Matrix3& R_WB = pose.R_WB;
  const Vector3& p_WBo = pose.p_WBo;
  const Vector3* v_B = mesh.vertices.data();
  const Vector3 r_z = R_WB.row(2).transpose();  // z_W = r_z . p_BoV + z_WBo
  for (const auto& t : mesh.triangles) {
    // heights first: dry triangles (about half the hull) cost three dot products
    const double z[3] = {r_z.dot(v_B[t[0]]) + p_WBo.z(), r_z.dot(v_B[t[1]]) + p_WBo.z(),
                         r_z.dot(v_B[t[2]]) + p_WBo.z()};
    // a vertex on the waterplane counts as dry, so a face lying in z = 0 is the lid,
    // not wetted surface
    const bool dry[3] = {z[0] >= 0.0, z[1] >= 0.0, z[2] >= 0.0};
    const int n_dry = int(dry[0]) + int(dry[1]) + int(dry[2]);
    if (n_dry == 3) continue;
    Vector3 p[3];
    for (int k = 0; k < 3; ++k) {
      const Vector3& v = v_B[t[k]];
      p[k] = Vector3(R_WB.row(0).dot(v) + p_WBo.x(), R_WB.row(1).dot(v) + p_WBo.y(), z[k]);
    }
    if (n_dry == 0) {
      addTriangle<kWaterplane>(p[0], p[1], p[2], s);
      continue;
    }
    // rotate the vertex order (keeping orientation) so that p[i0] is the odd one out
    int i0 = 0;
    if (n_dry == 1) {
      while (!dry[i0]) ++i0;
    } else {
      while (dry[i0]) ++i0;
    }
    const Vector3& a = p[i0];
    const Vector3& b = p[(i0 + 1) % 3];
    const Vector3& c = p[(i0 + 2) % 3];
    const Vector3 ab = cutAtWaterline(a, b);
    const Vector3 ac = cutAtWaterline(a, c);
    if (n_dry == 1) {
      // a dry: the wet part is the quad ab, b, c, ac
      addTriangle<kWaterplane>(ab, b, c, s);
      addTriangle<kWaterplane>(ab, c, ac, s);
    } else {
      // only a wet: the wet part is the triangle a, ab, ac
      addTriangle<kWaterplane>(a, ab, ac, s);
    }
  }
  return s;
}

// the volume, centre of buoyancy and wetted area from the sums
SubmergedVolume volumeFromSums(const SurfaceSums& s) {
  SubmergedVolume out;
  if (s.vol > 0.0) {
    out.volume = s.vol;
    out.p_WC = Vector3(s.mx, s.my, s.mz) / s.vol;
  }
  out.wetted_area = s.wetted;
  return out;
}

}  // namespace

SubmergedVolume computeSubmergedVolume(const HullMesh& mesh, const HullPose& pose) {
  return volumeFromSums(sumSubmerged<false>(mesh, pose));
}

SubmergedProperties computeSubmerged(const HullMesh& mesh, const HullPose& pose) {
  const SurfaceSums s = sumSubmerged<true>(mesh, pose);
  SubmergedProperties out;
  const SubmergedVolume volume = volumeFromSums(s);
  out.volume = volume.volume;
  out.p_WC = volume.p_WC;
  out.wetted_area = volume.wetted_area;
  // the lid closes the submerged surface with normal +z_W: for a field (0, 0, g(x, y)),
  // div = 0 gives int_lid g dA = -sum int g n_z dA over the wetted triangles
  const double A = -s.a;
  if (A > 0.0) {
    out.waterplane_area = A;
    const double x_F = -s.ax / A;
    const double y_F = -s.ay / A;
    out.p_WF = Vector3(x_F, y_F, 0.0);
    // parallel-axis shift to axes through F
    out.waterplane_Ixx = -s.ayy - A * y_F * y_F;
    out.waterplane_Iyy = -s.axx - A * x_F * x_F;
    out.waterplane_Ixy = -s.axy - A * x_F * y_F;
  }
  return out;
}

}  // namespace shipmotion
