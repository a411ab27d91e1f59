#include "core/detail/pattern.h"

#include "core/base/errors.h"
#include "core/detail/pattern_kernel.h"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mien {

namespace {
constexpr double kLogFloor = 1e-9;
constexpr double kMinPouchTime = 1e-3;

double guardedLog(double v) { return std::log(std::max(v, kLogFloor)); }
// For formulas: atan of a ratio that was 0/0 (NaN) is the origin's 0; ±inf gives ±π/2 by itself.
double formulaAtan(double v) { return std::isnan(v) ? 0.0 : std::atan(v); }

const std::pair<PatternKind, const char*> kNames[] = {{PatternKind::ForeheadWrinkles, "forehead"},
                                                      {PatternKind::EyeCornerWrinkles, "eye-corner"},
                                                      {PatternKind::CheekWrinkles, "cheek"},
                                                      {PatternKind::Frown, "frown"},
                                                      {PatternKind::Dimple, "dimple"},
                                                      {PatternKind::EyePouch, "eye-pouch"},
                                                      {PatternKind::Formula, "formula"}};
}  // namespace

std::string patternName(PatternKind kind) {
  for (const auto& [k, n] : kNames)
    if (k == kind) return n;
  return "formula";
}

PatternKind patternKind(const std::string& name) {
  std::string known;
  for (const auto& [k, n] : kNames) {
    if (name == n) return k;
    known += known.empty() ? n : std::string(", ") + n;
  }
  throw InvalidInput("unknown pattern '" + name + "' (known: " + known + ")");
}

PatternParams defaultParams(PatternKind kind) {
  PatternParams p;
  switch (kind) {
    case PatternKind::ForeheadWrinkles:
      p.alpha = 1.0;
      p.beta = 6.0;
      p.extent = 3.0;
      break;
    case PatternKind::EyeCornerWrinkles:
      p.alpha = 1.0;
      p.beta = -12.0;  // a ridge along r = t·sin(γθ) that falls off on both sides
      p.gamma = 5.0;
      p.extent = 1.5;
      break;
    case PatternKind::CheekWrinkles:
      p.alpha = 1.0;
      p.beta = 18.0;
      break;
    case PatternKind::Frown:
      p.alpha = 1.0;
      p.beta = 0.02;
      p.extent = 3.0;
      break;
    case PatternKind::Dimple:
      p.extent = 2.0;
      break;
    case PatternKind::EyePouch:
      p.alpha = 4.0;
      p.beta = 3.0;
      p.gamma = 2.0;
      p.extent = 4.0;
      break;
    case PatternKind::Formula:
      break;
  }
  return p;
}

// The printed functions in double (bulk evaluation runs the float kernels of pattern_kernel.h).
double patternValue(PatternKind kind, const PatternParams& params, double x, double y, double t) {
  const double a = params.alpha, b = params.beta, g = params.gamma;
  const double r2 = x * x + y * y;
  auto atanRatio = [](double yy, double xx) {
    if (xx == 0.0) return yy > 0.0 ? std::numbers::pi / 2 : (yy < 0.0 ? -std::numbers::pi / 2 : 0.0);
    return std::atan(yy / xx);
  };
  switch (kind) {
    case PatternKind::ForeheadWrinkles: {
      const double theta = atanRatio(y, x);
      const double inner = t * std::sin(theta) - std::sin(b * theta);
      return std::exp(a * std::abs(std::sin(r2 - inner * inner)));
    }
    case PatternKind::EyeCornerWrinkles:
      return a * std::exp(b * std::abs(std::sqrt(r2) - t * std::sin(g * atanRatio(y, x))));
    case PatternKind::CheekWrinkles:
      return a * std::sin(b * std::sqrt(r2) + t);
    case PatternKind::Frown: {
      double d = b + t;
      if (std::abs(d) < 1e-9) d = d < 0.0 ? -1e-9 : 1e-9;
      return a * std::sin(x * y / d);
    }
    case PatternKind::Dimple:
      return std::log(std::max(r2 + t, kLogFloor));
    case PatternKind::EyePouch:
      return std::pow(std::abs(std::cos(x + a * t) + std::cos(y + b * t)), g) / std::max(t, kMinPouchTime);
    case PatternKind::Formula:
      break;
  }
  throw InvalidInput("patternValue: a formula pattern needs a PatternFunction");
}

struct PatternFunction::Compiled {
  mu::Parser parser;
  double x = 0.0, y = 0.0, t = 0.0, alpha = 0.0, beta = 0.0, gamma = 0.0;
  std::map<std::string, double> named;
};

PatternFunction::PatternFunction(PatternKind kind, PatternParams params, const std::string& formula)
    : m_kind(kind), m_params(std::move(params)), m_formula(formula) {
  if (kind == PatternKind::Formula) {
    if (formula.find_first_not_of(" \t") == std::string::npos) throw InvalidInput("pattern formula: empty");
    m_compiled = std::make_shared<Compiled>();
    Compiled& c = *m_compiled;
    c.alpha = m_params.alpha;
    c.beta = m_params.beta;
    c.gamma = m_params.gamma;
    c.named = m_params.named;
    try {
      c.parser.DefineVar("x", &c.x);
      c.parser.DefineVar("y", &c.y);
      c.parser.DefineVar("t", &c.t);
      c.parser.DefineVar("alpha", &c.alpha);
      c.parser.DefineVar("beta", &c.beta);
      c.parser.DefineVar("gamma", &c.gamma);
      for (auto& [name, value] : c.named) c.parser.DefineVar(name, &value);
      c.parser.DefineFun("atan", formulaAtan);
      c.parser.DefineFun("log", guardedLog);
      c.parser.DefineFun("ln", guardedLog);
      c.parser.SetExpr(formula);
      (void)c.parser.Eval();  // parses now, so a bad formula is refused here
    } catch (const mu::Parser::exception_type& e) {
      throw InvalidInput("pattern formula '" + formula + "': " + e.GetMsg() +
                         (e.GetPos() >= 0 ? " (at character " + std::to_string(e.GetPos() + 1) + ")" : std::string()));
    }
  } else if (!formula.empty()) {
    throw InvalidInput("pattern '" + patternName(kind) + "' is built in and takes no formula");
  }
  if (!(m_params.extent > 0.0) || !std::isfinite(m_params.extent)) throw InvalidInput("pattern extent must be > 0");
  // K: the largest |f − rest| over the unit disk at t = 1.
  constexpr int kGrid = 65;
  double k = 0.0;
  bool anyFinite = false;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const double x = -1.0 + 2.0 * i / (kGrid - 1), y = -1.0 + 2.0 * j / (kGrid - 1);
      if (x * x + y * y > 1.0) continue;
      const double v = value(x * m_params.extent, y * m_params.extent, 1.0) - rest(1.0);
      if (!std::isfinite(v)) continue;
      anyFinite = true;
      k = std::max(k, std::abs(v));
    }
  if (!anyFinite)
    throw InvalidInput("pattern '" + (kind == PatternKind::Formula ? formula : patternName(kind)) +
                       "' is not finite anywhere on the layer's unit disk at t = 1");
  m_scale = k > 0.0 ? k : 1.0;
}

double PatternFunction::value(double x, double y, double t) const {
  if (m_kind != PatternKind::Formula) return patternValue(m_kind, m_params, x, y, t);
  Compiled& c = *m_compiled;
  c.x = x;
  c.y = y;
  c.t = t;
  try {
    return c.parser.Eval();
  } catch (const mu::Parser::exception_type&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

double PatternFunction::rest(double t) const {
  switch (m_kind) {
    case PatternKind::ForeheadWrinkles:
      return 1.0;
    case PatternKind::Dimple:
      return guardedLog(m_params.extent * m_params.extent + t);
    default:
      return 0.0;
  }
}

double PatternFunction::normalised(double u, double v, double t) const {
  const double e = m_params.extent;
  const double z = (value(u * e, v * e, t) - rest(t)) / m_scale;
  return std::isfinite(z) ? z : 0.0;
}

void PatternFunction::evaluate(const double* u, const double* v, int n, double t, double* out) const {
  const double r = rest(t), s = 1.0 / m_scale, e = m_params.extent;
  if (m_kind == PatternKind::Formula) {
    for (int i = 0; i < n; ++i) {
      const double z = (value(u[i] * e, v[i] * e, t) - r) * s;
      out[i] = std::isfinite(z) ? z : 0.0;
    }
    return;
  }
  detail_kernel::patternKernel(m_kind, m_params, u, v, n, t, out);
  for (int i = 0; i < n; ++i) {
    const double z = (out[i] - r) * s;
    out[i] = std::isfinite(z) ? z : 0.0;
  }
}

}  // namespace mien
