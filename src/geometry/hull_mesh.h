// A closed triangulated hull surface in the body frame B (see conventions.h).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "src/core/conventions.h"

namespace shipmotion {

// vertices are p_BoV in B (m); each triangle lists three vertex indices counter-clockwise
// seen from outside, so that (v1 - v0) x (v2 - v0) is the outward normal.
struct HullMesh {
  std::vector<Vector3> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::string source;  // where it came from ("box 100 x 20 x 10", a file path), for messages
};

// box L x B x D: x in [-L/2, L/2], y in [-B/2, B/2], z in [0, D]; each face split into
// divisions x divisions quads (divisions = 1: 12 triangles).
HullMesh makeBoxHull(double length, double beam, double depth, int divisions = 1);

// Wigley hull y = (B/2)(1 - (2x/L)^2)(1 - (zd/T)^2), zd measured down from the design
// waterline z_B = T; wall-sided above it up to a flat deck at z_B = depth.
// n_length panels along x, n_draft panels over the draft (and proportionally above it).
HullMesh makeWigleyHull(double length, double beam, double draft, double depth, int n_length = 40,
                        int n_draft = 10);

// sphere of the given radius with its bottom pole at Bo (the keel) and its centre at
// z_B = radius; n_around panels in azimuth, n_up latitude bands from pole to pole (vertices
// on the sphere, so the mesh is inscribed: its volume is low by O((pi / n)^2)).
HullMesh makeSphereHull(double radius, int n_around = 64, int n_up = 32);

// STL in metres, ASCII or binary (detected from the content); throws std::runtime_error
// naming the file on any read error. The result is validated.
HullMesh readStl(const std::string& path);
void writeStlAscii(const HullMesh& mesh, const std::string& path);
void writeStlBinary(const HullMesh& mesh, const std::string& path);

// throws std::invalid_argument naming mesh.source and the first defect found: NaN or
// infinite coordinates, an index out of range, a degenerate triangle (area below
// 1e-12 times the squared bounding-box diagonal), an open or non-manifold edge (each edge
// must be used exactly twice, once in each direction), inconsistent orientation,
// inward normals (negative enclosed volume) or zero volume.
void validateHullMesh(const HullMesh& mesh);

// enclosed volume (m^3) by the divergence theorem; positive for outward normals.
double enclosedVolume(const HullMesh& mesh);

}  // namespace shipmotion
