#include "osr/io/pcd.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

#include "osr/cloud/psf.hpp"
#include "osr/cloud/rht.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/detail/lzf.hpp"

namespace osr::io {
namespace {

PointGrid sample_grid(bool labels) {
  PointGrid grid(7, 5);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(-2.f, 2.f);
  for (std::size_t p = 0; p < grid.size(); ++p) {
    if (p % 6 != 2) grid.points[p] = {u(rng), u(rng), u(rng)};
  }
  if (labels) {
    grid.labels.resize(grid.size());
    for (std::size_t p = 0; p < grid.size(); ++p)
      grid.labels[p] = static_cast<std::uint32_t>(p % 4 + 100 * (p % 2));
  }
  return grid;
}

void expect_same(const PointGrid& a, const PointGrid& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_EQ(a.labels, b.labels);
  for (std::size_t p = 0; p < a.size(); ++p) {
    ASSERT_EQ(a.points[p].allFinite(), b.points[p].allFinite()) << p;
    if (a.points[p].allFinite()) {
      EXPECT_EQ(a.points[p], b.points[p]) << p;
    }
  }
}

std::string pcd_error_of(const std::string& bytes) {
  try {
    parse_pcd(bytes, "bad.pcd");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LzfTest, RoundTripsRandomAndRepetitiveData) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<std::uint8_t> in(static_cast<std::size_t>(rng() % 20000));
    const int alphabet = 1 + trial * 13;
    for (auto& b : in) b = static_cast<std::uint8_t>(rng() % alphabet);
    const auto packed = detail::lzf_compress(in);
    const auto back = detail::lzf_decompress(packed.data(), packed.size(), in.size());
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(*back, in);
    if (alphabet == 1 && in.size() > 1000) {
      EXPECT_LT(packed.size(), in.size() / 20);
    }
  }
}

TEST(LzfTest, RejectsCorruptStreams) {
  std::vector<std::uint8_t> in(5000, 42);
  auto packed = detail::lzf_compress(in);
  EXPECT_FALSE(detail::lzf_decompress(packed.data(), packed.size(), in.size() + 1));
  EXPECT_FALSE(detail::lzf_decompress(packed.data(), packed.size() - 1, in.size()));
  const std::uint8_t back_ref_before_start[] = {0xE0, 0x05, 0x10};
  EXPECT_FALSE(detail::lzf_decompress(back_ref_before_start, 3, 12));
}

TEST(PcdTest, RoundTripsEveryEncodingWithLabelsAndHoles) {
  for (bool labels : {false, true}) {
    for (PcdEncoding e :
         {PcdEncoding::kAscii, PcdEncoding::kBinary, PcdEncoding::kBinaryCompressed}) {
      const PointGrid grid = sample_grid(labels);
      expect_same(grid, parse_pcd(format_pcd(grid, e), "x.pcd"));
    }
  }
}

TEST(PcdTest, WritesAndReadsAFile) {
  const auto path = std::filesystem::temp_directory_path() / "osr_pcd_test.pcd";
  const PointGrid grid = sample_grid(true);
  write_pcd(path.string(), grid, PcdEncoding::kBinaryCompressed);
  expect_same(grid, read_pcd(path.string()));
  std::filesystem::remove(path);
  EXPECT_THROW(read_pcd(path.string()), InputError);
}

TEST(PcdTest, ReadsPclsOrganisedCompressedCloud) {
  const std::string path =
      std::string(OSR_SHARED_DIR) + "/data/pointclouds/table_scene_mug_stereo_textured.pcd";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data missing: " << path;
  const PointGrid grid = read_pcd(path);
  EXPECT_EQ(grid.width, 640);
  EXPECT_EQ(grid.height, 480);
  EXPECT_FALSE(grid.has_labels());
  const std::size_t valid = grid.count_valid();
  EXPECT_GT(valid, grid.size() / 4);
  EXPECT_LT(valid, grid.size());  // stereo leaves holes
  // A table scene a metre or so in front of the camera.
  for (std::size_t p = 0; p < grid.size(); p += 97) {
    if (grid.points[p].allFinite()) {
      EXPECT_GT(grid.points[p].z(), 0.2f);
      EXPECT_LT(grid.points[p].z(), 5.0f);
    }
  }
}

// The real cloud has no truth; its table is the dominant plane: PSF's first plane holds the
// largest share of the points, and RHT's largest plane is the same.
TEST(PcdTest, RealCloudsTableIsTheDominantPlane) {
  const std::string path =
      std::string(OSR_SHARED_DIR) + "/data/pointclouds/table_scene_mug_stereo_textured.pcd";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data missing: " << path;
  const PointGrid grid = read_pcd(path);
  cloud::PsfOptions psf;
  psf.viewpoint = Eigen::Vector3d::Zero();  // the stereo camera's origin
  const cloud::PlaneSet planes = cloud::find_planes_psf(grid, psf);
  ASSERT_GE(planes.planes.size(), 1u);
  const cloud::Plane& table = planes.planes[0];
  for (const auto& p : planes.planes) EXPECT_LE(p.inliers.size(), table.inliers.size());
  EXPECT_GT(table.inliers.size(), grid.count_valid() / 3);
  EXPECT_LT(table.rms, 0.008);
  EXPECT_GT(std::abs(table.offset), 0.3);  // in front of the camera, facing it
  EXPECT_LT(table.offset, 0.0);
  cloud::RhtOptions rht;
  rht.viewpoint = Eigen::Vector3d::Zero();
  std::mt19937_64 rng(1);
  const cloud::PlaneSet by_rht = cloud::find_planes_rht(grid, rht, rng);
  ASSERT_GE(by_rht.planes.size(), 1u);
  const cloud::Plane* largest = &by_rht.planes[0];
  for (const auto& p : by_rht.planes) {
    if (p.inliers.size() > largest->inliers.size()) largest = &p;
  }
  EXPECT_GT(std::abs(largest->normal.dot(table.normal)), std::cos(2.0 * M_PI / 180));
  EXPECT_NEAR(largest->offset, table.offset, 0.01);
  std::printf("table: normal %.4f %.4f %.4f offset %.4f inliers %zu of %zu rms %.4f; planes %zu\n",
              table.normal.x(), table.normal.y(), table.normal.z(), table.offset,
              table.inliers.size(), grid.count_valid(), table.rms, planes.planes.size());
}

TEST(PcdTest, UnorganisedCloudLoadsAsOneRowAndSkipsOtherFields) {
  const std::string text =
      "VERSION .7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT "
      "1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n1 2 3 4.2e-38\nnan nan nan 0\n0.5 -1 2 "
      "0\n";
  const PointGrid grid = parse_pcd(text, "a.pcd");
  EXPECT_EQ(grid.width, 3);
  EXPECT_EQ(grid.height, 1);
  EXPECT_EQ(grid.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_FALSE(grid.valid(1, 0));
  EXPECT_EQ(grid.points[2], Eigen::Vector3f(0.5f, -1, 2));
}

TEST(PcdTest, MalformedFilesGiveOneClearError) {
  const std::string head = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  auto with = [&](const std::string& size_line, const std::string& data) {
    return head + size_line + data;
  };
  EXPECT_NE(pcd_error_of(with("WIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n", "")).find("POINTS"),
            std::string::npos);
  EXPECT_NE(pcd_error_of("FIELDS x y z\nSIZE 4 4 4\nTYPE F F Q\nWIDTH 1\nDATA ascii\n0 0 0\n")
                .find("unknown field type 'Q'"),
            std::string::npos);
  EXPECT_NE(
      pcd_error_of("FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n0 0 0\n").find("SIZE"),
      std::string::npos);
  EXPECT_NE(pcd_error_of(with("WIDTH 2\nHEIGHT 1\nDATA ascii\n", "1 2 3\n")).find("truncated"),
            std::string::npos);
  EXPECT_NE(pcd_error_of(with("WIDTH 1\nHEIGHT 1\nDATA ascii\n", "1 2    \n")).find("2 values"),
            std::string::npos);
  EXPECT_NE(pcd_error_of(with("WIDTH 1\nHEIGHT 1\nDATA ascii\n", "1 2 x\n")).find("not a number"),
            std::string::npos);
  EXPECT_NE(pcd_error_of("FIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n0 0 0\n")
                .find("x, y and z"),
            std::string::npos);
  EXPECT_NE(pcd_error_of("hello world\n").find("bad.pcd"), std::string::npos);
  EXPECT_NE(pcd_error_of("").find("DATA"), std::string::npos);
  EXPECT_NE(pcd_error_of(with("WIDTH 1\nHEIGHT 1\nDATA lzma\n", "")).find("lzma"),
            std::string::npos);

  const PointGrid grid = sample_grid(true);
  const std::string binary = format_pcd(grid, PcdEncoding::kBinary);
  EXPECT_NE(pcd_error_of(binary.substr(0, binary.size() - 5)).find("truncated binary"),
            std::string::npos);
  const std::string packed = format_pcd(grid, PcdEncoding::kBinaryCompressed);
  EXPECT_NE(pcd_error_of(packed.substr(0, packed.size() - 5)).find("truncated compressed"),
            std::string::npos);
  std::string corrupt = packed;
  corrupt[corrupt.size() - 3] = static_cast<char>(0xFF);
  corrupt[corrupt.size() - 2] = static_cast<char>(0xFF);
  EXPECT_NE(pcd_error_of(corrupt), "no error");
  std::string wrong_size = packed;
  const std::size_t sizes_at = packed.find("DATA binary_compressed\n") + 23;
  wrong_size[sizes_at + 4] = static_cast<char>(wrong_size[sizes_at + 4] + 1);
  EXPECT_NE(pcd_error_of(wrong_size).find("uncompressed size"), std::string::npos);
}

// Issue 18: a COUNT × SIZE × WIDTH that wraps 64 bits made the data-size check pass on the
// wrapped product and read out of bounds, binary and binary_compressed alike.
TEST(PcdTest, OverflowingHeadersAreRefusedBeforeAnyRead) {
  // 2^20 values of 8 bytes a field, 3·2^20 bytes a record: × WIDTH·HEIGHT ≈ 2^63 wraps.
  const std::string fields = "FIELDS x y z pad\nSIZE 4 4 4 8\nTYPE F F F F\nCOUNT 1 1 1 1048576\n";
  const std::string big = "WIDTH 200000000\nHEIGHT 1\n";
  for (const char* data : {"binary", "binary_compressed", "ascii"}) {
    const std::string e =
        pcd_error_of(fields + big + "DATA " + data + "\n" + std::string(64, '\x01'));
    EXPECT_EQ(e.rfind("bad.pcd: key '", 0), 0u) << e;
    EXPECT_TRUE(e.find("overflows") != std::string::npos ||
                e.find("truncated") != std::string::npos ||
                e.find("disagrees") != std::string::npos)
        << data << ": " << e;
  }
  // 12 000 fields of 2^20 doubles: 10^11 bytes a record, × 2·10^8 points wraps 64 bits.
  std::string names = "FIELDS x y z", sizes = "SIZE 4 4 4", types = "TYPE F F F",
              counts = "COUNT 1 1 1";
  for (int k = 0; k < 12000; ++k) {
    names += " p" + std::to_string(k);
    sizes += " 8";
    types += " F";
    counts += " 1048576";
  }
  for (const char* data : {"binary", "binary_compressed", "ascii"}) {
    EXPECT_EQ(pcd_error_of(names + "\n" + sizes + "\n" + types + "\n" + counts + "\n" + big +
                           "DATA " + data + "\n" + std::string(64, '\x01')),
              "bad.pcd: key 'COUNT': COUNT×SIZE×POINTS overflows")
        << data;
  }
  // COUNT beyond 2^20, a SIZE that wraps an int to 4, many fields of the largest count.
  EXPECT_NE(pcd_error_of("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 4294967297\nWIDTH 1\n"
                         "DATA binary\n")
                .find("key 'COUNT'"),
            std::string::npos);
  EXPECT_NE(pcd_error_of("FIELDS x y z\nSIZE 4 4 4294967300\nTYPE F F F\nWIDTH 1\nDATA binary\n")
                .find("cannot have size 4294967300"),
            std::string::npos);
}

TEST(PcdTest, WrappedOrNegativeDimensionsAreRefused) {
  const std::string fields = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
  const auto e = [&](const std::string& dims) {
    return pcd_error_of(fields + dims + "DATA ascii\n1 2 3\n");
  };
  // 4294967978 read through an int cast was 682.
  EXPECT_EQ(e("WIDTH 4294967978\nHEIGHT 1\n"),
            "bad.pcd: key 'WIDTH': 4294967978 is out of range (expected 0 … 200000000)");
  EXPECT_EQ(e("WIDTH 1\nHEIGHT -1\n"),
            "bad.pcd: key 'HEIGHT': -1 is out of range (expected 0 … 200000000)");
  EXPECT_EQ(e("WIDTH 1\nHEIGHT 1\nPOINTS -1\n"),
            "bad.pcd: key 'POINTS': -1 is out of range (expected 0 … 200000000)");
  EXPECT_EQ(e("WIDTH -5\n"), "bad.pcd: key 'WIDTH': -5 is out of range (expected 0 … 200000000)");
  EXPECT_NE(e("WIDTH 100000\nHEIGHT 100000\n").find("too many points"), std::string::npos);
  EXPECT_NE(e("WIDTH 99999999999999999999\n").find("expected an integer"), std::string::npos);
}

// A 1 KB file that declares 2·10^8 points is refused from its length, before the grid (2.4 GB)
// is made.
TEST(PcdTest, ShortDataIsRefusedBeforeTheGridIsAllocated) {
  rusage before{};
  getrusage(RUSAGE_SELF, &before);
  const std::string header = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 200000000\nDATA ";
  EXPECT_NE(pcd_error_of(header + "binary\n" + std::string(1000, '\0')).find("truncated binary"),
            std::string::npos);
  EXPECT_NE(pcd_error_of(header + "ascii\n" + std::string(1000, '1')).find("truncated"),
            std::string::npos);
  std::string sizes(8, '\0');
  const std::uint32_t packed[2] = {100, 2'400'000'000u};
  std::memcpy(sizes.data(), packed, 8);
  EXPECT_NE(pcd_error_of(header + "binary_compressed\n" + sizes + std::string(100, '\0'))
                .find("cannot hold"),
            std::string::npos);
  rusage after{};
  getrusage(RUSAGE_SELF, &after);
  EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 100 * 1024);  // KiB
}

// A random or corrupt body is no scene: coordinates beyond ±1e6 are refused.
TEST(PcdTest, RandomBodyIsRefused) {
  std::mt19937 rng(18);
  std::string body(12 * 400, '\0');
  for (char& c : body) c = static_cast<char>(rng());
  const std::string e = pcd_error_of(
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 20\nHEIGHT 20\nDATA binary\n" + body);
  EXPECT_NE(e.find("key 'DATA': point "), std::string::npos) << e;
  EXPECT_NE(e.find("(expected at most 1e6"), std::string::npos) << e;
  EXPECT_NE(pcd_error_of("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n0 2e7 0\n"),
            "no error");
}

}  // namespace
}  // namespace osr::io
