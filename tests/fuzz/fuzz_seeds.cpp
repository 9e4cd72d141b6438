// Writes the fuzz targets' seeds that come from busboy's own serialisers into CORPUS/<target>/:
// RTDE and primary packages, dashboard and Robotiq replies and requests, Modbus frames, a frame
// folder (in fuzz_support.h's parts), a recording's index and run databases. Usage:
//   fuzz_seeds CORPUS
// The text inputs (scene, cell and URDF files) are the project's own files, copied by hand.
#include <QCoreApplication>
#include <QSqlDatabase>
#include <QSqlQuery>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../support/version1_run_log.h"
#include "dashboard/dashboard_protocol.h"
#include "model/cell_file.h"
#include "model/scene_file.h"
#include "perception/rgbd_frame.h"
#include "primary/primary_packages.h"
#include "recording/recording.h"
#include "robotiq/robotiq_modbus.h"
#include "robotiq/robotiq_socket.h"
#include "rtde/rtde_control.h"
#include "rtde/rtde_data_package.h"
#include "rtde/rtde_setup.h"
#include "rtde/rtde_text_message.h"
#include "run_database.h"
#include "run_log.h"
#include "scenario/tiers.h"
#include "ur/ur_connection.h"

namespace {

using namespace busboy;
namespace fs = std::filesystem;

fs::path g_corpus;

void seed(const std::string& target, const std::string& name, const std::string& bytes) {
  fs::create_directories(g_corpus / target);
  std::ofstream(g_corpus / target / name, std::ios::binary) << bytes;
}
std::string str(const Bytes& b) { return std::string(b.begin(), b.end()); }
std::string readAll(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
std::string part(const std::string& bytes) {  // fuzz_support.h's length prefix
  std::string out;
  for (int b = 0; b < 4; ++b) out += static_cast<char>((bytes.size() >> (8 * b)) & 0xFF);
  return out + bytes;
}

void fileSeeds() {
  // Scenes as the tools save them, on the design's cell and on the second catalogue's.
  const CellFile catalogue = readCellFile(BUSBOY_FUZZ_RESOURCES "/cells/two-cups-and-a-plate.json");
  seed("fuzz_scene_file", "tier1-seed3.json", serializeScene(generateScene(Tier::One, 3)));
  seed("fuzz_scene_file", "tier2-seed1.json", serializeScene(generateScene(Tier::Two, 1)));
  seed("fuzz_scene_file", "catalogue-tier2-seed2.json",
       serializeScene(generateScene(Tier::Two, 2, catalogue.cell), nlohmann::json::object(),
                      catalogue.cell.tableware));
  seed("fuzz_cell_file", "default-cell.json", cellFileToJson(defaultCellFile()).dump(2));
}

void rtdeSeeds() {
  const auto outputs = std::make_shared<const RtdeRecipe>(RtdeRecipe::outputs(1, urArmOutputs()));
  RtdeSetupOutputsReply oreply;
  oreply.recipe_id = 1;
  for (const auto& f : outputs->fields()) oreply.types.push_back(RtdeSetupSlot::of(f.type));
  RtdeSetupInputsReply ireply;
  ireply.recipe_id = 2;
  for (const auto& n : urArmInputs())
    ireply.types.push_back(RtdeSetupSlot::of(*rtdeInputFieldType(n)));
  RtdeDataPackage data(outputs);
  data.set("timestamp", 12.5);
  data.set("actual_q", std::array<double, 6>{0.1, -1.2, 1.3, -1.6, -1.5, 0.0});
  data.set("robot_mode", std::int32_t{7});
  const auto inputs = std::make_shared<const RtdeRecipe>(RtdeRecipe::inputs(2, urArmInputs()));
  RtdeDataPackage in(inputs);
  in.set("speed_slider_fraction", 0.5);
  const RtdeTextMessage text{"hello", "busboy", RtdeTextLevel::Warning};
  const std::string v2 = std::string(1, '\0');
  const std::string handshake = str(RtdeRequestProtocolVersionReply{true}.serialize()) +
                                str(RtdeGetUrControlVersionReply{5, 19, 0, 1210631}.serialize()) +
                                str(oreply.serialize()) + str(ireply.serialize()) +
                                str(RtdeStartReply{true}.serialize());
  seed("fuzz_rtde", "handshake", v2 + handshake);
  seed("fuzz_rtde", "stream",
       v2 + handshake + str(data.serialize()) + str(text.serialize()) + str(data.serialize()));
  seed("fuzz_rtde", "data", v2 + str(data.serialize()));
  seed("fuzz_rtde", "text", v2 + str(text.serialize()));
  seed("fuzz_rtde", "refused-setup",
       v2 + str(RtdeSetupOutputsReply{{0, {RtdeSetupSlot::notFound()}}}.serialize()));
  seed("fuzz_rtde", "client-packages",
       v2 + str(RtdeRequestProtocolVersion{2}.serialize()) +
           str(RtdeGetUrControlVersion{}.serialize()) +
           str(RtdeSetupOutputs{500.0, urArmOutputs()}.serialize()) +
           str(RtdeSetupInputs{urArmInputs()}.serialize()) + str(RtdeStart{}.serialize()) +
           str(in.serialize()) + str(RtdePause{}.serialize()));
  const std::string v1 = std::string(1, '\1');
  RtdeSetupOutputsReply oreply1 = oreply;
  seed("fuzz_rtde", "protocol1",
       v1 + str(oreply1.serialize(RtdeProtocol::V1)) + str(data.serialize(RtdeProtocol::V1)) +
           str(RtdeTextMessage{"old", "", RtdeTextLevel::Info}.serialize(RtdeProtocol::V1)));
}

void primarySeeds() {
  RobotModeData mode;
  mode.timestamp = 123456;
  mode.robot_power_on = true;
  mode.robot_mode = 7;
  mode.speed_scaling = 1.0;
  JointData joints{};
  for (std::size_t i = 0; i < joints.size(); ++i) joints[i].q_actual = 0.1 * static_cast<double>(i);
  KinematicsInfo kin;
  kin.dh_d = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  VersionMessage version;
  version.major = 5;
  version.minor = 19;
  version.build_date = "Oct 23 2024";
  KeyMessage key;
  key.code = 260;
  key.title = "PROGRAM_XXX_STARTED";
  key.text = "busboy";
  const std::string state = str(serializeRobotState(&mode, &joints, &kin));
  seed("fuzz_primary", "state", state);
  seed("fuzz_primary", "version", str(serializeVersion(version)));
  seed("fuzz_primary", "key", str(serializeKey(key)));
  seed("fuzz_primary", "stream",
       str(serializeVersion(version)) + state + str(serializeKey(key)) + state);
}

void dashboardSeeds() {
  seed("fuzz_dashboard", "welcome", std::string(1, '\0') + std::string(kDashboardWelcome));
  const DashboardView view{UrRobotMode::Running,
                           UrSafetyMode::ProtectiveStop,
                           UrProgramState::Playing,
                           "/programs/busboy.urp",
                           true,
                           "URSoftware 5.19.0.1210631 (Oct 23 2024)"};
  for (int c = 0; c <= static_cast<int>(DashboardCommand::Quit); ++c) {
    const auto command = static_cast<DashboardCommand>(c);
    DashboardRequest request{command,
                             command == DashboardCommand::Load ? "/programs/busboy.urp" : ""};
    for (int o = 0; o <= static_cast<int>(DashboardOutcome::NotInRemoteControl); ++o) {
      try {
        const std::string reply = formatReply(request, view, static_cast<DashboardOutcome>(o));
        seed("fuzz_dashboard", "reply-" + std::to_string(c) + "-" + std::to_string(o),
             std::string(1, static_cast<char>(c)) + reply);
      } catch (const std::invalid_argument&) {
      }
    }
    seed("fuzz_dashboard", "request-" + std::to_string(c),
         std::string(1, static_cast<char>(c)) + formatRequest(request));
  }
}

void robotiqSeeds() {
  for (int v = 0; v <= static_cast<int>(RobotiqVariable::Flt); ++v) {
    const auto variable = static_cast<RobotiqVariable>(v);
    const std::string id(1, static_cast<char>(v));
    seed("fuzz_robotiq_socket", "get-reply-" + std::to_string(v),
         id + formatGetReply(variable, maxValue(variable)));
    seed("fuzz_robotiq_socket", "get-" + std::to_string(v), id + formatGet(variable));
  }
  seed("fuzz_robotiq_socket", "ack", std::string(1, '\0') + std::string(kRobotiqAck));
  const RobotiqSetting set[] = {{RobotiqVariable::Pos, 128},
                                {RobotiqVariable::Spe, 255},
                                {RobotiqVariable::For, 150},
                                {RobotiqVariable::Gto, 1}};
  seed("fuzz_robotiq_socket", "set", std::string(1, '\0') + formatSet(set));

  // Settings byte: bit 1 function 0x03, bits 2-3: count - 1.
  const RobotiqStatus status{
      true, true, RobotiqActivation::Active, GripperObjectStatus::StoppedClosing, 0, 128, 127, 20};
  const RobotiqRegisters regs = encodeStatusRegisters(status);
  seed("fuzz_robotiq_modbus", "write-reply",
       std::string(1, '\0') + str(encodeWriteReply(kRobotiqSlaveId, kRobotiqActionRegister, 3)));
  seed("fuzz_robotiq_modbus", "read-reply-3",
       std::string(1, '\x08') +
           str(encodeReadReply(kRobotiqSlaveId, ModbusFunction::ReadInputRegisters, regs)));
  seed("fuzz_robotiq_modbus", "read-reply-1-fn3",
       std::string(1, '\x02') +
           str(encodeReadReply(kRobotiqSlaveId, ModbusFunction::ReadHoldingRegisters,
                               std::span(regs).first(1))));
  seed("fuzz_robotiq_modbus", "exception",
       std::string(1, '\0') +
           str(encodeExceptionReply(kRobotiqSlaveId, 0x04, ModbusException::IllegalDataAddress)));
  const RobotiqActionRequest action{true, true, false, false, 200, 255, 100};
  seed("fuzz_robotiq_modbus", "write-request",
       std::string(1, '\0') + str(encodeActionRequestFrame(action)));
  seed("fuzz_robotiq_modbus", "read-request",
       std::string(1, '\0') + str(encodeStatusRequestFrame()));
}

RgbdFrame smallFrame(std::uint8_t shade) {
  RgbdFrame f;
  f.intrinsics = CameraIntrinsics{8, 6, 7.5, 7.5, 3.5, 2.5};
  f.camera_to_table = overheadCameraPose();
  f.color.resize(8 * 6 * 3);
  for (std::size_t i = 0; i < f.color.size(); ++i)
    f.color[i] = static_cast<std::uint8_t>(shade + 5 * i);
  f.depth_mm.assign(8 * 6, 830);
  f.depth_mm[3] = 0;
  return f;
}

void frameAndRecordingSeeds(const fs::path& tmp) {
  const fs::path frame = tmp / "frame";
  writeFrame(frame, smallFrame(10));
  seed("fuzz_frame_folder", "frame",
       part(readAll(frame / "camera.json")) + part(readAll(frame / "color.png")) +
           readAll(frame / "depth.png"));
  {
    RecordingWriter writer(tmp / "recording");
    for (int i = 0; i < 2; ++i) {
      RgbdFrame f = smallFrame(static_cast<std::uint8_t>(40 * i));
      f.captured_at =
          std::chrono::steady_clock::time_point{} + std::chrono::milliseconds(1000 + 33 * i);
      writer.add(f);
    }
  }
  seed("fuzz_recording_index", "recording.json", readAll(tmp / "recording" / "recording.json"));
}

void databaseSeeds(const fs::path& tmp) {
  const fs::path live = tmp / "live.sqlite";
  {
    RunLog log(live);
    const TableState scene = generateScene(Tier::Cups0, 1);
    RunStart start;
    start.policy = "stack";
    start.parameters = {{"bin_delay_s", 0.0}};
    start.scene = scene;
    start.cell = "simulated cell (twin)";
    start.tier = 0;
    start.table_label = "Tier 0-cups, seed 1";
    const std::int64_t run = log.beginRun(start);
    ActionRecord r;
    r.decision = Decision{Grasp{{scene.stack(0).bottom().id}, GraspPose{}}, "nearest", nullptr};
    r.predicted_s = 9.5;
    r.measured_s = 10.25;
    LoggedFrame frame;
    frame.captured_at = "2026-12-16T10:00:00.000Z";
    frame.folder = "live.frames/run-1/frame-0";
    frame.camera = cameraJson(smallFrame(0));
    frame.perceived = serializeScene(scene);
    log.recordFrame(run, frame);
    log.recordAction(run, r, 0, JointVector{0, -1.5, 1.5, -1.5, -1.5, 0}, 0.0);
    log.recordSkip(run,
                   SkippedAction{1, Decision{Grasp{{"cup-9"}, GraspPose{}}, "skipped", nullptr}});
    log.recordEvent(run, RunEventKind::Pause, 3.5, "paused by the operator");
    RunMetrics m;
    m.actions = 1;
    m.time_s = 10.25;
    log.endRun(run, RunState::Done, m);
    (void)log.beginRun(RunStart{});  // left running
  }
  const fs::path old = tmp / "version1.sqlite";
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "v1");
    db.setDatabaseName(QString::fromStdString(old.string()));
    db.open();
    QSqlQuery q(db);
    // A small page size keeps the seed small, so the fuzzer's edits land in its structure.
    if (!q.exec("PRAGMA page_size=512")) std::fprintf(stderr, "version 1 seed: page_size failed\n");
    for (const char* sql : test::kVersion1RunLog) {
      if (!q.exec(sql)) std::fprintf(stderr, "version 1 seed: %s failed\n", sql);
    }
    db.close();
  }
  QSqlDatabase::removeDatabase("v1");
  // The live file in 512-byte pages, out of WAL mode: a small seed (the product sets WAL again).
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "shrink");
    db.setDatabaseName(QString::fromStdString(live.string()));
    db.open();
    QSqlQuery q(db);
    for (const char* sql : {"PRAGMA journal_mode=DELETE", "PRAGMA page_size=512", "VACUUM"})
      q.exec(sql);
    db.close();
  }
  QSqlDatabase::removeDatabase("shrink");
  seed("fuzz_run_database", "live.sqlite", readAll(live));
  seed("fuzz_run_database", "version1.sqlite", readAll(old));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds CORPUS\n");
    return 2;
  }
  QCoreApplication app(argc, argv);
  g_corpus = argv[1];
  const fs::path tmp =
      fs::temp_directory_path() / ("busboy-fuzz-seeds-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  fileSeeds();
  rtdeSeeds();
  primarySeeds();
  dashboardSeeds();
  robotiqSeeds();
  frameAndRecordingSeeds(tmp);
  databaseSeeds(tmp);
  fs::remove_all(tmp);
  return 0;
}
