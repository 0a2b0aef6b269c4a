#include "Pipeline/IgtlSceneSink.h"

#include <cmath>
#include <cstdio>
#include <limits>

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

std::string TrustStatusJson(double time_s, TrustState state, double distrust, double translation_mm,
                            double rotation_deg, std::string_view reason, double tipDistrust_mm) {
  std::string json = "{\"Timestamp\": ";
  char time[32];
  std::snprintf(time, sizeof time, "%.6f", time_s);
  json += time;
  json += ", \"State\": ";
  AppendQuoted(&json, ToString(state));
  json += ", \"Distrust\": ";
  AppendNumber(&json, distrust);
  json += ", \"DistrustTranslation_mm\": ";
  AppendNumber(&json, translation_mm);
  json += ", \"DistrustRotation_deg\": ";
  AppendNumber(&json, rotation_deg);
  json += ", \"TipDistrust_mm\": ";
  AppendNumber(&json, tipDistrust_mm);
  json += ", \"Reason\": ";
  AppendQuoted(&json, reason);
  json += '}';
  return json;
}

IgtlSceneSink::IgtlSceneSink(Sender send) : send_(std::move(send)) { ClearScalars(); }

void IgtlSceneSink::Publish(const Message& message) {
  send_(std::make_shared<const Bytes>(Encode(message)));
}

void IgtlSceneSink::ClearScalars() {
  distrust_ = translation_mm_ = rotation_deg_ = tipDistrust_mm_ =
      std::numeric_limits<double>::quiet_NaN();
}

void IgtlSceneSink::SetTransform(std::string_view name, const Rigid3& transform, double time_s) {
  Publish(TransformMessage{std::string(name), transform, time_s});
}

void IgtlSceneSink::SetScalar(std::string_view name, double value, double) {
  if (name == outputs::kDistrust) distrust_ = value;
  if (name == outputs::kDistrustTranslation) translation_mm_ = value;
  if (name == outputs::kDistrustRotation) rotation_deg_ = value;
  if (name == outputs::kTipDistrust) tipDistrust_mm_ = value;
}

void IgtlSceneSink::SetState(TrustState state, std::string_view reason, double time_s) {
  Publish(StringMessage{kStatusDeviceName, time_s,
                        TrustStatusJson(time_s, state, distrust_, translation_mm_, rotation_deg_,
                                        reason, tipDistrust_mm_)});
  ClearScalars();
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
