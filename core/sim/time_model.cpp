#include "sim/time_model.h"

namespace busboy {

double SimpleTimeModel::graspSeconds(const Grasp& grasp) const {
  return p_.grasp_s + (grasp.targets.size() > 1 ? p_.multi_grasp_extra_s : 0.0) +
         p_.bin_round_trip_s;
}

Result<double> SimpleTimeModel::seconds(const Action& action, const TableState& /*before*/) const {
  double t = p_.sense_and_plan_s;
  if (const auto* g = std::get_if<Grasp>(&action)) {
    t += graspSeconds(*g);
  } else if (const auto* p = std::get_if<Pull>(&action)) {
    t += p_.pull_s + norm(p->displacement) / p_.pull_speed;
  } else if (const auto* s = std::get_if<StackMove>(&action)) {
    t += p_.stack_s + distance(planar(s->pick.point), planar(s->place)) / p_.table_travel_speed;
  } else if (const auto* pg = std::get_if<PullGrasp>(&action)) {
    t += p_.pull_s + norm(pg->pull.displacement) / p_.pull_speed + graspSeconds(pg->grasp);
  } else if (const auto* sg = std::get_if<StackGrasp>(&action)) {
    const StackMove& move = sg->stack;
    t += p_.stack_s +
         distance(planar(move.pick.point), planar(move.place)) / p_.table_travel_speed +
         graspSeconds(sg->grasp);
  }
  return Result<double>::success(t);
}

double SimpleTimeModel::leastSeconds(ActionKind kind) const {
  const double grasp = p_.grasp_s + p_.bin_round_trip_s;
  switch (kind) {
    case ActionKind::Grasp: return p_.sense_and_plan_s + grasp;
    case ActionKind::Pull: return p_.sense_and_plan_s + p_.pull_s;
    case ActionKind::Stack: return p_.sense_and_plan_s + p_.stack_s;
    case ActionKind::PullGrasp: return p_.sense_and_plan_s + p_.pull_s + grasp;
    case ActionKind::StackGrasp: return p_.sense_and_plan_s + p_.stack_s + grasp;
  }
  return 0.0;
}

}  // namespace busboy
