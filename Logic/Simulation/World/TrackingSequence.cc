#include "Simulation/World/TrackingSequence.h"

#include "Core/Geometry/MatrixText.h"

namespace emtrust::world {
namespace {

void Add(SequenceFrame* frame, std::string name, const TrackedPose& pose) {
  frame->transforms.push_back(SequenceTransform{
      std::move(name), pose.valid ? pose.pose.matrix() : Eigen::Matrix4d::Identity(),
      pose.valid ? TransformStatus::kOk : TransformStatus::kInvalid});
}

// Walks the optical samples forward as the frame times increase.
class OpticalLookup {
 public:
  explicit OpticalLookup(const std::vector<OpticalSample>& samples) : samples_(samples) {}

  TrackedPose At(double time_s, int body) {
    while (next_ < samples_.size() && samples_[next_].time_s <= time_s) ++next_;
    if (next_ == 0 || next_ == samples_.size()) return TrackedPose{Rigid3::Identity(), false};
    const OpticalSample& before = samples_[next_ - 1];
    const OpticalSample& after = samples_[next_];
    const TrackedPose& a = before.bodies[body];
    const TrackedPose& b = after.bodies[body];
    if (!a.valid || !b.valid) return TrackedPose{Rigid3::Identity(), false};
    const double fraction = (time_s - before.time_s) / (after.time_s - before.time_s);
    return TrackedPose{Interpolate(a.pose, b.pose, fraction), true};
  }

 private:
  const std::vector<OpticalSample>& samples_;
  std::size_t next_ = 0;
};

}  // namespace

Sequence ToSequence(const TrackingRecord& record) {
  Sequence sequence;
  sequence.Reserve(record.em.size());
  OpticalLookup optical(record.optical);
  for (std::size_t i = 0; i < record.em.size(); ++i) {
    const EmSample& em = record.em[i];
    if (!em.recording) continue;
    SequenceFrame frame;
    frame.timestamp_s = em.time_s;
    frame.unfilteredTimestamp_s = em.time_s;
    frame.frameNumber = std::int64_t(i);
    for (int body = 0; body < kOpticalBodyCount; ++body) {
      Add(&frame, std::string(ToString(OpticalBody(body))) + "ToTracker",
          optical.At(em.time_s, body));
    }
    Add(&frame, "ShaftToEmTracker", em.shaft);
    Add(&frame, "TipToEmTracker", em.tip);
    if (em.cylinder) Add(&frame, "CylinderToEmTracker", *em.cylinder);
    Add(&frame, "TipTrueToTracker", TrackedPose{em.tipTrueToTracker, true});
    Add(&frame, "ShaftTrueToTracker", TrackedPose{em.shaftTrueToTracker, true});
    if (em.tip.valid) frame.fields.push_back({"TipError_mm", FormatNumber(em.tipError_mm)});
    frame.fields.push_back({"Distortion", em.distortion});
    sequence.AddFrame(std::move(frame));
  }
  return sequence;
}

}  // namespace emtrust::world
