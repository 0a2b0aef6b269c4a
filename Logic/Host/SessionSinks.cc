#include "Host/SessionSinks.h"

#include "Scene/SceneModel.h"

namespace emtrust {

SessionSinks::SessionSinks(SceneModel* model, const TruthBuffer* truth, IgtlSceneSink::Sender send)
    : modelTracking_(model ? model->NewWriter() : nullptr),
      modelImages_(model ? model->NewWriter() : nullptr),
      truthTracking_(model ? std::make_unique<TruthSink>(modelTracking_.get(), truth) : nullptr),
      wireTracking_(send),
      wireImages_(send),
      tracking_(truthTracking_.get(), &wireTracking_, &downstream_),
      images_(modelImages_.get(), &wireImages_, &downstream_) {}

void SessionSinks::Tee::SetTransform(std::string_view name, const Rigid3& transform,
                                     double time_s) {
  if (scene_) scene_->SetTransform(name, transform, time_s);
  if (wireOn_->load()) wire_->SetTransform(name, transform, time_s);
}

void SessionSinks::Tee::SetScalar(std::string_view name, double value, double time_s) {
  if (scene_) scene_->SetScalar(name, value, time_s);
  wire_->SetScalar(name, value, time_s);  // kept for the state's message, sent or not
}

void SessionSinks::Tee::SetState(TrustState state, std::string_view reason, double time_s) {
  if (scene_) scene_->SetState(state, reason, time_s);
  if (wireOn_->load()) wire_->SetState(state, reason, time_s);
}

void SessionSinks::Tee::SetImage(std::string_view name, const SceneImage& image) {
  if (scene_) scene_->SetImage(name, image);
  if (wireOn_->load()) wire_->SetImage(name, image);
}

}  // namespace emtrust
