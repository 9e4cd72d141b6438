// The console's main window: the Camera, Twin, Plan, Before choosing, Run and Log docks around
// a fault banner, a toolbar and menus for the run and the table, the device indicators in the
// status bar, the keyboard shortcuts, and the layout kept in QSettings. It wires the engine's
// signals to the panels; what each panel shows comes from console/.
#pragma once

#include <memory>
#include <optional>

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QSettings>
#include <QTimer>
#include <QToolBar>

#include "calibration_dock.h"
#include "camera_view.h"
#include "history_panel.h"
#include "history_report.h"
#include "log_panel.h"
#include "plan_panel.h"
#include "preview_panel.h"
#include "replay_bar.h"
#include "replay_controller.h"
#include "run_engine.h"
#include "run_panel.h"
#include "scenario/tiers.h"
#include "status_widgets.h"
#include "twin_view.h"

namespace busboy {

struct WindowOptions {
  QString settings_file;  // empty: the user's QSettings for busboy
  bool reset_layout = false;
  TwinScene twin;  // its cell is the cell the window generates, opens and draws scenes of
};

// The table in front of the cell and where it came from.
struct TableChoice {
  TableState scene{TableSize{}};
  std::optional<Tier> tier;
  std::uint64_t seed = 1;
  std::string label;
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  MainWindow(RunEngine& engine, WindowOptions options, QWidget* parent = nullptr);
  Q_DISABLE_COPY_MOVE(MainWindow)
  ~MainWindow() override;

  // Puts a table in front of the cell and looks at it.
  void setTable(TableChoice table);
  void generateTable(Tier tier, std::uint64_t seed);
  // Reads a scene file; false (with the reason in the log and a message box) when it cannot.
  bool openScene(const QString& path);
  bool saveScene(const QString& path);
  // Starts a run with the Plan panel's choices on the current table.
  Result<void> startRun();
  Result<void> control(RunControl control);
  void resetLayout();
  void setDarkTheme(bool dark);

  PlanPanel* planPanel() const { return plan_; }
  RunPanel* runPanel() const { return run_; }
  LogPanel* logPanel() const { return log_; }
  CameraView* cameraView() const { return camera_; }
  TwinView* twinView() const { return twin_; }
  PreviewPanel* previewPanel() const { return preview_; }
  HistoryPanel* historyPanel() const { return history_; }
  CalibrationDock* calibrationDock() const { return calibration_; }
  FaultBanner* banner() const { return banner_; }
  DeviceIndicators* indicators() const { return indicators_; }
  const TableChoice& table() const { return table_; }
  QAction* action(const QString& object_name) const;
  // Re-reads the engine and shows it (also on the engine's signals and a timer); while a replay
  // is open, shows the replayed decision instead.
  void refresh();
  // Replays run `run` of the engine's run database in the docks; false (with the reason in the
  // status bar and the log) when a run is going on or the run cannot be read.
  bool openReplay(std::int64_t run);
  void closeReplay();
  ReplayController* replay() const { return replay_; }
  // A report of the History dock's selection (one run: that run's; else the filtered runs') as
  // `html` and a PDF beside it, written off the GUI thread; reporter()->written() tells.
  bool writeReport(const QString& html);
  HistoryReporter* reporter() const { return reporter_; }
  ReplayBar* replayBar() const { return replay_bar_; }

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  QDockWidget* addDock(QWidget* content, const QString& title, const QString& object_name,
                       Qt::DockWidgetArea area);
  void buildMenus();
  void placeDocksByDefault();
  void sizeDocksByDefault();
  void saveLayout();
  void restoreLayout();
  void pollDevices();
  void takeMessages();
  void updatePreview(const std::shared_ptr<const Sighting>& sighting);
  void refreshReplay();
  void showShortcuts();
  void report(const Result<void>& result);

  RunEngine& engine_;
  WindowOptions options_;
  std::unique_ptr<QSettings> settings_;
  QByteArray default_state_;
  TableChoice table_;
  CameraView* camera_;
  TwinView* twin_;
  PlanPanel* plan_;
  PreviewPanel* preview_;
  RunPanel* run_;
  LogPanel* log_;
  HistoryPanel* history_;         // the runs of the engine's run database
  CalibrationDock* calibration_;  // the camera's and the base's calibration
  FaultBanner* banner_;
  DeviceIndicators* indicators_;
  ReplayController* replay_;
  HistoryReporter* reporter_;
  ReplayBar* replay_bar_;
  std::vector<QDockWidget*> docks_;
  QTimer device_timer_;
  QTimer refresh_timer_;
  std::shared_ptr<const Sighting> previewed_;  // the sighting "Before choosing" last worked on
  bool dark_ = false;
  bool shown_before_ = false;
  bool restored_ = false;  // a saved layout was restored: its dock sizes stand
};

}  // namespace busboy
