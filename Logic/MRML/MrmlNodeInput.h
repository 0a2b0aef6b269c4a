#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "IGTL/Messages.h"

class vtkMRMLNode;
class vtkMRMLScene;

namespace emtrust {

// The nodes Slicer's OpenIGTLinkIF makes from a PlusServer connection, as the session's upstream
// (ARCHITECTURE §3, Logic/MRML): the linear transform nodes and volume nodes named as the
// devices (`ShaftBodyToTracker`, `EmBodyToTracker`, `ShaftToEmTracker`, `Image_Image`, ...), made
// by OpenIGTLinkIF at a stream's first message and then only modified. Every modification of a
// named node becomes the message OpenIGTLinkIF received — a TRANSFORM of its matrix to its
// parent, an IMAGE of its voxels and IJK-to-RAS geometry — and is handed to `sink`
// (OnlineSession::PushUpstream). Each message carries the time stamp of the message the node was
// updated from, where the node's producer keeps it (`messageTime`: OpenIGTLinkIF keeps it on the
// connector's device of each incoming node, not on the node; Logic/Slicer reads it there), so
// that the pipeline sees the times the own client would see. Without one, messages are stamped
// by `clock` as they come, per burst: what OpenIGTLinkIF applies in one pass of its timer (each
// node at most once, within kBurst_s) shares one stamp, so that the two EM sensors of one
// tracker sample stay one sample, as the pipeline pairs them. Nodes added later are found as the
// scene adds them. On the thread that owns the MRML scene; the sink must not block.
class MrmlNodeInput {
 public:
  using Sink = std::function<void(Message message)>;
  using Clock = std::function<double()>;  // seconds on the pipeline's time base
  // The time stamp (seconds, the sender's epoch scale) of the message `node` was last updated
  // from, or nullopt when none is known.
  using MessageTime = std::function<std::optional<double>(vtkMRMLNode* node)>;
  static constexpr double kBurst_s = 0.002;

  struct Names {
    std::vector<std::string> transforms;  // e.g. ShaftBodyToTracker, EmBodyToTracker, …
    std::vector<std::string> images;      // e.g. Image_Image, Video_Video
  };
  // `scene` must outlive the input.
  MrmlNodeInput(vtkMRMLScene* scene, Names names, Sink sink, Clock clock,
                MessageTime messageTime = {});
  ~MrmlNodeInput();  // stops observing
  MrmlNodeInput(const MrmlNodeInput&) = delete;
  MrmlNodeInput& operator=(const MrmlNodeInput&) = delete;

  std::uint64_t forwarded() const;
  // Of them, those stamped with the message's own time (the rest: on arrival).
  std::uint64_t messageStamped() const;
  // Modifications that made no message (a matrix that is not rigid, a volume of another pixel
  // type than 8-bit grey or RGB), and the last one's reason naming the node.
  std::uint64_t skipped() const;
  std::string lastError() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace emtrust
