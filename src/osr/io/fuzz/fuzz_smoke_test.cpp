// The fuzz targets' smoke mode in every build (release and ASan+UBSan, `make test`): each
// target's seeds, then a fixed number of deterministic mutations of them (about a second a
// target under ASan): bit flips, cuts, copies and the numbers that broke readers before
// (wrapped, negative, huge, NaN). The coverage-guided long runs are libFuzzer's (preset
// `fuzz`, docs/fuzzing.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "osr/io/fuzz/fuzz_targets.hpp"

namespace osr::io::fuzz {
namespace {

using Target = int (*)(const std::uint8_t*, std::size_t);

std::vector<std::string> seeds(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(OSR_SOURCE_DIR) / "src/osr/io/fuzz/corpus" / name;
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    out.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// One to four edits of `s`.
std::string mutate(std::string s, std::mt19937_64& rng) {
  static const char* const kNumbers[] = {"4294967296", "-1",     "99999999999999999999", "1e300",
                                         "nan",        "0",      "2147483648",           "-0",
                                         "inf",        "1e-320", "18446744073709551617"};
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    if (s.empty()) s.push_back('0');
    const std::size_t at = rng() % s.size();
    switch (rng() % 6) {
      case 0:  // a bit flip
        s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8)));
        break;
      case 1:  // cut the tail
        s.resize(at);
        break;
      case 2: {  // a digit run becomes an awkward number
        const std::size_t d = s.find_first_of("0123456789", at);
        if (d == std::string::npos) break;
        const std::size_t end = s.find_first_not_of("0123456789.", d);
        s.replace(d, (end == std::string::npos ? s.size() : end) - d,
                  kNumbers[rng() % std::size(kNumbers)]);
        break;
      }
      case 3: {  // copy a piece elsewhere (concatenated: GCC 12 misreads insert as overlapping)
        const std::string piece = s.substr(at, std::min<std::size_t>(rng() % 64, s.size() - at));
        const std::size_t to = rng() % s.size();
        s = s.substr(0, to) + piece + s.substr(to);
        break;
      }
      case 4:  // delete a piece
        s.erase(at, std::min<std::size_t>(rng() % 16, s.size() - at));
        break;
      default:  // a random byte
        s[at] = static_cast<char>(rng());
        break;
    }
  }
  return s;
}

// OSR_FUZZ_SMOKE_SCALE=N runs N times as many mutations (a longer run without clang).
long long scaled(int mutations) {
  const char* scale = std::getenv("OSR_FUZZ_SMOKE_SCALE");
  return scale ? mutations * std::max(1LL, std::atoll(scale)) : mutations;
}

void smoke(const std::string& name, Target target, int base_mutations) {
  const long long mutations = scaled(base_mutations);
  const std::vector<std::string> corpus = seeds(name);
  ASSERT_FALSE(corpus.empty()) << name;
  const auto run = [&](const std::string& s) {
    target(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  };
  for (const std::string& s : corpus) run(s);
  std::mt19937_64 rng(18);
  for (long long i = 0; i < mutations; ++i) run(mutate(corpus[i % corpus.size()], rng));
}

TEST(FuzzSmokeTest, Pcd) { smoke("pcd", pcd, 8000); }
TEST(FuzzSmokeTest, Ply) { smoke("ply", ply, 6000); }
TEST(FuzzSmokeTest, ScanRaw) { smoke("scan_raw", scan_raw, 10000); }
TEST(FuzzSmokeTest, HeadConfig) { smoke("head_config", head_config, 500); }
TEST(FuzzSmokeTest, RobotConfig) { smoke("robot_config", robot_config, 300); }
TEST(FuzzSmokeTest, EigenModel) { smoke("eigen_model", eigen_model, 8000); }
TEST(FuzzSmokeTest, VocAnnotation) { smoke("voc_annotation", voc_annotation, 6000); }
TEST(FuzzSmokeTest, TemplatesJson) { smoke("templates_json", templates_json, 10000); }

}  // namespace
}  // namespace osr::io::fuzz
