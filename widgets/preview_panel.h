// The "Before choosing" dock: for the table as perceived now, every policy's predicted time,
// trips and OpT, each simulated to the end with noise off (console/policy_preview.h), worked out
// on a background thread; a newer table replaces a computation not yet shown.
#pragma once

#include <memory>
#include <optional>

#include <QFutureWatcher>
#include <QLabel>
#include <QTableWidget>
#include <QWidget>

#include "policy_preview.h"

namespace busboy {

struct PreviewInput {
  TableState table{TableSize{}};
  std::shared_ptr<const TimeModel> time_model;
  const PlanningModel* model = nullptr;
  std::uint64_t seed = 1;
  double drop_penalty_s = 60.0;
  std::string chosen;  // the policy the operator has chosen, marked in the table
};

class PreviewPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PreviewPanel(QWidget* parent = nullptr);
  Q_DISABLE_COPY_MOVE(PreviewPanel)
  ~PreviewPanel() override;
  void compute(PreviewInput input);
  bool busy() const { return watcher_.isRunning(); }
  QTableWidget* table() const { return table_; }
  int computations() const { return computations_; }

 signals:
  void computed();

 private:
  void start(PreviewInput input);
  void finished();

  QLabel* status_;
  QTableWidget* table_;
  QFutureWatcher<std::vector<PolicyPreview>> watcher_;
  std::optional<PreviewInput> queued_;
  std::string chosen_;
  qint64 started_ms_ = 0;
  int computations_ = 0;
};

}  // namespace busboy
