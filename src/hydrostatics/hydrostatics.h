// Exact hydrostatics of a triangulated hull below the calm water plane z_W = 0.
#pragma once

#include "src/core/conventions.h"
#include "src/geometry/hull_mesh.h"

namespace shipmotion {

// pose of the hull: R_WB and p_WBo (position of the keel origin Bo in W).
struct HullPose {
  Matrix3 R_WB = Matrix3::Identity();
  Vector3 p_WBo = Vector3::Zero();
};

// properties of the part of the hull below z_W = 0, all in W.
struct SubmergedProperties {
  double volume = 0.0;             // m^3
  Vector3 p_WC = Vector3::Zero();  // centre of buoyancy (m); zero when volume is 0
  double waterplane_area = 0.0;    // m^2, area of the section cut by z_W = 0
  Vector3 p_WF = Vector3::Zero();  // centre of flotation, centroid of that section (z = 0)
  // second moments of the waterplane area about axes through F parallel to x_W, y_W (m^4)
  double waterplane_Ixx = 0.0;  // int (y - y_F)^2 dA
  double waterplane_Iyy = 0.0;  // int (x - x_F)^2 dA
  double waterplane_Ixy = 0.0;  // int (x - x_F)(y - y_F) dA
  double wetted_area = 0.0;     // m^2, hull surface below z_W = 0
};

// exact for the polyhedron: each triangle is clipped at z_W = 0 and the volume, buoyancy
// centre and waterplane integrals come from the divergence theorem over the clipped
// surface (the waterplane lid contributes nothing at z = 0). Cost linear in triangles.
SubmergedProperties computeSubmerged(const HullMesh& mesh, const HullPose& pose);

// what a load needs of the part below z_W = 0 (hydrostatics, resistance), in W
struct SubmergedVolume {
  double volume = 0.0;             // m^3
  Vector3 p_WC = Vector3::Zero();  // centre of buoyancy (m); zero when volume is 0
  double wetted_area = 0.0;        // m^2
};

// computeSubmerged's volume, p_WC and wetted_area, bit for bit (the same sums, in the same
// order), without the waterplane's integrals
SubmergedVolume computeSubmergedVolume(const HullMesh& mesh, const HullPose& pose);

}  // namespace shipmotion
