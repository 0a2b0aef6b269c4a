#pragma once

#include <optional>
#include <string>
#include <vector>

#include "IGTL/Devices/DeviceSource.h"
#include "IGTL/Devices/PlusServerConfig.h"
#include "IGTL/Devices/TransformResolver.h"
#include "IGTL/Messages.h"

namespace emtrust {

// What a device server sends for every sample: which TRANSFORM and IMAGE messages, under which
// names, computed how. Built once at start-up, so that a request that can never be met is an
// error before any client connects, not a silent gap later.
class ServePlan {
 public:
  // As PlusServer with `config`: its TransformNames and ImageNames, computed through the
  // source's transforms and the CoordinateDefinitions. Throws InputError naming `configName`
  // for a request that cannot be computed or an image frame the source does not have.
  static ServePlan FromConfig(const PlusServerConfig& config, const DeviceSource& source,
                              const std::string& configName);
  // Every transform and image of the source under its own name; images in their pixel frame.
  // Throws InputError naming `sourceName` for a name that does not fit on the wire.
  static ServePlan Everything(const DeviceSource& source, const std::string& sourceName);

  // The messages for one sample, stamped `timestamp_s` (UTC). Throws InputError when a valid
  // image-to-reference matrix is no rotation times pixel size (a bad calibration).
  std::vector<Message> Messages(const DeviceSample& sample, double timestamp_s) const;

  struct Transform {
    std::string deviceName;
    TransformChain chain;
  };
  struct Image {
    std::string deviceName;
    std::string frame;
    TransformChain chain;  // frame to the embedded frame; no hops: the pixel frame itself
  };
  const std::vector<Transform>& transforms() const { return transforms_; }
  const std::vector<Image>& images() const { return images_; }

 private:
  void AddTransforms(std::vector<Message>* out, const DeviceSample& sample, double t_s) const;
  void AddImages(std::vector<Message>* out, const DeviceSample& sample, double t_s) const;

  bool sendValidTransformsOnly_ = true;
  std::vector<Transform> transforms_;
  std::vector<Image> images_;
};

}  // namespace emtrust
