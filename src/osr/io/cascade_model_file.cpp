#include "osr/io/cascade_model_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "osr/io/atomic_file.hpp"
#include "osr/io/config_error.hpp"

namespace osr::io {
namespace {

constexpr char kCascadeMagic[8] = {'O', 'S', 'R', 'C', 'A', 'S', 'C', 'D'};
constexpr char kEigenMagic[8] = {'O', 'S', 'R', 'E', 'I', 'G', 'E', 'N'};
constexpr size_t kHeader = 8 + 4 + 8;
constexpr std::uint64_t kMaxBody = 1ull << 31;

std::uint64_t hash_bytes(const char* data, size_t n) {  // FNV-1a, as the eigen-model file
  std::uint64_t h = 1469598103934665603ull;
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

std::string read_all(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "", "no such model file");
  if (std::filesystem::file_size(path, ec) > kMaxBody)
    throw InputError(path, "", "not an osr model (file too large)");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "", "cannot open the model file");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

nlohmann::json options_json(const vision::LitterCascadeModel& m) {
  const vision::ProposalOptions& p = m.options.proposals;
  const vision::VerifierOptions& v = m.verifier.options();
  nlohmann::json j = {{"method", "cascade"},
                      {"trained_on", m.trained_on},
                      {"proposals",
                       {{"ground_windows", p.ground_windows},
                        {"lightness_contrast", p.lightness_contrast},
                        {"colour_contrast", p.colour_contrast},
                        {"work_width", p.work_width},
                        {"min_side", p.min_side},
                        {"max_side_fraction", p.max_side_fraction},
                        {"dedupe_iou", p.dedupe_iou},
                        {"stack_overlap", p.stack_overlap},
                        {"stack_gap", p.stack_gap},
                        {"join_sideways", p.join_sideways},
                        {"texture_gain", p.texture_gain}}},
                      {"cascade",
                       {{"min_confidence", m.options.min_confidence},
                        {"nms_iou", m.options.nms_iou},
                        {"nms_cover", m.options.nms_cover},
                        {"max_detections", m.options.max_detections}}},
                      {"verifier_options",
                       {{"crop_size", v.crop_size},
                        {"context", v.context},
                        {"chroma_hog", v.chroma_hog},
                        {"trees", v.trees},
                        {"max_depth", v.max_depth},
                        {"min_sample_count", v.min_sample_count}}}};
  // Only photo models resize the frame; street model files stay as they were.
  if (m.options.frame_width != 0) j["cascade"]["frame_width"] = m.options.frame_width;
  if (m.options.relative_confidence != 0)
    j["cascade"]["relative_confidence"] = m.options.relative_confidence;
  // Files of models without a box refiner stay as they were.
  if (m.refiner.trained()) {
    j["cascade"]["refine_from"] = m.options.refine_from;
    j["refiner"] = {{"ridge", m.refiner.options().ridge},
                    {"max_offset", m.refiner.options().max_offset},
                    {"feature_length", m.refiner.feature_length()},
                    {"weights", m.refiner.weights()}};
  }
  // Only other verifiers than the forest name their classifier; a file without the key holds a
  // forest.
  if (v.classifier != "rtrees") {
    j["verifier_options"]["classifier"] = v.classifier;
    j["verifier_options"]["svm_c"] = v.svm_c;
    j["verifier_options"]["svm_gamma"] = v.svm_gamma;
    j["verifier_options"]["svm_max_background"] = v.svm_max_background;
  }
  if (v.classifier == "rtrees_cnn") {
    j["verifier_options"]["cnn_gate"] = v.cnn_gate;
    j["verifier_options"]["cnn_weight"] = v.cnn_weight;
    j["verifier_options"]["cnn_epochs"] = v.cnn_epochs;
    j["verifier_options"]["cnn_width"] = v.cnn_width;
  }
  return j;
}

// The box refiner of a file's JSON; it must take the verifier's descriptors.
vision::BoxRefiner refiner_from(const nlohmann::json& r, const vision::VerifierOptions& vo,
                                const std::string& file) {
  vision::BoxRefinerOptions ro;
  ro.ridge = r.at("ridge").get<double>();
  ro.max_offset = r.at("max_offset").get<double>();
  if (const std::string bad = ro.validate(); !bad.empty()) throw InputError(file, "refiner", bad);
  const int length = r.at("feature_length").get<int>();
  if (length != vision::LitterVerifier::descriptor_length(vo))
    throw InputError(file, "refiner.feature_length",
                     std::to_string(length) + ", but the verifier's descriptors are " +
                         std::to_string(vision::LitterVerifier::descriptor_length(vo)) + " long");
  auto weights = r.at("weights").get<std::vector<float>>();
  if (weights.size() != static_cast<size_t>(4 * (length + 1)) ||
      !std::all_of(weights.begin(), weights.end(), [](float w) { return std::isfinite(w); }))
    throw InputError(file, "refiner.weights",
                     "expected " + std::to_string(4 * (length + 1)) + " finite numbers");
  return vision::BoxRefiner::from_weights(std::move(weights), length, ro);
}

}  // namespace

std::string model_file_method(const std::string& path) {
  const std::string bytes = read_all(path);
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kCascadeMagic, 8) == 0) return "cascade";
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kEigenMagic, 8) == 0) return "eigenspace";
  return "";
}

std::string encode_cascade_model(const vision::LitterCascadeModel& m) {
  nlohmann::json j = options_json(m);
  j["verifier"] = m.verifier.serialise();
  const std::string body = j.dump();
  std::string out(kCascadeMagic, 8);
  const std::uint32_t version = kCascadeModelVersion;
  const std::uint64_t n = body.size();
  out.append(reinterpret_cast<const char*>(&version), 4);
  out.append(reinterpret_cast<const char*>(&n), 8);
  out += body;
  const std::uint64_t h = hash_bytes(out.data(), out.size());
  out.append(reinterpret_cast<const char*>(&h), 8);
  return out;
}

vision::LitterCascadeModel decode_cascade_model(const std::string& bytes, const std::string& file) {
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kEigenMagic, 8) == 0)
    throw InputError(file, "magic",
                     "an eigenspace model (OSREIGEN), not a cascade model: use --method "
                     "eigenspace or train with --method cascade");
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kCascadeMagic, 8) != 0)
    throw InputError(file, "magic", "not a cascade model file (expected OSRCASCD)");
  if (bytes.size() < kHeader + 8) throw InputError(file, "", "truncated: no room for the header");
  std::uint32_t version = 0;
  std::uint64_t n = 0;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&n, bytes.data() + 12, 8);
  if (version != kCascadeModelVersion)
    throw InputError(file, "version",
                     "format version " + std::to_string(version) + ", this build reads " +
                         std::to_string(kCascadeModelVersion));
  if (n > kMaxBody || bytes.size() != kHeader + n + 8)
    throw InputError(file, "length",
                     "the file holds " + std::to_string(bytes.size()) + " bytes, its header says " +
                         std::to_string(kHeader + n + 8) + " (truncated or padded)");
  std::uint64_t h = 0;
  std::memcpy(&h, bytes.data() + kHeader + n, 8);
  if (h != hash_bytes(bytes.data(), kHeader + n))
    throw InputError(file, "hash", "the FNV-1a hash does not match: the file is corrupt");
  vision::LitterCascadeModel m;
  try {
    const nlohmann::json j = nlohmann::json::parse(bytes.begin() + kHeader,
                                                   bytes.begin() + static_cast<long>(kHeader + n));
    if (j.at("method").get<std::string>() != "cascade")
      throw InputError(file, "method", "not a cascade model");
    m.trained_on = j.at("trained_on").get<std::string>();
    const auto& p = j.at("proposals");
    vision::ProposalOptions& po = m.options.proposals;
    po.ground_windows = p.at("ground_windows").get<std::vector<int>>();
    po.lightness_contrast = p.at("lightness_contrast").get<double>();
    po.colour_contrast = p.at("colour_contrast").get<double>();
    po.work_width = p.at("work_width").get<int>();
    po.min_side = p.at("min_side").get<int>();
    po.max_side_fraction = p.at("max_side_fraction").get<double>();
    po.dedupe_iou = p.at("dedupe_iou").get<double>();
    // Files written before the stacked unions have none.
    po.stack_overlap = p.value("stack_overlap", 0.0);
    po.stack_gap = p.value("stack_gap", po.stack_gap);
    po.join_sideways = p.value("join_sideways", false);
    po.texture_gain = p.value("texture_gain", 0.0);  // files before it: off
    const auto& c = j.at("cascade");
    m.options.min_confidence = c.at("min_confidence").get<double>();
    m.options.nms_iou = c.at("nms_iou").get<double>();
    m.options.nms_cover = c.value("nms_cover", 1.0);
    m.options.max_detections = c.at("max_detections").get<int>();
    m.options.frame_width = c.value("frame_width", 0);
    m.options.relative_confidence = c.value("relative_confidence", 0.0);
    m.options.refine_from = c.value("refine_from", m.options.refine_from);
    const auto& v = j.at("verifier_options");
    vision::VerifierOptions vo;
    vo.crop_size = v.at("crop_size").get<int>();
    vo.context = v.at("context").get<double>();
    vo.chroma_hog = v.value("chroma_hog", false);  // files before these features lack them
    vo.trees = v.at("trees").get<int>();
    vo.max_depth = v.at("max_depth").get<int>();
    vo.min_sample_count = v.at("min_sample_count").get<int>();
    vo.classifier = v.value("classifier", std::string("rtrees"));  // files before it: a forest
    vo.svm_c = v.value("svm_c", vo.svm_c);
    vo.svm_gamma = v.value("svm_gamma", vo.svm_gamma);
    vo.svm_max_background = v.value("svm_max_background", vo.svm_max_background);
    vo.cnn_gate = v.value("cnn_gate", vo.cnn_gate);
    vo.cnn_weight = v.value("cnn_weight", vo.cnn_weight);
    vo.cnn_epochs = v.value("cnn_epochs", vo.cnn_epochs);
    vo.cnn_width = v.value("cnn_width", vo.cnn_width);
    if (const std::string bad = m.options.validate(); !bad.empty())
      throw InputError(file, "cascade", bad);
    if (const std::string bad = vo.validate(); !bad.empty())
      throw InputError(file, "verifier_options", bad);
    m.verifier = vision::LitterVerifier::deserialise(j.at("verifier").get<std::string>(), vo);
    if (j.contains("refiner")) m.refiner = refiner_from(j.at("refiner"), vo, file);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "body", std::string("bad model body: ") + e.what());
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError(file, "verifier", e.what());
  }
  return m;
}

void write_cascade_model(const vision::LitterCascadeModel& model, const std::string& path) {
  write_file_atomically(path, encode_cascade_model(model));
}

vision::LitterCascadeModel read_cascade_model(const std::string& path) {
  return decode_cascade_model(read_all(path), path);
}

}  // namespace osr::io
