#include "Simulation/World/TrackingSequence.h"

#include "Core/Geometry/MatrixText.h"
#include "Simulation/World/RecordLookup.h"

namespace emtrust::world {
void AddTracked(SequenceFrame* frame, std::string name, const TrackedPose& pose) {
  frame->transforms.push_back(SequenceTransform{
      std::move(name), pose.valid ? pose.pose.matrix() : Eigen::Matrix4d::Identity(),
      pose.valid ? TransformStatus::kOk : TransformStatus::kInvalid});
}

Sequence ToSequence(const TrackingRecord& record) {
  Sequence sequence;
  sequence.Reserve(record.em.size());
  RecordLookup lookup(record);
  for (std::size_t i = 0; i < record.em.size(); ++i) {
    const EmSample& em = record.em[i];
    if (!em.recording) continue;
    SequenceFrame frame;
    frame.timestamp_s = em.time_s;
    frame.unfilteredTimestamp_s = em.time_s;
    frame.frameNumber = std::int64_t(i);
    for (int body = 0; body < kOpticalBodyCount; ++body) {
      AddTracked(&frame, std::string(ToString(OpticalBody(body))) + "ToTracker",
                 lookup.Optical(em.time_s, OpticalBody(body)));
    }
    AddTracked(&frame, "ShaftToEmTracker", em.shaft);
    AddTracked(&frame, "TipToEmTracker", em.tip);
    if (em.cylinder) AddTracked(&frame, "CylinderToEmTracker", *em.cylinder);
    AddTracked(&frame, "TipTrueToTracker", TrackedPose{em.tipTrueToTracker, true});
    AddTracked(&frame, "ShaftTrueToTracker", TrackedPose{em.shaftTrueToTracker, true});
    if (em.tip.valid) frame.fields.push_back({"TipError_mm", FormatNumber(em.tipError_mm)});
    frame.fields.push_back({"Distortion", em.distortion});
    sequence.AddFrame(std::move(frame));
  }
  return sequence;
}

}  // namespace emtrust::world
