#pragma once
/// \file
/// Core-internal: the node-record container of binary FBX files (7.x), written by
/// fbx_format.cpp and parsed by fbx_reader.cpp. A file is a list of named records, each with typed
/// properties (scalars, strings, raw bytes, arrays) and nested records.

#include "core/base/progress.h"

#include <cstdint>
#include <list>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace mien::detail::fbx {

/// FBX time units per second.
constexpr std::int64_t kKtimePerSecond = 46186158000LL;

struct Raw {
  std::string bytes;
};

struct Node {
  using Array = std::variant<std::vector<double>, std::vector<float>, std::vector<std::int32_t>, std::vector<std::int64_t>>;
  using Prop = std::variant<bool, std::int16_t, std::int32_t, std::int64_t, float, double, std::string, Raw, Array>;
  std::string name;
  std::vector<Prop> props;
  std::list<Node> children;  // a list: adding a child keeps references to its siblings valid
  /// Nodes the format always closes with a terminator, even without children.
  bool alwaysTerminate = false;

  Node& add(std::string n) {
    children.push_back(Node{std::move(n), {}, {}, false});
    return children.back();
  }
  template <typename... T>
  Node& add(std::string n, T&&... values) {
    Node& c = add(std::move(n));
    (c.props.emplace_back(Prop(std::forward<T>(values))), ...);
    return c;
  }

  /// First child with this name, or null.
  [[nodiscard]] const Node* child(std::string_view n) const;
  /// Property i as a number (any scalar type), or `fallback` when missing or not numeric.
  [[nodiscard]] double number(size_t i, double fallback = 0.0) const;
  /// Property i as an integer id (int64 or int32), or -1.
  [[nodiscard]] std::int64_t id(size_t i) const;
  /// Property i as a string, or empty.
  [[nodiscard]] std::string text(size_t i) const;
  /// Property 0 of the named child as an array of doubles (any numeric array type), or empty.
  [[nodiscard]] std::vector<double> doubles(std::string_view childName) const;
  /// Property 0 of the named child as an array of integers, or empty.
  [[nodiscard]] std::vector<std::int64_t> integers(std::string_view childName) const;
  /// Bytes of array data in this record and every record under it.
  [[nodiscard]] size_t arrayBytes() const;
};

/// Serialises node records (FBX 7.4 layout: 32-bit offsets).
class Encoder {
 public:
  Encoder() = default;
  /// Large arrays are checkpoints of `progress` at `fraction` (Cancel is honoured between them).
  Encoder(Progress* progress, double fraction) : m_progress(progress), m_fraction(fraction) {}
  void pod(const void* p, size_t n) { m_out.append(static_cast<const char*>(p), n); }
  template <typename T>
  void put(T v) {
    pod(&v, sizeof v);
  }
  [[nodiscard]] size_t tell() const { return m_out.size(); }
  /// Room for `bytes` of output at once (no copying as a large file grows).
  void reserve(size_t bytes) { m_out.reserve(bytes); }
  std::string& bytes() { return m_out; }
  /// One record with its children; `last` marks the last record of its list.
  void node(const Node& n, bool last);
  /// The 13-byte terminator that closes a nested list.
  void terminator() { m_out.append(13, '\0'); }

 private:
  void prop(const Node::Prop& p);
  void array(const Node::Array& a);
  void patch32(size_t at, std::uint32_t v);
  std::string m_out;
  Progress* m_progress = nullptr;
  double m_fraction = 0.0;
};

/// A binary FBX 7.4 file of these top-level records: header, records, footer.
std::string encodeBinary(const std::list<Node>& top, Progress* progress = nullptr, double fraction = 0.0);

/// Parses a binary FBX file into its top-level records.
/// \param version receives the file's version (7100..7700)
/// \throws IoError naming `path` for a file that is not binary FBX or is truncated or corrupt
std::list<Node> parseBinary(const std::string& path, std::string_view bytes, int& version);

}  // namespace mien::detail::fbx
