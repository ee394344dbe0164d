#pragma once
// Regimes of the sense of control (paper Fig. 3), classified online from the
// frustration trace, one call per update of the integrator.
//
//            f
//  helpless  |            ______________          f > helpless_above for
//  threshold +- - - - - -/- - - - - - - \- -      at least helpless_after updates
//            |          /                \   (f: the frustration trace)
//  frustrated+- - - - -/- - - - - - - - - \- -    f > frustrated_above
//  threshold |        /                    \    (t: updates)
//  optimal   |_______/  (control)           \     sudden fall (>= elation_drop in one
//  level  ---+- - - - - - - - - - - - - - - -\__  update) after >= elation_after updates
//            |                        elation      above frustrated_above: elation, until f is
//            +------------------------------> t    back at optimal_low or elation_max updates
//
//   regime      | entered when                                   | left when
//   ------------+------------------------------------------------+---------------------------
//   control     | none of the others holds                       |
//   frustrated  | f > frustrated_above                           | f <= frustrated_above
//   helpless    | f > helpless_above for >= helpless_after       | f <= helpless_above
//   elation     | f drops by >= elation_drop in one update after | f >= optimal_low, or
//               | a spell of >= elation_after updates above      | elation_max updates passed
//               | frustrated_above, and lands below optimal_low  |
//
// Parameters (validated: thresholds finite with optimal_low <= frustrated_above <=
// helpless_above; durations >= 1; elation_drop > 0).
#include <cstdint>
#include <string_view>

namespace soc {

class ConfigSection;

enum class Regime : std::uint8_t { kControl, kFrustrated, kHelpless, kElation };
std::string_view to_string(Regime regime);

struct RegimeParams {
  double optimal_low = 0.05;        ///< elation lasts while f < optimal_low
  double frustrated_above = 1.0;    ///< f above it: frustrated
  double helpless_above = 5.0;      ///< f above it for helpless_after updates: helpless
  std::int64_t helpless_after = 20;  ///< updates
  double elation_drop = 1.0;        ///< a fall of at least this much in one update ...
  std::int64_t elation_after = 10;   ///< ... after at least this many updates above frustrated_above
  std::int64_t elation_max = 1000;   ///< elation ends after this many updates at most
};

class RegimeClassifier {
 public:
  explicit RegimeClassifier(const RegimeParams& params = {});

  /// Classifies the new frustration value `f` (the value after the update).
  Regime update(double f) noexcept;
  void reset() noexcept;

  [[nodiscard]] Regime regime() const noexcept { return regime_; }
  [[nodiscard]] const RegimeParams& params() const noexcept { return params_; }

  /// Everything update() has accumulated (a checkpoint: restore() of it continues exactly).
  struct State {
    Regime regime = Regime::kControl;
    double previous = 0.0;
    bool has_previous = false;
    std::int64_t above_frustrated = 0;
    std::int64_t above_helpless = 0;
    std::int64_t in_elation = 0;
  };
  [[nodiscard]] State state() const noexcept {
    return {regime_, previous_, has_previous_, above_frustrated_, above_helpless_, in_elation_};
  }
  /// Throws std::invalid_argument for a state no run of the classifier could reach (a negative count).
  void restore(const State& s);

 private:
  RegimeParams params_;
  Regime regime_ = Regime::kControl;
  double previous_ = 0.0;
  bool has_previous_ = false;
  std::int64_t above_frustrated_ = 0;  // consecutive updates with f > frustrated_above
  std::int64_t above_helpless_ = 0;    // consecutive updates with f > helpless_above
  std::int64_t in_elation_ = 0;        // updates since elation began
};

/// A [regimes] table (optimal_low, frustrated_above, helpless_above, helpless_after, elation_drop,
/// elation_after, elation_max) with the given defaults; soc::ConfigError naming the key.
RegimeParams parse_regimes(ConfigSection regimes, const RegimeParams& defaults);

}  // namespace soc
