// TCP with timeouts on loopback: a connection both ways, a receive that times out, a closed peer,
// a refused connection, a bad address named; the listener takes a free port on 127.0.0.1.
#include "net/tcp.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace busboy {
namespace {

using namespace std::chrono_literals;

TEST(Tcp, BytesGoBothWaysOnLoopback) {
  TcpListener listener(0);
  EXPECT_EQ(listener.address(), "127.0.0.1");
  ASSERT_GT(listener.port(), 0);
  auto [client, connected] = TcpConnection::connect("127.0.0.1", listener.port(), 2000ms);
  ASSERT_TRUE(connected.ok()) << connected.message;
  std::optional<TcpConnection> server = listener.accept(2000ms);
  ASSERT_TRUE(server.has_value());
  const std::vector<std::uint8_t> request = {0x00, 0x05, 0x56, 0x00, 0x02};
  ASSERT_TRUE(client.sendAll(request, 1000ms).ok());
  std::vector<std::uint8_t> got;
  for (int i = 0; i < 20 && got.size() < request.size(); ++i)
    ASSERT_TRUE(server->receiveSome(got, 64, 1000ms).ok());
  EXPECT_EQ(got, request);
  ASSERT_TRUE(server->sendText("Powering on\n", 1000ms).ok());
  std::vector<std::uint8_t> reply;
  for (int i = 0; i < 20 && reply.size() < 12; ++i)
    ASSERT_TRUE(client.receiveSome(reply, 64, 1000ms).ok());
  EXPECT_EQ(std::string(reply.begin(), reply.end()), "Powering on\n");
}

TEST(Tcp, SilenceTimesOutAndACloseIsSeen) {
  TcpListener listener(0);
  auto [client, connected] = TcpConnection::connect("127.0.0.1", listener.port(), 2000ms);
  ASSERT_TRUE(connected.ok());
  std::optional<TcpConnection> server = listener.accept(2000ms);
  ASSERT_TRUE(server.has_value());
  std::vector<std::uint8_t> got;
  const NetResult quiet = client.receiveSome(got, 64, 50ms);
  EXPECT_EQ(quiet.status, NetStatus::Timeout);
  EXPECT_THAT(quiet.message, ::testing::HasSubstr("nothing received within 50 ms"));
  server->close();
  EXPECT_EQ(client.receiveSome(got, 64, 1000ms).status, NetStatus::Closed);
  EXPECT_FALSE(listener.accept(20ms).has_value());  // nobody else is coming
}

TEST(Tcp, ARefusedConnectionAndABadAddressAreNamed) {
  std::uint16_t closed_port = 0;
  { closed_port = TcpListener(0).port(); }  // a port nobody listens on now
  auto [none, refused] = TcpConnection::connect("127.0.0.1", closed_port, 1000ms);
  EXPECT_FALSE(none.isOpen());
  EXPECT_EQ(refused.status, NetStatus::Refused);
  EXPECT_THAT(refused.message, ::testing::HasSubstr("127.0.0.1:" + std::to_string(closed_port)));
  try {
    TcpConnection::connect("ur5.local", 30004, 100ms);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'ur5.local' is not an IPv4 address"));
  }
  EXPECT_THROW(TcpListener(0, "not-an-address"), std::invalid_argument);
}

}  // namespace
}  // namespace busboy
