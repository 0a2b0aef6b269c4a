#include <igtlTransformMessage.h>
#include <igtl_transform.h>

#include <cmath>

#include "IGTL/CodecDetail.h"

namespace emtrust::codec_detail {

namespace {

Eigen::Matrix4d ToEigen(const igtl::Matrix4x4& m) {
  Eigen::Matrix4d matrix;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) matrix(r, c) = m[r][c];
  }
  return matrix;
}

// Where the first non-finite element is, as "(row, column)"; empty when all are finite.
std::string FirstNonFinite(const Eigen::Matrix4d& matrix) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      if (!std::isfinite(matrix(r, c))) {
        return std::to_string(matrix(r, c)) + " at (" + std::to_string(r) + ", " +
               std::to_string(c) + ")";
      }
    }
  }
  return {};
}

}  // namespace

DecodeResult DecodeTransform(const Body& body, const DecodeLimits& limits) {
  // igtl::TransformMessage reads 48 bytes whatever the header says.
  if (body.size != IGTL_TRANSFORM_SIZE) {
    return ContentError(body, "body size", ByteCount(IGTL_TRANSFORM_SIZE), ByteCount(body.size));
  }
  igtl::TransformMessage::Pointer message = igtl::TransformMessage::New();
  if (!UnpackWithCrc(body, message)) return CrcError(body);
  igtl::Matrix4x4 wire;
  message->GetMatrix(wire);
  const Eigen::Matrix4d matrix = ToEigen(wire);
  if (const std::string where = FirstNonFinite(matrix); !where.empty()) {
    return ContentError(body, "matrix", "finite values", where);
  }
  TransformMessage decoded;
  RigidCheck check;
  if (!TryMakeRigid(matrix, limits.rigid, &decoded.transform, &check)) {
    return ContentError(body, "matrix", "a rigid transform", Describe(check, limits.rigid));
  }
  decoded.deviceName = body.info.deviceName;
  decoded.timestamp_s = body.timestamp_s;
  return Message(std::move(decoded));
}

Bytes EncodeTransform(const TransformMessage& message) {
  igtl::TransformMessage::Pointer wire = igtl::TransformMessage::New();
  igtl::Matrix4x4 matrix;
  const Eigen::Matrix4d& m = message.transform.matrix();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) matrix[r][c] = static_cast<float>(m(r, c));
  }
  wire->SetMatrix(matrix);
  return PackToBytes(wire.GetPointer(), message.deviceName, message.timestamp_s);
}

}  // namespace emtrust::codec_detail
