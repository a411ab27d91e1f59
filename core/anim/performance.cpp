#include "core/anim/performance.h"

#include "core/anim/shape_edit.h"
#include "core/base/errors.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace mien {

namespace {

int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// 'L', 'R' or 0 from a name's side suffix, in either spelling.
char sideOf(const std::string& name) {
  for (const char* l : {"_L", "_l", "Left", "left"})
    if (name.ends_with(l)) return 'L';
  for (const char* r : {"_R", "_r", "Right", "right"})
    if (name.ends_with(r)) return 'R';
  return 0;
}

// Linear interpolation of the take's rows at time t (clamped at the ends).
Eigen::RowVectorXd sampleAt(const std::vector<double>& times, const Eigen::MatrixXd& w, double t) {
  if (t <= times.front()) return w.row(0);
  if (t >= times.back()) return w.row(w.rows() - 1);
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const auto i = static_cast<Eigen::Index>(it - times.begin());
  const double a = (t - times[static_cast<size_t>(i - 1)]) / (times[static_cast<size_t>(i)] - times[static_cast<size_t>(i - 1)]);
  return (1.0 - a) * w.row(i - 1) + a * w.row(i);
}

// Zero-phase Gaussian smoothing over (possibly uneven) sample times; each output is a normalised
// weighted mean of the samples within 3 sigma, so ends are not pulled toward zero.
Eigen::MatrixXd smoothed(const std::vector<double>& times, const Eigen::MatrixXd& w, double sigma) {
  Eigen::MatrixXd out(w.rows(), w.cols());
  size_t lo = 0;
  for (size_t i = 0; i < times.size(); ++i) {
    while (times[lo] < times[i] - 3.0 * sigma) ++lo;
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(w.cols());
    double total = 0.0;
    for (size_t j = lo; j < times.size() && times[j] <= times[i] + 3.0 * sigma; ++j) {
      const double d = (times[j] - times[i]) / sigma;
      const double k = std::exp(-0.5 * d * d);
      sum += k * w.row(static_cast<Eigen::Index>(j));
      total += k;
    }
    out.row(static_cast<Eigen::Index>(i)) = sum / total;
  }
  return out;
}

}  // namespace

const std::vector<std::string>& arkitShapeNames() {
  static const std::vector<std::string> names = {
      "eyeBlink_L",     "eyeLookDown_L",    "eyeLookIn_L",      "eyeLookOut_L",    "eyeLookUp_L",     "eyeSquint_L",
      "eyeWide_L",      "eyeBlink_R",       "eyeLookDown_R",    "eyeLookIn_R",     "eyeLookOut_R",    "eyeLookUp_R",
      "eyeSquint_R",    "eyeWide_R",        "jawForward",       "jawLeft",         "jawRight",        "jawOpen",
      "mouthClose",     "mouthFunnel",      "mouthPucker",      "mouthLeft",       "mouthRight",      "mouthSmile_L",
      "mouthSmile_R",   "mouthFrown_L",     "mouthFrown_R",     "mouthDimple_L",   "mouthDimple_R",   "mouthStretch_L",
      "mouthStretch_R", "mouthRollLower",   "mouthRollUpper",   "mouthShrugLower", "mouthShrugUpper", "mouthPress_L",
      "mouthPress_R",   "mouthLowerDown_L", "mouthLowerDown_R", "mouthUpperUp_L",  "mouthUpperUp_R",  "browDown_L",
      "browDown_R",     "browInnerUp",      "browOuterUp_L",    "browOuterUp_R",   "cheekPuff",       "cheekSquint_L",
      "cheekSquint_R",  "noseSneer_L",      "noseSneer_R",      "tongueOut"};
  return names;
}

std::string normalisedShapeName(const std::string& name) {
  std::string s = name;
  // A namespace or node prefix: Maya's "blendShape1.jawOpen", "head:jawOpen", "Face|jawOpen".
  if (const auto cut = s.find_last_of(".:|"); cut != std::string::npos && cut + 1 < s.size()) s = s.substr(cut + 1);
  // The side is a token of its own, so "mouthRollUpper" never reads as "mouthRollUppe" on the right.
  const char side = sideOf(s);
  if (side) {
    for (const char* suffix : {"_L", "_l", "Left", "left", "_R", "_r", "Right", "right"})
      if (s.ends_with(suffix) && s.size() > std::string(suffix).size()) {
        s.resize(s.size() - std::string(suffix).size());
        break;
      }
  }
  std::string out;
  for (char c : s)
    if (c != '_' && c != '-' && c != ' ') out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  if (side) out += side == 'L' ? "_l" : "_r";
  return out;
}

namespace {

void checkTake(const Performance& take, const DriveOptions& options) {
  const auto frames = static_cast<Eigen::Index>(take.times.size());
  const auto nc = static_cast<Eigen::Index>(take.channels.size());
  if (frames == 0) throw InvalidInput("performance: the take has no frames");
  if (nc == 0) throw InvalidInput("performance: the take has no channels");
  if (take.weights.rows() != frames || take.weights.cols() != nc)
    throw InvalidInput("performance: the weight table is not #frames by #channels");
  if (!take.weights.allFinite()) throw InvalidInput("performance: a weight is not finite");
  for (Eigen::Index i = 0; i < frames; ++i) {
    if (!std::isfinite(take.times[static_cast<size_t>(i)])) throw InvalidInput("performance: a time is not finite");
    if (i > 0 && !(take.times[static_cast<size_t>(i)] > take.times[static_cast<size_t>(i - 1)]))
      throw InvalidInput("performance: times do not increase at frame " + std::to_string(i));
  }
  if (!(options.smooth >= 0.0) || !std::isfinite(options.smooth))
    throw InvalidInput("performance: smoothing must be 0 or more seconds");
  if (!(options.fps >= 0.0) || !std::isfinite(options.fps) || options.fps > 1000.0)
    throw InvalidInput("performance: the key rate must be between 0 (the take's frames) and 1000 fps");
  for (const auto& [name, g] : options.gains)
    if (!std::isfinite(g)) throw InvalidInput("performance: the gain of '" + name + "' is not finite");
}

// The meshes the take drives: the one asked for, or every one with blend shapes.
std::vector<int> drivenMeshes(const Scene& scene, const DriveOptions& options) {
  std::vector<int> meshes;
  if (options.mesh >= 0) {
    if (options.mesh >= static_cast<int>(scene.meshes.size()))
      throw InvalidInput("performance: mesh " + std::to_string(options.mesh) + " is not in the scene");
    if (scene.meshes[static_cast<size_t>(options.mesh)].morphTargets.empty())
      throw InvalidInput("performance: mesh '" + scene.meshes[static_cast<size_t>(options.mesh)].name + "' has no blend shapes");
    meshes.push_back(options.mesh);
  } else {
    for (size_t m = 0; m < scene.meshes.size(); ++m)
      if (!scene.meshes[m].morphTargets.empty()) meshes.push_back(static_cast<int>(m));
    if (meshes.empty()) throw InvalidInput("performance: the scene has no blend shapes to drive");
  }

  return meshes;
}

// The keys: the take's own frames, or resampled at options.fps; smoothing first, on the captured samples.
Eigen::MatrixXd keysOf(const Performance& take, const DriveOptions& options, std::vector<double>& keyTimes) {
  const auto nc = static_cast<Eigen::Index>(take.channels.size());
  Eigen::MatrixXd source = options.smooth > 0.0 ? smoothed(take.times, take.weights, options.smooth) : take.weights;
  Eigen::MatrixXd keys;
  if (options.fps > 0.0) {
    // Counted in double first: a take of 1e19 s would not fit an integer.
    const double count = std::floor(take.duration() * options.fps + 1e-9) + 1.0;
    if (!(count <= 10'000'000.0))
      throw InvalidInput("performance: " + std::to_string(take.duration()) + " s at " + std::to_string(options.fps) +
                         " fps is more than the limit of 10,000,000 keys");
    const auto n = static_cast<Eigen::Index>(count);
    keys.resize(n, nc);
    for (Eigen::Index k = 0; k < n; ++k) {
      const double t = take.times.front() + static_cast<double>(k) / options.fps;
      keyTimes.push_back(static_cast<double>(k) / options.fps);
      keys.row(k) = sampleAt(take.times, source, t);
    }
  } else {
    keys = std::move(source);
    for (double t : take.times) keyTimes.push_back(t - take.times.front());
  }

  return keys;
}

// The nearest spelling of `channel` among the undriven shapes, when it is close (a typo, not another
// shape); empty when there is none.
std::string nearMiss(const std::string& channel, const std::set<std::string>& undriven) {
  const std::string& name = channel;
  const std::string key = normalisedShapeName(name);
  std::string best;
  int bestDistance = 1 << 30;
  for (const std::string& s : undriven) {
    if (sideOf(s) != sideOf(name)) continue;  // the other side's shape is not a misspelling
    const int d = editDistance(key, normalisedShapeName(s));
    if (d < bestDistance) {
      bestDistance = d;
      best = s;
    }
  }
  return !best.empty() && bestDistance <= std::max<int>(1, static_cast<int>(key.size()) / 5) ? best : std::string();
}

}  // namespace

DriveResult drivePerformance(const Scene& scene, const Performance& take, const DriveOptions& options) {
  const auto nc = static_cast<Eigen::Index>(take.channels.size());
  checkTake(take, options);
  const std::vector<int> meshes = drivenMeshes(scene, options);

  // The keys: the take's own frames, or resampled; smoothing first, on the captured samples.
  std::vector<double> keyTimes;
  const Eigen::MatrixXd keys = keysOf(take, options, keyTimes);

  // Gains, by normalised channel or shape name.
  std::map<std::string, double> gains;
  for (const auto& [name, g] : options.gains) gains[normalisedShapeName(name)] = g;
  std::set<std::string> usedGains;

  DriveResult result;
  DriveReport& report = result.report;
  result.clip.name = options.clipName;
  std::vector<char> channelUsed(static_cast<size_t>(nc), 0);
  std::vector<std::vector<std::string>> channelShapes(static_cast<size_t>(nc));
  std::set<std::string> undriven, combos;
  for (int m : meshes) {
    const MeshPart& mesh = scene.meshes[static_cast<size_t>(m)];
    const auto nt = static_cast<Eigen::Index>(mesh.morphTargets.size());
    std::map<std::string, int> byName;
    for (Eigen::Index t = 0; t < nt; ++t)
      byName.emplace(normalisedShapeName(mesh.morphTargets[static_cast<size_t>(t)].name), static_cast<int>(t));
    std::set<std::string> comboTargets;
    for (const auto& c : mesh.combinations) comboTargets.insert(c.target);
    MorphChannel channel;
    channel.mesh = m;
    channel.times = keyTimes;
    channel.weights = Eigen::MatrixXd::Zero(keys.rows(), nt);
    std::vector<char> driven(static_cast<size_t>(nt), 0);
    for (Eigen::Index c = 0; c < nc; ++c) {
      const std::string key = normalisedShapeName(take.channels[static_cast<size_t>(c)]);
      std::vector<int> targets;
      if (auto it = byName.find(key); it != byName.end()) {
        targets.push_back(it->second);
      } else if (byName.count(key + "_l") && byName.count(key + "_r")) {
        targets = {byName[key + "_l"], byName[key + "_r"]};
      }
      double gain = 1.0;
      if (auto g = gains.find(key); g != gains.end()) {
        gain = g->second;
        usedGains.insert(key);
      }
      for (int t : targets) {
        const std::string& shapeName = mesh.morphTargets[static_cast<size_t>(t)].name;
        if (comboTargets.count(shapeName)) continue;  // set from its drivers below
        double shapeGain = gain;
        if (auto g = gains.find(normalisedShapeName(shapeName)); g != gains.end()) {
          shapeGain = g->second;
          usedGains.insert(g->first);
        }
        channel.weights.col(t) = shapeGain * keys.col(c);
        driven[static_cast<size_t>(t)] = 1;
        channelUsed[static_cast<size_t>(c)] = 1;
        auto& list = channelShapes[static_cast<size_t>(c)];
        if (std::find(list.begin(), list.end(), shapeName) == list.end()) list.push_back(shapeName);
      }
    }
    applyCombinations(mesh, channel.weights);
    for (Eigen::Index t = 0; t < nt; ++t) {
      const std::string& name = mesh.morphTargets[static_cast<size_t>(t)].name;
      if (comboTargets.count(name))
        combos.insert(name);
      else if (!driven[static_cast<size_t>(t)])
        undriven.insert(name);
    }
    result.clip.morphChannels.push_back(std::move(channel));
  }
  for (Eigen::Index c = 0; c < nc; ++c) {
    const std::string& name = take.channels[static_cast<size_t>(c)];
    if (channelUsed[static_cast<size_t>(c)]) {
      report.matched.push_back({name, channelShapes[static_cast<size_t>(c)]});
      continue;
    }
    report.unmatchedChannels.push_back(name);
    if (const std::string best = nearMiss(name, undriven); !best.empty()) report.nearMisses[name] = best;
  }
  if (report.matched.empty())
    throw InvalidInput("performance: no channel of the take names a blend shape of the scene (first channel '" +
                       take.channels.front() + "')");
  report.undrivenShapes.assign(undriven.begin(), undriven.end());
  report.combinationShapes.assign(combos.begin(), combos.end());
  for (const auto& [name, g] : options.gains)
    if (!usedGains.count(normalisedShapeName(name))) report.unusedGains.push_back(name);
  report.frames = static_cast<int>(keys.rows());
  report.duration = keyTimes.back();
  report.startTime = take.times.front();
  return result;
}

}  // namespace mien
