#include "IGTL/Devices/ServePlan.h"

#include <algorithm>

#include "Core/Geometry/InputError.h"
#include "IGTL/Devices/PlusImageMessage.h"

namespace emtrust {
namespace {

TransformChain MeasuredAsIs(const std::string& name) {
  TransformName target;
  TransformName::TryParse(name, &target);
  TransformChain chain{target, {}};
  chain.hops.push_back({name, true, Eigen::Matrix4d::Identity(), false});
  return chain;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const DeviceImage* FindImage(const DeviceSample& sample, const std::string& frame) {
  for (const DeviceImage& image : sample.images) {
    if (image.frame == frame) return &image;
  }
  return nullptr;
}

}  // namespace

ServePlan ServePlan::FromConfig(const PlusServerConfig& config, const DeviceSource& source,
                                const std::string& configName) {
  ServePlan plan;
  plan.sendValidTransformsOnly_ = config.sendValidTransformsOnly;
  const TransformResolver resolver(source.TransformNames(), config.coordinateDefinitions);
  const std::string where = configName + ": TransformNames";
  if (config.sendTransforms) {
    for (const std::string& name : config.transformNames) {
      plan.transforms_.push_back({name, resolver.Resolve(TransformName::Parse(name), where)});
    }
  }
  if (!config.sendImages) return plan;
  const std::vector<std::string> frames = source.ImageFrames();
  for (const ServedImage& image : config.images) {
    const std::string imageWhere = configName + ": ImageNames: Image '" + image.name + "'";
    if (!Contains(frames, image.name)) {
      throw InputError(
          imageWhere, "Name",
          "an image frame of the source (" + (frames.empty() ? "none" : frames.front()) + ")",
          image.name);
    }
    plan.images_.push_back(
        {image.DeviceName(), image.name, resolver.Resolve({image.name, image.frame}, imageWhere)});
  }
  return plan;
}

ServePlan ServePlan::Everything(const DeviceSource& source, const std::string& sourceName) {
  ServePlan plan;
  for (const std::string& name : source.TransformNames()) {
    RequireWireName(name, sourceName);
    plan.transforms_.push_back({name, MeasuredAsIs(name)});
  }
  for (const std::string& frame : source.ImageFrames()) {
    RequireWireName(frame, sourceName);
    plan.images_.push_back({frame, frame, TransformChain{{frame, frame}, {}}});
  }
  return plan;
}

std::vector<Message> ServePlan::Messages(const DeviceSample& sample, double timestamp_s) const {
  std::vector<Message> messages;
  AddTransforms(&messages, sample, timestamp_s);
  AddImages(&messages, sample, timestamp_s);
  return messages;
}

void ServePlan::AddTransforms(std::vector<Message>* out, const DeviceSample& sample,
                              double t_s) const {
  for (const Transform& served : transforms_) {
    const std::optional<ChainValue> value = Evaluate(served.chain, sample);
    if (!value) continue;  // this sample does not hold a transform the chain needs
    // PlusServer: an invalid pose is left out, or sent as the identity when asked to send all.
    if (!value->valid && sendValidTransformsOnly_) continue;
    TransformMessage message;
    message.deviceName = served.deviceName;
    message.timestamp_s = t_s;
    if (value->valid) message.transform.matrix() = value->matrix;
    out->push_back(std::move(message));
  }
}

void ServePlan::AddImages(std::vector<Message>* out, const DeviceSample& sample, double t_s) const {
  for (const Image& served : images_) {
    const DeviceImage* image = FindImage(sample, served.frame);
    if (image == nullptr) continue;
    // PlusServer embeds the repository's matrix whatever its status: an image is sent even
    // while a pose behind it is invalid, so invalid chains only skip images they cannot place.
    const std::optional<ChainValue> value = Evaluate(served.chain, sample);
    if (!value) continue;
    std::optional<ImageMessage> message =
        MakePlusImageMessage(served.deviceName, *image, value->matrix, t_s);
    if (!message && value->valid) {
      throw InputError(served.deviceName, served.chain.Describe(),
                       "a rotation times a positive pixel size per axis", "another matrix");
    }
    if (message) out->push_back(std::move(*message));
  }
}

}  // namespace emtrust
