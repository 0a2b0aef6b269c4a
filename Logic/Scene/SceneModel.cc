#include "Scene/SceneModel.h"

#include <chrono>
#include <cmath>
#include <cstring>

#include "Core/Geometry/TransformName.h"
#include "Pipeline/IgtlSceneSink.h"
#include "Pipeline/OnlinePipeline.h"

namespace emtrust {

namespace {

double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The simulator's truth keeps its origin whoever writes it, so a host can tell it apart.
NodeOrigin OriginOf(std::string_view name, NodeOrigin writer) {
  if (name == scene::kTipTrueToTracker || name == scene::kTipError) return NodeOrigin::kTruth;
  return writer;
}

// The frame an item of the scene is drawn in, and so the frame it hangs under: B of `AToB`; the
// B-scan's pixel frame for the Ultrasound image; none for the video frame and the values.
std::string ParentFrameOf(std::string_view name, NodeKind kind, std::string* ownFrame) {
  TransformName parsed;
  if (kind == NodeKind::kTransform && TransformName::TryParse(name, &parsed)) {
    // `TrackerToX` does not take the root's children: the root stays the root.
    if (parsed.from != scene::kRoot) *ownFrame = parsed.from;
    return parsed.to;
  }
  if (kind == NodeKind::kImage && name == outputs::kUltrasound) return "Image";
  return "";
}

}  // namespace

struct SceneModel::Entry {
  SceneNode node;
  std::string frame;        // the frame this node provides to its children (A of AToB)
  std::string parentFrame;  // the frame it hangs under (B of AToB)
  bool dirty = false;
  DistrustSample status;  // kStatus: the values of the update, for its text
  std::array<std::shared_ptr<NodeImage>, 3> pool;  // kImage: buffers for the next frames
  std::size_t nextEvicted = 0;
};

// One pipeline thread's sink: it keeps that thread's scalars until its state comes, so that one
// update's values and state go into the history together.
class SceneModel::Writer : public SceneSink {
 public:
  Writer(SceneModel& model, NodeOrigin origin) : model_(model), origin_(origin) {}

  void SetTransform(std::string_view name, const Rigid3& transform, double time_s) override {
    bool wake = false;
    {
      std::lock_guard<std::mutex> lock(model_.mutex_);
      model_.CommitTransform(name, OriginOf(name, origin_), transform, time_s, &wake);
    }
    model_.Wake(wake);
  }

  void SetScalar(std::string_view name, double value, double time_s) override {
    if (name == outputs::kDistrust) pending_.distrust = value;
    if (name == outputs::kDistrustTranslation) pending_.translation_mm = value;
    if (name == outputs::kDistrustRotation) pending_.rotation_deg = value;
    if (name == outputs::kTipDistrust) pending_.tipDistrust_mm = value;
    if (name == outputs::kTipFusedSigma) pending_.tipFusedSigma_mm = value;
    if (name == scene::kTipError) pending_.tipError_mm = value;
    bool wake = false;
    {
      std::lock_guard<std::mutex> lock(model_.mutex_);
      model_.CommitScalar(name, OriginOf(name, origin_), value, time_s, &wake);
    }
    model_.Wake(wake);
  }

  void SetState(TrustState state, std::string_view reason, double time_s) override {
    DistrustSample sample = pending_;
    sample.time_s = time_s;
    sample.state = state;
    pending_ = DistrustSample{};
    bool wake = false;
    {
      std::lock_guard<std::mutex> lock(model_.mutex_);
      model_.CommitState(sample, reason, &wake);
    }
    model_.Wake(wake);
  }

  void SetImage(std::string_view name, const SceneImage& image) override {
    bool wake = false;
    {
      std::lock_guard<std::mutex> lock(model_.mutex_);
      model_.CommitImage(name, OriginOf(name, origin_), image, &wake);
    }
    model_.Wake(wake);
  }

 private:
  SceneModel& model_;
  NodeOrigin origin_;
  DistrustSample pending_;
};

SceneModel::SceneModel(Clock clock) : clock_(clock ? std::move(clock) : Clock(SteadySeconds)) {
  Entry& root = Create(scene::kRoot, NodeKind::kFrame, NodeOrigin::kOutput);
  root.frame = scene::kRoot;
  dirty_.reserve(64);
}

SceneModel::~SceneModel() = default;

std::unique_ptr<SceneSink> SceneModel::NewWriter(NodeOrigin origin) {
  return std::make_unique<Writer>(*this, origin);
}

void SceneModel::SetUpstreamTransform(std::string_view name, const Rigid3& transform,
                                      double time_s) {
  bool wake = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    CommitTransform(name, NodeOrigin::kUpstream, transform, time_s, &wake);
  }
  Wake(wake);
}

void SceneModel::SetCalibration(const OnlineSettings& settings) {
  bool wake = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CommitTransform("ShaftToShaftBody", NodeOrigin::kCalibration,
                    settings.distrust.shaftToShaftBody, nan, &wake);
    CommitTransform("EmTrackerToEmBody", NodeOrigin::kCalibration,
                    settings.distrust.emTrackerToEmBody, nan, &wake);
    if (settings.cameraToLapBody) {
      CommitTransform("CameraToLapBody", NodeOrigin::kCalibration, *settings.cameraToLapBody, nan,
                      &wake);
    }
  }
  Wake(wake);
}

SceneModel::Entry& SceneModel::Find(std::string_view name, NodeKind kind, NodeOrigin origin) {
  const auto found = index_.find(name);
  if (found != index_.end()) return *entries_[found->second];
  return Create(name, kind, origin);
}

// A new node, hung under the node that provides its parent frame (a frame node is made for a
// frame nobody provides yet); a new transform takes over the children waiting on a frame node of
// its own frame.
SceneModel::Entry& SceneModel::Create(std::string_view name, NodeKind kind, NodeOrigin origin) {
  auto entry = std::make_unique<Entry>();
  entry->node.name.assign(name);
  entry->node.kind = kind;
  entry->node.origin = origin;
  entry->node.reason.reserve(sizeof SampleResult{}.reason);
  entry->parentFrame = ParentFrameOf(name, kind, &entry->frame);
  if (kind == NodeKind::kFrame) entry->frame.assign(name);
  Entry* provider = nullptr;
  for (const auto& other : entries_) {
    if (entry->parentFrame == scene::kRoot) break;
    if (!entry->parentFrame.empty() && other->frame == entry->parentFrame) {
      if (!provider || provider->node.kind == NodeKind::kFrame) provider = other.get();
    }
  }
  if (!entry->parentFrame.empty() && !provider) {
    provider = &Create(entry->parentFrame, NodeKind::kFrame, origin);
  }
  if (entry->parentFrame == scene::kRoot) provider = entries_.front().get();
  if (provider) entry->node.parent = provider->node.name;
  if (kind == NodeKind::kTransform && !entry->frame.empty()) {
    for (const auto& other : entries_) {
      const auto parent = index_.find(other->node.parent);
      if (other->parentFrame == entry->frame && parent != index_.end() &&
          entries_[parent->second]->node.kind == NodeKind::kFrame) {
        other->node.parent = entry->node.name;
        if (!other->dirty) {
          other->dirty = true;
          dirty_.push_back(index_.at(other->node.name));
        }
      }
    }
  }
  index_.emplace(entry->node.name, entries_.size());
  entries_.push_back(std::move(entry));
  return *entries_.back();
}

void SceneModel::Touch(Entry& entry, double time_s, bool* wake) {
  entry.node.time_s = time_s;
  entry.node.updatedAt_s = clock_();
  ++entry.node.updates;
  if (!entry.dirty) {
    entry.dirty = true;
    dirty_.push_back(index_.find(entry.node.name)->second);
  }
  if (!wakePending_) {
    wakePending_ = true;
    *wake = true;
  }
}

void SceneModel::CommitTransform(std::string_view name, NodeOrigin origin, const Rigid3& transform,
                                 double time_s, bool* wake) {
  Entry& entry = Find(name, NodeKind::kTransform, origin);
  entry.node.toParent = transform;
  Touch(entry, time_s, wake);
}

void SceneModel::CommitScalar(std::string_view name, NodeOrigin origin, double value, double time_s,
                              bool* wake) {
  Entry& entry = Find(name, NodeKind::kScalar, origin);
  entry.node.value = value;
  Touch(entry, time_s, wake);
}

void SceneModel::CommitState(const DistrustSample& sample, std::string_view reason, bool* wake) {
  Entry& entry = Find(scene::kStatus, NodeKind::kStatus, NodeOrigin::kOutput);
  DistrustSample shown = sample;
  if (sample.state == TrustState::kCorrected) lastCorrection_s_ = sample.time_s;
  if (sample.state == TrustState::kDistorted &&
      std::abs(sample.time_s - lastCorrection_s_) <= scene::kCorrectionHold_s) {
    shown.state = TrustState::kCorrected;
  }
  entry.node.state = shown.state;
  entry.node.reason.assign(reason);
  entry.status = shown;
  history_.Append(shown);
  Touch(entry, sample.time_s, wake);
}

void SceneModel::CommitImage(std::string_view name, NodeOrigin origin, const SceneImage& image,
                             bool* wake) {
  Entry& entry = Find(name, NodeKind::kImage, origin);
  // A buffer only the pool holds; the node's current image is also held by the node, so it is
  // never written over while a reader may be looking at it.
  std::shared_ptr<NodeImage>* slot = nullptr;
  for (auto& buffer : entry.pool) {
    if (!buffer || buffer.use_count() == 1) {
      slot = &buffer;
      break;
    }
  }
  if (!slot) {  // readers hold every buffer: give one up to them and start a new one
    slot = &entry.pool[entry.nextEvicted++ % entry.pool.size()];
    slot->reset();
  }
  if (!*slot) *slot = std::make_shared<NodeImage>();
  NodeImage& target = **slot;
  target.time_s = image.time_s;
  target.format = image.format;
  target.width = image.width;
  target.height = image.height;
  target.spacing_mm = image.spacing_mm;
  target.placed = name == outputs::kUltrasound;
  target.imageToTracker = image.imageToTracker;
  const std::size_t bytes = static_cast<std::size_t>(image.width) *
                            static_cast<std::size_t>(image.height) *
                            static_cast<std::size_t>(ComponentCount(image.format));
  target.pixels.resize(bytes);
  if (bytes > 0) std::memcpy(target.pixels.data(), image.pixels, bytes);
  entry.node.image = *slot;
  Touch(entry, image.time_s, wake);
}

SceneNode SceneModel::Snapshot(const Entry& entry) const {
  SceneNode node = entry.node;
  if (node.kind == NodeKind::kStatus) {
    const DistrustSample& s = entry.status;
    node.text = TrustStatusJson(
        s.time_s, s.state,
        {s.distrust, s.translation_mm, s.rotation_deg, s.tipDistrust_mm, s.tipFusedSigma_mm},
        node.reason);
  }
  return node;
}

void SceneModel::Wake(bool wake) const {
  if (wake && wake_) wake_();
}

std::vector<std::string> SceneModel::NodeNames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> names;
  names.reserve(entries_.size());
  for (const auto& entry : entries_) names.push_back(entry->node.name);
  return names;
}

std::optional<SceneNode> SceneModel::Node(std::string_view name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = index_.find(name);
  if (found == index_.end()) return std::nullopt;
  return Snapshot(*entries_[found->second]);
}

std::optional<Rigid3> SceneModel::NodeToTracker(std::string_view name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  Rigid3 toTracker = Rigid3::Identity();
  auto found = index_.find(name);
  for (std::size_t hops = 0; found != index_.end() && hops <= entries_.size(); ++hops) {
    const SceneNode& node = entries_[found->second]->node;
    if (node.kind == NodeKind::kFrame) {
      if (node.name == scene::kRoot) return toTracker;
      return std::nullopt;
    }
    if (node.kind == NodeKind::kImage) {
      if (!node.image || !node.image->placed) return std::nullopt;
      return node.image->imageToTracker;
    }
    if (node.kind != NodeKind::kTransform || node.updates == 0) return std::nullopt;
    toTracker = node.toParent * toTracker;
    found = index_.find(node.parent);
  }
  return std::nullopt;
}

int SceneModel::Observe(std::string name, NodeObserver observer) {
  observers_.push_back({nextObserverId_, std::move(name), std::move(observer), {}});
  return nextObserverId_++;
}

int SceneModel::ObserveHistory(HistoryObserver observer) {
  observers_.push_back({nextObserverId_, "", {}, std::move(observer)});
  return nextObserverId_++;
}

void SceneModel::Unobserve(int id) {
  for (auto it = observers_.begin(); it != observers_.end(); ++it) {
    if (it->id == id) {
      observers_.erase(it);
      return;
    }
  }
}

void SceneModel::SetWake(std::function<void()> wake) {
  std::lock_guard<std::mutex> lock(mutex_);
  wake_ = std::move(wake);
}

void SceneModel::DispatchChanges() {
  std::vector<SceneNode> changed;
  std::vector<DistrustSample> samples;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    changed.reserve(dirty_.size());
    for (const std::size_t index : dirty_) {
      entries_[index]->dirty = false;
      changed.push_back(Snapshot(*entries_[index]));
    }
    dirty_.clear();
    history_.ReadSince(&historyCursor_, &samples);
    wakePending_ = false;
  }
  // A copy: an observer may observe or unobserve from its callback.
  const std::vector<Observer> observers = observers_;
  for (const SceneNode& node : changed) {
    for (const Observer& observer : observers) {
      if (observer.onNode && (observer.name.empty() || observer.name == node.name)) {
        observer.onNode(node);
      }
    }
  }
  if (samples.empty()) return;
  for (const Observer& observer : observers) {
    if (observer.onHistory) observer.onHistory(samples);
  }
}

std::uint64_t SceneModel::ReadHistory(std::uint64_t* cursor,
                                      std::vector<DistrustSample>* out) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return history_.ReadSince(cursor, out);
}

}  // namespace emtrust
