#include "history_filter_bar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>

namespace busboy {
namespace {

// A date edit at its minimum shows "any": no bound on that side.
const QDate kNoDate(2000, 1, 1);
constexpr qint64 kEpochJulianDay = 2440588;  // 1970-01-01

int dayOf(const QDate& d) { return static_cast<int>(d.toJulianDay() - kEpochJulianDay); }
QDate dateOf(int day) { return QDate::fromJulianDay(day + kEpochJulianDay); }

QDateEdit* dateEdit(const QString& tip, QWidget* parent) {
  auto* e = new QDateEdit(parent);
  e->setCalendarPopup(true);
  e->setDisplayFormat("yyyy-MM-dd");
  e->setMinimumDate(kNoDate);
  e->setSpecialValueText(QObject::tr("any"));
  e->setDate(kNoDate);
  e->setToolTip(tip);
  return e;
}

std::optional<std::string> chosenText(const QComboBox* box) {
  const QVariant v = box->currentData();
  if (!v.isValid()) return std::nullopt;
  return v.toString().toStdString();
}

void choose(QComboBox* box, const QVariant& value) {
  const int i = value.isValid() ? box->findData(value) : 0;
  box->setCurrentIndex(i >= 0 ? i : 0);
}

}  // namespace

HistoryFilterBar::HistoryFilterBar(QWidget* parent)
    : QWidget(parent),
      policy_(new QComboBox(this)),
      tier_(new QComboBox(this)),
      scene_(new QLineEdit(this)),
      cell_(new QComboBox(this)),
      status_(new QComboBox(this)),
      source_(new QComboBox(this)),
      from_(dateEdit(tr("The first day shown (UTC); \"any\": from the oldest run"), this)),
      to_(dateEdit(tr("The last day shown (UTC); \"any\": to the newest run"), this)),
      clear_(new QToolButton(this)) {
  policy_->setToolTip(tr("Only this policy's runs"));
  tier_->setToolTip(tr("Only runs on tables of this tier, or on scene files (no tier)"));
  scene_->setPlaceholderText(tr("table contains..."));
  scene_->setClearButtonEnabled(true);
  // Each control may shrink below its size hint (its text clipped): the dock shares the
  // bottom of the window and must not set the window's minimum width.
  const int narrow = fontMetrics().horizontalAdvance("0000");
  for (QWidget* w : std::initializer_list<QWidget*>{policy_, tier_, scene_, cell_, status_, source_,
                                                    from_, to_}) {
    w->setMinimumWidth(narrow);
  }
  scene_->setToolTip(tr(
      "Only runs whose table label contains this text (\"seed 3\", \"kitchen\"), ignoring case"));
  cell_->setToolTip(tr("Runs on the simulated cell, or on a robot"));
  status_->setToolTip(tr("Only runs that ended so (or are still running)"));
  source_->setToolTip(tr("Runs of the console (live) or of busboy-eval (batch)"));
  clear_->setText(tr("Clear"));
  clear_->setToolTip(tr("Show every run"));
  refill(policy_, tr("any policy"), {});
  refill(tier_, tr("any table"), {});
  refill(cell_, tr("any cell"), {{tr("simulated"), true}, {tr("robot"), false}});
  refill(status_, tr("any status"), {});
  refill(source_, tr("live and batch"), {});

  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  for (QWidget* w : {static_cast<QWidget*>(policy_), static_cast<QWidget*>(tier_)})
    row->addWidget(w);
  row->addWidget(scene_, 1);
  for (QWidget* w : {static_cast<QWidget*>(cell_), static_cast<QWidget*>(status_),
                     static_cast<QWidget*>(source_)})
    row->addWidget(w);
  row->addWidget(new QLabel(tr("from"), this));
  row->addWidget(from_);
  row->addWidget(new QLabel(tr("to"), this));
  row->addWidget(to_);
  row->addWidget(clear_);

  typing_.setSingleShot(true);
  typing_.setInterval(200);
  connect(&typing_, &QTimer::timeout, this, [this] { emitUnlessQuiet(); });
  connect(scene_, &QLineEdit::textChanged, this, [this] { typing_.start(); });
  for (QComboBox* box : {policy_, tier_, cell_, status_, source_}) {
    connect(box, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { emitUnlessQuiet(); });
  }
  for (QDateEdit* e : {from_, to_})
    connect(e, &QDateEdit::dateChanged, this, [this] { emitUnlessQuiet(); });
  connect(clear_, &QToolButton::clicked, this, [this] { clear(); });
}

void HistoryFilterBar::refill(QComboBox* box, const QString& any,
                              const QList<QPair<QString, QVariant>>& items) {
  const QSignalBlocker block(box);
  const QVariant chosen = box->currentData();
  box->clear();
  box->addItem(any);
  for (const auto& [text, value] : items) box->addItem(text, value);
  choose(box, chosen);
}

void HistoryFilterBar::setChoices(const FilterChoices& choices) {
  const HistoryFilter before = filter();
  QList<QPair<QString, QVariant>> items;
  for (const std::string& p : choices.policies)
    items.append({QString::fromStdString(p), QString::fromStdString(p)});
  refill(policy_, tr("any policy"), items);
  items.clear();
  for (const int t : choices.tiers) {
    items.append(
        {QString::fromStdString(t == kNoTier ? std::string("no tier (scene file)") : tierGroup(t)),
         t});
  }
  refill(tier_, tr("any table"), items);
  items.clear();
  for (const std::string& s : choices.statuses)
    items.append({QString::fromStdString(s), QString::fromStdString(s)});
  refill(status_, tr("any status"), items);
  items.clear();
  for (const std::string& s : choices.sources)
    items.append({QString::fromStdString(s), QString::fromStdString(s)});
  refill(source_, tr("live and batch"), items);
  if (filter() != before) emit changed();  // a chosen value no longer offered fell back to "any"
}

HistoryFilter HistoryFilterBar::filter() const {
  HistoryFilter f;
  f.policy = chosenText(policy_);
  if (tier_->currentData().isValid()) f.tier = tier_->currentData().toInt();
  f.scene = scene_->text().trimmed().toStdString();
  if (cell_->currentData().isValid()) f.simulated = cell_->currentData().toBool();
  f.status = chosenText(status_);
  f.source = chosenText(source_);
  if (from_->date() != kNoDate) f.from_day = dayOf(from_->date());
  if (to_->date() != kNoDate) f.to_day = dayOf(to_->date());
  return f;
}

void HistoryFilterBar::setFilter(const HistoryFilter& f) {
  quiet_ = true;
  const auto text = [](const std::optional<std::string>& s) {
    return s ? QVariant(QString::fromStdString(*s)) : QVariant();
  };
  choose(policy_, text(f.policy));
  choose(tier_, f.tier ? QVariant(*f.tier) : QVariant());
  scene_->setText(QString::fromStdString(f.scene));
  typing_.stop();
  choose(cell_, f.simulated ? QVariant(*f.simulated) : QVariant());
  choose(status_, text(f.status));
  choose(source_, text(f.source));
  from_->setDate(f.from_day ? dateOf(*f.from_day) : kNoDate);
  to_->setDate(f.to_day ? dateOf(*f.to_day) : kNoDate);
  quiet_ = false;
  emit changed();
}

void HistoryFilterBar::clear() { setFilter(HistoryFilter{}); }

void HistoryFilterBar::emitUnlessQuiet() {
  if (!quiet_) emit changed();
}

}  // namespace busboy
