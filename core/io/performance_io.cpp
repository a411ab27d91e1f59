#include "core/io/performance_io.h"

#include "core/base/errors.h"
#include "core/io/atomic_file.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <string_view>
#include <vector>

namespace mien {

namespace {

constexpr std::size_t kMaxBytes = std::size_t{64} << 20;
constexpr std::size_t kMaxChannels = 4096;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '"' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '"' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

bool number(std::string_view s, double& value) {
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(value);
}

// HH:MM:SS:FF or HH:MM:SS:FF.fff (';' as the drop-frame separator) in seconds.
bool timecode(std::string_view s, double rate, double& seconds) {
  double parts[4];
  for (int k = 0; k < 4; ++k) {
    const size_t sep = k < 3 ? s.find_first_of(":;") : std::string_view::npos;
    if (k < 3 && sep == std::string_view::npos) return false;
    if (!number(s.substr(0, sep), parts[k]) || parts[k] < 0.0) return false;
    if (k < 3 && parts[k] != std::floor(parts[k])) return false;
    if (k < 3) s.remove_prefix(sep + 1);
  }
  if (parts[1] >= 60.0 || parts[2] >= 60.0 || parts[3] >= rate + 1.0) return false;
  seconds = parts[0] * 3600.0 + parts[1] * 60.0 + parts[2] + parts[3] / rate;
  return true;
}

}  // namespace

PerformanceFile parsePerformance(const std::string& text, const std::string& source, const PerformanceReadOptions& options) {
  if (!(options.frameRate > 0.0) || !(options.timecodeRate > 0.0) || !std::isfinite(options.frameRate) ||
      !std::isfinite(options.timecodeRate))
    throw InvalidInput("performance: frame rates must be positive");
  if (text.size() > kMaxBytes) throw IoError(source, "performance file larger than 64 MiB");
  std::string_view rest(text);
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);  // a UTF-8 byte-order mark
  int lineNo = 0;
  auto nextLine = [&](std::string_view& line) {
    while (!rest.empty()) {
      const size_t nl = rest.find('\n');
      line = rest.substr(0, nl);
      rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
      ++lineNo;
      if (!trim(line).empty()) return true;
    }
    return false;
  };
  auto fail = [&](const std::string& problem) { throw IoError(source, "line " + std::to_string(lineNo) + ": " + problem); };
  std::string_view line;
  if (!nextLine(line)) throw IoError(source, "empty performance file");
  if (line.find('\0') != std::string_view::npos) fail("not a text CSV file");
  const std::vector<std::string_view> header = fields(line);
  PerformanceFile out;
  const std::string first = lower(header.front());
  bool liveLink = false, frames = false;
  size_t skip = 1;  // columns before the channels
  if (first == "timecode") {
    liveLink = true;
    out.layout = "live-link";
    if (header.size() > 1 && lower(header[1]) == "blendshapecount") skip = 2;
  } else if (first == "time" || first == "time_s" || first == "seconds" || first == "timestamp" || first == "t") {
    out.layout = "weights";
  } else if (first == "frame") {
    frames = true;
    out.layout = "weights";
  } else {
    fail("the first column must be the time (time, time_s, seconds, timestamp, frame or Timecode), not '" +
         std::string(header.front()) + "'");
  }
  if (header.size() <= skip) fail("no weight columns after the time");
  if (header.size() - skip > kMaxChannels) fail(std::to_string(header.size() - skip) + " channels, more than the limit of 4096");
  std::set<std::string> seen;
  for (size_t c = skip; c < header.size(); ++c) {
    if (header[c].empty()) fail("column " + std::to_string(c + 1) + " has no name");
    if (!seen.insert(std::string(header[c])).second) fail("channel '" + std::string(header[c]) + "' appears twice");
    out.take.channels.emplace_back(header[c]);
  }
  const size_t nc = out.take.channels.size();
  std::vector<double> values;
  while (nextLine(line)) {
    const std::vector<std::string_view> f = fields(line);
    if (f.size() != header.size())
      fail(std::to_string(f.size()) + " fields where the header has " + std::to_string(header.size()));
    double t = 0.0;
    if (liveLink) {
      if (!timecode(f[0], options.timecodeRate, t)) fail("bad timecode '" + std::string(f[0]) + "' (HH:MM:SS:FF[.fff])");
    } else if (!number(f[0], t)) {
      fail("the time '" + std::string(f[0]) + "' is not a finite number");
    }
    if (frames) t /= options.frameRate;
    if (!out.take.times.empty()) {
      if (t < out.take.times.back()) fail("the time goes back");
      if (t == out.take.times.back()) {
        ++out.droppedRows;
        continue;
      }
    }
    out.take.times.push_back(t);
    for (size_t c = skip; c < f.size(); ++c) {
      double v = 0.0;
      if (!number(f[c], v))
        fail("the weight of '" + out.take.channels[c - skip] + "' is not a finite number: '" + std::string(f[c]) + "'");
      values.push_back(v);
    }
  }
  if (out.take.times.empty()) throw IoError(source, "the performance has a header but no frames");
  out.take.weights = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      values.data(), static_cast<Eigen::Index>(out.take.times.size()), static_cast<Eigen::Index>(nc));
  return out;
}

PerformanceFile loadPerformance(const std::string& path, const PerformanceReadOptions& options) {
  return parsePerformance(readFile(path, kMaxBytes), path, options);
}

std::string performanceCsv(const Performance& take) {
  std::string out = "time_s";
  for (const std::string& c : take.channels) out += "," + c;
  out += "\n";
  char buf[32];
  for (size_t f = 0; f < take.times.size(); ++f) {
    std::snprintf(buf, sizeof buf, "%.6g", take.times[f]);
    out += buf;
    for (Eigen::Index c = 0; c < take.weights.cols(); ++c) {
      std::snprintf(buf, sizeof buf, ",%.6g", take.weights(static_cast<Eigen::Index>(f), c));
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace mien
