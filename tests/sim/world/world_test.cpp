// Golden tests of the world frame conventions: ego-frame transforms, angle wrapping, footprints
// and the road map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/world/world.hpp"
#include "tests/support/test_tmp.hpp"

namespace bevsim {
namespace {

// A checkpoint's file hash is its body's hash carried on over the checksum (agent/checkpoint.cpp).
TEST(Fnv1a, HashingPartsInOrderGivesTheWholeHash) {
  const std::string a = "network body", b = "0123456789abcdef";
  EXPECT_EQ(hex16(fnv1a(b, fnv1a(a))), fnv1a_hex(a + b));
  EXPECT_NE(hex16(fnv1a(a, fnv1a(b))), fnv1a_hex(a + b));  // order matters
  EXPECT_EQ(fnv1a_hex(""), hex16(kFnv1aOffsetBasis));
  EXPECT_EQ(fnv1a_hex("a"), "44bd8ad473cd9906");  // the value every stored hash was made with
}

TEST(EgoFrame, PointAheadAndLeft) {
  const Pose ego{100.0, 50.0, M_PI / 2};  // facing north
  // 10 m ahead of a north-facing ego is 10 m north; 5 m to its left is 5 m west.
  const Vec2 ahead = world_from_body(ego, {10.0, 0.0});
  EXPECT_NEAR(ahead.x(), 100.0, 1e-12);
  EXPECT_NEAR(ahead.y(), 60.0, 1e-12);
  const Vec2 left = world_from_body(ego, {0.0, 5.0});
  EXPECT_NEAR(left.x(), 95.0, 1e-12);
  EXPECT_NEAR(left.y(), 50.0, 1e-12);
  const Vec2 back = body_from_world(ego, Vec2(95.0, 60.0));
  EXPECT_NEAR(back.x(), 10.0, 1e-12);
  EXPECT_NEAR(back.y(), 5.0, 1e-12);
  const Pose rel = body_from_world(ego, Pose{100.0, 60.0, M_PI});
  EXPECT_NEAR(rel.yaw, M_PI / 2, 1e-12);
}

TEST(WrapAngle, StaysInHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(2 * M_PI + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.25), -0.25, 1e-12);
}

TEST(Actor, CornersAreCounterClockwiseFromFrontLeft) {
  Actor a;
  a.pose = {0.0, 0.0, 0.0};
  a.length = 4.0;
  a.width = 2.0;
  const auto c = a.corners();
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(c[0].x(), 2.0, 1e-12);   // front-left
  EXPECT_NEAR(c[0].y(), 1.0, 1e-12);
  EXPECT_NEAR(c[1].x(), -2.0, 1e-12);  // rear-left
  EXPECT_NEAR(c[2].y(), -1.0, 1e-12);  // rear-right
  EXPECT_NEAR(c[3].x(), 2.0, 1e-12);   // front-right
  EXPECT_NEAR(c[3].y(), -1.0, 1e-12);
}

TEST(RoadMap, FinalizeBuildsBoundariesAndIndex) {
  RoadMap map;
  Lane lane;
  lane.id = "e_0";
  lane.centreline = {{0.0, 0.0}, {100.0, 0.0}};
  lane.width = 4.0;
  map.lanes.push_back(lane);
  map.finalize();
  ASSERT_TRUE(map.lane_index("e_0").has_value());
  EXPECT_FALSE(map.lane_index("nope").has_value());
  const Lane& l = map.lanes[0];
  EXPECT_NEAR(l.left_boundary[0].y(), 2.0, 1e-12);
  EXPECT_NEAR(l.right_boundary[1].y(), -2.0, 1e-12);
  EXPECT_EQ(l.polygon.size(), 4u);
  EXPECT_NEAR(l.length(), 100.0, 1e-12);
  EXPECT_NEAR(map.min_corner.y(), -2.0, 1e-12);
  EXPECT_NEAR(map.max_corner.x(), 100.0, 1e-12);
}

}  // namespace
// ---- atomic writes ----------------------------------------------------------------------------

std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir = bevsim::test::test_tmp_dir("world") / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<std::string> names_in(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(WriteFileAtomic, ThroughASymbolicLinkKeepsTheLinkAndReplacesItsTarget) {
  const auto dir = fresh_dir("symlink");
  std::filesystem::create_directories(dir / "shared");
  write_file_atomic((dir / "shared" / "real.json").string(), "old");
  std::filesystem::create_symlink(dir / "shared" / "real.json", dir / "link.json");
  write_file_atomic((dir / "link.json").string(), "new");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.json"));
  EXPECT_EQ(read_file((dir / "shared" / "real.json").string()), "new");
}

TEST(AtomicFileSet, AFailedAddLeavesEveryEarlierFileAsItWasAndNoTemporary) {
  const auto dir = fresh_dir("set-fails");
  write_file_atomic((dir / "a.json").string(), "a1");
  std::filesystem::create_directory(dir / "b.json");  // a folder where the set writes a file
  {
    AtomicFileSet files;
    files.add((dir / "a.json").string(), "a2");
    EXPECT_THROW(files.add((dir / "b.json").string(), "b2"), Error);
  }
  EXPECT_EQ(read_file((dir / "a.json").string()), "a1");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.json", "b.json"}));
}

TEST(AtomicFileSet, CommitReplacesEveryFile) {
  const auto dir = fresh_dir("set-commits");
  write_file_atomic((dir / "a.json").string(), "a1");
  AtomicFileSet files;
  files.add((dir / "a.json").string(), "a2");
  files.add((dir / "sub" / "b.json").string(), "b2");
  EXPECT_EQ(read_file((dir / "a.json").string()), "a1") << "nothing replaced before the commit";
  files.commit();
  EXPECT_EQ(read_file((dir / "a.json").string()), "a2");
  EXPECT_EQ(read_file((dir / "sub" / "b.json").string()), "b2");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.json", "sub"}));
}

}  // namespace bevsim
