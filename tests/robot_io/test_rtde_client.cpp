// The RTDE client against the emulator's RTDE server on loopback (a free port): the handshake at
// the controller's rate, data at 500 Hz, inputs applied, a field the controller does not know and
// a rate above the controller's refused by name, a dropped connection and a silent controller
// (the watchdog) seen as lost. Every wait is bounded.
#include "rtde/rtde_client.h"

#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "emulator/rtde_server.h"
#include "fake_peer.h"
#include "rtde/rtde_control.h"
#include "rtde/rtde_setup.h"
#include "rtde/rtde_stream_reader.h"
#include "waits.h"

namespace busboy {
namespace {

using test::eventually;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

struct RtdeController {
  explicit RtdeController(RtdeGetUrControlVersionReply version = {5, 12, 2, 0})
      : server(
            {0, "127.0.0.1", version, version.major < 5 ? 125.0 : 500.0},
            [this](const std::vector<std::string>& names) {
              // One control cycle per package: its tick stamps it and fills register 25.
              const int tick = ticks++;
              std::vector<RtdeValue> values;
              values.reserve(names.size());
              for (const std::string& name : names) values.push_back(value(name, tick));
              return values;
            },
            [this](const RtdeDataPackage& in) { slider = in.getDouble("speed_slider_fraction"); }) {
  }
  static RtdeValue value(const std::string& name, int tick) {
    if (name == "timestamp") return 0.002 * static_cast<double>(tick);
    if (name == "robot_mode") return std::int32_t{7};
    if (name == "actual_q") return std::array<double, 6>{0.1, -1.2, 1.3, -1.6, -1.57, 0.25};
    if (name == "output_int_register_25") return std::int32_t{tick};
    return std::int32_t{0};
  }
  std::atomic<int> ticks{0};
  std::atomic<double> slider{1.0};
  RtdeServer server;
};

RtdeClientOptions optionsFor(std::uint16_t port) {
  RtdeClientOptions o;
  o.port = port;
  o.outputs = {"timestamp", "actual_q", "robot_mode", "output_int_register_25"};
  o.inputs = {"speed_slider_mask", "speed_slider_fraction"};
  return o;
}

TEST(RtdeClient, StreamsAtTheControllersRateAndSendsInputs) {
  RtdeController robot;
  RtdeClient client(optionsFor(robot.server.port()));
  const NetResult r = client.connect();
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(client.controllerVersion().major, 5u);
  EXPECT_DOUBLE_EQ(client.frequency(), 500.0);
  ASSERT_TRUE(eventually([&] { return client.packagesReceived() >= 50; }));
  const auto latest = client.latest();
  ASSERT_TRUE(latest.has_value());
  EXPECT_EQ(latest->package.getInt32("robot_mode"), 7);
  EXPECT_DOUBLE_EQ(latest->package.getVector6d("actual_q")[5], 0.25);
  RtdeDataPackage in(client.inputRecipe());
  in.set("speed_slider_mask", std::uint32_t{1});
  in.set("speed_slider_fraction", 0.3);
  ASSERT_TRUE(client.send(in).ok());
  EXPECT_TRUE(eventually([&] { return robot.slider.load() == 0.3; }));
  EXPECT_FALSE(client.lost());
  EXPECT_EQ(robot.server.wrongValues(), 0u);
}

// The server asks for a whole package's values at once, so every field of a package comes from
// one sample: the register the tick wrote always pairs with that tick's timestamp. (The emulator
// once read each field from a fresh sample, and a move's "reached" register came with joints
// read before the move ended.)
TEST(RtdeClient, EveryPackageIsOneSampleOfTheController) {
  RtdeController robot;
  RtdeClient client(optionsFor(robot.server.port()));
  ASSERT_TRUE(client.connect().ok());
  ASSERT_TRUE(eventually([&] { return client.packagesReceived() >= 5; }));
  for (int k = 0; k < 50; ++k) {  // 50 packages, about 100 ms apart in all
    const auto latest = client.latest();
    ASSERT_TRUE(latest.has_value());
    const double stamp = latest->package.getDouble("timestamp");
    EXPECT_EQ(latest->package.getInt32("output_int_register_25"), std::lround(stamp / 0.002));
    std::this_thread::sleep_for(2ms);
  }
  EXPECT_EQ(robot.server.wrongValues(), 0u);
}

TEST(RtdeClient, AFieldTheControllerDoesNotKnowIsRefusedByName) {
  RtdeController robot;
  RtdeClientOptions o = optionsFor(robot.server.port());
  o.outputs.push_back("flux_capacitor");
  RtdeClient client(o);
  const NetResult r = client.connect();
  EXPECT_FALSE(r.ok());
  EXPECT_THAT(r.message, HasSubstr("flux_capacitor"));
}

TEST(RtdeClient, ARateAboveACB3sIsRefused) {
  RtdeController cb3(RtdeGetUrControlVersionReply{3, 15, 7, 0});
  RtdeClientOptions o = optionsFor(cb3.server.port());
  o.frequency = 500.0;
  RtdeClient client(o);
  const NetResult r = client.connect();
  EXPECT_FALSE(r.ok());
  EXPECT_THAT(r.message, HasSubstr("the controller runs at 125"));
  RtdeClient at_rate(optionsFor(cb3.server.port()));
  ASSERT_TRUE(at_rate.connect().ok());
  EXPECT_DOUBLE_EQ(at_rate.frequency(), 125.0);
}

TEST(RtdeClient, ADroppedConnectionIsLost) {
  RtdeController robot;
  RtdeClient client(optionsFor(robot.server.port()));
  ASSERT_TRUE(client.connect().ok());
  ASSERT_TRUE(eventually([&] { return client.packagesReceived() >= 5; }));
  robot.server.dropClient();
  ASSERT_TRUE(eventually([&] { return client.lost(); }));
  EXPECT_FALSE(client.lostReason().empty());
}

TEST(RtdeClient, ASilentControllerTripsTheWatchdog) {
  // A controller that answers the handshake and then sends nothing.
  TcpListener listener(0);
  std::thread controller([&] {
    std::optional<TcpConnection> c = listener.accept(5000ms);
    if (!c) return;
    RtdeStreamReader reader;
    int answered = 0;
    for (int i = 0; i < 500 && answered < 5; ++i) {
      Bytes got;
      if (c->receiveSome(got, 4096, 10ms).status == NetStatus::Closed) return;
      reader.feed(got);
      while (std::optional<Bytes> p = reader.next()) {
        switch (static_cast<RtdePackageType>((*p)[2])) {
          case RtdePackageType::RequestProtocolVersion:
            c->sendAll(RtdeRequestProtocolVersionReply{true}.serialize(), 1000ms);
            break;
          case RtdePackageType::GetUrControlVersion:
            c->sendAll(RtdeGetUrControlVersionReply{5, 12, 2, 0}.serialize(), 1000ms);
            break;
          case RtdePackageType::SetupOutputs: {
            RtdeSetupOutputsReply reply;
            reply.recipe_id = 1;
            for (const std::string& n : RtdeSetupOutputs::parse(*p).names)
              reply.types.push_back(RtdeSetupSlot::of(*rtdeOutputFieldType(n)));
            c->sendAll(reply.serialize(), 1000ms);
            break;
          }
          case RtdePackageType::SetupInputs: {
            RtdeSetupInputsReply reply;
            reply.recipe_id = 1;
            for (const std::string& n : RtdeSetupInputs::parse(*p).names)
              reply.types.push_back(RtdeSetupSlot::of(*rtdeInputFieldType(n)));
            c->sendAll(reply.serialize(), 1000ms);
            break;
          }
          case RtdePackageType::Start: c->sendAll(RtdeStartReply{true}.serialize(), 1000ms); break;
          default: break;
        }
        ++answered;
      }
    }
    std::this_thread::sleep_for(300ms);  // silent, with the connection open
  });
  RtdeClient client(optionsFor(listener.port()));
  ASSERT_TRUE(client.connect().ok());
  EXPECT_TRUE(eventually([&] { return client.lost(); }));
  EXPECT_THAT(client.lostReason(), HasSubstr("no RTDE data for 100 ms (at least 5 periods)"));
  controller.join();
}

// A controller that speaks another RTDE version (version 1 only, as before CB3 3.3) refuses the
// client's request for version 2: the client says so, naming the controller, and stays
// disconnected, with nothing received and no receiving thread left behind.
TEST(RtdeClient, AControllerThatRefusesProtocolVersion2IsNamedAndNothingStarts) {
  test::FakePeer version_1_only([](TcpConnection& c, const std::atomic<bool>& stop) {
    std::vector<std::uint8_t> got;
    for (int i = 0; i < 100 && !stop && got.size() < 5; ++i) (void)c.receiveSome(got, 64, 50ms);
    (void)c.sendAll(RtdeRequestProtocolVersionReply{false}.serialize(), 1s);
    test::holdOpen(stop);
  });
  RtdeClient client(optionsFor(version_1_only.port()));
  const NetResult r = client.connect();
  EXPECT_FALSE(r.ok());
  EXPECT_THAT(r.message, HasSubstr("127.0.0.1:" + std::to_string(version_1_only.port())));
  EXPECT_THAT(r.message, HasSubstr("refused RTDE protocol version 2"));
  EXPECT_EQ(client.packagesReceived(), 0u);
  EXPECT_FALSE(client.latest().has_value());
}

}  // namespace
}  // namespace busboy
