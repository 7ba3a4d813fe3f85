// ctest-labels: unit
// The fast Froude-Krylov path (FroudeKrylovLoad::calcLoad: closed-form components summed per
// vertex, waterline cells skipped where provably dry or wet) against the reference path
// (calcLoadReference: today's per-triangle, per-component integrals) on box, Wigley and a
// finer Wigley mesh, in regular, 100-component JONSWAP (deep and finite depth) and
// two-direction seas, at several poses and times. Agreement to 1e-9 of the force scale
// rho g a A_wp (a = sum of the amplitudes, A_wp = length x beam of the hull's bounding box),
// and of rho g a A_wp L for the moments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "forces/froude_krylov_closed_sum.h"
#include "forces/wave_load.h"
#include "tests/support/expect_invalid.h"

namespace shipmotion {
namespace {

struct Hull {
  std::string name;
  std::shared_ptr<const HullMesh> mesh;
  double draft;  // m
  double length, beam;
};

std::vector<Hull> hulls() {
  return {
      {"box", std::make_shared<HullMesh>(makeBoxHull(100, 20, 10)), 5.0, 100, 20},
      {"box_divided", std::make_shared<HullMesh>(makeBoxHull(100, 20, 10, 6)), 5.0, 100, 20},
      {"wigley", std::make_shared<HullMesh>(makeWigleyHull(100, 10, 6.25, 10)), 6.25, 100, 10},
      {"wigley_fine", std::make_shared<HullMesh>(makeWigleyHull(100, 10, 6.25, 10, 80, 20)), 6.25,
       100, 10},
  };
}

struct Sea {
  std::string name;
  std::shared_ptr<const WaveField> field;
};

std::vector<Sea> seas() {
  RegularWave wave;
  wave.amplitude = 1.0;
  wave.period = 8.0;
  wave.heading = degToRad(150.0);
  IrregularSea sea;
  sea.Hs = 3.0;
  sea.Tp = 10.0;
  sea.components = 100;
  sea.heading = degToRad(150.0);
  IrregularSea beam = sea;
  beam.heading = kPi / 2;
  beam.seed = 7;
  RegularWave swell = wave;  // k |X| ~ 1e-3 on a Wigley panel: the closed form would cancel
  swell.period = 0.0;
  swell.length = 3000.0;
  std::vector<WaveComponent> crossed = {{0.8, 0.9, 0.0, degToRad(170.0), 0.3},
                                        {0.5, 1.4, 0.0, degToRad(60.0), 1.9}};
  return {
      {"regular", std::make_shared<WaveField>(makeRegularWaveField(wave))},
      {"jonswap100", std::make_shared<WaveField>(makeIrregularWaveField(sea))},
      {"jonswap100_beam_depth30",
       std::make_shared<WaveField>(makeIrregularWaveField(beam, 30.0, kDefaultGravity, 5.0))},
      {"long_swell", std::make_shared<WaveField>(makeRegularWaveField(swell))},
      {"two_directions", std::make_shared<WaveField>(crossed)},
  };
}

struct Pose {
  std::string name;
  double roll, pitch, heave;  // rad, rad, m (above the design draft)
  double x, y;                // m
  double yaw;                 // rad
};

const Pose kPoses[] = {
    {"upright", 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {"heeled", 0.3, 0.0, 0.0, 0.0, 0.0, 0.0},
    {"trimmed_heaved", 0.0, 0.04, 1.0, 0.0, 0.0, 0.0},
    {"moving", -0.1, -0.02, -0.8, 37.0, -12.0, 0.4},
};

TEST(FroudeKrylovFast, MatchesTheReferencePerTriangleIntegrals) {
  const double rho = 1025.0;
  for (const Hull& hull : hulls()) {
    for (const Sea& sea : seas()) {
      const FroudeKrylovLoad load(hull.mesh, sea.field, rho);
      const double a = sea.field->calcAmplitudeBound();
      const double scale = rho * sea.field->getGravity() * a * hull.length * hull.beam;
      const bool fine = hull.name == "wigley_fine";
      for (const Pose& pose : kPoses) {
        if (fine && pose.name != "heeled" && pose.name != "moving") continue;
        // 2e5 s: phases beyond the in-line sincos's reduction (the library's sincos instead)
        for (double t : {3.0, 41.7, 2.0e5}) {
          HullMotion motion;
          motion.time = t;
          motion.R_WB = toEigen(rotationFromRollPitchYaw(pose.roll, pose.pitch, pose.yaw));
          motion.p_WBo = Vector3(pose.x, pose.y, pose.heave - hull.draft);
          const Vector6 fast = load.calcLoad(motion);
          const Vector6 reference = load.calcLoadReference(motion);
          ASSERT_GT(reference.head<3>().norm(), 1e-5 * scale) << "a load to compare";
          for (int dof = 0; dof < 6; ++dof) {
            EXPECT_NEAR(fast[dof], reference[dof], 1e-9 * scale * (dof < 3 ? 1 : hull.length))
                << hull.name << " " << sea.name << " " << pose.name << " t " << t << " dof " << dof;
          }
        }
      }
    }
  }
}

TEST(FroudeKrylovFast, IsBitIdenticalFromRunToRun) {
  const Hull hull = hulls()[2];
  const Sea sea = seas()[1];
  const FroudeKrylovLoad load(hull.mesh, sea.field, 1025.0);
  HullMotion motion;
  motion.time = 12.3;
  motion.R_WB = toEigen(rotationFromRollPitchYaw(0.1, 0.02, 0.0));
  motion.p_WBo = Vector3(0.0, 0.0, -hull.draft);
  const Vector6 first = load.calcLoad(motion);
  EXPECT_EQ(load.calcLoad(motion), first);
  motion.time = 50.0;  // another evaluation in between must not change the next one
  load.calcLoad(motion);
  motion.time = 12.3;
  EXPECT_EQ(load.calcLoad(motion), first);
}

// the helper thread sums a fixed half of the triangles, the halves added in a fixed order:
// with one thread or two, the load is the same bit for bit, whichever thread sums the second
// half (the caller takes it back when the helper is late); many evaluations in a row, so that
// both orders happen. Run under ThreadSanitizer by scripts/test.sh.
TEST(FroudeKrylovFast, TwoThreadsGiveTheOneThreadLoadBitForBit) {
  const double rho = 1025.0;
  int compared = 0;
  for (const Hull& hull : hulls()) {
    if (hull.name != "wigley" && hull.name != "box") continue;
    for (const Sea& sea : seas()) {
      WaveLoadOptions one, two;
      one.threads = 1;
      two.threads = 2;
      const FroudeKrylovLoad single(hull.mesh, sea.field, rho, one);
      const FroudeKrylovLoad pair(hull.mesh, sea.field, rho, two);
      ASSERT_EQ(single.getThreadCount(), 1);
      ASSERT_EQ(pair.getThreadCount(), 2);
      for (const Pose& pose : kPoses) {
        for (int i = 0; i < 8; ++i) {
          HullMotion motion;
          motion.time = 3.0 + 5.3 * i;
          motion.R_WB = toEigen(rotationFromRollPitchYaw(pose.roll, pose.pitch, pose.yaw));
          motion.p_WBo = Vector3(pose.x, pose.y, pose.heave - hull.draft);
          const Vector6 expected = single.calcLoad(motion);
          EXPECT_EQ(pair.calcLoad(motion), expected)
              << hull.name << " " << sea.name << " " << pose.name << " t " << motion.time;
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 2 * 5 * 4 * 8);
}

// prepareLoad hands the helper its chunks, which the caller's other loads overlap (the
// vessel force prepares every load, then sums them): whatever was prepared, calcLoad gives
// the one-thread load of its own motion, bit for bit; a prepare left uncollected (another
// load threw in between) is settled by the next call or by the load's end. Under TSan.
TEST(FroudeKrylovFast, TwoThreadsGiveTheOneThreadLoadWhateverWasPrepared) {
  const Hull hull = hulls()[2];
  ASSERT_EQ(hull.name, "wigley");
  const Sea sea = seas()[1];
  WaveLoadOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const FroudeKrylovLoad single(hull.mesh, sea.field, 1025.0, one);
  const auto motionAt = [&](double t, double heave) {
    HullMotion motion;
    motion.time = t;
    motion.R_WB = toEigen(rotationFromRollPitchYaw(0.05, -0.01, 0.2));
    motion.p_WBo = Vector3(0.0, 0.0, heave - hull.draft);
    return motion;
  };
  const HullMotion a = motionAt(12.0, 0.3), b = motionAt(12.0, -0.2), c = motionAt(14.0, 0.3);
  const Vector6 load_a = single.calcLoad(a), load_b = single.calcLoad(b),
                load_c = single.calcLoad(c);
  ASSERT_NE(load_a, load_b);
  ASSERT_NE(load_a, load_c);
  for (int repeat = 0; repeat < 4; ++repeat) {
    const FroudeKrylovLoad pair(hull.mesh, sea.field, 1025.0, two);
    pair.prepareLoad(a);
    EXPECT_EQ(pair.calcLoad(a), load_a);
    pair.prepareLoad(a);
    EXPECT_EQ(pair.calcLoad(b), load_b);  // prepared for another pose
    pair.prepareLoad(a);
    EXPECT_EQ(pair.calcLoad(c), load_c);  // for another time
    pair.prepareLoad(a);
    pair.prepareLoad(b);  // a left uncollected
    EXPECT_EQ(pair.calcLoad(b), load_b);
    // another thread's evaluation while this one holds the helper: one thread there
    pair.prepareLoad(c);
    Vector6 elsewhere;
    std::thread other([&] { elsewhere = pair.calcLoad(a); });
    other.join();
    EXPECT_EQ(elsewhere, load_a);
    EXPECT_EQ(pair.calcLoad(c), load_c);
    pair.prepareLoad(b);  // never collected: the load ends with its helper's job in flight
  }
}

TEST(FroudeKrylovFast, ThreadsAreOneOrTwo) {
  const Hull hull = hulls()[2];
  const Sea sea = seas()[1];
  WaveLoadOptions options;
  options.threads = 3;
  testing::expectThrowsMentioning([&] { FroudeKrylovLoad(hull.mesh, sea.field, 1025.0, options); },
                                  {"threads", "3", "1, 2"});
  options.threads = 0;
  setenv("SHIPMOTION_FK_THREADS", "many", 1);
  testing::expectThrowsMentioning([&] { FroudeKrylovLoad(hull.mesh, sea.field, 1025.0, options); },
                                  {"SHIPMOTION_FK_THREADS", "'many'", "1 (one thread), 2"});
  setenv("SHIPMOTION_FK_THREADS", "1", 1);
  EXPECT_EQ(FroudeKrylovLoad(hull.mesh, sea.field, 1025.0, options).getThreadCount(), 1);
  setenv("SHIPMOTION_FK_THREADS", "2", 1);
  EXPECT_EQ(FroudeKrylovLoad(hull.mesh, sea.field, 1025.0, options).getThreadCount(), 2);
  unsetenv("SHIPMOTION_FK_THREADS");
  // automatic: a small hull never takes a second thread
  const Hull box = hulls()[0];
  EXPECT_EQ(FroudeKrylovLoad(box.mesh, sea.field, 1025.0, options).getThreadCount(), 1);
}

TEST(FroudeKrylovFast, SinCosIsWithinTwoUlpOfTheLibrary) {
  // phases as the load sees them: k x + eps - omega t up to hours of simulated time
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double x = -3e4 + 0.3000001 * i;
    double sn, cs;
    froude_krylov::calcSinCos(x, sn, cs);
    worst = std::max({worst, std::fabs(sn - std::sin(x)), std::fabs(cs - std::cos(x))});
  }
  EXPECT_LE(worst, 2.3e-16);
  double sn, cs;
  froude_krylov::calcSinCos(3e5, sn, cs);  // beyond the reduction: the library's
  EXPECT_EQ(sn, std::sin(3e5));
  EXPECT_EQ(cs, std::cos(3e5));
}

TEST(FroudeKrylovFast, ExpIsWithinTwoUlpOfTheLibrary) {
  // k z from the deepest point of any hull to the crest; relative to e^x (2 ulp = 4.4e-16)
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double x = -708.0 + 0.00708000001 * i;
    const double exact = std::exp(x);
    worst = std::max(worst, std::fabs(froude_krylov::calcExpKernel(x) - exact) / exact);
  }
  EXPECT_LE(worst, 4.5e-16);
  EXPECT_EQ(froude_krylov::calcExpKernel(0.0), 1.0);
}

}  // namespace
}  // namespace shipmotion
