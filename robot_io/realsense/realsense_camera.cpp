// The D455 through librealsense2 (built only when CMake finds realsense2).
#include "realsense/realsense_camera.h"

#include <librealsense2/rs.hpp>

#include <mutex>

#include "realsense/realsense_frames.h"

namespace busboy {
namespace {

class RealsenseCamera final : public Camera {
 public:
  explicit RealsenseCamera(const RealsenseOptions& o) : options_(o), align_(RS2_STREAM_COLOR) {
    rs2::config config;
    if (!o.serial.empty()) config.enable_device(o.serial);
    config.enable_stream(RS2_STREAM_COLOR, o.width, o.height, RS2_FORMAT_RGB8, o.fps);
    config.enable_stream(RS2_STREAM_DEPTH, o.width, o.height, RS2_FORMAT_Z16, o.fps);
    const rs2::pipeline_profile profile = pipeline_.start(config);
    depth_scale_ = profile.get_device().first<rs2::depth_sensor>().get_depth_scale();
    const rs2_intrinsics k =
        profile.get_stream(RS2_STREAM_COLOR).as<rs2::video_stream_profile>().get_intrinsics();
    intrinsics_ = CameraIntrinsics{k.width, k.height, k.fx, k.fy, k.ppx, k.ppy};
  }
  RealsenseCamera(const RealsenseCamera&) = delete;
  RealsenseCamera& operator=(const RealsenseCamera&) = delete;
  RealsenseCamera(RealsenseCamera&&) = delete;
  RealsenseCamera& operator=(RealsenseCamera&&) = delete;
  ~RealsenseCamera() override {
    try {
      pipeline_.stop();
    } catch (const rs2::error&) {
      // Unplugged: nothing to stop.
    }
  }

  CameraIntrinsics intrinsics() const override { return intrinsics_; }

  DeviceResult capture(RgbdFrame& frame, std::chrono::milliseconds timeout) override {
    const std::lock_guard lock(mutex_);
    try {
      rs2::frameset frames;
      if (!pipeline_.try_wait_for_frames(
              &frames, static_cast<unsigned>(std::max<long long>(1, timeout.count())))) {
        return DeviceResult::failed(
            DeviceStatus::Timeout,
            "the RealSense gave no frame within " + std::to_string(timeout.count()) + " ms");
      }
      const DeviceClock::time_point at = DeviceClock::now();
      frames = align_.process(frames);
      const rs2::video_frame colour = frames.get_color_frame();
      const rs2::depth_frame depth = frames.get_depth_frame();
      if (!colour || !depth)
        return DeviceResult::failed(DeviceStatus::Fault,
                                    "the RealSense frame set lacks colour or depth");
      RealsenseImages images;
      images.colour = static_cast<const std::uint8_t*>(colour.get_data());
      images.colour_stride = static_cast<std::size_t>(colour.get_stride_in_bytes());
      images.depth = static_cast<const std::uint16_t*>(depth.get_data());
      images.depth_stride = static_cast<std::size_t>(depth.get_stride_in_bytes());
      images.depth_scale = depth_scale_;
      frame = frameFromRealsense(images, intrinsics_, options_.camera_to_table);
      frame.captured_at = at;
      status_ = DeviceStatus::Ok;
      return DeviceResult::ok();
    } catch (const rs2::error& e) {
      status_ = DeviceStatus::ConnectionLost;
      return DeviceResult::failed(
          DeviceStatus::ConnectionLost,
          std::string("RealSense: ") + e.what() + " (in " + e.get_failed_function() + ")");
    } catch (const std::invalid_argument& e) {
      return DeviceResult::failed(DeviceStatus::Fault, e.what());
    }
  }

  DeviceStatus status() const override {
    const std::lock_guard lock(mutex_);
    return status_;
  }

  DeviceResult resetFault() override {
    const std::lock_guard lock(mutex_);
    try {
      pipeline_.stop();
    } catch (const rs2::error&) {
    }
    try {
      rs2::config config;
      if (!options_.serial.empty()) config.enable_device(options_.serial);
      config.enable_stream(RS2_STREAM_COLOR, options_.width, options_.height, RS2_FORMAT_RGB8,
                           options_.fps);
      config.enable_stream(RS2_STREAM_DEPTH, options_.width, options_.height, RS2_FORMAT_Z16,
                           options_.fps);
      pipeline_.start(config);
      status_ = DeviceStatus::Ok;
      return DeviceResult::ok();
    } catch (const rs2::error& e) {
      status_ = DeviceStatus::NotConnected;
      return DeviceResult::failed(DeviceStatus::NotConnected,
                                  std::string("RealSense: ") + e.what());
    }
  }

 private:
  RealsenseOptions options_;
  mutable std::mutex mutex_;
  rs2::pipeline pipeline_;
  rs2::align align_;
  double depth_scale_ = 0.001;
  CameraIntrinsics intrinsics_;
  DeviceStatus status_ = DeviceStatus::Ok;
};

}  // namespace

bool realsenseAvailable() { return true; }

Result<std::shared_ptr<Camera>> openRealsenseCamera(const RealsenseOptions& options) {
  try {
    rs2::context context;
    if (context.query_devices().size() == 0) {
      return Result<std::shared_ptr<Camera>>::refused("no RealSense camera is connected");
    }
    return Result<std::shared_ptr<Camera>>::success(std::make_shared<RealsenseCamera>(options));
  } catch (const rs2::error& e) {
    return Result<std::shared_ptr<Camera>>::refused(
        std::string("RealSense") + (options.serial.empty() ? "" : " " + options.serial) + ": " +
        e.what());
  }
}

}  // namespace busboy
