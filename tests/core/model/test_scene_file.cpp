// Tests of scene files (model/scene_file.h, model/scene_validation.h): round trips, stacks
// from "on" links, unknown fields, warnings, and every rejection's message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include <unistd.h>

#include "model/scene_file.h"

namespace busboy {
namespace {

using nlohmann::json;
using testing::Contains;
using testing::HasSubstr;

constexpr const char* kSceneSource = "scenes/under-test.json";

json document(std::vector<json> items) {
  return {{"format", "busboy-scene"},
          {"version", 1},
          {"units", "m"},
          {"table", {{"size", {0.78, 0.61}}}},
          {"items", std::move(items)}};
}
json dish(const std::string& id, const std::string& kind, double x, double y, json on = nullptr) {
  return {{"id", id}, {"kind", kind}, {"x", x}, {"y", y}, {"on", std::move(on)}};
}
json utensil(const std::string& id, const std::string& variant, double x, double y, double theta,
             json on = nullptr) {
  return {{"id", id}, {"kind", "utensil"}, {"variant", variant}, {"x", x},
          {"y", y},   {"theta", theta},    {"on", std::move(on)}};
}

// A scene with every kind, a three-high stack, a utensil in a bowl and a table of its own size.
json fullScene() {
  json doc = document({dish("bowl-1", "bowl", -0.2, 0.1), dish("cup-1", "cup", -0.2, 0.1, "bowl-1"),
                       utensil("spoon-1", "spoon", -0.2, 0.1, 2.5, "cup-1"),
                       dish("cup-2", "cup", 0.1, -0.05), dish("bowl-2", "bowl", 0.2, 0.15),
                       utensil("fork-1", "fork", 0.21, 0.14, 0.3, "bowl-2"),
                       utensil("fork-2", "fork", 0.0, -0.2, 1.2)});
  doc["table"]["size"] = {0.8, 0.62};
  return doc;
}

// The message of the SceneError that `f` throws; a test failure if it throws nothing or else.
template <typename F>
std::string sceneErrorFrom(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a SceneError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected a SceneError";
  return {};
}

std::string errorOf(const std::string& text) {
  return sceneErrorFrom([&] { (void)parseScene(text, kSceneSource); });
}

// Found by tests/fuzz/fuzz_scene_file (a saved tier-2 scene, mutated): nlohmann::json throws
// out_of_range, not parse_error, for a number beyond a double's range, and it left parseScene
// as that.
constexpr const char* kSceneWithAnOverflowingNumber = R"({
  "format": "busboy-scene",
  "items": [
    {
      "id": "bowl-1",
      "kind": "bowl",
      "on": null,
      "x": 0.2382307877769289,
      "y": -0.18459938454942443
    },
    {
      "id": "cup-1",
      "kind": "cup",
      "on": "bowl-1",
      "x": 0.2382307877769289,
      "y": -0.18459938454942443
    },
    {
      "id": "spoon-1",
      "kind": "utensil",
      "on": null,
      "theta": 1.5436527645599842,
      "variant": "spoon",
      "x": -0.34399253018289033,
      "y": -0.191753490128435
    },
    {
      "id": "bowl-2",
      "kind": "bowl",
      "on": null,
      "x": 0.06758321033055703,
      "y": -0.06610277448396298
    },
    {
      "id": "cup-3",
      "kind": "cup",
      "on": "bowl-2",
      "x": 0.06758321033055703,
      "y": -0.06610277448396298
    },
    {
      "id": "fork-2",
      "kind": "utensil",
      "on": "cup-3",
      "theta": 2.6309789520946163,
    "  variant": "fork",
      "x": 0.06758321033055703,
      "y": -0.06610277448396298
    },
    {
      "id": "bowl-3",
      "kind": "bowl",
      "on": null,
      "x": -0.16114532618407934,
      "y": -0.11121921929503333
    },
    {
      "id": "fork-1",
      "kind": "utensil",
      "on": "bowl-3",
      "theta": 1.2705885677201902,
      "variant": "fork",
      "x": -0.16114532618407934,
      "y": -0.11121921929503333
    },
    {
      "id": "bowl-4",
      "kind": "bowl",
      "on": null,
      "x": 0.21620306803036166,
      "y": 0.11050296143776589
    },
    {
      "id": "cup-2",
      "kind": "cup",
      "on": null,
      "x": 0.263060065803605,
      "y": -0.03746131713143161
    },
    {
      "id": "cup-4",
      "kind": "cup",
      "on": null,
      "x": -0.0724948339767803,
      "y": 0.077551e3084575331
    },
    {
      "id": "spoon-2",
      "kind": "utensil",
      "on": null,
      "theta": 0.26319478741165026,
      "variant": "spoon",
      "x": -0.2940608454680201,
      "y": -0.00306922091619366
    }
  ],
  "table": {
    "size": [
      0.78,
      0.61
    ]
  },
  "units": "m",
  "version": 1
}
)";

TEST(SceneFile, ANumberBeyondADoublesRangeIsMalformedJson) {
  const std::string message = errorOf(kSceneWithAnOverflowingNumber);
  EXPECT_THAT(message, HasSubstr("scenes/under-test.json: malformed JSON: "));
  EXPECT_THAT(message, HasSubstr("number overflow parsing '0.077551e3084575331'"));
}

TEST(SceneFile, ParsesAFullScene) {
  const SceneDocument doc = parseScene(fullScene().dump(), kSceneSource);
  EXPECT_TRUE(doc.warnings.empty()) << doc.warnings.front();
  const TableState& s = doc.state;
  EXPECT_DOUBLE_EQ(s.table().x, 0.8);
  EXPECT_DOUBLE_EQ(s.table().y, 0.62);
  ASSERT_EQ(s.stacks().size(), 4u);
  EXPECT_EQ(s.itemCount(), 7u);
  EXPECT_EQ(s.locate("spoon-1"), (ItemLocation{0, 2}));
  EXPECT_EQ(s.locate("fork-1"), (ItemLocation{2, 1}));
  const Item& spoon = s.item({0, 2});
  EXPECT_EQ(spoon.kind, Kind::Utensil);
  EXPECT_EQ(spoon.variant, UtensilVariant::Spoon);
  EXPECT_DOUBLE_EQ(spoon.theta, 2.5);
  EXPECT_DOUBLE_EQ(s.item({3, 0}).y, -0.2);
}

TEST(SceneFile, RoundTripGivesAnEqualState) {
  const SceneDocument first = parseScene(fullScene().dump(), kSceneSource);
  const std::string text = serializeScene(first.state, first.extras);
  const SceneDocument second = parseScene(text, "<round trip>");
  EXPECT_EQ(second.state, first.state);
  EXPECT_EQ(serializeScene(second.state, second.extras), text);
  const json written = sceneToJson(first.state);
  EXPECT_EQ(written["format"], "busboy-scene");
  EXPECT_EQ(written["version"], 1);
  EXPECT_EQ(written["units"], "m");
  EXPECT_EQ(written["items"].size(), 7u);
  EXPECT_TRUE(written["items"][0]["on"].is_null());
  EXPECT_EQ(written["items"][1]["on"], "bowl-1");
  EXPECT_FALSE(written["items"][0].contains("variant"));
}

TEST(SceneFile, StacksFollowOnLinksInAnyItemOrder) {
  const json doc =
      document({utensil("fork-1", "fork", 0.1, 0.0, 0.0, "bowl-1"),
                dish("cup-3", "cup", -0.2, 0.0, "cup-2"), dish("cup-2", "cup", -0.2, 0.0, "cup-1"),
                dish("bowl-1", "bowl", 0.1, 0.0), dish("cup-1", "cup", -0.2, 0.0)});
  const TableState s = parseScene(doc.dump(), kSceneSource).state;
  ASSERT_EQ(s.stacks().size(), 2u);
  EXPECT_EQ(s.locate("bowl-1"), (ItemLocation{0, 0}));
  EXPECT_EQ(s.locate("fork-1"), (ItemLocation{0, 1}));
  EXPECT_EQ(s.locate("cup-1"), (ItemLocation{1, 0}));
  EXPECT_EQ(s.locate("cup-2"), (ItemLocation{1, 1}));
  EXPECT_EQ(s.locate("cup-3"), (ItemLocation{1, 2}));
}

TEST(SceneFile, UnknownFieldsAreKeptAndWarnedAbout) {
  json doc = fullScene();
  doc["operator"] = "ana";
  doc["lighting"] = {{"lux", 300}};
  doc["items"][3]["colour"] = "red";
  const SceneDocument first = parseScene(doc.dump(), kSceneSource);
  EXPECT_THAT(first.warnings, Contains(HasSubstr("operator")));
  EXPECT_THAT(first.warnings, Contains(HasSubstr("lighting")));
  EXPECT_THAT(first.warnings, Contains(HasSubstr("items[3].colour")));
  EXPECT_EQ(first.warnings.size(), 3u);
  EXPECT_EQ(first.extras["scene"]["operator"], "ana");
  EXPECT_EQ(first.extras["items"]["cup-2"]["colour"], "red");

  const json written = sceneToJson(first.state, first.extras);
  EXPECT_EQ(written["operator"], "ana");
  EXPECT_EQ(written["lighting"]["lux"], 300);
  EXPECT_EQ(written["items"][3]["colour"], "red");
  const SceneDocument second = parseScene(written.dump(), kSceneSource);
  EXPECT_EQ(second.state, first.state);
  EXPECT_EQ(second.extras, first.extras);
  EXPECT_EQ(second.warnings, first.warnings);
}

TEST(SceneFile, MissingVariantThetaUnitsAndTableAreWarnings) {
  json entry = {{"id", "fork-1"}, {"kind", "utensil"}, {"x", 0.0}, {"y", 0.0}};
  json doc = document({entry});
  doc.erase("units");
  doc.erase("table");
  const SceneDocument parsed = parseScene(doc.dump(), kSceneSource);
  EXPECT_THAT(parsed.warnings, Contains(HasSubstr("items[0].variant")));
  EXPECT_THAT(parsed.warnings, Contains(HasSubstr("items[0].theta")));
  EXPECT_THAT(parsed.warnings, Contains(HasSubstr("units")));
  EXPECT_THAT(parsed.warnings, Contains(HasSubstr("table")));
  const Item& fork = parsed.state.item({0, 0});
  EXPECT_EQ(fork.variant, UtensilVariant::Fork);
  EXPECT_EQ(fork.theta, 0.0);
  EXPECT_EQ(parsed.state.table(), defaultCell().table);
}

// SceneDocument::warnings lists "fields ignored or defaulted, each naming the field": a dish's
// theta is read, then dropped (it is not written back), so it must be reported.
TEST(SceneFile, IgnoredDishThetaIsAWarning) {
  json cup = dish("cup-1", "cup", 0.0, 0.0);
  cup["theta"] = 0.7;
  const SceneDocument parsed = parseScene(document({cup}).dump(), kSceneSource);
  EXPECT_EQ(parsed.state.item({0, 0}).theta, 0.0);
  EXPECT_THAT(parsed.warnings, Contains(HasSubstr("items[0].theta")));
}

TEST(SceneFile, UtensilAxisIsWrapped) {
  const json doc = document({utensil("spoon-1", "spoon", 0.0, 0.0, -0.5)});
  const double theta = parseScene(doc.dump(), kSceneSource).state.item({0, 0}).theta;
  EXPECT_NEAR(theta, 3.141592653589793 - 0.5, 1e-12);
}

struct RejectCase {
  std::string name;
  std::string text;
  std::vector<std::string> parts;  // each must appear in the message, besides the source
};
void PrintTo(const RejectCase& c, std::ostream* os) { *os << c.name; }

json withItem(const json& item) { return document({item}); }

std::vector<RejectCase> rejectCases() {
  std::vector<RejectCase> cases;
  const auto add = [&](std::string name, const json& doc, std::vector<std::string> parts) {
    cases.push_back({std::move(name), doc.dump(), std::move(parts)});
  };
  cases.push_back(
      {"MalformedJson", R"({"format": "busboy-scene", "items": [)", {"malformed JSON"}});
  add("NotAnObject", json::array({1, 2}), {"(document)", "array"});
  json doc = document({});
  doc["format"] = "kitchen-scene";
  add("WrongFormat", doc, {"format", "\"kitchen-scene\""});
  doc = document({});
  doc["version"] = 2;
  add("VersionTwo", doc, {"version", "2"});
  doc["version"] = 1.5;
  add("FractionalVersion", doc, {"version"});
  // 2^32 + 1 must not be read as version 1.
  doc["version"] = 4294967297LL;
  add("HugeVersion", doc, {"version", "4294967297"});
  doc = document({});
  doc["units"] = "cm";
  add("UnitsCm", doc, {"units", "\"cm\""});
  doc = document({});
  doc["table"]["size"] = {0.78, -0.61};
  add("NegativeTable", doc, {"table.size", "-0.61"});
  doc = document({});
  doc.erase("items");
  add("MissingItems", doc, {"items", "missing"});
  add("UnknownKind", document({dish("cup-1", "cup", 0.2, 0.0), dish("plate-1", "plate", 0.0, 0.0)}),
      {"items[1].kind", "\"plate\""});
  json item = dish("cup-1", "cup", 0.0, 0.0);
  item["x"] = "0.1";
  add("XNotANumber", withItem(item), {"items[0].x", "\"0.1\""});
  item = dish("cup-1", "cup", 0.0, 0.0);
  item.erase("y");
  add("MissingY", withItem(item), {"items[0].y", "missing"});
  item = dish("cup-1", "cup", 0.0, 0.0);
  item.erase("id");
  add("MissingId", withItem(item), {"items[0].id", "missing"});
  add("EmptyId", withItem(dish("", "cup", 0.0, 0.0)), {"items[0].id", "empty"});
  add("OnNotAString", withItem(dish("cup-1", "cup", 0.0, 0.0, 5)), {"items[0].on", "5"});
  add("OutsideTheTable",
      document({dish("cup-2", "cup", 0.0, 0.0), dish("cup-1", "cup", 0.37, 0.0)}),
      {"items[1]", "\"cup-1\"", "outside the table", "0.370"});
  add("OutsideTheTableUtensil", withItem(utensil("fork-1", "fork", 0.0, 0.28, 1.5708)),
      {"items[0]", "\"fork-1\"", "outside the table"});
  add("OverlapNotStacked",
      document({dish("cup-1", "cup", 0.0, 0.0), dish("bowl-1", "bowl", 0.1, 0.0)}),
      {"\"cup-1\"", "\"bowl-1\"", "overlap", "0.030 m"});
  add("CupOnAUtensil",
      document(
          {utensil("fork-1", "fork", 0.0, 0.0, 0.0), dish("cup-1", "cup", 0.0, 0.0, "fork-1")}),
      {"items[1]", "\"cup-1\"", ".on", "unstable", "\"fork-1\""});
  add("BowlOnACup",
      document({dish("cup-1", "cup", 0.0, 0.0), dish("bowl-1", "bowl", 0.0, 0.0, "cup-1")}),
      {"items[1]", "\"bowl-1\"", ".on", "unstable", "\"cup-1\""});
  add("CentreBeyondTheRim",
      document({dish("bowl-1", "bowl", 0.0, 0.0), dish("cup-1", "cup", 0.1, 0.0, "bowl-1")}),
      {"items[1]", "\"cup-1\"", "x/y", "\"bowl-1\"", "0.100 m"});
  add("DuplicateId", document({dish("cup-1", "cup", -0.2, 0.0), dish("cup-1", "cup", 0.2, 0.0)}),
      {"items[1].id", "duplicate", "\"cup-1\""});
  add("OnNamesNoItem", withItem(dish("cup-1", "cup", 0.0, 0.0, "ghost")),
      {"items[0].on", "\"ghost\""});
  add("OnLoop", document({dish("a", "cup", 0.0, 0.0, "b"), dish("b", "cup", 0.0, 0.0, "a")}),
      {"items[0].on", "loop", "\"b\"", "a -> b -> a"});
  add("OnLoopOfThree",
      document({dish("a", "cup", 0.0, 0.0, "b"), dish("b", "cup", 0.0, 0.0, "c"),
                dish("c", "cup", 0.0, 0.0, "a")}),
      {"items[0].on", "loop", "a -> b -> c -> a"});
  add("OnItself", withItem(dish("a", "cup", 0.0, 0.0, "a")),
      {"items[0].on", "loop", "\"a\"", "itself"});
  add("TwoItemsOnOne",
      document({dish("bowl-1", "bowl", 0.0, 0.0), dish("cup-1", "cup", 0.0, 0.0, "bowl-1"),
                utensil("fork-1", "fork", 0.0, 0.0, 0.0, "bowl-1")}),
      {"items[2].on", "\"bowl-1\"", "\"cup-1\"", "already has"});
  add("UnknownVariant", withItem(utensil("knife-1", "knife", 0.0, 0.0, 0.0)),
      {"items[0].variant", "\"knife\""});
  item = utensil("fork-1", "fork", 0.0, 0.0, 0.0);
  item["theta"] = "flat";
  add("ThetaNotANumber", withItem(item), {"items[0].theta", "\"flat\""});
  return cases;
}

class SceneRejection : public testing::TestWithParam<RejectCase> {};

TEST_P(SceneRejection, ThrowsSceneErrorNamingSourceFieldAndValue) {
  const std::string message = errorOf(GetParam().text);
  EXPECT_THAT(message, HasSubstr(kSceneSource));
  for (const std::string& part : GetParam().parts) EXPECT_THAT(message, HasSubstr(part));
}

INSTANTIATE_TEST_SUITE_P(SceneFile, SceneRejection, testing::ValuesIn(rejectCases()),
                         [](const testing::TestParamInfo<RejectCase>& p) { return p.param.name; });

class SceneFileOnDisk : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("busboy-core-model-") + info->name() + "-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(SceneFileOnDisk, LoadingAMissingFileNamesThePath) {
  const std::filesystem::path missing = dir_ / "no-such-scene.json";
  EXPECT_THAT(sceneErrorFrom([&] { (void)loadScene(missing); }), HasSubstr(missing.string()));
}

TEST_F(SceneFileOnDisk, SaveThenLoadGivesTheSameSceneAndExtras) {
  json doc = fullScene();
  doc["operator"] = "ana";
  doc["items"][0]["colour"] = "blue";
  const SceneDocument original = parseScene(doc.dump(), kSceneSource);
  const std::filesystem::path path = dir_ / "scene.json";
  saveScene(path, original.state, original.extras);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "scene.json.tmp"));
  const SceneDocument loaded = loadScene(path);
  EXPECT_EQ(loaded.state, original.state);
  EXPECT_EQ(loaded.extras, original.extras);
  // Saving again replaces the file.
  TableState moved = loaded.state;
  moved.moveStack(3, {0.01, 0.0});
  saveScene(path, moved);
  EXPECT_EQ(loadScene(path).state, moved);
}

TEST_F(SceneFileOnDisk, ErrorsInAFileNameThePath) {
  const std::filesystem::path path = dir_ / "broken.json";
  std::ofstream(path) << "{ not json";
  const std::string message = sceneErrorFrom([&] { (void)loadScene(path); });
  EXPECT_THAT(message, HasSubstr(path.string()));
  EXPECT_THAT(message, HasSubstr("malformed JSON"));
}

TEST_F(SceneFileOnDisk, SavingIntoAMissingDirectoryThrowsSceneError) {
  const std::filesystem::path path = dir_ / "missing-dir" / "scene.json";
  EXPECT_THAT(sceneErrorFrom([&] { saveScene(path, TableState{}); }), HasSubstr(path.string()));
}

}  // namespace
}  // namespace busboy
