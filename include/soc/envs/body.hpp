#pragma once
// The know-how module: kinematics of a seated humanoid body in the sagittal
// plane and an analytical inverse-kinematics solver that decides whether an
// object can be reached (paper, "Elation and fine-tuning": "an analytical
// inverse kinematics solver").
//
//                         target (x, y)
//               L2   .--> o
//            elbow  /             x: forward from the hip joint (cm)
//              o---'              y: up from the hip joint (cm)
//          L1 /                   lean  theta: torso from vertical, forward > 0
//            o shoulder           shoulder: upper arm from the torso's forward
//            |\                             perpendicular, up > 0
//          T |  theta             elbow: flexion, 0 = straight arm
//            |/                   step: the body moved forward by a step
//   ---------o hip (0, 0) -------------------------------------------
//
//   parameter       | meaning                                  | default
//   ----------------+------------------------------------------+--------
//   torso           | hip to shoulder, cm, > 0                 | 25
//   upper_arm       | shoulder to elbow, cm, > 0               | 16
//   forearm         | elbow to the hand's grip point, cm, > 0  | 18
//   lean_min/max    | torso lean limits, degrees               | 0 / 45
//   shoulder_min/max| shoulder limits, degrees                 | -90 / 135
//   elbow_min/max   | elbow flexion limits, degrees, in [0,180]| 0 / 150
//   object_height   | y of the objects, cm                     | 20
//   step            | forward step of a walking body, cm, >= 0 | 0 (seated)
//
// With the defaults the reachable space at the objects' height ends at 51.6 cm:
// between the infant study's 47 cm and 60 cm distances, so 60 and 70 cm are out
// of reach. A walking body (step > 0) moves the hip forward by `step`.
//
// solve() prefers the most upright posture: the smallest lean for which the arm
// reaches the target within its limits. The leans for which the shoulder-target
// distance is within the arm's span form at most two intervals (per turn of the
// angle), found in closed form; within them the shoulder limit can exclude a part,
// so each interval is scanned from its upright end and the first feasible lean is
// refined by bisection to 1e-13 rad. The arm is the elbow-below configuration
// (flexion raises the forearm), the human one for reaching forward.
#include <string_view>

namespace soc {

class ConfigSection;

struct BodyParams {
  double torso = 25.0;
  double upper_arm = 16.0;
  double forearm = 18.0;
  double lean_min = 0.0;
  double lean_max = 45.0;
  double shoulder_min = -90.0;
  double shoulder_max = 135.0;
  double elbow_min = 0.0;
  double elbow_max = 150.0;
  double object_height = 20.0;
  double step = 0.0;
};

enum class ReachOutcome { kReached, kTooFar, kTooClose, kJointLimit };
std::string_view to_string(ReachOutcome outcome);

struct Point {
  double x = 0.0;
  double y = 0.0;
};

struct ReachSolution {
  ReachOutcome outcome = ReachOutcome::kTooFar;
  double lean = 0.0;      ///< degrees (valid when reached)
  double shoulder = 0.0;  ///< degrees
  double elbow = 0.0;     ///< degrees
  [[nodiscard]] bool reached() const noexcept { return outcome == ReachOutcome::kReached; }
};

class Body {
 public:
  /// Validates the parameters: std::invalid_argument naming the first bad one.
  explicit Body(const BodyParams& params = {});

  /// Whether, and how, the hand reaches the point (x, y).
  [[nodiscard]] ReachSolution solve(Point target) const;
  /// An object at `distance` cm in front, at the objects' height.
  [[nodiscard]] ReachSolution solve_distance(double distance) const {
    return solve({distance, params_.object_height});
  }
  /// Where the hand is for a posture (degrees): forward kinematics.
  [[nodiscard]] Point hand(double lean, double shoulder, double elbow) const;
  /// The farthest reachable distance at the objects' height (bisection on solve, to 1e-9 cm).
  [[nodiscard]] double max_reach() const;
  [[nodiscard]] const BodyParams& params() const noexcept { return params_; }

 private:
  ReachSolution arm_at(double lean_rad, Point target) const;
  BodyParams params_;
};

/// A [body] table (cm, degrees) with the given defaults; soc::ConfigError naming the key.
BodyParams parse_body(ConfigSection body, const BodyParams& defaults);

}  // namespace soc
