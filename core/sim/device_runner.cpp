#include "sim/device_runner.h"

#include <stdexcept>

namespace busboy {

DeviceRunner::DeviceRunner(ActionExecutor& executor, std::function<double()> clock,
                           const KinematicTimeModel::Parameters& overheads)
    : executor_(executor), clock_(std::move(clock)), overheads_(overheads) {}

double DeviceRunner::run(const Action& action, const TableState& planned_in) {
  const double start = clock_();
  const ExecutionReport report = executor_.execute(action, planned_in);
  if (!report.completed) {
    throw std::runtime_error("the devices stopped during " + describe(action) + " after " +
                             std::to_string(report.steps_sent) + " of " + std::to_string(report.steps) +
                             " steps (" + std::string(toString(report.status)) + "): " + report.failure);
  }
  return overheads_.actionSeconds(clock_() - start, report.bin_trips);
}

}  // namespace busboy
