#include "src/hull_mesh.h"

namespace shipmotion {

double enclosedVolume(const HullMesh& mesh) {
  // divergence theorem: V = (1/6) sum p0 . (p1 x p2)
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    six_volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return six_volume / 6.0;
}

}  // namespace shipmotion
