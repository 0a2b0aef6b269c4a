// The streamer reads a source made of lanes each on a thread of its own, on one time base: a
// device that takes long to make its sample (a frame being rendered) holds up no other's.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "IGTL/Devices/ServePlan.h"
#include "IGTL/Devices/Streamer.h"

namespace emtrust {
namespace {

// One device: samples of transform `name` every `period_s` from `first_s`, each taking `making`
// to make.
class Lane : public DeviceSource {
 public:
  Lane(std::string name, double first_s, double period_s, int count,
       std::chrono::milliseconds making)
      : name_(std::move(name)),
        first_s_(first_s),
        period_s_(period_s),
        count_(count),
        making_(making) {}
  std::vector<std::string> TransformNames() const override { return {name_}; }
  std::vector<std::string> ImageFrames() const override { return {}; }
  std::optional<DeviceSample> Next() override {
    if (made_ == count_) return std::nullopt;
    std::this_thread::sleep_for(making_);
    DeviceSample sample;
    sample.timestamp_s = first_s_ + period_s_ * made_++;
    sample.transforms.push_back({name_, Eigen::Matrix4d::Identity(), TransformStatus::kOk});
    return sample;
  }

 private:
  std::string name_;
  double first_s_, period_s_;
  int count_, made_ = 0;
  std::chrono::milliseconds making_;
};

// A tracker and a slow camera: each of the camera's frames takes 300 ms to make.
class TwoDevices : public DeviceSource {
 public:
  std::vector<std::string> TransformNames() const override {
    return {"ProbeToTracker", "LapBodyToTracker"};
  }
  std::vector<std::string> ImageFrames() const override { return {}; }
  std::optional<DeviceSample> Next() override { return std::nullopt; }
  std::vector<std::unique_ptr<DeviceSource>> TakeLanes() override {
    std::vector<std::unique_ptr<DeviceSource>> lanes;
    lanes.push_back(
        std::make_unique<Lane>("ProbeToTracker", 0.0, 0.01, 20, std::chrono::milliseconds(0)));
    lanes.push_back(
        std::make_unique<Lane>("LapBodyToTracker", 0.0, 0.04, 2, std::chrono::milliseconds(300)));
    return lanes;
  }
};

TEST(StreamerLanes, ASlowDeviceHoldsUpNoOtherAndAllShareOneTimeBase) {
  TwoDevices source;
  const ServePlan plan = ServePlan::Everything(source, "two devices");
  std::mutex mutex;
  std::vector<Message> sent;
  SystemStreamClock clock;
  Streamer streamer(
      source, plan,
      [&](const Message& message) {
        std::lock_guard<std::mutex> lock(mutex);
        sent.push_back(message);
      },
      clock);
  const std::atomic<bool> stop{false};
  const StreamStats stats = streamer.Run(stop);
  EXPECT_TRUE(stats.sourceEnded);
  EXPECT_EQ(stats.samples, 22u);
  EXPECT_EQ(stats.messagesOf.at("ProbeToTracker"), 20u);
  EXPECT_EQ(stats.messagesOf.at("LapBodyToTracker"), 2u);
  ASSERT_EQ(sent.size(), 22u);
  // The tracker's samples of the 300 ms it takes the camera to make its second frame all go
  // out before that frame; one thread for both would have held them behind it.
  std::size_t trackerBefore = 0, frames = 0;
  for (const Message& message : sent) {
    if (DeviceName(message) == "LapBodyToTracker" && ++frames == 2) break;
    trackerBefore += DeviceName(message) == "ProbeToTracker";
  }
  EXPECT_EQ(trackerBefore, 20u);
  // One time base: the lanes' stamps keep the sources' intervals between them.
  double tracker0_s = 0.0, camera0_s = 0.0;
  for (const Message& message : sent) {
    const auto& t = std::get<TransformMessage>(message);
    if (t.deviceName == "ProbeToTracker" && tracker0_s == 0.0) tracker0_s = t.timestamp_s;
    if (t.deviceName == "LapBodyToTracker" && camera0_s == 0.0) camera0_s = t.timestamp_s;
  }
  EXPECT_NEAR(camera0_s, tracker0_s, 1e-9) << "both devices' first samples are at source time 0";
}

}  // namespace
}  // namespace emtrust
