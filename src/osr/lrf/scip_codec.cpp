#include "osr/lrf/scip_codec.hpp"

#include <algorithm>
#include <cstdio>

#include "osr/core/error.hpp"

namespace osr::lrf::scip {

namespace {

constexpr std::size_t kDataLineChars = 64;

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

int to_int(std::string_view s) {
  int v = 0;
  for (char c : s) v = v * 10 + (c - '0');
  return v;
}

bool valid_tag(std::string_view tag) {
  if (tag.size() > 16) return false;
  return std::all_of(tag.begin(), tag.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == ' ' ||
           c == '.' || c == '_' || c == '+' || c == '@';
  });
}

std::string scan_command(const char* symbol, const ScanRequest& r, bool continuous) {
  char buf[64];
  if (continuous)
    std::snprintf(buf, sizeof buf, "%s%04d%04d%02d%01d%02d", symbol, r.start_step, r.end_step,
                  r.cluster, r.interval, r.scans);
  else
    std::snprintf(buf, sizeof buf, "%s%04d%04d%02d", symbol, r.start_step, r.end_step, r.cluster);
  std::string out = buf;
  if (!r.tag.empty()) out += ";" + r.tag;
  return out;
}

void set_detail(std::string* detail, std::string text) {
  if (detail) *detail = std::move(text);
}

}  // namespace

// ---- Checksums and encodings ------------------------------------------------------------

char checksum(std::string_view text) {
  unsigned sum = 0;
  for (char c : text) sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3F) + 0x30);
}

std::string encode(std::uint32_t value, int chars) {
  std::string out(static_cast<std::size_t>(chars), '0');
  for (int i = chars - 1; i >= 0; --i) {
    out[static_cast<std::size_t>(i)] = static_cast<char>((value & 0x3F) + 0x30);
    value >>= 6;
  }
  return out;
}

std::optional<std::uint32_t> decode(std::string_view text) {
  if (text.empty() || text.size() > 4) return std::nullopt;
  std::uint32_t v = 0;
  for (char c : text) {
    const int d = static_cast<unsigned char>(c) - 0x30;
    if (d < 0 || d > 0x3F) return std::nullopt;
    v = (v << 6) | static_cast<std::uint32_t>(d);
  }
  return v;
}

// ---- Commands ---------------------------------------------------------------------------

int ScanRequest::values() const {
  const int c = std::max(1, cluster);
  return (end_step - start_step + 1 + c - 1) / c;
}

std::string ScanRequest::validate() const {
  if (start_step < 0 || start_step > 9999) return "start step must be in 0..9999";
  if (end_step < start_step || end_step > 9999) return "end step must be in start..9999";
  if (cluster < 0 || cluster > 99) return "cluster count must be in 0..99";
  if (interval < 0 || interval > 9) return "scan interval must be in 0..9";
  if (scans < 0 || scans > 99) return "number of scans must be in 0..99 (0 = unlimited)";
  if (!valid_tag(tag)) return "tag must be at most 16 characters of [A-Za-z0-9 ._+@]";
  return {};
}

std::string md_command(const ScanRequest& r) {
  require_valid(r, "md_command");
  return scan_command(r.encoding == Encoding::kThreeChar ? "MD" : "MS", r, true);
}

std::string gd_command(const ScanRequest& r) {
  require_valid(r, "gd_command");
  return scan_command(r.encoding == Encoding::kThreeChar ? "GD" : "GS", r, false);
}

Command parse_command(std::string_view line) {
  Command c;
  if (line.substr(0, 7) == "SCIP2.0") {
    c.symbol = "SCIP2.0";
    line.remove_prefix(7);
  } else {
    c.symbol = std::string(line.substr(0, 2));
    line.remove_prefix(std::min<std::size_t>(2, line.size()));
  }
  const std::size_t semi = line.find(';');
  c.params = std::string(line.substr(0, semi));
  if (semi != std::string_view::npos) {
    c.has_tag = true;
    c.tag = std::string(line.substr(semi + 1));
  }
  return c;
}

ParsedScanCommand parse_scan_command(const Command& command) {
  ParsedScanCommand out;
  const bool continuous = command.symbol == "MD" || command.symbol == "MS";
  out.request.encoding = (command.symbol == "MS" || command.symbol == "GS") ? Encoding::kTwoChar
                                                                            : Encoding::kThreeChar;
  out.request.tag = command.tag;
  const std::string_view p = command.params;
  if (p.size() != (continuous ? 13u : 10u)) {
    out.error_status = "0C";
    return out;
  }
  if (!all_digits(p.substr(0, 4))) return out.error_status = "01", out;
  if (!all_digits(p.substr(4, 4))) return out.error_status = "02", out;
  if (!all_digits(p.substr(8, 2))) return out.error_status = "03", out;
  out.request.start_step = to_int(p.substr(0, 4));
  out.request.end_step = to_int(p.substr(4, 4));
  out.request.cluster = to_int(p.substr(8, 2));
  if (out.request.end_step < out.request.start_step) return out.error_status = "05", out;
  if (continuous) {
    if (!all_digits(p.substr(10, 1))) return out.error_status = "06", out;
    if (!all_digits(p.substr(11, 2))) return out.error_status = "07", out;
    out.request.interval = to_int(p.substr(10, 1));
    out.request.scans = to_int(p.substr(11, 2));
  }
  if (command.has_tag && !valid_tag(command.tag)) {
    out.error_status = command.tag.size() > 16 ? "0G" : "0H";
  }
  return out;
}

// ---- Replies ----------------------------------------------------------------------------

bool Frame::status_ok() const {
  return status_line.size() == 3 && status_line[2] == checksum(status_line.substr(0, 2));
}

std::string with_checksum(std::string_view text) {
  std::string out(text);
  out += checksum(text);
  return out;
}

std::string key_value_line(std::string_view key, std::string_view value) {
  std::string text = std::string(key) + ":" + std::string(value);
  return text + ";" + checksum(text);
}

std::string encode_reply(std::string_view echo, std::string_view status,
                         const std::vector<std::string>& lines) {
  std::string out(echo);
  out += '\n';
  out += with_checksum(status);
  out += '\n';
  for (const std::string& line : lines) {
    out += line;
    out += '\n';
  }
  out += '\n';
  return out;
}

std::vector<std::string> encode_data_block(const std::vector<std::uint16_t>& values,
                                           Encoding encoding) {
  const int chars = static_cast<int>(encoding);
  std::string joined;
  joined.reserve(values.size() * static_cast<std::size_t>(chars));
  for (std::uint16_t v : values) joined += encode(v, chars);
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < joined.size(); i += kDataLineChars)
    lines.push_back(with_checksum(std::string_view(joined).substr(i, kDataLineChars)));
  return lines;
}

std::string encode_scan_frame(std::string_view echo, std::string_view status,
                              std::uint32_t timestamp_ms, const std::vector<std::uint16_t>& values,
                              Encoding encoding) {
  std::vector<std::string> lines{with_checksum(encode(timestamp_ms & 0xFFFFFF, 4))};
  std::vector<std::string> block = encode_data_block(values, encoding);
  lines.insert(lines.end(), block.begin(), block.end());
  return encode_reply(echo, status, lines);
}

// ---- Decoding ---------------------------------------------------------------------------

const char* to_string(DecodeError error) {
  switch (error) {
    case DecodeError::kNone:
      return "ok";
    case DecodeError::kBadStatusChecksum:
      return "bad status line";
    case DecodeError::kBadStatus:
      return "error status";
    case DecodeError::kBadChecksum:
      return "checksum error";
    case DecodeError::kBadLength:
      return "wrong length";
    case DecodeError::kBadCharacter:
      return "bad character";
    case DecodeError::kBadEcho:
      return "echo mismatch";
    case DecodeError::kMissingKey:
      return "missing key";
  }
  return "?";
}

DecodeError decode_data_block(const std::vector<std::string>& lines, std::size_t first_line,
                              Encoding encoding, std::vector<std::uint16_t>& values,
                              std::string* detail) {
  const std::size_t chars = static_cast<std::size_t>(encoding);
  values.clear();
  std::string joined;
  joined.reserve((lines.size() - std::min(first_line, lines.size())) * kDataLineChars);
  for (std::size_t i = first_line; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.size() < 2) {
      set_detail(detail, "data line " + std::to_string(i) + " is too short");
      return DecodeError::kBadLength;
    }
    const std::string_view data = std::string_view(line).substr(0, line.size() - 1);
    if (line.back() != checksum(data)) {
      set_detail(detail, "data line " + std::to_string(i) + ": checksum");
      return DecodeError::kBadChecksum;
    }
    if (data.size() > kDataLineChars || (i + 1 < lines.size() && data.size() != kDataLineChars)) {
      set_detail(detail, "data line " + std::to_string(i) + " holds " +
                             std::to_string(data.size()) + " characters");
      return DecodeError::kBadLength;
    }
    joined += data;
  }
  if (joined.size() % chars != 0) {
    set_detail(detail, std::to_string(joined.size()) + " data characters, not a multiple of " +
                           std::to_string(chars));
    return DecodeError::kBadLength;
  }
  values.resize(joined.size() / chars);
  const char* p = joined.data();
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::uint32_t v = 0;
    unsigned bad = 0;
    for (std::size_t c = 0; c < chars; ++c, ++p) {
      const unsigned d = static_cast<unsigned char>(*p) - 0x30u;  // wraps when below '0'
      bad |= d & ~0x3Fu;
      v = (v << 6) | (d & 0x3Fu);
    }
    if (bad || v > 0xFFFF) {
      set_detail(detail, "value " + std::to_string(k) + " is not a range");
      values.clear();
      return DecodeError::kBadCharacter;
    }
    values[k] = static_cast<std::uint16_t>(v);
  }
  return DecodeError::kNone;
}

ScanDecodeResult decode_scan_frame(const Frame& frame, const ScanRequest& request, bool continuous,
                                   const UrgParameters& params, int* remaining) {
  require_valid(request, "decode_scan_frame");
  require_valid(params, "decode_scan_frame");
  ScanDecodeResult out;
  auto fail = [&out](DecodeError e, std::string detail) {
    out.error = e;
    out.detail = std::move(detail);
    return out;
  };
  if (!frame.status_ok())
    return fail(DecodeError::kBadStatusChecksum, "status '" + frame.status_line + "'");
  const std::string expected_status = continuous ? "99" : "00";
  if (frame.status() != expected_status)
    return fail(DecodeError::kBadStatus, "status " + frame.status());
  const std::string expected = continuous ? md_command(request) : gd_command(request);
  if (continuous) {
    // The echo's digits 13–14 are the remaining-scan count; the rest is the command.
    constexpr std::size_t kCount = 13;
    if (frame.echo.size() != expected.size() ||
        frame.echo.compare(0, kCount, expected, 0, kCount) ||
        frame.echo.compare(kCount + 2, std::string::npos, expected, kCount + 2) ||
        !all_digits(std::string_view(frame.echo).substr(kCount, 2)))
      return fail(DecodeError::kBadEcho, "echo '" + frame.echo + "'");
    if (remaining) *remaining = to_int(std::string_view(frame.echo).substr(kCount, 2));
  } else if (frame.echo != expected) {
    return fail(DecodeError::kBadEcho, "echo '" + frame.echo + "'");
  }
  if (frame.lines.empty()) return fail(DecodeError::kBadLength, "no timestamp line");
  const std::string& ts = frame.lines[0];
  if (ts.size() != 5) return fail(DecodeError::kBadLength, "timestamp line '" + ts + "'");
  if (ts[4] != checksum(std::string_view(ts).substr(0, 4)))
    return fail(DecodeError::kBadChecksum, "timestamp line");
  const std::optional<std::uint32_t> t = decode(std::string_view(ts).substr(0, 4));
  if (!t) return fail(DecodeError::kBadCharacter, "timestamp");
  std::string detail;
  const DecodeError e =
      decode_data_block(frame.lines, 1, request.encoding, out.scan.ranges_mm, &detail);
  if (e != DecodeError::kNone) return fail(e, detail);
  if (static_cast<int>(out.scan.ranges_mm.size()) != request.values())
    return fail(DecodeError::kBadLength, std::to_string(out.scan.ranges_mm.size()) +
                                             " values, expected " +
                                             std::to_string(request.values()));
  out.scan.first_step = request.start_step;
  out.scan.last_step = request.end_step;
  out.scan.cluster = std::max(1, request.cluster);
  out.scan.device_time_ms = *t;
  out.scan.min_range_mm = params.min_range_mm;
  out.scan.max_range_mm = params.max_range_mm;
  return out;
}

KeyValueResult decode_key_values(const Frame& frame) {
  KeyValueResult out;
  if (!frame.status_ok()) {
    out.error = DecodeError::kBadStatusChecksum;
    out.detail = "status '" + frame.status_line + "'";
    return out;
  }
  if (frame.status() != "00") {
    out.error = DecodeError::kBadStatus;
    out.detail = "status " + frame.status();
    return out;
  }
  for (const std::string& line : frame.lines) {
    // KEY:value;S — the sum covers the text before ';' (or, tolerated, including it).
    if (line.size() < 4 || line[line.size() - 2] != ';') {
      out.error = DecodeError::kBadLength;
      out.detail = "not KEY:value;S: '" + line + "'";
      return out;
    }
    const std::string_view text = std::string_view(line).substr(0, line.size() - 2);
    const std::string_view with_semi = std::string_view(line).substr(0, line.size() - 1);
    if (line.back() != checksum(text) && line.back() != checksum(with_semi)) {
      out.error = DecodeError::kBadChecksum;
      out.detail = "line '" + line + "'";
      return out;
    }
    const std::size_t colon = text.find(':');
    if (colon == std::string_view::npos || colon == 0) {
      out.error = DecodeError::kBadLength;
      out.detail = "no KEY: in '" + line + "'";
      return out;
    }
    out.values[std::string(text.substr(0, colon))] = std::string(text.substr(colon + 1));
  }
  return out;
}

DecodeError parameters_from_pp(const std::map<std::string, std::string>& pp, UrgParameters& out,
                               std::string* detail) {
  UrgParameters p;
  const std::pair<const char*, int*> keys[] = {
      {"DMIN", &p.min_range_mm}, {"DMAX", &p.max_range_mm}, {"ARES", &p.angular_resolution},
      {"AMIN", &p.first_step},   {"AMAX", &p.last_step},    {"AFRT", &p.front_step},
      {"SCAN", &p.scan_rpm}};
  for (const auto& [key, field] : keys) {
    const auto it = pp.find(key);
    if (it == pp.end() || !all_digits(it->second) || it->second.size() > 9) {
      set_detail(detail, std::string("PP lacks a numeric ") + key);
      return DecodeError::kMissingKey;
    }
    *field = to_int(it->second);
  }
  if (const auto it = pp.find("MODL"); it != pp.end()) p.model = it->second;
  if (const std::string why = p.validate(); !why.empty()) {
    set_detail(detail, "PP: " + why);
    return DecodeError::kMissingKey;
  }
  out = p;
  return DecodeError::kNone;
}

// ---- Stream parser ----------------------------------------------------------------------

const char* to_string(StreamError error) {
  switch (error) {
    case StreamError::kLineTooLong:
      return "line too long";
    case StreamError::kBadByte:
      return "garbage byte";
    case StreamError::kTooManyLines:
      return "frame too long";
    case StreamError::kTruncated:
      return "truncated frame";
  }
  return "?";
}

void FrameParser::fail(StreamError error, std::string detail) {
  Event e;
  e.error = error;
  e.detail = std::move(detail);
  events_.push_back(std::move(e));
  line_.clear();
  lines_.clear();
  skipping_ = true;
  last_was_lf_ = false;
}

void FrameParser::end_line() {
  if (line_.empty()) {
    if (lines_.empty()) return;  // stray empty line between frames
    Event e;
    e.is_frame = true;
    e.frame.echo = std::move(lines_[0]);
    if (lines_.size() > 1) e.frame.status_line = std::move(lines_[1]);
    for (std::size_t i = 2; i < lines_.size(); ++i) e.frame.lines.push_back(std::move(lines_[i]));
    events_.push_back(std::move(e));
    lines_.clear();
    return;
  }
  lines_.push_back(std::move(line_));
  line_.clear();
  if (lines_.size() > kMaxFrameLines) {
    fail(StreamError::kTooManyLines, std::to_string(lines_.size()) + " lines without an end");
    last_was_lf_ = true;
  }
}

void FrameParser::feed(std::string_view bytes) {
  auto printable = [](char c) {
    return static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) <= 0x7E;
  };
  std::size_t i = 0;
  while (i < bytes.size()) {
    const char c = bytes[i];
    if (skipping_) {
      if (c == '\n') {
        if (last_was_lf_) skipping_ = false;
        last_was_lf_ = true;
      } else if (c != '\r') {
        last_was_lf_ = false;
      }
      ++i;
      continue;
    }
    if (printable(c)) {
      // A run of line characters at once, bounded by what the line may still hold.
      std::size_t end = i;
      const std::size_t limit = std::min(bytes.size(), i + (kMaxLineLength + 1 - line_.size()));
      while (end < limit && printable(bytes[end])) ++end;
      line_.append(bytes.data() + i, end - i);
      i = end;
      if (line_.size() > kMaxLineLength)
        fail(StreamError::kLineTooLong, "more than " + std::to_string(kMaxLineLength) + " bytes");
      continue;
    }
    ++i;
    if (c == '\n') {
      end_line();
    } else if (c != '\r') {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(c));
      fail(StreamError::kBadByte, std::string("byte ") + hex);
    }
  }
}

std::optional<FrameParser::Event> FrameParser::next() {
  if (events_.empty()) return std::nullopt;
  Event e = std::move(events_.front());
  events_.pop_front();
  return e;
}

void FrameParser::reset() {
  if (!skipping_ && (!line_.empty() || !lines_.empty())) {
    Event e;
    e.error = StreamError::kTruncated;
    e.detail = std::to_string(lines_.size()) + " lines and " + std::to_string(line_.size()) +
               " bytes of an unfinished frame";
    events_.push_back(std::move(e));
  }
  line_.clear();
  lines_.clear();
  skipping_ = false;
  last_was_lf_ = false;
}

}  // namespace osr::lrf::scip
