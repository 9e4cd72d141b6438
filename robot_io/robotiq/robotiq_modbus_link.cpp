#include "robotiq/robotiq_modbus_link.h"

#include <modbus.h>

#include <cerrno>

namespace busboy {
namespace {

std::string errorText(int error) { return modbus_strerror(error); }

}  // namespace

RobotiqModbusLinkOpened RobotiqModbusLink::open(const std::string& device,
                                                RobotiqModbusLinkOptions options) {
  const std::string where = "Robotiq Modbus RTU " + device + ": ";
  modbus_t* context = modbus_new_rtu(device.c_str(), options.baud, 'N', 8, 1);
  if (context == nullptr) {
    return {DeviceResult::failed(DeviceStatus::NotConnected, where + "cannot set up the line at " +
                                                                 std::to_string(options.baud) +
                                                                 " bit/s: " + errorText(errno)),
            nullptr};
  }
  const auto timeout_us = options.response_timeout.count() * 1000;
  if (modbus_set_slave(context, options.slave) == -1 ||
      modbus_set_response_timeout(context, static_cast<std::uint32_t>(timeout_us / 1000000),
                                  static_cast<std::uint32_t>(timeout_us % 1000000)) == -1) {
    const int error = errno;
    modbus_free(context);
    return {DeviceResult::failed(DeviceStatus::NotConnected,
                                 where + "slave " + std::to_string(options.slave) + " or timeout " +
                                     std::to_string(options.response_timeout.count()) +
                                     " ms refused: " + errorText(error)),
            nullptr};
  }
  if (modbus_connect(context) == -1) {
    const int error = errno;
    modbus_free(context);
    return {DeviceResult::failed(DeviceStatus::NotConnected,
                                 where + "cannot open: " + errorText(error)),
            nullptr};
  }
  return {DeviceResult::ok(),
          std::unique_ptr<RobotiqModbusLink>(new RobotiqModbusLink(device, context))};
}

RobotiqModbusLink::RobotiqModbusLink(std::string device, _modbus* context)
    : device_(std::move(device)), context_(context) {}

RobotiqModbusLink::~RobotiqModbusLink() {
  modbus_close(context_);
  modbus_free(context_);
}

std::string RobotiqModbusLink::describe() const { return "Modbus RTU " + device_; }

DeviceResult RobotiqModbusLink::failure(const std::string& what) {
  const int error = errno;
  modbus_flush(context_);
  DeviceStatus status = DeviceStatus::ConnectionLost;
  if (error == ETIMEDOUT) {
    status = DeviceStatus::Timeout;
  } else if (error > MODBUS_ENOBASE) {
    status = DeviceStatus::Fault;  // an exception reply, a bad CRC or a reply of another shape
  }
  return DeviceResult::failed(status,
                              "Robotiq " + describe() + ": " + what + ": " + errorText(error));
}

DeviceResult RobotiqModbusLink::write(const RobotiqActionRequest& request) {
  const RobotiqRegisters registers = encodeActionRegisters(request);
  std::lock_guard lock(mutex_);
  if (modbus_write_registers(context_, kRobotiqActionRegister, kRobotiqRegisterCount,
                             registers.data()) == -1) {
    return failure("writing the action registers at 0x03E8");
  }
  return DeviceResult::ok();
}

DeviceResult RobotiqModbusLink::read(RobotiqStatus& status) {
  RobotiqRegisters registers{};
  std::lock_guard lock(mutex_);
  if (modbus_read_input_registers(context_, kRobotiqStatusRegister, kRobotiqRegisterCount,
                                  registers.data()) == -1) {
    return failure("reading the status registers at 0x07D0");
  }
  status = decodeStatusRegisters(registers);
  return DeviceResult::ok();
}

}  // namespace busboy
