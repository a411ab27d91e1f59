#include "core/io/fbx_nodes.h"

#include "core/base/errors.h"

#include <zlib.h>

#include <cstring>
#include <type_traits>

namespace mien::detail::fbx {

// ------------------------------------------------------------------------------------ accessors

const Node* Node::child(std::string_view n) const {
  for (const auto& c : children)
    if (c.name == n) return &c;
  return nullptr;
}

double Node::number(size_t i, double fallback) const {
  if (i >= props.size()) return fallback;
  return std::visit(
      [fallback](const auto& v) -> double {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_arithmetic_v<T>)
          return static_cast<double>(v);
        else
          return fallback;
      },
      props[i]);
}

std::int64_t Node::id(size_t i) const {
  if (i >= props.size()) return -1;
  if (const auto* v = std::get_if<std::int64_t>(&props[i])) return *v;
  if (const auto* v = std::get_if<std::int32_t>(&props[i])) return *v;
  return -1;
}

std::string Node::text(size_t i) const {
  if (i >= props.size()) return {};
  if (const auto* v = std::get_if<std::string>(&props[i])) return *v;
  return {};
}

namespace {
template <typename Out>
std::vector<Out> arrayAs(const Node* n) {
  std::vector<Out> out;
  if (!n || n->props.empty()) return out;
  if (const auto* a = std::get_if<Node::Array>(&n->props[0]))
    std::visit([&](const auto& v) { out.assign(v.begin(), v.end()); }, *a);
  return out;
}
}  // namespace

std::vector<double> Node::doubles(std::string_view childName) const { return arrayAs<double>(child(childName)); }
std::vector<std::int64_t> Node::integers(std::string_view childName) const { return arrayAs<std::int64_t>(child(childName)); }

// -------------------------------------------------------------------------------------- encoder

void Encoder::patch32(size_t at, std::uint32_t v) { std::memcpy(m_out.data() + at, &v, 4); }

void Encoder::prop(const Node::Prop& p) {
  std::visit(
      [this](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          put<char>('C');
          put<std::uint8_t>(v ? 1 : 0);
        } else if constexpr (std::is_same_v<T, std::int16_t>) {
          put<char>('Y');
          put(v);
        } else if constexpr (std::is_same_v<T, std::int32_t>) {
          put<char>('I');
          put(v);
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          put<char>('L');
          put(v);
        } else if constexpr (std::is_same_v<T, float>) {
          put<char>('F');
          put(v);
        } else if constexpr (std::is_same_v<T, double>) {
          put<char>('D');
          put(v);
        } else if constexpr (std::is_same_v<T, std::string>) {
          put<char>('S');
          put(static_cast<std::uint32_t>(v.size()));
          pod(v.data(), v.size());
        } else if constexpr (std::is_same_v<T, Raw>) {
          put<char>('R');
          put(static_cast<std::uint32_t>(v.bytes.size()));
          pod(v.bytes.data(), v.bytes.size());
        } else {
          array(v);
        }
      },
      p);
}

size_t Node::arrayBytes() const {
  size_t bytes = 0;
  for (const Prop& p : props)
    if (const auto* a = std::get_if<Array>(&p)) std::visit([&bytes](const auto& v) { bytes += v.size() * sizeof(v[0]); }, *a);
  for (const Node& c : children) bytes += c.arrayBytes();
  return bytes;
}

void Encoder::array(const Node::Array& a) {
  std::visit(
      [this](const auto& v) {
        using E = typename std::decay_t<decltype(v)>::value_type;
        const char code = std::is_same_v<E, double>         ? 'd'
                          : std::is_same_v<E, float>        ? 'f'
                          : std::is_same_v<E, std::int32_t> ? 'i'
                                                            : 'l';
        if (v.size() >= (size_t{1} << 18)) checkpoint(m_progress, m_fraction, "writing FBX");
        put<char>(code);
        put(static_cast<std::uint32_t>(v.size()));
        put<std::uint32_t>(0);  // encoding: raw
        put(static_cast<std::uint32_t>(v.size() * sizeof(E)));
        pod(v.data(), v.size() * sizeof(E));
      },
      a);
}

void Encoder::node(const Node& n, bool last) {
  const size_t start = tell();
  put<std::uint32_t>(0);
  put(static_cast<std::uint32_t>(n.props.size()));
  put<std::uint32_t>(0);
  put(static_cast<std::uint8_t>(n.name.size()));
  pod(n.name.data(), n.name.size());
  const size_t propsStart = tell();
  for (const auto& p : n.props) prop(p);
  patch32(start + 8, static_cast<std::uint32_t>(tell() - propsStart));
  if (!n.children.empty()) {
    for (auto it = n.children.begin(); it != n.children.end(); ++it) node(*it, std::next(it) == n.children.end());
    terminator();
  } else if ((n.props.empty() || n.alwaysTerminate) && !last) {
    terminator();
  }
  if (tell() > 0xffffffffu) throw IoError("FBX", "file exceeds the 4 GiB limit of FBX 7.4");
  patch32(start, static_cast<std::uint32_t>(tell()));
}

// --------------------------------------------------------------------------------------- parser

namespace {

class Parser {
 public:
  Parser(const std::string& path, std::string_view bytes, bool wide) : m_path(path), m_bytes(bytes), m_wide(wide) {}

  // The records in [at, end), stopping at a terminator; `at` moves past what was read.
  std::list<Node> records(size_t& at, size_t end, int depth) {
    if (depth > 64) fail("records are nested too deeply");
    std::list<Node> out;
    const size_t header = m_wide ? 25 : 13;
    while (at + header <= end) {
      const std::uint64_t recordEnd = offset(at), count = offset(at + (m_wide ? 8 : 4)), propLen = offset(at + (m_wide ? 16 : 8));
      const auto nameLen = static_cast<unsigned char>(m_bytes[at + header - 1]);
      if (recordEnd == 0 && count == 0 && propLen == 0 && nameLen == 0) {  // terminator
        at += header;
        return out;
      }
      if (recordEnd <= at || recordEnd > end) fail("record end offset out of range");
      size_t p = at + header;
      if (p + nameLen > recordEnd) fail("record name runs past the record");
      Node n;
      n.name.assign(m_bytes.data() + p, nameLen);
      p += nameLen;
      const size_t propsEnd = p + propLen;
      if (propsEnd > recordEnd || propLen > recordEnd) fail("property list runs past the record");
      if (count > propLen) fail("more properties than property bytes");
      for (std::uint64_t i = 0; i < count; ++i) n.props.push_back(prop(p, propsEnd));
      if (p != propsEnd) fail("property list length does not match its properties");
      if (p < recordEnd) n.children = records(p, static_cast<size_t>(recordEnd), depth + 1);
      out.push_back(std::move(n));
      at = static_cast<size_t>(recordEnd);
    }
    return out;
  }

  [[noreturn]] void fail(const std::string& why) const { throw IoError(m_path, "corrupt FBX (" + why + ")"); }

 private:
  std::uint64_t offset(size_t at) const {
    if (m_wide) return read<std::uint64_t>(at, m_bytes.size());
    return read<std::uint32_t>(at, m_bytes.size());
  }

  template <typename T>
  T read(size_t at, size_t end) const {
    if (at + sizeof(T) > end) fail("truncated");
    T v;
    std::memcpy(&v, m_bytes.data() + at, sizeof(T));
    return v;
  }

  Node::Prop prop(size_t& p, size_t end) {
    const char type = read<char>(p, end);
    ++p;
    auto take = [&](auto v) {
      v = read<decltype(v)>(p, end);
      p += sizeof v;
      return v;
    };
    switch (type) {
      case 'C':
        return take(std::uint8_t{}) != 0;
      case 'Y':
        return take(std::int16_t{});
      case 'I':
        return take(std::int32_t{});
      case 'L':
        return take(std::int64_t{});
      case 'F':
        return take(float{});
      case 'D':
        return take(double{});
      case 'S':
      case 'R': {
        const std::uint32_t n = take(std::uint32_t{});
        if (p + n > end) fail("string runs past its record");
        std::string s(m_bytes.data() + p, n);
        p += n;
        if (type == 'S') return s;
        return Raw{std::move(s)};
      }
      case 'd':
        return Node::Array(array<double>(p, end));
      case 'f':
        return Node::Array(array<float>(p, end));
      case 'i':
        return Node::Array(array<std::int32_t>(p, end));
      case 'l':
        return Node::Array(array<std::int64_t>(p, end));
      case 'b': {  // bool arrays: kept as int32
        const auto bytes = array<std::uint8_t>(p, end);
        return Node::Array(std::vector<std::int32_t>(bytes.begin(), bytes.end()));
      }
      default:
        fail(std::string("unknown property type '") + type + "'");
    }
  }

  template <typename E>
  std::vector<E> array(size_t& p, size_t end) {
    const std::uint32_t count = read<std::uint32_t>(p, end), encoding = read<std::uint32_t>(p + 4, end),
                        stored = read<std::uint32_t>(p + 8, end);
    p += 12;
    if (p + stored > end) fail("array runs past its record");
    if (static_cast<std::uint64_t>(count) * sizeof(E) > (std::uint64_t{1} << 31)) fail("array is implausibly large");
    const size_t want = static_cast<size_t>(count) * sizeof(E);
    // The count is checked against the bytes stored before anything is allocated: raw arrays store
    // exactly their size, and deflate cannot shrink data by more than about 1032 : 1.
    if (encoding == 0 && stored != want) fail("array size does not match its count");
    if (encoding == 1 && static_cast<std::uint64_t>(want) > static_cast<std::uint64_t>(stored) * 1032 + 64)
      fail("compressed array is too short for its count");
    std::vector<E> out(count);
    if (encoding == 0) {
      if (want > 0) std::memcpy(out.data(), m_bytes.data() + p, want);  // (an empty vector's data() may be null)
    } else if (encoding == 1) {
      uLongf len = static_cast<uLongf>(want);
      if (::uncompress(reinterpret_cast<Bytef*>(out.data()), &len, reinterpret_cast<const Bytef*>(m_bytes.data() + p), stored) !=
              Z_OK ||
          len != want)
        fail("compressed array does not inflate to its count");
    } else {
      fail("unknown array encoding");
    }
    p += stored;
    return out;
  }

  const std::string& m_path;
  std::string_view m_bytes;
  bool m_wide;
};

}  // namespace

std::list<Node> parseBinary(const std::string& path, std::string_view bytes, int& version) {
  static constexpr char kMagic[] = "Kaydara FBX Binary  \x00\x1a\x00";
  if (bytes.size() < 27 || std::memcmp(bytes.data(), kMagic, 23) != 0) throw IoError(path, "not a binary FBX file");
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + 23, 4);
  if (v < 7000 || v > 7999) throw IoError(path, "unsupported FBX version " + std::to_string(v));
  version = static_cast<int>(v);
  Parser parser(path, bytes, v >= 7500);
  size_t at = 27;
  return parser.records(at, bytes.size(), 0);
}

std::string encodeBinary(const std::list<Node>& top, Progress* progress, double fraction) {
  Encoder e(progress, fraction);
  size_t arrays = 0;
  for (const Node& n : top) arrays += n.arrayBytes();
  e.reserve(arrays + (size_t{1} << 20));  // and a megabyte for the records themselves (it grows if they need more)
  const char magic[] = "Kaydara FBX Binary  \x00\x1a\x00";
  e.pod(magic, sizeof magic - 1);
  e.put<std::uint32_t>(7400);
  for (const Node& n : top) e.node(n, false);
  e.terminator();
  const unsigned char footId[16] = {0xfa, 0xbc, 0xab, 0x09, 0xd0, 0xc8, 0xd4, 0x66,
                                    0xb1, 0x76, 0xfb, 0x83, 0x1c, 0xf7, 0x26, 0x7e};
  e.pod(footId, 16);
  e.put<std::uint32_t>(0);
  const size_t pad = ((e.tell() + 15) & ~size_t{15}) - e.tell();
  e.bytes().append(pad == 0 ? 16 : pad, '\0');
  e.put<std::uint32_t>(7400);
  e.bytes().append(120, '\0');
  const unsigned char footMagic[16] = {0xf8, 0x5a, 0x8c, 0x6a, 0xde, 0xf5, 0xd9, 0x7e,
                                       0xec, 0xe9, 0x0c, 0xe3, 0x75, 0x8f, 0x29, 0x0b};
  e.pod(footMagic, 16);
  return std::move(e.bytes());
}

}  // namespace mien::detail::fbx
