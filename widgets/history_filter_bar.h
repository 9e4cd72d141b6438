// The History dock's filters row: policy, tier, the table label's text, cell (simulated or
// robot), status, source (live or batch), and the date range (UTC days). It offers the values
// the loaded runs have (FilterChoices) and says when the operator changed one; the filtering is
// history/'s HistoryFilter.
#pragma once

#include <QComboBox>
#include <QDateEdit>
#include <QLineEdit>
#include <QTimer>
#include <QToolButton>
#include <QWidget>

#include "history_filter.h"

namespace busboy {

class HistoryFilterBar : public QWidget {
  Q_OBJECT

 public:
  explicit HistoryFilterBar(QWidget* parent = nullptr);

  HistoryFilter filter() const;
  // The choices of newly loaded runs; what is chosen stays chosen while it is offered.
  void setChoices(const FilterChoices& choices);
  // Sets every control to `filter` (tests, and a restored view); emits changed() once.
  void setFilter(const HistoryFilter& filter);
  void clear();

  QComboBox* policyBox() const { return policy_; }
  QComboBox* tierBox() const { return tier_; }
  QLineEdit* sceneEdit() const { return scene_; }
  QComboBox* cellBox() const { return cell_; }
  QComboBox* statusBox() const { return status_; }
  QComboBox* sourceBox() const { return source_; }
  QDateEdit* fromEdit() const { return from_; }
  QDateEdit* toEdit() const { return to_; }

 signals:
  void changed();

 private:
  void refill(QComboBox* box, const QString& any, const QList<QPair<QString, QVariant>>& items);
  void emitUnlessQuiet();

  QComboBox* policy_;
  QComboBox* tier_;
  QLineEdit* scene_;
  QComboBox* cell_;
  QComboBox* status_;
  QComboBox* source_;
  QDateEdit* from_;
  QDateEdit* to_;
  QToolButton* clear_;
  QTimer typing_;  // the label's text filters once typing pauses
  bool quiet_ = false;
};

}  // namespace busboy
