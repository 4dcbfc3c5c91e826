#include "osr/io/eigen_model_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "osr/io/config_error.hpp"
#include "osr/synthetic/synthetic_bottles.hpp"

namespace osr::io {
namespace {

vision::EigenModel small_model() {
  vision::TrainingOptions o;
  o.width = 30;
  o.height = 22;
  o.k = 5;
  auto r = vision::train_eigen_model(synthetic::synthetic_template_set(1, 8), o);
  EXPECT_TRUE(r.model) << r.error;
  return *r.model;
}

std::string eigen_decode_error(const std::string& bytes) {
  try {
    decode_eigen_model(bytes, "m.osr");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << bytes.size() << " bytes";
  return {};
}

TEST(EigenModelFileTest, RoundTripsExactly) {
  const vision::EigenModel m = small_model();
  const vision::EigenModel back = decode_eigen_model(encode_eigen_model(m), "m.osr");
  EXPECT_EQ(back.width, m.width);
  EXPECT_EQ(back.height, m.height);
  EXPECT_EQ(back.k, m.k);
  EXPECT_EQ(back.templates, m.templates);
  EXPECT_EQ(back.basis, m.basis);
  EXPECT_EQ(back.singular_values, m.singular_values);
  EXPECT_EQ(back.cumulative_d, m.cumulative_d);
  EXPECT_EQ(back.cumulative_energy, m.cumulative_energy);
  EXPECT_EQ(back.template_coefficients, m.template_coefficients);
  EXPECT_EQ(back.template_boxes, m.template_boxes);
}

TEST(EigenModelFileTest, ReadsVersionOneAsWholeWindowBoxes) {
  // A version-1 file is the version-2 layout without the boxes (4·L·4 bytes), its own hash.
  const vision::EigenModel m = small_model();
  std::string bytes = encode_eigen_model(m);
  bytes.resize(bytes.size() - 8 - 16 * static_cast<size_t>(m.templates));
  bytes[8] = 1;
  std::uint64_t h = 1469598103934665603ull;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  bytes.append(reinterpret_cast<const char*>(&h), sizeof h);
  const vision::EigenModel back = decode_eigen_model(bytes, "v1.osr");
  ASSERT_EQ(back.template_boxes.size(), 4u * m.templates);
  EXPECT_EQ(back.template_boxes[2], 30.0f);
  EXPECT_EQ(back.template_boxes[3], 22.0f);
  EXPECT_EQ(back.basis, m.basis);
}

TEST(EigenModelFileTest, EveryTruncationIsAClearError) {
  const std::string bytes = encode_eigen_model(small_model());
  for (size_t n = 0; n < bytes.size(); n += (n < 64 ? 1 : 97)) {
    const std::string what = eigen_decode_error(bytes.substr(0, n));
    EXPECT_TRUE(what.find("truncated") != std::string::npos ||
                what.find("not an osr eigenspace model") != std::string::npos)
        << n << ": " << what;
  }
  EXPECT_NE(eigen_decode_error(bytes + "x").find("longer"), std::string::npos);
}

TEST(EigenModelFileTest, CorruptForeignAndNewerFilesAreRefused) {
  const std::string bytes = encode_eigen_model(small_model());
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  EXPECT_NE(eigen_decode_error(flipped).find("checksum"), std::string::npos);
  EXPECT_NE(eigen_decode_error("\x89PNG\r\n\x1a\n and more").find("not an osr"), std::string::npos);
  std::string newer = bytes;
  newer[8] = 3;
  EXPECT_NE(eigen_decode_error(newer).find("version 3"), std::string::npos);
  std::string huge_k = bytes;
  huge_k[20] = static_cast<char>(0xff);  // K far above the rank
  EXPECT_NE(eigen_decode_error(huge_k).find("K"), std::string::npos);
}

TEST(EigenModelFileTest, WritesAtomicallyAndReadsBack) {
  const std::string dir = ::testing::TempDir() + "osr_eigen_model_file_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/model.osr";
  const vision::EigenModel m = small_model();
  write_eigen_model(m, path);
  EXPECT_EQ(read_eigen_model(path).basis, m.basis);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_THROW(read_eigen_model(dir + "/missing.osr"), InputError);
  EXPECT_THROW(write_eigen_model(m, dir + "/no/such/dir/model.osr"), InputError);
  EXPECT_EQ(read_eigen_model(path).k, m.k);  // the failed write left the good file alone
}

// FNV-1a 64 with the standard offset basis: the published test vectors.
std::uint64_t trailing_hash(const std::string& bytes) {
  std::uint64_t h = 0;
  std::memcpy(&h, bytes.data() + bytes.size() - 8, 8);
  return h;
}

std::uint64_t fnv1a_64(const std::string& bytes, std::uint64_t basis) {
  std::uint64_t h = basis;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

TEST(EigenModelFileTest, ChecksumIsStandardFnv1a64AndOldFilesAreStillRead) {
  EXPECT_EQ(fnv1a_64("a", 14695981039346656037ull), 0xaf63dc4c8601ec8cull);  // published vector
  const vision::EigenModel m = small_model();
  const std::string bytes = encode_eigen_model(m);
  const std::string body = bytes.substr(0, bytes.size() - 8);
  EXPECT_EQ(trailing_hash(bytes), fnv1a_64(body, 14695981039346656037ull));
  // A file written before issue 18 (the basis one digit short) still loads.
  std::string old = body;
  const std::uint64_t h = fnv1a_64(body, 1469598103934665603ull);
  old.append(reinterpret_cast<const char*>(&h), 8);
  EXPECT_EQ(decode_eigen_model(old, "old.osr").basis, m.basis);
}

// Issue 18: a model with NaN coefficients and a valid checksum loaded.
TEST(EigenModelFileTest, NonFiniteValuesWithAValidChecksumAreRefused) {
  const vision::EigenModel m = small_model();
  const auto with_hash = [](std::string body) {
    const std::uint64_t h = fnv1a_64(body, 14695981039346656037ull);
    body.append(reinterpret_cast<const char*>(&h), 8);
    return body;
  };
  const std::string bytes = encode_eigen_model(m);
  const std::size_t coefficients = bytes.size() - 8 - 16 * static_cast<std::size_t>(m.templates) -
                                   4 * static_cast<std::size_t>(m.templates) * (m.k + 1);
  std::string nan = bytes.substr(0, bytes.size() - 8);
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + coefficients + 4, &q, 4);
  EXPECT_EQ(eigen_decode_error(with_hash(nan)),
            "m.osr: key 'coefficients': value 1 is not a finite number");
  std::string inf = bytes.substr(0, bytes.size() - 8);
  const double i = std::numeric_limits<double>::infinity();
  std::memcpy(inf.data() + 36, &i, 8);  // d_1
  EXPECT_EQ(eigen_decode_error(with_hash(inf)),
            "m.osr: key 'singular_values': value 0 is not a finite number");
}

}  // namespace
}  // namespace osr::io
