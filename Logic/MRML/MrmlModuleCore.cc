#include "MRML/MrmlModuleCore.h"

#include <vtkMRMLScene.h>
#include <vtkMRMLScriptedModuleNode.h>

#include "Core/Geometry/InputError.h"
#include "Host/HostClock.h"
#include "Host/OnlineSession.h"
#include "IGTL/HostPort.h"
#include "IGTL/IgtlClient.h"
#include "IO/Config/PlusConfiguration.h"
#include "MRML/MrmlModels.h"
#include "MRML/MrmlNodeInput.h"
#include "MRML/MrmlParameters.h"
#include "MRML/MrmlSceneWriter.h"
#include "Pipeline/RecordingDetector.h"
#include "Scene/SceneModel.h"

namespace emtrust {

namespace {

UpstreamSpec SpecOf(const ModuleParameters& parameters) {
  UpstreamSpec spec;
  if (parameters.input == ModuleParameters::Input::kNodes) {
    spec.kind = UpstreamSpec::Kind::kPushed;
    return spec;
  }
  IgtlClientOptions parsed;
  ParseHostPort(parameters.upstream, "Upstream", &parsed);
  spec.host = parsed.host;
  spec.port = parsed.port;
  return spec;
}

}  // namespace

class MrmlModuleCore::Impl {
 public:
  Impl(vtkMRMLScene* scene, MrmlNodeInput::MessageTime messageTime)
      : scene_(scene), messageTime_(std::move(messageTime)) {}

  vtkMRMLScriptedModuleNode* parameterNode() const { return EMTrustParameterNode(scene_); }

  void Start() {
    Stop();
    const ModuleParameters parameters = ReadParameters(parameterNode());
    if (parameters.calibrationPath.empty()) {
      throw InputError(std::string("parameter node ") + parameterNode()->GetName(),
                       "CalibrationPath", "the calibration file (a PLUS configuration)", "none");
    }
    const UpstreamSpec spec = SpecOf(parameters);
    auto model = std::make_unique<SceneModel>();
    auto session = std::make_unique<OnlineSession>(
        PlusConfiguration::Load(parameters.calibrationPath), model.get(), SessionOptions{});
    if (parameters.tuning.threshold > 0.0) session->Apply(parameters.tuning);
    session->Connect(spec);
    writer_ = std::make_unique<MrmlSceneWriter>(model.get(), scene_);
    if (spec.kind == UpstreamSpec::Kind::kPushed) {
      OnlineSession* target = session.get();
      input_ = std::make_unique<MrmlNodeInput>(
          scene_,
          MrmlNodeInput::Names{
              InputTransformNames(),
              {SessionOptions{}.ultrasoundImageName, SessionOptions{}.videoImageName}},
          [target](Message message) { target->PushUpstream(std::move(message)); },
          [this] { return clock_.Now(); }, messageTime_);
    }
    model_ = std::move(model);
    session_ = std::move(session);
  }

  // The input first (no more pushes), then the session's threads, then the writer.
  void Stop() {
    input_.reset();
    session_.reset();
    writer_.reset();
    model_.reset();
  }

  void Update() {
    if (!model_) return;
    model_->DispatchChanges();
    UpdateModelColours(scene_, *model_);
    UpdateBScanTexture(scene_);
  }

  void CreateModels() {
    CreateTransducerAndFrameModels(scene_, model_.get());
    if (model_) UpdateModelColours(scene_, *model_);
  }

  vtkMRMLScene* scene_;
  const MrmlNodeInput::MessageTime messageTime_;
  HostClock clock_;
  std::unique_ptr<SceneModel> model_;
  std::unique_ptr<OnlineSession> session_;
  std::unique_ptr<MrmlSceneWriter> writer_;
  std::unique_ptr<MrmlNodeInput> input_;
};

MrmlModuleCore::MrmlModuleCore(vtkMRMLScene* scene, MrmlNodeInput::MessageTime messageTime)
    : impl_(std::make_unique<Impl>(scene, std::move(messageTime))) {}
MrmlModuleCore::~MrmlModuleCore() { impl_->Stop(); }

vtkMRMLScriptedModuleNode* MrmlModuleCore::parameterNode() const { return impl_->parameterNode(); }
void MrmlModuleCore::Start() { impl_->Start(); }
void MrmlModuleCore::Stop() { impl_->Stop(); }
bool MrmlModuleCore::running() const { return impl_->session_ != nullptr; }
void MrmlModuleCore::Update() { impl_->Update(); }
void MrmlModuleCore::CreateModels() { impl_->CreateModels(); }
OnlineSession* MrmlModuleCore::session() const { return impl_->session_.get(); }
SceneModel* MrmlModuleCore::model() const { return impl_->model_.get(); }
const MrmlNodeInput* MrmlModuleCore::nodeInput() const { return impl_->input_.get(); }

std::vector<std::string> MrmlModuleCore::InputTransformNames() {
  return {names::kShaftBodyToTracker, names::kEmBodyToTracker, names::kShaftToEmTracker,
          names::kTipToEmTracker,     "LapBodyToTracker",      "TelescopeToTracker"};
}

}  // namespace emtrust
