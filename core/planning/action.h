// The paper's action primitives (Section IV-A) as value types. Every point is in the table frame
// (metres); every theta is the direction, from the x axis in radians, along which the gripper's
// jaws close, in [0, pi).
//
// Items are named by id. Grasping or moving an item takes it together with everything stacked
// above it, so a grasp of a stack's bottom item lifts the whole stack.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "model/vec.h"

namespace busboy {

struct GraspPose {
  Vec3 point;          // centre between the finger pads when they close
  double theta = 0.0;  // closing direction of the jaws

  friend bool operator==(const GraspPose&, const GraspPose&) = default;
};

// u_G = [p_G, theta_G]; one target is a single-object grasp, two a multi-object grasp.
struct Grasp {
  std::vector<std::string> targets;
  GraspPose pose;

  friend bool operator==(const Grasp&, const Grasp&) = default;
};

// u_P = [p_S, theta_S, p_E, theta_E]: an internal pull (gripper inside the dish, dragging it by
// its inner wall) for cups and bowls, a caging pull for utensils. `moved` is the bottom item of
// the dragged stack, `toward` the bottom item of the stack it ends beside.
struct Pull {
  std::string moved;
  std::string toward;
  Vec3 start;
  double theta_start = 0.0;
  Vec3 end;
  double theta_end = 0.0;
  Vec2 displacement;  // of the dragged stack's centre, metres

  friend bool operator==(const Pull&, const Pull&) = default;
};

// u_S = [u_Gi, p_L, theta_L]: lift `moved` (and what is above it) with the grasp `pick` and put
// it on the top item `onto` of another stack, at `place`.
struct StackMove {
  std::string moved;
  std::string onto;
  GraspPose pick;
  Vec3 place;
  double theta_place = 0.0;

  friend bool operator==(const StackMove&, const StackMove&) = default;
};

// u_PG = [u_P, u_G]
struct PullGrasp {
  Pull pull;
  Grasp grasp;

  friend bool operator==(const PullGrasp&, const PullGrasp&) = default;
};

// u_SG = [u_S, u_G]
struct StackGrasp {
  StackMove stack;
  Grasp grasp;

  friend bool operator==(const StackGrasp&, const StackGrasp&) = default;
};

using Action = std::variant<Grasp, Pull, StackMove, PullGrasp, StackGrasp>;

// "grasp", "multi-grasp", "pull", "stack", "pull-grasp", "stack-grasp".
std::string_view actionName(const Action& action);
// One line for logs and the console, e.g.
// "stack-grasp: stack fork-1 onto bowl-2 at (0.100, -0.050, 0.065) theta 1.571; grasp [bowl-2] ..."
std::string describe(const Action& action);
// What the operator chooses between: the primitive and the items it names ("stack-grasp
// fork-1>bowl-2"). Two actions with one key are the same choice, whatever their rim angle.
std::string choiceKey(const Action& action);
// The grasp that carries items to the bin at the end of the action, if any.
const Grasp* finalGrasp(const Action& action);
// The action's pull (a bare pull or a pull-grasp's) and its stack move, if any.
const Pull* pullOf(const Action& action);
const StackMove* stackMoveOf(const Action& action);
// The action with every item id it names passed through `rename` (the perceived items of a
// decision as the true ones they are, for one); nullopt when `rename` has no name for one.
std::optional<Action> withItemIds(
    const Action& action,
    const std::function<std::optional<std::string>(const std::string&)>& rename);

}  // namespace busboy
