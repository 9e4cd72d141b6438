// The History dock, offscreen (QtTest): the table shows a literal database's runs, a filter
// narrows it, the charts have their series and points and hovering a dot names its run,
// compare shows the runs side by side, export writes the file, delete asks and removes, replay
// is asked for; and in the console's window the dock is there and shows a run once it ended.
#include <QDockWidget>
#include <QFile>
#include <QMenuBar>
#include <QSignalSpy>
#include <QtCharts/QChart>
#include <QtCharts/QXYSeries>

#include "../history/literal_database.h"
#include "console_fixture.h"
#include "history_panel.h"

namespace busboy::test {

namespace {

// Four runs: two policies on Tier 2 on two days, one consolidate run on a scene file, one
// interrupted run without figures.
struct FourRuns {
  explicit FourRuns(const QTemporaryDir& dir) : path(dir.filePath("runs.sqlite").toStdString()) {
    LiteralDatabase db(path);
    RunRow r;
    r.policy = "random";
    r.time_s = 120.0;
    r.opt = 1.0;
    r.started_at = "2024-05-01T09:00:00.000Z";
    random = db.addRun(r);
    db.addAction(random, 0, "grasp", 10.0, "succeeded", "auto", 0.0);
    db.addAction(random, 1, "grasp", 12.0, "empty grasp", "auto", 10.0);
    r.policy = "consolidate";
    r.time_s = 80.0;
    r.opt = 2.5;
    r.started_at = "2024-05-02T09:00:00.000Z";
    consolidate = db.addRun(r);
    db.addAction(consolidate, 0, "stack-grasp", 20.0, "succeeded", "auto", 0.0);
    db.addAction(consolidate, 1, "multi-grasp", 15.0, "succeeded", "auto", 20.0);
    db.addEvent(consolidate, 0, "pause");
    r.tier = std::nullopt;
    r.table_label = "kitchen.json";
    r.started_at = "2024-05-02T15:00:00.000Z";
    r.time_s = 60.0;
    r.opt = 2.0;
    scene = db.addRun(r);
    r.status = "interrupted";
    r.time_s = std::nullopt;
    r.opt = std::nullopt;
    interrupted = db.addRun(r);
  }
  std::filesystem::path path;
  std::int64_t random = 0;
  std::int64_t consolidate = 0;
  std::int64_t scene = 0;
  std::int64_t interrupted = 0;
};

}  // namespace

class HistoryDockTest : public QObject {
  Q_OBJECT

 private:
  // A panel on `path`, shown and read; its dialogs answered by the test.
  static std::unique_ptr<HistoryPanel> open(const std::filesystem::path& path,
                                            bool confirm = true) {
    auto panel = std::make_unique<HistoryPanel>();
    panel->resize(1500, 600);
    HistoryDialogs dialogs;
    dialogs.confirm = [confirm](const QString&) { return confirm; };
    dialogs.save_file = [] { return QString(); };
    dialogs.warn = [](const QString& message) { qWarning("%s", qPrintable(message)); };
    panel->setDialogs(dialogs);
    QSignalSpy loaded(panel.get(), &HistoryPanel::reloaded);
    panel->setDatabase(path);
    panel->show();
    if (!loaded.wait(10000)) qWarning("the history was not read");
    return panel;
  }
  static QString cell(const HistoryPanel& p, int row, HistoryColumn column) {
    return p.model()->data(p.model()->index(row, static_cast<int>(column))).toString();
  }
  static int seriesCount(const HistoryPanel& p, HistoryChartViews::Chart which) {
    return static_cast<int>(p.charts()->view(which)->chart()->series().size());
  }

 private slots:
  void tableShowsTheRuns() {
    QTemporaryDir dir;
    const FourRuns runs(dir);
    const auto panel = open(runs.path);
    QCOMPARE(panel->model()->rowCount(), 4);
    // Newest first.
    QCOMPARE(cell(*panel, 0, HistoryColumn::Id), QString::number(runs.interrupted));
    QCOMPARE(cell(*panel, 3, HistoryColumn::Policy), QString("random"));
    QCOMPARE(cell(*panel, 3, HistoryColumn::Time), QString("120.0"));
    QCOMPARE(cell(*panel, 2, HistoryColumn::OpT), QString("2.50"));
    QCOMPARE(cell(*panel, 1, HistoryColumn::Table), QString("kitchen.json"));
    QCOMPARE(cell(*panel, 0, HistoryColumn::Status), QString("interrupted"));
    QCOMPARE(cell(*panel, 0, HistoryColumn::Time), QString("-"));
    QVERIFY(panel->statusLine()->text().contains("4 of 4 runs"));
    // Sorting by time puts the run without figures first, then the fastest.
    panel->table()->sortByColumn(static_cast<int>(HistoryColumn::Time), Qt::AscendingOrder);
    QCOMPARE(cell(*panel, 0, HistoryColumn::Id), QString::number(runs.interrupted));
    QCOMPARE(cell(*panel, 1, HistoryColumn::Id), QString::number(runs.scene));
    QCOMPARE(cell(*panel, 3, HistoryColumn::Id), QString::number(runs.random));
  }

  void aFilterNarrowsTheTable() {
    QTemporaryDir dir;
    const FourRuns runs(dir);
    const auto panel = open(runs.path);
    QComboBox* policy = panel->filterBar()->policyBox();
    QCOMPARE(policy->count(), 3);  // any, consolidate, random
    policy->setCurrentIndex(policy->findData(QString("consolidate")));
    QCOMPARE(panel->model()->rowCount(), 3);
    QComboBox* tier = panel->filterBar()->tierBox();
    tier->setCurrentIndex(tier->findData(kNoTier));
    QCOMPARE(panel->model()->rowCount(), 2);
    QComboBox* status = panel->filterBar()->statusBox();
    status->setCurrentIndex(status->findData(QString("done")));
    QCOMPARE(panel->model()->rowCount(), 1);
    QCOMPARE(cell(*panel, 0, HistoryColumn::Id), QString::number(runs.scene));
    // The label's text filters once typing pauses.
    panel->filterBar()->clear();
    QCOMPARE(panel->model()->rowCount(), 4);
    panel->filterBar()->sceneEdit()->setText("KITCHEN");
    QTRY_COMPARE(panel->model()->rowCount(), 2);
    panel->filterBar()->clear();
    panel->filterBar()->toEdit()->setDate(QDate(2024, 5, 1));
    QCOMPARE(panel->model()->rowCount(), 1);
    QCOMPARE(cell(*panel, 0, HistoryColumn::Id), QString::number(runs.random));
    QVERIFY(panel->statusLine()->text().contains("1 of 4 runs"));
  }

  void chartsHaveTheirSeriesAndHoverNamesARun() {
    QTemporaryDir dir;
    const FourRuns runs(dir);
    const auto panel = open(runs.path);
    using Chart = HistoryChartViews::Chart;
    HistoryChartViews* charts = panel->charts();
    // Per policy: a box plot series per policy; boxes where a policy has runs (random: Tier 2;
    // consolidate: Tier 2 and no tier).
    QCOMPARE(seriesCount(*panel, Chart::PolicyTime), 2);
    QCOMPARE(charts->boxesDrawn(Chart::PolicyTime), 3);
    QCOMPARE(charts->boxesDrawn(Chart::PolicyOpT), 3);
    // Over the days: dots and day means per policy; the interrupted run has no dot.
    QCOMPARE(seriesCount(*panel, Chart::DaysTime), 4);
    QCOMPARE(charts->dotsDrawn(Chart::DaysTime), 3);
    QCOMPARE(charts->dotsDrawn(Chart::DaysOpT), 3);
    const auto* dots =
        qobject_cast<QtCharts::QXYSeries*>(charts->view(Chart::DaysTime)->chart()->series().at(0));
    QVERIFY(dots != nullptr);
    QCOMPARE(dots->count(), 2);       // consolidate's two runs
    QCOMPARE(dots->at(0).y(), 80.0);  // by start time
    QCOMPARE(dots->at(1).y(), 60.0);

    charts->tabs()->setCurrentIndex(1);
    QApplication::processEvents();
    const std::optional<QPoint> at = charts->dotPosition(Chart::DaysTime, runs.random);
    QVERIFY(at.has_value());
    QMouseEvent move(QEvent::MouseMove, QPointF(*at + QPoint(2, 1)), Qt::NoButton, Qt::NoButton,
                     Qt::NoModifier);
    QApplication::sendEvent(charts->view(Chart::DaysTime)->viewport(), &move);
    QVERIFY2(panel->statusLine()->text().startsWith(QString("run %1: random").arg(runs.random)),
             qPrintable(panel->statusLine()->text()));
    QVERIFY(panel->statusLine()->text().contains("time 120.0 s"));
    QVERIFY(charts->describeAt(Chart::DaysTime, QPoint(2, 2)).isEmpty());

    // A filter redraws the charts.
    QComboBox* policy = panel->filterBar()->policyBox();
    policy->setCurrentIndex(policy->findData(QString("random")));
    QCOMPARE(seriesCount(*panel, Chart::PolicyTime), 1);
    QCOMPARE(charts->dotsDrawn(Chart::DaysTime), 1);
  }

  void compareShowsBothRuns() {
    QTemporaryDir dir;
    const FourRuns runs(dir);
    const auto panel = open(runs.path);
    panel->selectRuns({runs.random});
    QVERIFY(!panel->button("historyCompare")->isEnabled());
    QVERIFY(panel->compareSelected() == nullptr);
    panel->selectRuns({runs.random, runs.consolidate});
    QVERIFY(panel->button("historyCompare")->isEnabled());
    QTest::mouseClick(panel->button("historyCompare"), Qt::LeftButton);
    auto* dialog = panel->findChild<HistoryCompareDialog*>("historyCompareDialog");
    QVERIFY(dialog != nullptr);
    QVERIFY(dialog->isVisible());
    QTableWidget* metrics = dialog->metricsTable();
    QCOMPARE(metrics->columnCount(), 2);
    // The table's order: newest first.
    QCOMPARE(metrics->horizontalHeaderItem(0)->text(), QString("run %1").arg(runs.consolidate));
    QCOMPARE(metrics->horizontalHeaderItem(1)->text(), QString("run %1").arg(runs.random));
    int policy_row = -1;
    int grasp_row = -1;
    for (int r = 0; r < metrics->rowCount(); ++r) {
      if (metrics->verticalHeaderItem(r)->text() == "Policy") policy_row = r;
      if (metrics->verticalHeaderItem(r)->text() == "grasp actions") grasp_row = r;
    }
    QVERIFY(policy_row >= 0 && grasp_row >= 0);
    QCOMPARE(metrics->item(policy_row, 0)->text(), QString("consolidate"));
    QCOMPARE(metrics->item(policy_row, 1)->text(), QString("random"));
    QCOMPARE(metrics->item(grasp_row, 0)->text(), QString("0"));
    QCOMPARE(metrics->item(grasp_row, 1)->text(), QString("2"));
    QCOMPARE(dialog->actionTables().size(), std::size_t{2});
    QCOMPARE(dialog->actionTables()[0]->rowCount(), 2);
    QCOMPARE(dialog->actionTables()[0]->item(1, 3)->text(), QString("multi-grasp"));
    QCOMPARE(dialog->actionTables()[1]->item(1, 4)->text(), QString("empty grasp"));
    QCOMPARE(dialog->comparison().longest_s, 35.0);
    dialog->close();
  }

  void exportWritesTheFilteredRuns() {
    QTemporaryDir dir;
    const FourRuns runs(dir);
    const auto panel = open(runs.path);
    QComboBox* policy = panel->filterBar()->policyBox();
    policy->setCurrentIndex(policy->findData(QString("consolidate")));
    QString file = dir.filePath("shown.csv");  // not const: the lambda below returns its copy
    HistoryDialogs dialogs;
    dialogs.confirm = [](const QString&) { return false; };
    dialogs.save_file = [file] { return file; };
    dialogs.warn = [](const QString& message) { qWarning("%s", qPrintable(message)); };
    panel->setDialogs(dialogs);
    QTest::mouseClick(panel->button("historyExport"), Qt::LeftButton);
    QFile csv(file);
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = csv.readAll().split('\n');
    QCOMPARE(lines.size(), 5);  // header, three runs, and after the last CRLF nothing
    QVERIFY(lines[0].startsWith("id,started_at,"));
    QVERIFY(
        lines[1].startsWith(QByteArray::number(static_cast<qlonglong>(runs.interrupted)) + ","));
    QVERIFY(lines[3].contains(",consolidate,"));
    QVERIFY(lines[4].isEmpty());
    QVERIFY(panel->statusLine()->text().contains("3 runs written"));
    QVERIFY(!panel->exportCsv(dir.filePath("no/such/folder.csv")));
  }

  void deleteAsksThenRemovesTheRun() {
    QTemporaryDir dir;
    const FourRuns runs(dir);
    {
      const auto refusing = open(runs.path, false);
      refusing->selectRuns({runs.consolidate});
      QTest::mouseClick(refusing->button("historyDelete"), Qt::LeftButton);
      QCOMPARE(refusing->model()->rowCount(), 4);  // cancelled: nothing gone
    }
    const auto panel = open(runs.path, true);
    QString asked;
    HistoryDialogs dialogs;
    dialogs.confirm = [&asked](const QString& question) {
      asked = question;
      return true;
    };
    dialogs.save_file = [] { return QString(); };
    dialogs.warn = [](const QString& message) { qWarning("%s", qPrintable(message)); };
    panel->setDialogs(dialogs);
    panel->selectRuns({runs.consolidate});
    QSignalSpy loaded(panel.get(), &HistoryPanel::reloaded);
    QTest::mouseClick(panel->button("historyDelete"), Qt::LeftButton);
    QVERIFY(asked.contains(QString("Delete run %1").arg(runs.consolidate)));
    QCOMPARE(panel->model()->rowCount(), 3);
    QVERIFY(!panel->browser().rowOf(runs.consolidate));
    QVERIFY(loaded.wait(10000));  // read again: the database agrees
    QCOMPARE(panel->model()->rowCount(), 3);
    LiteralDatabase db(runs.path);
    QCOMPARE(db.count("SELECT COUNT(*) FROM runs"), 3);
    QCOMPARE(
        db.count("SELECT COUNT(*) FROM actions WHERE run_id = " + std::to_string(runs.consolidate)),
        0);
    QCOMPARE(db.count("SELECT COUNT(*) FROM events"), 0);
  }

  void replayIsAskedForTheSelectedRun() {
    QTemporaryDir dir;
    const FourRuns runs(dir);
    const auto panel = open(runs.path);
    QSignalSpy replay(panel.get(), &HistoryPanel::replayRequested);
    panel->selectRuns({runs.random, runs.scene});
    QVERIFY(!panel->button("historyReplay")->isEnabled());
    panel->selectRuns({runs.scene});
    QVERIFY(panel->button("historyReplay")->isEnabled());
    QTest::mouseClick(panel->button("historyReplay"), Qt::LeftButton);
    QCOMPARE(replay.count(), 1);
    QCOMPARE(replay.at(0).at(0).toLongLong(), static_cast<qlonglong>(runs.scene));
  }

  void theConsoleShowsARunInItsHistoryDockOnceItEnded() {
    QTemporaryDir dir;
    Console c(dir);
    auto* dock = c.window->findChild<QDockWidget*>("historyDock");
    QVERIFY(dock != nullptr);
    QVERIFY(c.window->historyPanel() != nullptr);
    bool in_view_menu = false;
    for (QAction* menu : c.window->menuBar()->actions()) {
      if (menu->menu() && menu->menu()->actions().contains(dock->toggleViewAction()))
        in_view_menu = true;
    }
    QVERIFY(in_view_menu);
    QCOMPARE(c.window->historyPanel()->database(), c.db);
    c.window->generateTable(Tier::Cups0, 2);
    c.window->planPanel()->setChoice(PolicyChoice{"consolidate", 0.0, 60.0, 3, RunMode::Auto, 1.0});
    RunEndCount ended(*c.engine);
    QVERIFY(c.window->startRun().ok());
    QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, kWaitMs);
    QTRY_VERIFY_WITH_TIMEOUT(c.window->historyPanel()->model()->rowCount() == 1 &&
                                 c.window->historyPanel()->browser().row(0).status == "done",
                             kWaitMs);
    QCOMPARE(c.window->historyPanel()->browser().row(0).id, c.engine->lastRunId());
  }
};

}  // namespace busboy::test

QTEST_MAIN(busboy::test::HistoryDockTest)
#include "test_history_dock.moc"
