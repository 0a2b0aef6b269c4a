#pragma once

#include <atomic>
#include <memory>

#include "Host/SimulatorTruth.h"
#include "Pipeline/IgtlSceneSink.h"

namespace emtrust {

class SceneModel;

// Where a session's pipeline publishes, one sink per pipeline thread: the host's scene model
// (the tracking thread's through the simulator's truth) and, while the downstream server is on,
// OpenIGTLink messages exactly as `emtrust run` sends them. Without a model only the messages.
class SessionSinks {
 public:
  SessionSinks(SceneModel* model, const TruthBuffer* truth, IgtlSceneSink::Sender send);

  SceneSink* tracking() { return &tracking_; }
  SceneSink* images() { return &images_; }
  // Any thread; the next call of each sink sees it.
  void SetDownstream(bool on) { downstream_ = on; }

 private:
  class Tee : public SceneSink {
   public:
    Tee(SceneSink* scene, SceneSink* wire, const std::atomic<bool>* wireOn)
        : scene_(scene), wire_(wire), wireOn_(wireOn) {}
    void SetTransform(std::string_view name, const Rigid3& transform, double time_s) override;
    void SetScalar(std::string_view name, double value, double time_s) override;
    void SetState(TrustState state, std::string_view reason, double time_s) override;
    void SetImage(std::string_view name, const SceneImage& image) override;

   private:
    SceneSink* scene_;  // may be null
    SceneSink* wire_;
    const std::atomic<bool>* wireOn_;
  };

  std::unique_ptr<SceneSink> modelTracking_;
  std::unique_ptr<SceneSink> modelImages_;
  std::unique_ptr<TruthSink> truthTracking_;
  IgtlSceneSink wireTracking_;
  IgtlSceneSink wireImages_;
  std::atomic<bool> downstream_{false};
  Tee tracking_;
  Tee images_;
};

}  // namespace emtrust
