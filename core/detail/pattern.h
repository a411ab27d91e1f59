#pragma once
/// \file
/// The pattern functions: the seed's six height fields z = f(x, y, t) exactly as printed, with domain
/// guards, and muparser formulas, each normalised over the layer's unit disk.
/// Seed: Lin 2011 §2.3.1 (pattern functions).
/// Method, choices and figures: docs/detail.md ("The method, step by step", step 4).

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mien {

enum class PatternKind { ForeheadWrinkles, EyeCornerWrinkles, CheekWrinkles, Frown, Dimple, EyePouch, Formula };

/// The name used in files and on the command line ("forehead", "eye-corner", "cheek", "frown",
/// "dimple", "eye-pouch", "formula").
[[nodiscard]] std::string patternName(PatternKind kind);
/// \throws InvalidInput for an unknown name (the message lists the known ones)
[[nodiscard]] PatternKind patternKind(const std::string& name);

struct PatternParams {
  double alpha = 1.0;
  double beta = 1.0;
  double gamma = 1.0;
  double extent = 1.0;  ///< the pattern's (x, y) at the layer's unit: how many of the function's units span the region
  std::map<std::string, double> named;  ///< further parameters of a formula
};

/// Default parameters of each built-in pattern (chosen to look like the seed's figures on a layer whose
/// unit disk covers the region).
[[nodiscard]] PatternParams defaultParams(PatternKind kind);

/// The printed f(x, y, t) of a built-in pattern, with the domain guards (docs/detail.md).
/// \throws InvalidInput for PatternKind::Formula (use PatternFunction)
[[nodiscard]] double patternValue(PatternKind kind, const PatternParams& p, double x, double y, double t);

/// A pattern ready to evaluate: a built-in one or a compiled formula, with its rest level and
/// normaliser. Copyable (a formula is compiled once and shared); evaluate from one thread at a time.
class PatternFunction {
 public:
  /// \throws InvalidInput for a formula that does not parse, names unknown variables, or is not
  ///         finite anywhere on the layer's unit disk at t = 1 (the message says where and why)
  PatternFunction(PatternKind kind, PatternParams params, const std::string& formula = {});
  [[nodiscard]] PatternKind kind() const { return m_kind; }
  [[nodiscard]] const PatternParams& params() const { return m_params; }
  [[nodiscard]] const std::string& formula() const { return m_formula; }
  /// f(x, y, t) as printed (or as typed), in the function's own units.
  [[nodiscard]] double value(double x, double y, double t) const;
  /// (f(u·extent, v·extent, t) − rest) / K at layer coordinates (u, v): about −1..1 over the unit disk
  /// at t = 1.
  [[nodiscard]] double normalised(double u, double v, double t) const;
  /// normalised() at n layer points: out[i] for (u[i], v[i]) at time t. Non-finite values become 0.
  /// Built-in patterns are computed in float here, vectorised (pattern_kernel.h; the offsets are
  /// thousandths of the head, far above float's resolution), on all cores above 20,000 points.
  void evaluate(const double* u, const double* v, int n, double t, double* out) const;
  [[nodiscard]] double normaliser() const { return m_scale; }

 private:
  [[nodiscard]] double rest(double t) const;
  struct Compiled;
  PatternKind m_kind;
  PatternParams m_params;
  std::string m_formula;
  std::shared_ptr<Compiled> m_compiled;
  double m_scale = 1.0;
};

}  // namespace mien
