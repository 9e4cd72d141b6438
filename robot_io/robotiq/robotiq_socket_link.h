// RobotiqLink over the Robotiq URCap's socket server on the robot (TCP, port 63352, ASCII lines;
// digest 6.1, robotiq_socket.h). A write is one "SET ACT a POS p SPE s FOR f GTO g\n" answered by
// "ack" (GTO last, as ur_rtde's move sends it, so the position is in place when the motion
// starts); a read is one GET per status value (STA, OBJ, FLT, PRE, POS, and ACT and GTO where the
// URCap has them). Every call is bounded by the link's timeout (500 ms unless told otherwise).
//
// After a timeout or a reply that cannot be parsed the stream is out of step (a late reply would
// be taken for the next one), so the link closes the connection and opens a new one on the next
// call.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "net/tcp.h"
#include "robotiq/robotiq_link.h"
#include "robotiq/robotiq_socket.h"

namespace busboy {

inline constexpr std::uint16_t kRobotiqSocketPort = 63352;

struct RobotiqSocketLinkOptions {
  std::chrono::milliseconds timeout{500};  // each request and its reply, also each connect
  // GET ACT / GET GTO: ur_rtde uses them; a URCap without them has gACT read as STA != 0 and
  // gGTO as false.
  bool has_act_gto = true;
};

class RobotiqSocketLink;

// What connect() gives: the link when result is Ok, else nullptr and why.
struct RobotiqSocketLinkConnected {
  DeviceResult result;
  std::unique_ptr<RobotiqSocketLink> link;
};

class RobotiqSocketLink final : public RobotiqLink {
 public:
  // `host`: a dotted IPv4 address (std::invalid_argument naming it otherwise, from TcpConnection).
  static RobotiqSocketLinkConnected connect(const std::string& host,
                                            std::uint16_t port = kRobotiqSocketPort,
                                            RobotiqSocketLinkOptions options = {});
  RobotiqSocketLink(const RobotiqSocketLink&) = delete;
  RobotiqSocketLink& operator=(const RobotiqSocketLink&) = delete;
  RobotiqSocketLink(RobotiqSocketLink&&) = delete;
  RobotiqSocketLink& operator=(RobotiqSocketLink&&) = delete;
  ~RobotiqSocketLink() override = default;

  DeviceResult write(const RobotiqActionRequest& request) override;
  DeviceResult read(RobotiqStatus& status) override;
  std::string describe() const override;  // "socket 127.0.0.1:63352"

 private:
  RobotiqSocketLink(std::string host, std::uint16_t port, RobotiqSocketLinkOptions options,
                    TcpConnection connection);
  // Each under mutex_: opens the connection again when an earlier call closed it.
  DeviceResult ensureConnected();
  // Sends `line`, waits for a reply ("ack" for SET, one line for GET) and hands it back.
  DeviceResult transact(const std::string& line, bool is_set, std::string& reply);
  DeviceResult get(RobotiqVariable variable, int& value);
  DeviceResult fail(DeviceStatus status, const std::string& why);  // closes the connection

  const std::string host_;
  const std::uint16_t port_;
  const RobotiqSocketLinkOptions options_;
  std::mutex mutex_;
  TcpConnection connection_;
  std::vector<std::uint8_t> received_;  // bytes that came after the last reply
};

}  // namespace busboy
