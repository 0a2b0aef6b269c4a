#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "IGTL/Messages.h"

class vtkMRMLScene;

namespace emtrust {

// The nodes Slicer's OpenIGTLinkIF makes from a PlusServer connection, as the session's upstream
// (ARCHITECTURE §3, Logic/MRML): the linear transform nodes and volume nodes named as the
// devices (`ShaftBodyToTracker`, `EmBodyToTracker`, `ShaftToEmTracker`, `Image_Image`, ...), made
// by OpenIGTLinkIF at a stream's first message and then only modified. Every modification of a
// named node becomes the message OpenIGTLinkIF received — a TRANSFORM of its matrix to its
// parent, an IMAGE of its voxels and IJK-to-RAS geometry — and is handed to `sink`
// (OnlineSession::PushUpstream). OpenIGTLinkIF keeps no message time on its nodes, so messages
// are stamped by `clock` as they come, per burst: what OpenIGTLinkIF applies in one pass of its
// timer (each node at most once, within kBurst_s) shares one stamp, so that the two EM sensors
// of one tracker sample stay one sample, as the pipeline pairs them. Nodes added later are found
// as the scene adds them. On the thread that owns the MRML scene; the sink must not block.
class MrmlNodeInput {
 public:
  using Sink = std::function<void(Message message)>;
  using Clock = std::function<double()>;  // seconds on the pipeline's time base
  static constexpr double kBurst_s = 0.002;

  struct Names {
    std::vector<std::string> transforms;  // e.g. ShaftBodyToTracker, EmBodyToTracker, …
    std::vector<std::string> images;      // e.g. Image_Image, Video_Video
  };
  // `scene` must outlive the input.
  MrmlNodeInput(vtkMRMLScene* scene, Names names, Sink sink, Clock clock);
  ~MrmlNodeInput();  // stops observing
  MrmlNodeInput(const MrmlNodeInput&) = delete;
  MrmlNodeInput& operator=(const MrmlNodeInput&) = delete;

  std::uint64_t forwarded() const;
  // Modifications that made no message (a matrix that is not rigid, a volume of another pixel
  // type than 8-bit grey or RGB), and the last one's reason naming the node.
  std::uint64_t skipped() const;
  std::string lastError() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace emtrust
