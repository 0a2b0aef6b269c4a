#include "Support/SyntheticSequence.h"

#include "Core/Geometry/MatrixText.h"

namespace emtrust::testing {
namespace {

void AddTransform(SequenceFrame* frame, const char* name, const Rigid3& pose,
                  TransformStatus status) {
  frame->transforms.push_back(SequenceTransform{name, pose.matrix(), status});
}

}  // namespace

Sequence ToSequence(const std::vector<SyntheticFrame>& frames) {
  Sequence sequence;
  sequence.Reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const SyntheticFrame& synthetic = frames[i];
    SequenceFrame frame;
    frame.timestamp_s = synthetic.time_s;
    frame.unfilteredTimestamp_s = synthetic.time_s;
    frame.frameNumber = static_cast<std::int64_t>(i);
    AddTransform(&frame, "ShaftBodyToTracker", synthetic.measured.shaftBodyToTracker,
                 synthetic.shaftBodyStatus);
    AddTransform(&frame, "EmBodyToTracker", synthetic.measured.emBodyToTracker,
                 synthetic.emBodyStatus);
    AddTransform(&frame, "ShaftToEmTracker", synthetic.measured.shaftToEmTracker,
                 synthetic.shaftStatus);
    AddTransform(&frame, "TipToEmTracker", synthetic.tipToEmTracker, synthetic.tipStatus);
    AddTransform(&frame, "ShaftTrueToTracker", synthetic.shaftTrueToTracker, TransformStatus::kOk);
    AddTransform(&frame, "TipTrueToTracker", synthetic.tipTrueToTracker, TransformStatus::kOk);
    frame.fields.push_back({"TipError_mm", FormatNumber(synthetic.tipError_mm)});
    frame.fields.push_back({"Distortion", synthetic.distortion});
    sequence.AddFrame(std::move(frame));
  }
  return sequence;
}

}  // namespace emtrust::testing
