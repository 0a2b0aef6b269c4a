#include "Pipeline/IgtlSceneSink.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "Pipeline/OnlinePipeline.h"

namespace emtrust {

namespace {

void AppendNumber(std::string* out, double value) {
  if (!std::isfinite(value)) {
    *out += "null";
    return;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  *out += text;
}

void AppendQuoted(std::string* out, std::string_view text) {
  *out += '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      *out += '\\';
      *out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
      *out += escaped;
    } else {
      *out += c;
    }
  }
  *out += '"';
}

}  // namespace

std::string TrustStatusJson(double time_s, TrustState state, const TrustScalars& scalars,
                            std::string_view reason) {
  std::string json = "{\"Timestamp\": ";
  char time[32];
  std::snprintf(time, sizeof time, "%.6f", time_s);
  json += time;
  json += ", \"State\": ";
  AppendQuoted(&json, ToString(state));
  const std::pair<const char*, double> numbers[] = {
      {"Distrust", scalars.distrust},
      {"DistrustTranslation_mm", scalars.translation_mm},
      {"DistrustRotation_deg", scalars.rotation_deg},
      {"TipDistrust_mm", scalars.tipDistrust_mm},
      {"TipFusedSigma_mm", scalars.tipFusedSigma_mm}};
  for (const auto& [name, value] : numbers) {
    json += ", \"";
    json += name;
    json += "\": ";
    AppendNumber(&json, value);
  }
  json += ", \"Reason\": ";
  AppendQuoted(&json, reason);
  json += '}';
  return json;
}

IgtlSceneSink::IgtlSceneSink(Sender send) : send_(std::move(send)) {}

void IgtlSceneSink::Publish(const Message& message) {
  send_(std::make_shared<const Bytes>(Encode(message)));
}

void IgtlSceneSink::SetTransform(std::string_view name, const Rigid3& transform, double time_s) {
  Publish(TransformMessage{std::string(name), transform, time_s});
}

void IgtlSceneSink::SetScalar(std::string_view name, double value, double) {
  if (name == outputs::kDistrust) scalars_.distrust = value;
  if (name == outputs::kDistrustTranslation) scalars_.translation_mm = value;
  if (name == outputs::kDistrustRotation) scalars_.rotation_deg = value;
  if (name == outputs::kTipDistrust) scalars_.tipDistrust_mm = value;
  if (name == outputs::kTipFusedSigma) scalars_.tipFusedSigma_mm = value;
}

void IgtlSceneSink::SetState(TrustState state, std::string_view reason, double time_s) {
  Publish(
      StringMessage{kStatusDeviceName, time_s, TrustStatusJson(time_s, state, scalars_, reason)});
  scalars_ = TrustScalars{};
}

void IgtlSceneSink::SetImage(std::string_view name, const SceneImage& image) {
  imageFields_.deviceName.assign(name);
  imageFields_.timestamp_s = image.time_s;
  imageFields_.format = image.format;
  imageFields_.width = image.width;
  imageFields_.height = image.height;
  imageFields_.spacing_mm = image.spacing_mm;
  imageFields_.imageToReference = image.imageToTracker;
  const std::size_t bytes =
      static_cast<std::size_t>(image.width) * image.height * ComponentCount(image.format);
  const std::shared_ptr<Bytes> encoded = images_->Take();
  EncodeImageInto(imageFields_, image.pixels, bytes, encoded.get());
  send_(encoded);
}

}  // namespace emtrust
