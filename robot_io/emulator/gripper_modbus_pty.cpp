#include "emulator/gripper_modbus_pty.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>

namespace busboy {
namespace {

constexpr int kSilenceMs = 3;  // ends an RTU frame (3.5 characters are 0.3 ms at 115200)
constexpr int kIdleMs = 20;    // wait when nothing is gathered: how soon the destructor is heard
constexpr std::size_t kMaxFrame = 256;  // the RTU maximum; more is noise

[[noreturn]] void failed(const char* call) {
  throw std::runtime_error(std::string("GripperModbusPty: ") + call +
                           " failed: " + std::strerror(errno));
}

// The length a request of this function needs, once enough of it is there to tell.
std::optional<std::size_t> expectedLength(const Bytes& b) {
  if (b.size() < 2) return std::nullopt;
  const auto fn = b[1];
  if (fn == 0x03 || fn == 0x04) return 8;
  if (fn == 0x10 && b.size() >= 7) return std::size_t{9} + b[6];
  return std::nullopt;  // another function: the silence ends it
}

}  // namespace

GripperModbusPty::GripperModbusPty(EmulatedGripper& gripper, std::uint8_t slave)
    : gripper_(gripper), slave_(slave) {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0) failed("posix_openpt");
  const auto close_all = [this] {
    if (slave_fd_ >= 0) ::close(slave_fd_);
    ::close(master_);
  };
  if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
    close_all();
    failed("grantpt/unlockpt");
  }
  const char* name = ::ptsname(master_);
  if (name == nullptr) {
    close_all();
    failed("ptsname");
  }
  slave_path_ = name;
  slave_fd_ = ::open(name, O_RDWR | O_NOCTTY);
  termios tio{};
  if (slave_fd_ < 0 || ::tcgetattr(slave_fd_, &tio) != 0) {
    close_all();
    failed("opening the pseudo-terminal's slave side");
  }
  ::cfmakeraw(&tio);  // no echo, no line editing: the bytes pass as they are
  if (::tcsetattr(slave_fd_, TCSANOW, &tio) != 0) {
    close_all();
    failed("tcsetattr (raw)");
  }
  thread_ = std::thread([this] { loop(); });
}

GripperModbusPty::~GripperModbusPty() {
  stopping_ = true;
  thread_.join();
  ::close(slave_fd_);
  ::close(master_);
}

void GripperModbusPty::loop() {
  Bytes frame;
  while (!stopping_) {
    pollfd p{master_, POLLIN, 0};
    const int n = ::poll(&p, 1, frame.empty() ? kIdleMs : kSilenceMs);
    if (n < 0 && errno != EINTR) return;
    if (n <= 0) {
      if (!frame.empty()) handle(frame);  // the line went quiet: the frame is complete
      frame.clear();
      continue;
    }
    std::uint8_t chunk[256];
    const ssize_t got = ::read(master_, chunk, sizeof chunk);
    if (got <= 0) {  // EIO, EAGAIN: nothing to gather; wait rather than spin
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    frame.insert(frame.end(), chunk, chunk + got);
    // Requests back to back without a pause: cut each at the length its function needs.
    while (const auto need = expectedLength(frame)) {
      if (frame.size() < *need) break;
      const Bytes one(frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(*need));
      frame.erase(frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(*need));
      handle(one);
    }
    if (frame.size() > kMaxFrame) {
      ++ignored_;
      frame.clear();
    }
  }
}

void GripperModbusPty::handle(const Bytes& frame) {
  ModbusRequest q;
  try {
    q = decodeRequest(frame);
  } catch (const ModbusRequestRefused& e) {
    if (e.slave() != slave_) {
      ++ignored_;
      return;
    }
    ++exceptions_;
    reply(encodeExceptionReply(slave_, e.function(), e.code()));
    return;
  } catch (const ProtocolError&) {
    ++ignored_;  // bad CRC or short: a Modbus server stays silent
    return;
  }
  if (q.slave != slave_) {
    ++ignored_;
    return;
  }
  const auto fn = static_cast<std::uint8_t>(q.function);
  if (q.function == ModbusFunction::WriteMultipleRegisters) {
    if (q.address != kRobotiqActionRegister || q.count != kRobotiqRegisterCount) {
      ++exceptions_;
      reply(encodeExceptionReply(slave_, fn, ModbusException::IllegalDataAddress));
      return;
    }
    gripper_.request(decodeActionRegisters({q.values[0], q.values[1], q.values[2]}));
    reply(encodeWriteReply(slave_, q.address, q.count));
    return;
  }
  if (q.address != kRobotiqStatusRegister || q.count > kRobotiqRegisterCount) {
    ++exceptions_;
    reply(encodeExceptionReply(slave_, fn, ModbusException::IllegalDataAddress));
    return;
  }
  const RobotiqRegisters registers = encodeStatusRegisters(gripper_.status());
  reply(encodeReadReply(slave_, q.function, std::span(registers).first(q.count)));
}

void GripperModbusPty::reply(const Bytes& bytes) {
  ++answered_;  // before the write: a client that got the reply sees it counted
  std::size_t sent = 0;
  // Bounded: a pseudo-terminal takes a few bytes at once; a failure drops the reply.
  for (int tries = 0; sent < bytes.size() && tries < 100; ++tries) {
    const ssize_t n = ::write(master_, bytes.data() + sent, bytes.size() - sent);
    if (n < 0 && errno != EINTR && errno != EAGAIN) return;
    if (n > 0) sent += static_cast<std::size_t>(n);
  }
}

}  // namespace busboy
