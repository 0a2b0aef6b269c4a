#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "Pipeline/OnlineSettings.h"
#include "Pipeline/SceneSink.h"
#include "Scene/DistrustHistory.h"
#include "Scene/SceneNode.h"

namespace emtrust {

// Names the scene model adds to the pipeline's outputs (ARCHITECTURE §1 has the rest).
namespace scene {
inline constexpr const char* kRoot = "Tracker";          // the tracker frame, root of the tree
inline constexpr const char* kStatus = "EMTrustStatus";  // the state node, named as its STRING
inline constexpr const char* kTipTrueToTracker = "TipTrueToTracker";  // simulator truth
inline constexpr const char* kTipError = "TipError_mm";  // |TipToTracker − truth|, simulator only
// How long a vision-based correction keeps the state shown CORRECTED while the EM samples stay
// DISTORTED: the corrections come per laparoscope frame (25 fps), the samples at 40 Hz.
inline constexpr double kCorrectionHold_s = 0.2;
}  // namespace scene

// The host-neutral scene (ARCHITECTURE §3, Logic/Scene): the latest value of every published
// item as a node, the way MRML holds nodes, so that a host (the standalone application, the
// Slicer adapter) translates nodes one to one and decides nothing.
//  - The tree: `Tracker` is the root; a transform `AToB` hangs under the node of frame B (the
//    transform `BTo…` received or calibrated first, else a frame node B), so that composing up
//    the tree gives each node's pose in the tracker frame: ShaftToEmTracker sits under the
//    calibration's EmTrackerToEmBody, under the received EmBodyToTracker. The pipeline's outputs
//    sit under `Tracker`, the `Ultrasound` image under `ImageToTracker`, the `Overlay` image
//    (a 2D video frame) and the scalars and `EMTrustStatus` outside the tree.
//  - Writers: each pipeline thread writes through its own SceneSink (NewWriter), which keeps that
//    thread's scalars with its state, so that one update's distrust and state go into the
//    history together. Writes hold the model's lock for a copy; after the first value of each
//    node nothing is allocated.
//  - The state shown (`EMTrustStatus` and the history): each update's own, except that a DISTORTED
//    sample within kCorrectionHold_s of a vision-based correction is shown CORRECTED, with its
//    distrust, so that the indicator, the plot's band and the overlay's outline agree while the
//    frames are being corrected (the OpenIGTLink status stream keeps each sample's own state).
//  - Readers: the host reads on its own thread. DispatchChanges() calls the observers of every
//    node changed since its last call, once each however often it changed (coalesced), and the
//    history observers with every state update since (none lost within the history's length).
//    A wake function, if set, is called on the writing thread at the first change after a
//    dispatch, so a host can schedule one; it must not block.
class SceneModel {
 public:
  using Clock = std::function<double()>;  // seconds, any origin, never going back
  using NodeObserver = std::function<void(const SceneNode&)>;
  using HistoryObserver = std::function<void(const std::vector<DistrustSample>&)>;

  // `clock` stamps each value's updatedAt_s (default: a steady clock).
  explicit SceneModel(Clock clock = {});
  ~SceneModel();
  SceneModel(const SceneModel&) = delete;
  SceneModel& operator=(const SceneModel&) = delete;

  // A sink for one writing thread. `origin` is that of the nodes it creates, except for the
  // simulator's truth (TipTrueToTracker, TipError_mm), which is always kTruth.
  std::unique_ptr<SceneSink> NewWriter(NodeOrigin origin = NodeOrigin::kOutput);
  // A transform received from the device server, as the host takes it off the queue.
  void SetUpstreamTransform(std::string_view name, const Rigid3& transform, double time_s);
  // The calibration's constant transforms: ShaftToShaftBody (X), EmTrackerToEmBody (Y),
  // CameraToLapBody when the calibration has it.
  void SetCalibration(const OnlineSettings& settings);

  // --- the host's thread ---
  std::vector<std::string> NodeNames() const;  // in order of creation, root first
  std::optional<SceneNode> Node(std::string_view name) const;
  // The node's frame in the tracker frame, composed up the tree; nullopt when some node on the
  // way has no value yet or the chain does not reach the root.
  std::optional<Rigid3> NodeToTracker(std::string_view name) const;
  // `name` empty: every node. Returns an id for Unobserve.
  int Observe(std::string name, NodeObserver observer);
  int ObserveHistory(HistoryObserver observer);
  void Unobserve(int id);
  void SetWake(std::function<void()> wake);
  void DispatchChanges();
  // Every state update after `*cursor` (0: all kept), for a reader of its own; returns how many
  // it lost for reading too rarely.
  std::uint64_t ReadHistory(std::uint64_t* cursor, std::vector<DistrustSample>* out) const;

 private:
  class Writer;
  struct Entry;
  struct Observer {
    int id;
    std::string name;
    NodeObserver onNode;
    HistoryObserver onHistory;
  };

  // All under mutex_.
  Entry& Find(std::string_view name, NodeKind kind, NodeOrigin origin);
  Entry& Create(std::string_view name, NodeKind kind, NodeOrigin origin);
  void Touch(Entry& entry, double time_s, bool* wake);
  void CommitTransform(std::string_view name, NodeOrigin origin, const Rigid3& transform,
                       double time_s, bool* wake);
  void CommitScalar(std::string_view name, NodeOrigin origin, double value, double time_s,
                    bool* wake);
  void CommitState(const DistrustSample& sample, std::string_view reason, bool* wake);
  void CommitImage(std::string_view name, NodeOrigin origin, const SceneImage& image, bool* wake);
  SceneNode Snapshot(const Entry& entry) const;
  void Wake(bool wake) const;

  Clock clock_;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<Entry>> entries_;  // creation order
  std::map<std::string, std::size_t, std::less<>> index_;
  std::vector<std::size_t> dirty_;
  DistrustHistory history_;
  double lastCorrection_s_ = -std::numeric_limits<double>::infinity();
  bool wakePending_ = false;
  std::function<void()> wake_;

  // The host's thread only.
  std::vector<Observer> observers_;
  int nextObserverId_ = 1;
  std::uint64_t historyCursor_ = 0;
};

}  // namespace emtrust
