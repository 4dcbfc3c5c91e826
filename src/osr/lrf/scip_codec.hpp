#pragma once
// SCIP 2.0 as a URG-04LX speaks it (ALGORITHMS.md §5.1–5.2, ../shared/SCIP2.md): checksums,
// the 2/3/4-character encodings, command lines, reply frames and a stream parser that never
// trusts its input. No I/O: bytes in, values out.

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "osr/core/urg_parameters.hpp"
#include "osr/lrf/scan.hpp"

namespace osr::lrf::scip {

// ---- Checksums and encodings ------------------------------------------------------------

// The SCIP checksum character of `text`: (Σ bytes & 0x3F) + 0x30.
char checksum(std::string_view text);

// `value` in `chars` characters (2, 3 or 4; 6 bits each + 0x30, most significant first).
// The value is masked to 6·chars bits.
std::string encode(std::uint32_t value, int chars);
// Decodes 1–4 encoded characters; nullopt when a character lies outside 0x30..0x6F.
std::optional<std::uint32_t> decode(std::string_view text);

// ---- Commands (host → sensor) -----------------------------------------------------------

// The range encoding of a scan command: MD/GD send 3 characters per value, MS/GS 2.
enum class Encoding { kThreeChar = 3, kTwoChar = 2 };

struct ScanRequest {
  int start_step = 44;                       // first step, 0..9999
  int end_step = 725;                        // last step, ≥ start_step
  int cluster = 1;                           // steps per value, 0..99 (0 means 1)
  int interval = 0;                          // MD/MS: scans skipped between two sent scans, 0..9
  int scans = 0;                             // MD/MS: scans to send, 0..99 (0 = until QT)
  Encoding encoding = Encoding::kThreeChar;  // MD/GD (3) or MS/GS (2)
  std::string tag;  // optional tag, ≤ 16 characters of [A-Za-z0-9 ._+@], echoed back
  // Number of values a scan of this request holds: ceil((end − start + 1) / cluster).
  int values() const;
  std::string validate() const;
};

// "MD0044072501000" (continuous) or "GD0044072501" (single), without the LF; the tag, if
// any, as ";tag".
std::string md_command(const ScanRequest& request);
std::string gd_command(const ScanRequest& request);

// A command line as the sensor sees it: symbol, parameter text and tag.
struct Command {
  std::string symbol;  // "MD", "VV", "SCIP2.0", … (the first two characters, or SCIP2.0)
  std::string params;  // everything after the symbol and before ';'
  std::string tag;     // after ';', empty when none
  bool has_tag = false;
};
// Splits a command line (no terminator). Never fails: validation is the caller's.
Command parse_command(std::string_view line);
// A scan command's fields, or the SCIP status ("01".."07", "0C") for the first bad field.
struct ParsedScanCommand {
  ScanRequest request;
  std::string error_status;  // empty when valid, else the SCIP status to answer
};
ParsedScanCommand parse_scan_command(const Command& command);

// ---- Replies (sensor → host) ------------------------------------------------------------

// A reply frame with its lines split off: the echo, the status line, then every further line
// (with its checksum character still on). The empty line that ends it is not included.
struct Frame {
  std::string echo;                // line 1: the command as sent
  std::string status_line;         // line 2 with its checksum ("00P"), may be empty
  std::vector<std::string> lines;  // the remaining lines
  std::string status() const { return status_line.substr(0, 2); }
  // True when the status line is 2 characters + their checksum.
  bool status_ok() const;
};

// The bytes of a reply: echo, status + sum, each line as given (the caller adds sums),
// an empty line.
std::string encode_reply(std::string_view echo, std::string_view status,
                         const std::vector<std::string>& lines = {});
// `text` + its checksum (data and timestamp lines).
std::string with_checksum(std::string_view text);
// "KEY:value;S" (VV/PP/II lines; the sum covers the text before ';').
std::string key_value_line(std::string_view key, std::string_view value);
// The encoded values of a scan cut into lines of 64 characters, each + its checksum.
std::vector<std::string> encode_data_block(const std::vector<std::uint16_t>& values,
                                           Encoding encoding);
// A whole scan reply: echo, status, timestamp line, data block, empty line.
std::string encode_scan_frame(std::string_view echo, std::string_view status,
                              std::uint32_t timestamp_ms, const std::vector<std::uint16_t>& values,
                              Encoding encoding);

// ---- Decoding replies -------------------------------------------------------------------

enum class DecodeError {
  kNone,
  kBadStatusChecksum,  // the status line's sum is wrong or the line is not 3 characters
  kBadStatus,          // a status other than the expected ones (e.g. an error code)
  kBadChecksum,        // a data, timestamp or KEY:value line's sum is wrong
  kBadLength,          // lines or values missing, a short line in the middle, too many values
  kBadCharacter,       // a character outside the encoding's alphabet
  kBadEcho,            // the echo is not the command's
  kMissingKey,         // PP lacks one of the seven numeric keys
};
const char* to_string(DecodeError error);

struct ScanDecodeResult {
  DecodeError error = DecodeError::kNone;
  std::string detail;  // what was wrong, for the log
  Scan scan;           // valid only when error == kNone
  bool ok() const { return error == DecodeError::kNone; }
};
// Decodes a GD/GS reply or an MD/MS data frame of `request`: checks the status sum, the status
// (00 for G*, 99 for an M* data frame), the timestamp sum, every data-line sum, that every
// line but the last carries 64 characters and that exactly request.values() values arrive.
// The echo is checked against the request (the last two digits of an M* echo are the
// remaining-scan count, returned in `remaining`). min/max range come from `params`.
ScanDecodeResult decode_scan_frame(const Frame& frame, const ScanRequest& request, bool continuous,
                                   const UrgParameters& params, int* remaining = nullptr);
// The values of a data block (lines with sums): checks sums and line lengths.
DecodeError decode_data_block(const std::vector<std::string>& lines, std::size_t first_line,
                              Encoding encoding, std::vector<std::uint16_t>& values,
                              std::string* detail = nullptr);

// KEY → value of a VV/PP/II reply (status must be 00 and every sum right; the sum may cover
// the text with or without the ';', as the URG library accepts).
struct KeyValueResult {
  DecodeError error = DecodeError::kNone;
  std::string detail;
  std::map<std::string, std::string> values;
  bool ok() const { return error == DecodeError::kNone; }
};
KeyValueResult decode_key_values(const Frame& frame);
// UrgParameters from a decoded PP reply; kMissingKey unless DMIN, DMAX, ARES, AMIN, AMAX,
// AFRT and SCAN are all there and numeric (MODL is optional).
DecodeError parameters_from_pp(const std::map<std::string, std::string>& pp, UrgParameters& out,
                               std::string* detail = nullptr);

// ---- Stream parser ----------------------------------------------------------------------

enum class StreamError {
  kLineTooLong,   // a line longer than kMaxLineLength without LF
  kBadByte,       // a byte outside printable ASCII (other than LF/CR)
  kTooManyLines,  // a frame longer than kMaxFrameLines
  kTruncated,     // the stream ended (or was cut) inside a frame
};
const char* to_string(StreamError error);

// Splits a byte stream into reply frames. Every malformed stretch is reported once and the
// parser resynchronises at the next empty line (the end of a frame). Bounded memory: a line is
// at most kMaxLineLength bytes, a frame at most kMaxFrameLines lines.
class FrameParser {
 public:
  static constexpr std::size_t kMaxLineLength = 128;
  static constexpr std::size_t kMaxFrameLines = 64;

  struct Event {
    bool is_frame = false;
    Frame frame;          // when is_frame
    StreamError error{};  // when !is_frame
    std::string detail;
  };

  // Consumes bytes; complete frames and errors queue up for next().
  void feed(std::string_view bytes);
  // The next frame or error, in stream order.
  std::optional<Event> next();
  // Drops a partial frame (after a timeout); reports kTruncated if one was pending.
  void reset();
  // True when bytes of an unfinished frame are held.
  bool in_frame() const { return !line_.empty() || !lines_.empty() || skipping_; }
  std::size_t pending_events() const { return events_.size(); }

 private:
  void end_line();
  void fail(StreamError error, std::string detail);

  std::string line_;
  std::vector<std::string> lines_;
  bool skipping_ = false;     // after an error: dropping bytes until the next empty line
  bool last_was_lf_ = false;  // while skipping: the previous byte was LF
  std::deque<Event> events_;
};

}  // namespace osr::lrf::scip
