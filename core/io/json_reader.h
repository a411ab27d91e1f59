#pragma once
/// \file
/// Reading the fields of Mien's JSON files (detail regions, tears) with errors that name the file
/// and the field: a shared helper of core/io's readers, not a public interface.

#include "core/base/errors.h"
#include "core/base/types.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <utility>

namespace mien::json_fields {

using nlohmann::json;

struct Reader {
  const std::string& source;  ///< the file (or "the project's ...") named in errors
  [[noreturn]] void bad(const std::string& why) const { throw IoError(source, why); }
  /// o[key] as a finite number, or `fallback` when absent.
  double number(const json& o, const char* key, double fallback, const std::string& where) const {
    if (!o.contains(key)) return fallback;
    if (!o[key].is_number() || !std::isfinite(o[key].get<double>())) bad(where + ": \"" + key + "\" must be a finite number");
    return o[key].get<double>();
  }
  /// o[key] as a whole number within ±10⁹, or `fallback` when absent.
  int integer(const json& o, const char* key, int fallback, const std::string& where) const {
    if (!o.contains(key)) return fallback;
    if (!o[key].is_number_integer()) bad(where + ": \"" + key + "\" must be a whole number");
    const auto v = o[key].get<long long>();
    if (v < -1000000000LL || v > 1000000000LL) bad(where + ": \"" + key + "\" is out of range");
    return static_cast<int>(v);
  }
  Vec3 vec3(const json& v, const std::string& what) const {
    if (!v.is_array() || v.size() != 3) bad(what + " must be [x, y, z]");
    Vec3 out;
    for (int k = 0; k < 3; ++k) {
      if (!v[static_cast<size_t>(k)].is_number()) bad(what + " must hold numbers");
      out[k] = v[static_cast<size_t>(k)].get<double>();
    }
    if (!out.allFinite()) bad(what + " is not finite");
    return out;
  }
  std::pair<double, double> pair(const json& v, const std::string& what) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) bad(what + " must be [a, b]");
    return {v[0].get<double>(), v[1].get<double>()};
  }
};

}  // namespace mien::json_fields
