#include "planning/action_json.h"

#include <string>

namespace busboy {
namespace {

using nlohmann::json;

json pointJson(const Vec3& p) { return json::array({p.x, p.y, p.z}); }
json poseJson(const GraspPose& p) { return {{"point", pointJson(p.point)}, {"theta", p.theta}}; }

json grasp(const Grasp& g) {
  return {{"type", "grasp"}, {"targets", g.targets}, {"pose", poseJson(g.pose)}};
}
json pull(const Pull& p) {
  return {{"type", "pull"},
          {"moved", p.moved},
          {"toward", p.toward},
          {"start", pointJson(p.start)},
          {"theta_start", p.theta_start},
          {"end", pointJson(p.end)},
          {"theta_end", p.theta_end},
          {"displacement", json::array({p.displacement.x, p.displacement.y})}};
}
json stack(const StackMove& s) {
  return {{"type", "stack"},
          {"moved", s.moved},
          {"onto", s.onto},
          {"pick", poseJson(s.pick)},
          {"place", pointJson(s.place)},
          {"theta_place", s.theta_place}};
}

// Reads with the path of each field in the message: "run 3 action 2: pull.start: ...".
class Reader {
 public:
  Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw ActionJsonError(std::string(source_) + ": " + field + ": " + why);
  }
  const json& member(const json& j, const std::string& at, const char* key) const {
    if (!j.is_object()) fail(at, "expected an object");
    const auto it = j.find(key);
    if (it == j.end()) fail(at.empty() ? key : at + "." + key, "missing");
    return *it;
  }
  double number(const json& j, const std::string& at, const char* key) const {
    const json& v = member(j, at, key);
    if (!v.is_number()) fail(at + "." + key, "expected a number, got " + v.dump());
    return v.get<double>();
  }
  std::string text(const json& j, const std::string& at, const char* key) const {
    const json& v = member(j, at, key);
    if (!v.is_string()) fail(at + "." + key, "expected a string, got " + v.dump());
    return v.get<std::string>();
  }
  std::vector<double> numbers(const json& j, const std::string& at, const char* key,
                              std::size_t n) const {
    const json& v = member(j, at, key);
    if (!v.is_array() || v.size() != n)
      fail(at + "." + key, "expected " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (const json& x : v) {
      if (!x.is_number()) fail(at + "." + key, "expected numbers, got " + x.dump());
      out.push_back(x.get<double>());
    }
    return out;
  }
  Vec3 pointJson(const json& j, const std::string& at, const char* key) const {
    const std::vector<double> p = numbers(j, at, key, 3);
    return {p[0], p[1], p[2]};
  }
  GraspPose poseJson(const json& j, const std::string& at, const char* key) const {
    const json& p = member(j, at, key);
    const std::string here = at + "." + key;
    return {pointJson(p, here, "point"), number(p, here, "theta")};
  }
  Grasp grasp(const json& j, const std::string& at) const {
    const json& targets = member(j, at, "targets");
    if (!targets.is_array() || targets.empty())
      fail(at + ".targets", "expected a list of item ids");
    Grasp g;
    for (const json& t : targets) {
      if (!t.is_string()) fail(at + ".targets", "expected item ids, got " + t.dump());
      g.targets.push_back(t.get<std::string>());
    }
    g.pose = poseJson(j, at, "pose");
    return g;
  }
  Pull pull(const json& j, const std::string& at) const {
    Pull p;
    p.moved = text(j, at, "moved");
    p.toward = text(j, at, "toward");
    p.start = pointJson(j, at, "start");
    p.theta_start = number(j, at, "theta_start");
    p.end = pointJson(j, at, "end");
    p.theta_end = number(j, at, "theta_end");
    const std::vector<double> d = numbers(j, at, "displacement", 2);
    p.displacement = {d[0], d[1]};
    return p;
  }
  StackMove stack(const json& j, const std::string& at) const {
    StackMove s;
    s.moved = text(j, at, "moved");
    s.onto = text(j, at, "onto");
    s.pick = poseJson(j, at, "pick");
    s.place = pointJson(j, at, "place");
    s.theta_place = number(j, at, "theta_place");
    return s;
  }

 private:
  std::string_view source_;
};

}  // namespace

nlohmann::json actionToJson(const Action& action) {
  struct Visit {
    json operator()(const Grasp& g) const { return grasp(g); }
    json operator()(const Pull& p) const { return pull(p); }
    json operator()(const StackMove& s) const { return stack(s); }
    json operator()(const PullGrasp& pg) const {
      return {{"type", "pull-grasp"}, {"pull", pull(pg.pull)}, {"grasp", grasp(pg.grasp)}};
    }
    json operator()(const StackGrasp& sg) const {
      return {{"type", "stack-grasp"}, {"stack", stack(sg.stack)}, {"grasp", grasp(sg.grasp)}};
    }
  };
  return std::visit(Visit{}, action);
}

Action actionFromJson(const nlohmann::json& j, std::string_view source) {
  const Reader r(source);
  const std::string type = r.text(j, "action", "type");
  if (type == "grasp") return r.grasp(j, "grasp");
  if (type == "pull") return r.pull(j, "pull");
  if (type == "stack") return r.stack(j, "stack");
  if (type == "pull-grasp")
    return PullGrasp{r.pull(r.member(j, "", "pull"), "pull"),
                     r.grasp(r.member(j, "", "grasp"), "grasp")};
  if (type == "stack-grasp") {
    return StackGrasp{r.stack(r.member(j, "", "stack"), "stack"),
                      r.grasp(r.member(j, "", "grasp"), "grasp")};
  }
  r.fail("action.type", "'" + type + "' is none of grasp, pull, stack, pull-grasp, stack-grasp");
}

}  // namespace busboy
