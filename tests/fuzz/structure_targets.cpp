// Structure-aware fuzz targets for the two container formats whose damage a byte mutator rarely
// reaches past the parser: GLB, mutated as a JSON document (numbers, arrays, keys, strings) with its
// binary chunk, and binary FBX, mutated as a node tree (records deleted or repeated, ids swapped,
// numbers and arrays set to edge values). Each mutation is written back as a well-formed file, so
// the readers' checks of meaning (indices, counts, layouts, links, limits) are what gets tested.
// MIEN_FUZZ_STRUCTURE picks the format ("glb" or "fbx"). The contract is that of fuzz_targets.cpp:
// a scene or a mien::Error, nothing else.

#include "core/base/errors.h"
#include "core/io/fbx_nodes.h"
#include "core/io/scene_io.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t maxSize);

namespace {
using json = nlohmann::json;
using Rng = std::minstd_rand;

size_t below(Rng& rng, size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(rng); }

// Numbers at the edges readers get wrong: zero, signs, off by one, past 16, 31 and 32 bits, past
// float and double range, not finite, denormal.
double edgeNumber(Rng& rng, double was) {
  static const double edges[] = {0.0,
                                 -0.0,
                                 1.0,
                                 -1.0,
                                 2.0,
                                 3.0,
                                 4.0,
                                 255.0,
                                 256.0,
                                 65535.0,
                                 65536.0,
                                 2147483647.0,
                                 2147483648.0,
                                 4294967295.0,
                                 4294967296.0,
                                 1e18,
                                 1e39,
                                 -1e39,
                                 1e308,
                                 std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::quiet_NaN(),
                                 4.9e-324,
                                 1e-45};
  switch (below(rng, 4)) {
    case 0:
      return was + 1;
    case 1:
      return was - 1;
    case 2:
      return was * 2;
    default:
      return edges[below(rng, sizeof edges / sizeof edges[0])];
  }
}

size_t fallback(uint8_t* data, size_t size, size_t maxSize) { return LLVMFuzzerMutate(data, size, maxSize); }

size_t emit(const std::string& bytes, uint8_t* data, size_t size, size_t maxSize) {
  if (bytes.size() > maxSize) return fallback(data, size, maxSize);
  std::memcpy(data, bytes.data(), bytes.size());
  return bytes.size();
}

#if MIEN_FUZZ_STRUCTURE_GLB
std::uint32_t u32(const std::string& s, size_t at) {
  std::uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

void nodesOf(json& j, std::vector<json*>& out) {
  out.push_back(&j);
  if (j.is_object())
    for (auto& [k, v] : j.items()) nodesOf(v, out);
  if (j.is_array())
    for (auto& v : j) nodesOf(v, out);
}

// One change to the document: a number to an edge value, an array element repeated or removed, a
// key removed, a string swapped for another of the document's.
void mutateJson(json& doc, Rng& rng) {
  std::vector<json*> all;
  nodesOf(doc, all);
  std::vector<json*> numbers, arrays, objects, strings;
  for (json* n : all) {
    if (n->is_number()) numbers.push_back(n);
    if (n->is_array() && !n->empty()) arrays.push_back(n);
    if (n->is_object() && !n->empty()) objects.push_back(n);
    if (n->is_string()) strings.push_back(n);
  }
  switch (below(rng, 5)) {
    case 0:
    case 1:
      if (!numbers.empty()) {
        json& n = *numbers[below(rng, numbers.size())];
        const double v = edgeNumber(rng, n.get<double>());
        if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9e18)
          n = static_cast<std::int64_t>(v);
        else
          n = v;  // JSON has no infinity or NaN: written as null, which readers must refuse
      }
      break;
    case 2:
      if (!arrays.empty()) {
        json& a = *arrays[below(rng, arrays.size())];
        const size_t k = below(rng, a.size());
        if (below(rng, 2))
          a.push_back(a[k]);
        else
          a.erase(a.begin() + static_cast<std::ptrdiff_t>(k));
      }
      break;
    case 3:
      if (!objects.empty()) {
        json& o = *objects[below(rng, objects.size())];
        auto it = o.begin();
        std::advance(it, static_cast<std::ptrdiff_t>(below(rng, o.size())));
        o.erase(it.key());
      }
      break;
    default:
      if (strings.size() >= 2) *strings[below(rng, strings.size())] = *strings[below(rng, strings.size())];
      break;
  }
}

size_t mutate(uint8_t* data, size_t size, size_t maxSize, unsigned seed) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  if (size < 20 || bytes.compare(0, 4, "glTF") != 0) return fallback(data, size, maxSize);
  const std::uint32_t jsonLength = u32(bytes, 12);
  if (20 + static_cast<size_t>(jsonLength) > size) return fallback(data, size, maxSize);
  std::string bin;
  const size_t binAt = 20 + jsonLength;
  if (binAt + 8 <= size && binAt + 8 + u32(bytes, binAt) <= size) bin = bytes.substr(binAt + 8, u32(bytes, binAt));
  json doc = json::parse(bytes.substr(20, jsonLength), nullptr, false);
  if (doc.is_discarded()) return fallback(data, size, maxSize);
  Rng rng(seed);
  if (below(rng, 8) == 0 && !bin.empty()) {  // now and then the binary chunk's bytes instead
    std::vector<uint8_t> b(bin.begin(), bin.end());
    b.resize(b.size() * 2 + 64);
    b.resize(LLVMFuzzerMutate(b.data(), bin.size(), b.size()));
    bin.assign(b.begin(), b.end());
  } else {
    for (size_t k = 0, n = 1 + below(rng, 3); k < n; ++k) mutateJson(doc, rng);
  }
  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out;
  const auto put = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  out += "glTF";
  put(2);
  put(static_cast<std::uint32_t>(20 + text.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put(static_cast<std::uint32_t>(text.size()));
  out += "JSON" + text;
  if (!bin.empty()) {
    put(static_cast<std::uint32_t>(bin.size()));
    out.append("BIN\0", 4);
    out += bin;
  }
  return emit(out, data, size, maxSize);
}
constexpr const char* kFormat = "glb";
#else
using mien::detail::fbx::Node;

void nodesOf(std::list<Node>& list, std::vector<std::pair<std::list<Node>*, std::list<Node>::iterator> >& out) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    out.emplace_back(&list, it);
    nodesOf(it->children, out);
  }
}

// One change to the tree: a record removed or repeated, an id swapped for another record's, a number
// or an array element set to an edge value, an array cut or grown.
void mutateTree(std::list<Node>& top, Rng& rng) {
  std::vector<std::pair<std::list<Node>*, std::list<Node>::iterator> > all;
  nodesOf(top, all);
  if (all.empty()) return;
  auto [list, it] = all[below(rng, all.size())];
  Node& n = *it;
  std::vector<std::int64_t> ids;
  for (const auto& [l, i] : all)
    if (!i->props.empty())
      if (const auto* id = std::get_if<std::int64_t>(&i->props[0])) ids.push_back(*id);
  switch (below(rng, 6)) {
    case 0:
      list->erase(it);
      return;
    case 1:
      for (size_t k = 0, copies = 1 + below(rng, 64); k < copies; ++k) list->insert(it, n);
      return;
    default:
      break;
  }
  if (n.props.empty()) return;
  Node::Prop& p = n.props[below(rng, n.props.size())];
  std::visit(
      [&](auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::int64_t>) {
          static const std::int64_t edges[] = {0, -1, 1, std::numeric_limits<std::int64_t>::max(),
                                               std::numeric_limits<std::int64_t>::min()};
          v = !ids.empty() && below(rng, 2) ? ids[below(rng, ids.size())] : edges[below(rng, 5)];
        } else if constexpr (std::is_same_v<T, std::int32_t> || std::is_same_v<T, std::int16_t>) {
          const double e = edgeNumber(rng, static_cast<double>(v));
          v = std::isfinite(e) && std::abs(e) < 2e9 ? static_cast<T>(e) : T{-1};
        } else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
          v = static_cast<T>(edgeNumber(rng, static_cast<double>(v)));
        } else if constexpr (std::is_same_v<T, Node::Array>) {
          std::visit(
              [&](auto& a) {
                using E = typename std::decay_t<decltype(a)>::value_type;
                if (below(rng, 3) == 0) {
                  a.resize(below(rng, 2) ? a.size() / 2 : a.size() + 1 + below(rng, 16));
                } else if (!a.empty()) {
                  const double e = edgeNumber(rng, static_cast<double>(a[below(rng, a.size())]));
                  if constexpr (std::is_floating_point_v<E>)
                    a[below(rng, a.size())] = static_cast<E>(e);
                  else
                    a[below(rng, a.size())] = std::isfinite(e) && std::abs(e) < 2e9 ? static_cast<E>(e) : E{-1};
                }
              },
              v);
        }
      },
      p);
}

size_t mutate(uint8_t* data, size_t size, size_t maxSize, unsigned seed) {
  std::list<Node> top;
  try {
    int version = 0;
    top = mien::detail::fbx::parseBinary("fuzz.fbx", std::string_view(reinterpret_cast<const char*>(data), size), version);
  } catch (const mien::Error&) {
    return fallback(data, size, maxSize);
  }
  Rng rng(seed);
  for (size_t k = 0, n = 1 + below(rng, 3); k < n; ++k) mutateTree(top, rng);
  std::string out;
  try {
    out = mien::detail::fbx::encodeBinary(top);
  } catch (const mien::Error&) {
    return fallback(data, size, maxSize);
  }
  return emit(out, data, size, maxSize);
}
constexpr const char* kFormat = "fbx";
#endif

}  // namespace

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t maxSize, unsigned int seed) {
  return mutate(data, size, maxSize, seed);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    (void)mien::decodeScene(std::string(reinterpret_cast<const char*>(data), size), kFormat, std::string("fuzz.") + kFormat);
  } catch (const mien::Error&) {
    // A refusal with a message: the expected outcome for a damaged file.
  }
  return 0;
}
