// ctest-labels: unit
#include "src/geometry/hull_mesh.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "src/hydrostatics/hydrostatics.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

// a fresh file name in the test's temporary directory
std::string tempPath(const std::string& name) {
  return (::shipmotion::testing::testTempRoot().string() + "/") + "shipmotion_hull_mesh_test_" +
         name;
}

// expects validateHullMesh to throw with every fragment in the message
void expectDefect(const HullMesh& mesh, const std::vector<std::string>& fragments) {
  try {
    validateHullMesh(mesh);
    ADD_FAILURE() << "no error for " << fragments.front();
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(mesh.source), std::string::npos) << message;
    for (const auto& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "'" << fragment << "' not in: " << message;
    }
  }
}

TEST(HullMesh, BoxIsClosedAndOutward) {
  for (int divisions : {1, 2, 5}) {
    const HullMesh box = makeBoxHull(100, 20, 10, divisions);
    EXPECT_EQ(box.triangles.size(), 12u * divisions * divisions);
    EXPECT_EQ(box.vertices.size(), 6u * divisions * divisions + 2u);  // Euler: V - E + F = 2
    EXPECT_NO_THROW(validateHullMesh(box));
    EXPECT_NEAR(enclosedVolume(box), 100 * 20 * 10, 1e-9 * 20000);
  }
}

TEST(HullMesh, BoxRejectsBadDimensions) {
  EXPECT_THROW(makeBoxHull(-1, 20, 10), std::invalid_argument);
  EXPECT_THROW(makeBoxHull(100, std::nan(""), 10), std::invalid_argument);
  EXPECT_THROW(makeBoxHull(100, 20, 10, 0), std::invalid_argument);
}

TEST(HullMesh, WigleyIsClosedAndOutward) {
  for (int n : {4, 10, 40}) {
    const HullMesh wigley = makeWigleyHull(100, 10, 6.25, 10, n, n / 2);
    EXPECT_NO_THROW(validateHullMesh(wigley)) << n;
    EXPECT_GT(enclosedVolume(wigley), 0.0);
  }
  // deck at the waterline: no wall-sided part
  EXPECT_NO_THROW(validateHullMesh(makeWigleyHull(100, 10, 6.25, 6.25, 8, 3)));
  EXPECT_THROW(makeWigleyHull(100, 10, 6.25, 5.0), std::invalid_argument);
  EXPECT_THROW(makeWigleyHull(100, 10, 6.25, 10, 1, 3), std::invalid_argument);
}

TEST(HullMesh, WigleyVolumeIsBelowTheSmoothHullAndConverges) {
  // V = 4 L B T / 9 below the waterline plus the wall-sided part (2/3) L B (D - T)
  const double L = 100, B = 10, T = 6.25, D = 10;
  const double V_exact = 4 * L * B * T / 9 + 2.0 / 3.0 * L * B * (D - T);
  double previous_error = HUGE_VAL;
  for (int n : {10, 20, 40, 80}) {
    const double error = V_exact - enclosedVolume(makeWigleyHull(L, B, T, D, n, n / 2));
    EXPECT_GT(error, 0.0);  // chords lie inside the convex sections
    EXPECT_LT(error, previous_error);
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-3 * V_exact);
}

TEST(HullMesh, ValidationNamesEachDefect) {
  const HullMesh box = makeBoxHull(100, 20, 10);
  {
    HullMesh mesh = box;
    mesh.source = "nan case";
    mesh.vertices[3].y() = std::nan("");
    expectDefect(mesh, {"vertex 3", "NaN"});
  }
  {
    HullMesh mesh = box;
    mesh.source = "index case";
    mesh.triangles[5][1] = 42;
    expectDefect(mesh, {"triangle 5", "index 42", "out of range [0, 7]"});
  }
  {
    HullMesh mesh = box;
    mesh.source = "open case";
    mesh.triangles.pop_back();
    expectDefect(mesh, {"open edge", "only", "closed"});
  }
  {
    HullMesh mesh = box;
    mesh.source = "open coordinates case";
    // drop one triangle of the bottom face (z = 0, vertices at the corners): the message
    // carries an open edge's end points
    mesh.triangles.erase(mesh.triangles.begin());
    expectDefect(mesh, {"open edge", "(-50, -10, 0)"});
  }
  {
    HullMesh mesh = box;
    mesh.source = "orientation case";
    std::swap(mesh.triangles[0][1], mesh.triangles[0][2]);
    expectDefect(mesh, {"inconsistent orientation", "same direction"});
  }
  {
    HullMesh mesh = box;
    mesh.source = "inward case";
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    expectDefect(mesh, {"inward", "negative"});
  }
  {
    HullMesh mesh = box;
    mesh.source = "non-manifold case";
    // a two-sided fin glued onto an existing edge: that edge joins 4 triangles
    const std::array<int, 3> t = mesh.triangles[0];
    const int apex = static_cast<int>(mesh.vertices.size());
    mesh.vertices.emplace_back(0, 0, -5);
    mesh.triangles.push_back({t[0], t[1], apex});
    mesh.triangles.push_back({t[1], t[0], apex});
    expectDefect(mesh, {"non-manifold edge", "4 triangles"});
  }
  {
    HullMesh mesh = box;
    mesh.source = "degenerate case";
    mesh.vertices.emplace_back(mesh.vertices[0]);
    mesh.triangles.push_back({0, 8, 1});
    expectDefect(mesh, {"triangle 12 is degenerate", "1e-12 times the squared"});
  }
  {
    // a closed, consistently oriented surface enclosing nothing: two coincident faces
    HullMesh mesh;
    mesh.source = "flat case";
    mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 1}};
    expectDefect(mesh, {"zero volume"});
  }
  {
    HullMesh mesh;
    mesh.source = "empty case";
    expectDefect(mesh, {"no triangles"});
  }
}

// box written with each triangle's corners separately, as STL stores them
void checkRoundTrip(const HullMesh& original, const std::string& path) {
  const HullMesh back = readStl(path);
  EXPECT_EQ(back.source, path);
  EXPECT_EQ(back.triangles.size(), original.triangles.size());
  EXPECT_EQ(back.vertices.size(), original.vertices.size());
  HullPose pose;
  pose.R_WB = Eigen::AngleAxisd(0.2, Vector3::UnitX()).toRotationMatrix();
  pose.p_WBo = Vector3(0, 0, -5);
  const SubmergedProperties a = computeSubmerged(original, pose);
  const SubmergedProperties b = computeSubmerged(back, pose);
  EXPECT_NEAR(b.volume, a.volume, 1e-9 * a.volume);
  EXPECT_NEAR((b.p_WC - a.p_WC).norm(), 0.0, 1e-9 * 100);
  EXPECT_NEAR(b.waterplane_area, a.waterplane_area, 1e-9 * a.waterplane_area);
  EXPECT_NEAR(b.waterplane_Ixx, a.waterplane_Ixx, 1e-9 * a.waterplane_Ixx);
  EXPECT_NEAR(b.wetted_area, a.wetted_area, 1e-9 * a.wetted_area);
}

TEST(Stl, AsciiAndBinaryRoundTripGiveTheGeneratorsHydrostatics) {
  const HullMesh box = makeBoxHull(100, 20, 10, 3);
  const std::string ascii = tempPath("box_ascii.stl");
  const std::string binary = tempPath("box_binary.stl");
  writeStlAscii(box, ascii);
  writeStlBinary(box, binary);
  checkRoundTrip(box, ascii);
  checkRoundTrip(box, binary);
}

TEST(Stl, BinaryWithSolidHeaderIsReadAsBinary) {
  const HullMesh box = makeBoxHull(100, 20, 10);
  const std::string path = tempPath("box_solid_header.stl");
  writeStlBinary(box, path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(0);
    f.write("solid box", 9);
  }
  const HullMesh back = readStl(path);
  EXPECT_EQ(back.triangles.size(), 12u);
  EXPECT_NEAR(enclosedVolume(back), 20000, 1e-9 * 20000);
}

TEST(Stl, WigleyRoundTripKeepsVolume) {
  const HullMesh wigley = makeWigleyHull(100, 10, 6.25, 10, 30, 8);
  const std::string path = tempPath("wigley.stl");
  writeStlBinary(wigley, path);
  const HullMesh back = readStl(path);
  EXPECT_EQ(back.vertices.size(), wigley.vertices.size());
  // single precision coordinates: relative error ~ 1e-7
  EXPECT_NEAR(enclosedVolume(back), enclosedVolume(wigley), 1e-6 * enclosedVolume(wigley));
}

TEST(Stl, MalformedFilesGiveTheirErrors) {
  const auto write = [](const std::string& name, const std::string& text) {
    const std::string path = tempPath(name);
    std::ofstream(path, std::ios::binary) << text;
    return path;
  };
  const auto expectMessage = [](const std::string& path, const std::string& fragment) {
    try {
      readStl(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const std::exception& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_NE(message.find(fragment), std::string::npos) << fragment << " not in " << message;
    }
  };
  expectMessage(tempPath("does_not_exist.stl"), "cannot open");
  expectMessage(write("garbage.stl", "hello world, not an stl file at all"), "neither ASCII");
  expectMessage(write("four_vertices.stl",
                      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                      "vertex 0 1 0\nvertex 1 1 0\nendloop\nendfacet\nendsolid x\n"),
                "exactly 3");
  expectMessage(write("bad_number.stl",
                      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 zero 0\n"),
                "line 5: 'vertex' must be followed by three numbers");
  // a single facet: a valid STL, but not a closed hull
  expectMessage(write("single.stl",
                      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                      "vertex 0 1 0\nendloop\nendfacet\nendsolid x\n"),
                "open edge");
  // an open box written to ASCII and read back names the open edge
  HullMesh open = makeBoxHull(100, 20, 10);
  open.triangles.pop_back();
  const std::string open_path = tempPath("open_box.stl");
  writeStlAscii(open, open_path);
  expectMessage(open_path, "open edge");
}

TEST(Stl, CoincidentVerticesWithinToleranceAreMerged) {
  // the box as 12 separate triangles with one corner moved by 1e-8 m, below the merge
  // tolerance min(1e-6 m, 1e-9 times the 103 m diagonal)
  const HullMesh box = makeBoxHull(100, 20, 10);
  std::string text = "solid moved\n";
  for (size_t f = 0; f < box.triangles.size(); ++f) {
    text += "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k) {
      Vector3 p = box.vertices[box.triangles[f][k]];
      if (f == 0 && k == 0) p.x() += 1e-8;
      char buffer[128];
      std::snprintf(buffer, sizeof(buffer), "vertex %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
      text += buffer;
    }
    text += "endloop\nendfacet\n";
  }
  text += "endsolid moved\n";
  const std::string path = tempPath("moved.stl");
  std::ofstream(path) << text;
  EXPECT_EQ(readStl(path).vertices.size(), 8u);
}

}  // namespace
}  // namespace shipmotion
