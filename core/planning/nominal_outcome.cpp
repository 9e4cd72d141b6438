#include "planning/nominal_outcome.h"

#include <stdexcept>

namespace busboy {

ItemLocation requireLocation(const TableState& state, const std::string& id) {
  const auto loc = state.locate(id);
  if (!loc) throw std::invalid_argument("no item \"" + id + "\" on the table");
  return *loc;
}

Stack stackedResult(const TableState& state, ItemLocation moved, std::size_t onto_stack) {
  return stackedResult(state.stack(moved.stack), moved.level, state.stack(onto_stack));
}

Stack stackedResult(const Stack& source, std::size_t from_level, const Stack& onto) {
  Stack merged = onto;
  const Item target = merged.top();  // a copy: the push_backs below may reallocate merged.items
  const Item& lowest = source.items.at(from_level);
  const Vec2 delta = target.centre() - lowest.centre();
  const bool align_axis = lowest.kind == Kind::Utensil && target.kind == Kind::Utensil;
  for (std::size_t level = from_level; level < source.items.size(); ++level) {
    Item it = source.items[level];
    it.x += delta.x;
    it.y += delta.y;
    if (align_axis && it.kind == Kind::Utensil) it.theta = target.theta;
    merged.items.push_back(std::move(it));
  }
  return merged;
}

std::vector<Item> applyNominalGrasp(TableState& state, const Grasp& grasp) {
  std::vector<Item> lifted;
  for (const std::string& id : grasp.targets) {
    std::vector<Item> part = state.takeFrom(requireLocation(state, id));
    lifted.insert(lifted.end(), part.begin(), part.end());
  }
  return lifted;
}

void applyNominalPull(TableState& state, const Pull& pull) {
  const ItemLocation loc = requireLocation(state, pull.moved);
  if (loc.level != 0) {
    throw std::invalid_argument("pull: \"" + pull.moved + "\" is not at the bottom of its stack");
  }
  state.moveStack(loc.stack, pull.displacement);
}

void applyNominalStack(TableState& state, const StackMove& stack) {
  const ItemLocation moved = requireLocation(state, stack.moved);
  const ItemLocation onto = requireLocation(state, stack.onto);
  if (moved.stack == onto.stack) {
    throw std::invalid_argument("stack: \"" + stack.moved + "\" and \"" + stack.onto +
                                "\" are in the same stack");
  }
  state.restack(moved, onto.stack, stackedResult(state, moved, onto.stack));
}

GraspTake whatTheGraspTakes(const TableState& state, const Action& action) {
  GraspTake take{state, {}};
  if (const auto* pg = std::get_if<PullGrasp>(&action))
    applyNominalPull(take.before_grasp, pg->pull);
  if (const auto* sg = std::get_if<StackGrasp>(&action))
    applyNominalStack(take.before_grasp, sg->stack);
  if (const auto* p = std::get_if<Pull>(&action)) applyNominalPull(take.before_grasp, *p);
  if (const auto* s = std::get_if<StackMove>(&action)) applyNominalStack(take.before_grasp, *s);
  if (const Grasp* g = finalGrasp(action)) {
    for (const std::string& id : g->targets) {
      const ItemLocation at = requireLocation(take.before_grasp, id);
      const Stack& s = take.before_grasp.stack(at.stack);
      for (std::size_t l = at.level; l < s.size(); ++l) take.lifted.push_back(s.items[l].id);
    }
  }
  return take;
}

TableState applyNominal(const TableState& state, const Action& action) {
  TableState next = state;
  if (const auto* g = std::get_if<Grasp>(&action)) {
    applyNominalGrasp(next, *g);
  } else if (const auto* p = std::get_if<Pull>(&action)) {
    applyNominalPull(next, *p);
  } else if (const auto* s = std::get_if<StackMove>(&action)) {
    applyNominalStack(next, *s);
  } else if (const auto* pg = std::get_if<PullGrasp>(&action)) {
    applyNominalPull(next, pg->pull);
    applyNominalGrasp(next, pg->grasp);
  } else if (const auto* sg = std::get_if<StackGrasp>(&action)) {
    applyNominalStack(next, sg->stack);
    applyNominalGrasp(next, sg->grasp);
  }
  return next;
}

}  // namespace busboy
