// Clouds as users bring them (issue 15): PLY read back, PCD normals and viewpoints, the same
// unorganised synthetic cloud measured from PLY and from PCD, and bad files refused.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "osr/cloud/scan_measurement.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/pcd.hpp"
#include "osr/io/ply.hpp"
#include "osr/synthetic/synthetic_scene.hpp"

namespace osr::io {
namespace {

const char* kHeaderXyzNormalLabel =
    "property float x\nproperty float y\nproperty float z\n"
    "property float nx\nproperty float ny\nproperty float nz\nproperty int label\n";

TEST(CloudFileTest, AsciiPlyWithNormalsLabelsAndComments) {
  const std::string ply = std::string("ply\nformat ascii 1.0\ncomment viewpoint 0 0 1.5\n") +
                          "comment floor_normal 0 -1 0\nelement vertex 2\n" +
                          kHeaderXyzNormalLabel +
                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                          "1 2 3 0 0 1 7\nnan 0 0 0 1 0 3\n3 0 1 2\n";
  const CloudFile c = parse_ply(ply, "a.ply");
  ASSERT_EQ(c.grid.width, 2);
  EXPECT_EQ(c.grid.height, 1);
  EXPECT_EQ(c.grid.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_FALSE(c.grid.points[1].allFinite());
  ASSERT_EQ(c.normals.size(), 2u);
  EXPECT_EQ(c.normals[0], Eigen::Vector3f(0, 0, 1));
  ASSERT_EQ(c.grid.labels.size(), 2u);
  EXPECT_EQ(c.grid.labels[0], 7u);
  ASSERT_TRUE(c.viewpoint && c.floor_normal);
  EXPECT_EQ(*c.viewpoint, Eigen::Vector3d(0, 0, 1.5));
  EXPECT_EQ(*c.floor_normal, Eigen::Vector3d(0, -1, 0));
}

TEST(CloudFileTest, BinaryPlyOfAnyNumericTypes) {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty double x\n"
      "property uchar red\nproperty float y\nproperty short z\nend_header\n";
  for (int p = 0; p < 2; ++p) {
    const double x = 0.5 + p;
    const unsigned char red = 9;
    const float y = -2.0f * p;
    const std::int16_t z = static_cast<std::int16_t>(3 + p);
    ply.append(reinterpret_cast<const char*>(&x), 8);
    ply.append(reinterpret_cast<const char*>(&red), 1);
    ply.append(reinterpret_cast<const char*>(&y), 4);
    ply.append(reinterpret_cast<const char*>(&z), 2);
  }
  const CloudFile c = parse_ply(ply, "b.ply");
  ASSERT_EQ(c.grid.size(), 2u);
  EXPECT_EQ(c.grid.points[1], Eigen::Vector3f(1.5f, -2.0f, 4.0f));
  EXPECT_TRUE(c.normals.empty());
  EXPECT_FALSE(c.grid.has_labels());
}

TEST(CloudFileTest, OurOwnPlyReadsBack) {
  PointGrid grid(3, 1);
  grid.points[0] = {1, 2, 3};
  grid.points[2] = {-1, 0.5f, 0};
  const CloudFile c = parse_ply(format_ply(grid, {}), "own.ply");
  ASSERT_EQ(c.grid.size(), 2u);
  EXPECT_EQ(c.grid.points[1], Eigen::Vector3f(-1, 0.5f, 0));
}

TEST(CloudFileTest, BadPlyFilesGiveOneClearError) {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\n";
  const std::string xyz = "property float x\nproperty float y\nproperty float z\nend_header\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"not ply", "PLY"},
      {head + xyz + "1 2 3\n4 5 6\n", "truncated"},  // 2 of 3 vertices
      {head + "property float x\nproperty float y\nproperty float q\nend_header\n1 2 3\n1 2 3\n1 2 "
              "3\n",
       "x, y and z"},
      {head + xyz + "1 2 3\n4 five 6\n7 8 9\n", "not a number"},
      {head + xyz + "1 2 3\n4 5\n7 8 9\n", "values"},
      {"ply\nformat binary_big_endian 1.0\nelement vertex 1\n" + xyz + "123456789012", "format"},
      {"ply\nformat binary_little_endian 1.0\nelement vertex 2\n" + xyz + "12345678901234",
       "truncated"},
      {head + "property float x\n", "end_header"},
      {"ply\nformat ascii 1.0\n" + xyz, "vertex"},
      {head + "property float64x x\n" + xyz, "property"},
      {"ply\nformat ascii 1.0\ncomment floor_normal 0 0 0\nelement vertex 1\n" + xyz + "1 2 3\n",
       "floor_normal"},
  };
  for (const auto& [bytes, what] : cases) {
    try {
      parse_ply(bytes, "bad.ply");
      ADD_FAILURE() << "accepted: " << bytes;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("bad.ply"), std::string::npos) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
}

TEST(CloudFileTest, PcdNormalsViewpointAndFloorNormal) {
  const std::string pcd =
      "# .PCD v0.7\n# floor_normal 0 -1 0\nVERSION 0.7\nFIELDS x y z normal_x normal_y normal_z\n"
      "SIZE 4 4 4 4 4 4\nTYPE F F F F F F\nCOUNT 1 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\n"
      "VIEWPOINT 0.1 0.2 0.3 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3 0 0 1\n4 5 6 nan nan nan\n";
  const CloudFile c = parse_pcd_cloud(pcd, "n.pcd");
  ASSERT_EQ(c.normals.size(), 2u);
  EXPECT_EQ(c.normals[0], Eigen::Vector3f(0, 0, 1));
  EXPECT_FALSE(c.normals[1].allFinite());
  ASSERT_TRUE(c.viewpoint && c.floor_normal);
  EXPECT_EQ(*c.viewpoint, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(*c.floor_normal, Eigen::Vector3d(0, -1, 0));
  // PCL's default viewpoint says nothing.
  const CloudFile d = parse_pcd_cloud(format_pcd(c.grid, PcdEncoding::kAscii), "d.pcd");
  EXPECT_FALSE(d.viewpoint.has_value());
  EXPECT_TRUE(d.normals.empty());
}

// The valid points of a synthetic tilt scan (a floor and a lying bottle), shuffled, as one row.
PointGrid shuffled_scan() {
  synthetic::SyntheticScene scene;
  scene.planes.push_back({});
  scene.cylinders.push_back({{1.0, 0.1, 0.035}, Eigen::Vector3d(0.8, 0.6, 0), 0.035, 0.22});
  std::mt19937_64 rng(41);
  const PointGrid grid = synthetic::render_synthetic_scan(scene, {}, rng);
  std::vector<Eigen::Vector3f> points;
  for (const auto& p : grid.points)
    if (p.allFinite()) points.push_back(p);
  std::shuffle(points.begin(), points.end(), rng);
  PointGrid row(static_cast<int>(points.size()), 1);
  row.points = points;
  return row;
}

std::string ascii_ply(const PointGrid& row) {
  std::string s = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(row.size()) +
                  "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  char line[96];
  for (const auto& p : row.points) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    s += line;
  }
  return s;
}

TEST(CloudFileTest, UnorganisedCloudAsPlyAndAsPcdGivesTheSameAnswer) {
  const PointGrid row = shuffled_scan();
  const CloudFile from_pcd = parse_pcd_cloud(format_pcd(row, PcdEncoding::kBinary), "c.pcd");
  const CloudFile from_ascii = parse_ply(ascii_ply(row), "c.ply");
  const CloudFile from_binary = parse_ply(format_ply(row, {}), "b.ply");
  ASSERT_EQ(from_ascii.grid.points, row.points);
  ASSERT_EQ(from_binary.grid.points, row.points);
  for (auto method : {cloud::PlaneMethod::kPsf, cloud::PlaneMethod::kRht}) {
    cloud::ScanMeasurementOptions o;
    o.method = method;
    const auto a = cloud::measure_scan(from_pcd.grid, o);
    EXPECT_EQ(a.normals, cloud::NormalSource::kNearestNeighbours);
    ASSERT_TRUE(a.floor.has_value());
    EXPECT_GT(std::abs(a.planes.planes[*a.floor].normal.z()), std::cos(0.5 * M_PI / 180));
    ASSERT_EQ(a.objects.size(), 1u);
    EXPECT_LT((a.objects[0].posture.center - Eigen::Vector3d(1.0, 0.1, 0.035)).norm(), 0.015);
    for (const CloudFile* ply : {&from_ascii, &from_binary}) {
      const auto b = cloud::measure_scan(ply->grid, o);
      ASSERT_EQ(b.planes.planes.size(), a.planes.planes.size());
      EXPECT_EQ(b.planes.planes[0].normal, a.planes.planes[0].normal);
      EXPECT_EQ(b.planes.planes[0].inliers, a.planes.planes[0].inliers);
      ASSERT_EQ(b.objects.size(), a.objects.size());
      EXPECT_EQ(b.objects[0].posture.center, a.objects[0].posture.center);
      EXPECT_EQ(b.labels, a.labels);
    }
  }
}

}  // namespace
}  // namespace osr::io
