#pragma once

#include <opencv2/core/mat.hpp>

#include "Vision/ImageBuffer.h"

namespace emtrust {

// A cv::Mat header over an image buffer's pixels, without a copy: valid while the buffer is
// neither destroyed nor resized.
template <int kChannels>
cv::Mat AsMat(Image8<kChannels>& image) {
  return cv::Mat(image.height, image.width, CV_8UC(kChannels), image.pixels.data(),
                 static_cast<std::size_t>(image.stride));
}

template <int kChannels>
const cv::Mat AsMat(const Image8<kChannels>& image) {
  return cv::Mat(image.height, image.width, CV_8UC(kChannels),
                 const_cast<std::uint8_t*>(image.pixels.data()),
                 static_cast<std::size_t>(image.stride));
}

template <int kChannels>
const cv::Mat AsMat(const Image8View<kChannels>& view) {
  return cv::Mat(view.height, view.width, CV_8UC(kChannels), const_cast<std::uint8_t*>(view.pixels),
                 static_cast<std::size_t>(view.stride));
}

}  // namespace emtrust
