// Tests: src/run/Checkpoint.hpp — values, sequences, text and a Kokkos view come back exactly
// as written; a truncated or altered file is recognised (verify) and a section read under the
// wrong name or size is refused; one `checkpoint(ar)` member saves and loads the same state
// (PitchDynamics: the continued ODE is bit-identical to the uninterrupted one); when the
// schedule of src/run/RunCheckpoint.hpp says a checkpoint is due.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <deque>
#include <filesystem>
#include <fstream>
#include <thread>
#include "coupling/hinge/LinearHinge.hpp"
#include "coupling/kinematics/FourierSeries.hpp"
#include "coupling/pitch/PitchDynamics.hpp"
#include "src/run/Checkpoint.hpp"
#include "src/run/RunCheckpoint.hpp"
#include "tests/src/CliRun.hpp"

namespace fs = std::filesystem;
using namespace wingbeat;

namespace {

struct Pod {
  int a;
  double b;
};

void writeSample(const std::string& path, Kokkos::View<float*> v) {
  CheckpointWriter w(path);
  w.value("pod", Pod{7, 0.1});
  w.sequence("seq", std::deque<double>{1.5, -2.25, 1e-300});
  w.text("text", "hello");
  w.view("view", v);
  w.finish();
}

}  // namespace

TEST(Checkpoint, RoundTripOfValuesSequencesTextAndViews) {
  const fs::path d = wingbeat::testing::freshTempDir("wingbeat_ckpt_format");
  Kokkos::View<float*> v("v", 1000), back("back", 1000);
  Kokkos::parallel_for("fill", 1000, KOKKOS_LAMBDA(int i) { v(i) = 1.0f / float(i + 1); });
  writeSample((d / "c.bin").string(), v);
  EXPECT_EQ(CheckpointReader::verify((d / "c.bin").string()), "");

  CheckpointReader r((d / "c.bin").string());
  Pod p{};
  std::vector<double> s;
  std::string t;
  r.value("pod", p);
  r.sequence("seq", s);
  r.text("text", t);
  r.view("view", back);
  EXPECT_EQ(p.a, 7);
  EXPECT_EQ(p.b, 0.1);
  EXPECT_EQ(s, (std::vector<double>{1.5, -2.25, 1e-300}));
  EXPECT_EQ(t, "hello");
  auto hv = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), back);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(hv(i), hb(i)) << i;
  const auto sec = CheckpointReader::sections((d / "c.bin").string());
  ASSERT_EQ(sec.size(), 5u);
  EXPECT_EQ(sec[3].name, "view");
  EXPECT_EQ(sec[3].bytes, 4000u);
  EXPECT_EQ(sec[4].name, "end");
  fs::remove_all(d);
}

TEST(Checkpoint, DamageAndWrongSectionsAreRecognised) {
  const fs::path d = wingbeat::testing::freshTempDir("wingbeat_ckpt_damage");
  Kokkos::View<float*> v("v", 100);
  const std::string path = (d / "c.bin").string();
  writeSample(path, v);
  const std::string full = wingbeat::testing::readAll(path);
  wingbeat::testing::writeAll(d / "t.bin", full.substr(0, full.size() / 2));
  EXPECT_NE(CheckpointReader::verify((d / "t.bin").string()).find("truncated"), std::string::npos);
  std::string flipped = full;
  flipped[full.size() / 2] ^= 1;
  wingbeat::testing::writeAll(d / "f.bin", flipped);
  EXPECT_NE(CheckpointReader::verify((d / "f.bin").string()), "");
  wingbeat::testing::writeAll(d / "x.bin", "not a checkpoint at all");
  EXPECT_EQ(CheckpointReader::verify((d / "x.bin").string()), "not a wingbeat checkpoint");
  EXPECT_THROW(CheckpointReader((d / "x.bin").string()), std::runtime_error);

  CheckpointReader r(path);
  int wrongSize = 0;
  EXPECT_THROW(r.value("pod", wrongSize), std::runtime_error);  // 16 bytes stored, 4 asked
  CheckpointReader r2(path);
  Pod p{};
  EXPECT_THROW(r2.value("other", p), std::runtime_error);
  fs::remove_all(d);
}

TEST(Checkpoint, PitchDynamicsContinuesBitIdentically) {
  using namespace wingbeat::coupling;
  PitchDynamicsConfig cfg;
  cfg.mass.Jx_kgm2 = 2e-10;
  cfg.mass.Jy_kgm2 = 1e-10;
  cfg.mass.Jz_kgm2 = 1.1e-10;
  cfg.mass.Jyz_kgm2 = 1e-11;
  cfg.hinge = std::make_shared<const LinearHinge>(2e-6);
  cfg.flapping = std::make_shared<const FourierSeries>(100.0, 0.0, std::vector<double>{0.5}, std::vector<double>{0.2});
  cfg.scheme = PitchScheme::PredictorCorrector;  // uses the held load of the previous step
  const auto load = [](int n) { return PitchLoad{1e-7 * std::sin(0.1 * n), 0.0}; };
  PitchDynamics a(cfg, 0.0, 0.5, 0.0), b(cfg, 0.0, 0.5, 0.0);
  const fs::path d = wingbeat::testing::freshTempDir("wingbeat_ckpt_pitch");
  for (int n = 0; n < 37; ++n) a.step(1e-5, load(n));
  {
    CheckpointWriter w((d / "p.bin").string());
    a.checkpoint(w);
    w.finish();
  }
  CheckpointReader r((d / "p.bin").string());
  b.checkpoint(r);
  for (int n = 37; n < 80; ++n) {
    a.step(1e-5, load(n));
    b.step(1e-5, load(n));
  }
  EXPECT_EQ(a.theta_rad(), b.theta_rad());
  EXPECT_EQ(a.thetaDot_rad_s(), b.thetaDot_rad_s());
  EXPECT_EQ(a.t_s(), b.t_s());
  fs::remove_all(d);
}

TEST(Checkpoint, ScheduleEveryStepsMinutesAndAtTheEnd) {
  CheckpointSchedule off(0, 0, 100);
  EXPECT_FALSE(off.due(100));
  CheckpointSchedule steps(30, 0, 100);
  EXPECT_FALSE(steps.due(29));
  EXPECT_TRUE(steps.due(60));
  EXPECT_FALSE(steps.due(99));
  EXPECT_TRUE(steps.due(100));  // the end of a run with checkpoints on
  CheckpointSchedule minutes(0, 5e-4, 100);  // 30 ms
  minutes.written();
  EXPECT_FALSE(minutes.due(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  EXPECT_TRUE(minutes.due(2));
  minutes.written();
  EXPECT_FALSE(minutes.due(3));
}
