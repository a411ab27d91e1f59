#include "core/mesh/landmark_names.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <map>
#include <set>

namespace mien {

namespace {

// mien-face-25 names from the 68-point convention (the subject's right is the jaw line's start). Two
// sources: the one nearer the eye's centre (an eyelid's middle).
struct Derived {
  const char* name;
  int a, b;  // b = -1 for one source
};
constexpr Derived kDerived[] = {
    {"eye_inner_L", 42, -1},
    {"eye_outer_L", 45, -1},
    {"eyelid_upper_L", 43, 44},
    {"eyelid_lower_L", 46, 47},
    {"eye_inner_R", 39, -1},
    {"eye_outer_R", 36, -1},
    {"eyelid_upper_R", 37, 38},
    {"eyelid_lower_R", 40, 41},
    {"mouth_corner_L", 54, -1},
    {"mouth_corner_R", 48, -1},
    {"lip_upper", 51, -1},
    {"lip_lower", 57, -1},
    {"nose_tip", 30, -1},
    {"nose_wing_L", 35, -1},
    {"nose_wing_R", 31, -1},
    {"nose_bridge", 27, -1},
    {"chin", 8, -1},
    {"brow_inner_L", 22, -1},
    {"brow_inner_R", 21, -1},
    {"brow_outer_L", 26, -1},
    {"brow_outer_R", 17, -1},
    {"jaw_angle_L", 13, -1},
    {"jaw_angle_R", 3, -1},
    // The jaw line's ends, where it meets the ear: the rig's jaw pivot leans toward them.
    {"earlobe_L", 16, -1},
    {"earlobe_R", 0, -1},
};

}  // namespace

std::optional<Point68> parsePoint68(const std::string& name) {
  const auto us = name.rfind('_');
  const std::string digits = us == std::string::npos ? name : name.substr(us + 1);
  if (digits.empty() || digits.size() > 2) return std::nullopt;
  int n = -1;
  const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (err != std::errc() || end != digits.data() + digits.size() || n < 0 || n > 67) return std::nullopt;
  return Point68{us == std::string::npos ? std::string() : name.substr(0, us), n};
}

std::string mirrorLandmarkName(const std::string& name) {
  // The 68-point convention's pairs (Multi-PIE / iBUG numbering, the subject's right first).
  static constexpr std::array<std::pair<int, int>, 29> kPairs{
      {{0, 16},  {1, 15},  {2, 14},  {3, 13},  {4, 12},  {5, 11},  {6, 10},  {7, 9},   {17, 26}, {18, 25},
       {19, 24}, {20, 23}, {21, 22}, {31, 35}, {32, 34}, {36, 45}, {37, 44}, {38, 43}, {39, 42}, {40, 47},
       {41, 46}, {48, 54}, {49, 53}, {50, 52}, {55, 59}, {56, 58}, {60, 64}, {61, 63}, {65, 67}}};
  if (const auto p = parsePoint68(name)) {
    for (const auto& [a, b] : kPairs)
      if (p->index == a || p->index == b) {
        const int other = p->index == a ? b : a;
        return p->prefix.empty() ? std::to_string(other) : p->prefix + "_" + std::to_string(other);
      }
    return {};
  }
  if (name.size() > 2 && name.ends_with("_L")) return name.substr(0, name.size() - 2) + "_R";
  if (name.size() > 2 && name.ends_with("_R")) return name.substr(0, name.size() - 2) + "_L";
  return {};
}

std::vector<Landmark> withFaceLandmarks(const std::vector<Landmark>& marks, const MatrixX3d& positions) {
  // The prefix with the most distinct indices.
  std::map<std::string, std::map<int, const Landmark*>> sets;
  for (const Landmark& l : marks)
    if (auto p = parsePoint68(l.name)) sets[p->prefix].emplace(p->index, &l);
  const std::map<int, const Landmark*>* best = nullptr;
  for (const auto& [prefix, set] : sets)
    if (!best || set.size() > best->size()) best = &set;
  if (!best || best->size() < 34) return marks;

  std::set<std::string> have;
  for (const Landmark& l : marks) have.insert(l.name);
  const auto at = [&](const Landmark& l) -> Vec3 {
    return l.vertex >= 0 && l.vertex < positions.rows() ? Vec3(positions.row(l.vertex).transpose()) : l.position;
  };
  const auto find = [&](int i) -> const Landmark* {
    const auto it = best->find(i);
    return it == best->end() ? nullptr : it->second;
  };
  std::vector<Landmark> out = marks;
  for (const Derived& d : kDerived) {
    if (have.count(d.name)) continue;
    const Landmark* a = find(d.a);
    const Landmark* b = d.b >= 0 ? find(d.b) : nullptr;
    const Landmark* src = a ? a : b;
    if (a && b) {
      // The eye's centre from its corners (right eye 36/39, left 42/45), else the pair's middle.
      const bool left = d.a >= 42;
      const Landmark* c0 = find(left ? 42 : 36);
      const Landmark* c1 = find(left ? 45 : 39);
      const Vec3 centre = c0 && c1 ? Vec3(0.5 * (at(*c0) + at(*c1))) : Vec3(0.5 * (at(*a) + at(*b)));
      src = (at(*a) - centre).squaredNorm() <= (at(*b) - centre).squaredNorm() ? a : b;
    }
    if (!src) continue;
    Landmark l = *src;
    l.name = d.name;
    out.push_back(std::move(l));
  }
  return out;
}

FaceRegion faceRegionOf(const std::string& name) {
  if (const auto p = parsePoint68(name)) {
    // The jaw line runs from the subject's right (0) to the left (16), the brows and eyes right first,
    // the lips round from the right corner (48 outer, 60 inner).
    const int i = p->index;
    auto side = [](bool right, bool left) { return right ? -1 : left ? 1 : 0; };
    if (i == 8) return {"chin", 0};
    if (i <= 16) return {"jawline", side(i<8, i> 8)};
    if (i <= 26) return {"brow", side(i <= 21, true)};
    if (i <= 35) return {"nose", side(i == 31 || i == 32, i == 34 || i == 35)};
    if (i <= 47) return {"lid", side(i <= 41, true)};
    if (i == 48 || i == 60) return {"mouth", -1};
    if (i == 54 || i == 64) return {"mouth", 1};
    if ((i >= 49 && i <= 53) || (i >= 61 && i <= 63)) return {"lip_upper", 0};
    return {"lip_lower", 0};
  }
  auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
  const bool left = name.size() > 2 && name.compare(name.size() - 2, 2, "_L") == 0;
  const bool right = name.size() > 2 && name.compare(name.size() - 2, 2, "_R") == 0;
  const int side = left ? 1 : right ? -1 : 0;
  if (starts("brow")) return {"brow", side};
  if (starts("eye")) return {"lid", side};
  if (starts("nose")) return {"nose", side};
  if (starts("mouth")) return {"mouth", side};
  if (starts("lip_upper")) return {"lip_upper", 0};
  if (starts("lip_lower")) return {"lip_lower", 0};
  if (starts("chin")) return {"chin", 0};
  if (starts("jaw")) return {"jawline", side};
  if (starts("ear")) return {"ear", side};
  return {};
}

}  // namespace mien
