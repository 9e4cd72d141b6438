// The emulator's URScript subset: busboy's own move programs parse to their calls, and what the
// controller could not compile is refused with the line and the reason.
#include "emulator/urscript_program.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "refusal.h"
#include "urscript/move_script.h"

namespace busboy {
namespace {

using test::refusalOf;
using ::testing::HasSubstr;

TEST(UrScriptProgram, ParsesBusboysMovejProgram) {
  const ScriptProgram p =
      parseScript(movejProgram(7, {0.1, -1.2, 1.3, -1.6, -1.57, 0.25}, {1.4, 1.05}));
  EXPECT_EQ(p.name, "busboy_move_7");
  ASSERT_EQ(p.calls.size(), 3u);
  EXPECT_EQ(p.calls[0].function, "write_output_integer_register");
  EXPECT_EQ(p.calls[0].argument(0, "address")->number, 24.0);
  EXPECT_EQ(p.calls[0].argument(1, "value")->number, 7.0);
  const ScriptCall& move = p.calls[1];
  EXPECT_EQ(move.function, "movej");
  EXPECT_EQ(move.line, 3);
  ASSERT_EQ(move.argument(0, "q")->kind, ScriptValue::Kind::List);
  EXPECT_EQ(move.argument(0, "q")->list, (std::vector<double>{0.1, -1.2, 1.3, -1.6, -1.57, 0.25}));
  EXPECT_EQ(move.argument(1, "a")->number, 1.4);
  EXPECT_EQ(move.argument(2, "v")->number, 1.05);
  EXPECT_EQ(p.calls[2].argument(0, "address")->number, 25.0);
}

TEST(UrScriptProgram, ParsesAMovelWithItsTcpAndAPose) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.1, 0.4, 0.2);
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  tcp.translation().z() = 0.16;
  const ScriptProgram p = parseScript(movelProgram(3, pose, {1.2, 0.25}, tcp));
  ASSERT_EQ(p.calls.size(), 4u);
  ASSERT_EQ(p.calls[0].function, "set_tcp");
  ASSERT_EQ(p.calls[0].argument(0, "pose")->kind, ScriptValue::Kind::Pose);
  EXPECT_EQ(p.calls[0].argument(0, "pose")->list[2], 0.16);
  EXPECT_EQ(p.calls[1].function, "write_output_integer_register");
  ASSERT_EQ(p.calls[2].function, "movel");
  EXPECT_EQ(p.calls[2].argument(0, "pose")->list[1], 0.4);
}

TEST(UrScriptProgram, AOneLinerIsASecondaryProgram) {
  const ScriptProgram p = parseScript("stopj(2.5)\n");
  EXPECT_EQ(p.name, "secondary");
  ASSERT_EQ(p.calls.size(), 1u);
  EXPECT_EQ(p.calls[0].argument(0, "a")->number, 2.5);
}

TEST(UrScriptProgram, StringsCommentsAndBlankLines) {
  const ScriptProgram p =
      parseScript("def hello():\n\n  # a comment\n  textmsg(\"hi there\")  # why not\nend\n");
  ASSERT_EQ(p.calls.size(), 1u);
  EXPECT_EQ(p.calls[0].argument(0, "s")->text, "hi there");
}

TEST(UrScriptProgram, RefusesWhatItCannotCompileWithTheLine) {
  EXPECT_THAT(refusalOf<ScriptError>([] { (void)parseScript("def p():\n  x = 3\nend\n"); }),
              HasSubstr("line 2: 'x = 3' is not a call"));
  EXPECT_THAT(
      refusalOf<ScriptError>([] { (void)parseScript("def p():\n  movej([1, 2,], a=1)\nend\n"); }),
      HasSubstr("line 2: expected a number"));
  EXPECT_THAT(
      refusalOf<ScriptError>([] { (void)parseScript("def p():\n  movej([0,0,0,0,0,0])\n"); }),
      HasSubstr("the program 'p' has no 'end'"));
  EXPECT_THAT(
      refusalOf<ScriptError>([] { (void)parseScript("def p():\n  movel(p[1, 2, 3])\nend\n"); }),
      HasSubstr("line 2: a pose has 6 numbers, this one 3"));
  EXPECT_THAT(refusalOf<ScriptError>([] { (void)parseScript("def p():\nend\nstopj(1)\n"); }),
              HasSubstr("line 3: text after the program's end"));
  EXPECT_THAT(refusalOf<ScriptError>([] { (void)parseScript("\n \n"); }),
              HasSubstr("the program is empty"));
  EXPECT_THAT(
      refusalOf<ScriptError>([] { (void)parseScript("def p():\n  sleep(1) extra\nend\n"); }),
      HasSubstr("line 2: 'sleep(1) extra' is not a call"));
}

}  // namespace
}  // namespace busboy
