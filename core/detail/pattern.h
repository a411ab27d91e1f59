#pragma once
/// \file
/// The seed's pattern functions (Lin 2011 §2.3.1): height fields z = f(x, y, t) over a pattern
/// layer, written p = f − z in the seed. The six built-in ones exactly as printed, with α, β, γ:
///
/// | kind | f(x, y, t) |
/// |---|---|
/// | ForeheadWrinkles | e^(α·│sin((x²+y²) − (t·sin(atan(y/x)) − sin(β·atan(y/x)))²)│) |
/// | EyeCornerWrinkles | α·e^(β·│√(x²+y²) − t·sin(γ·atan(y/x))│) |
/// | CheekWrinkles | α·sin(β·√(x²+y²) + t) |
/// | Frown | α·sin(x·y / (β + t)) |
/// | Dimple | log(x² + y² + t) |
/// | EyePouch | │cos(x + α·t) + cos(y + β·t)│^γ / t |
///
/// and any user formula in x, y, t, alpha, beta, gamma and named parameters (muparser syntax: + − * /
/// ^, sin cos tan asin acos atan sinh cosh tanh exp log (natural) ln log10 log2 sqrt abs sign rint,
/// min max sum avg, _pi _e).
///
/// Domain guards (where the printed formula is undefined), the same for formulas through the
/// functions `atan`, `log` and `ln`, and for the one division of the eye pouch:
/// - atan(y/x) at x = 0 is its limit, ±π/2 by the sign of y, and 0 at the origin (atan, not atan2:
///   the printed range (−π/2, π/2) makes the patterns symmetric about the layer's y axis);
/// - log and ln of a value ≤ 1e-9 are log(1e-9) (the dimple at its centre at t = 0);
/// - the eye pouch's 1/t uses max(t, 1e-3);
/// - the frown's x·y / (β + t) uses β + t pushed away from 0 to ±1e-9.
///
/// Scale: the seed draws its functions over a few of their own units (Fig. 2.1-2.11), so a layer's
/// unit square (the region's extent) spans `extent` units of x and y: 3 for the forehead (rings of
/// sin(x² + y²) that cross the brow as folds), 1.5 for the eye corner (petals: crow's feet), 1 for
/// the cheek (its β = 18 gives the rings), 3 for the frown (the cross of sin(x·y)), 2 for the dimple
/// and 4 for the eye pouch (a few bumps); 1 for formulas.
///
/// Normalisation: the printed functions have very different ranges (e^α grows fast; log and 1/t are
/// unbounded), so a layer displaces by `amplitude × (f − rest) / K`: `rest` is the level of the flat
/// skin (1 for the forehead's e^0, log(extent² + t) for the dimple, whose rim is then the layer's unit
/// circle, 0 otherwise, and for formulas), and K the largest │f − rest│ over the layer's unit disk at
/// t = 1, computed once per parameter set on a 65 × 65 grid (1 when that is 0). A multiplier such as
/// the cheek's α is therefore one knob with the amplitude; parameters inside the functions (β, γ, and
/// the forehead's α) keep their shaping effect, and t keeps its effect over time.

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

/// The printed f(x, y, t) of a built-in pattern, with the domain guards above.
/// \throws InvalidInput for PatternKind::Formula (use PatternFunction)
[[nodiscard]] double patternValue(PatternKind kind, const PatternParams& p, double x, double y, double t);

/// A pattern ready to evaluate: a built-in one or a compiled formula, with its rest level and
/// normaliser. Copyable (a formula is compiled once and shared); evaluate from one thread at a time.
class PatternFunction {
 public:
  /// \throws InvalidInput for a formula that does not parse, names unknown variables, or is not
  ///         finite at the layer's centre at t = 1 (the message says where and why)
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
