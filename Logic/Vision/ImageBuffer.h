#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace emtrust {

// 8-bit images as plain values: `height` rows of `stride` bytes, the first `width · channels`
// of each row used. The renderers write them, OpenIGTLink IMAGE messages carry them, and
// ImageBufferMat.h wraps them as cv::Mat without a copy.
template <int kChannels>
struct Image8 {
  static constexpr int channels = kChannels;

  int width = 0;
  int height = 0;
  int stride = 0;  // bytes from one row to the next
  std::vector<std::uint8_t> pixels;

  // Sizes the buffer for width × height with packed rows; keeps the allocation when the size
  // is unchanged, so a stream of same-size frames reuses one buffer.
  void Resize(int newWidth, int newHeight) {
    width = newWidth;
    height = newHeight;
    stride = newWidth * kChannels;
    pixels.resize(static_cast<std::size_t>(stride) * static_cast<std::size_t>(newHeight));
  }

  std::uint8_t* Row(int y) { return pixels.data() + static_cast<std::ptrdiff_t>(y) * stride; }
  const std::uint8_t* Row(int y) const {
    return pixels.data() + static_cast<std::ptrdiff_t>(y) * stride;
  }
};

// Grayscale: a B-scan.
using Gray8Image = Image8<1>;
// Colour, bytes in the order red, green, blue (as OpenIGTLink and Slicer take them; convert
// with cv::COLOR_RGB2BGR before cv::imwrite).
using Rgb8Image = Image8<3>;

// Read-only pixels held elsewhere, laid out as Image8's: an Image8 (implicitly) or a frame of a
// recording read in place, without a copy. Valid while the pixels' owner keeps them.
template <int kChannels>
struct Image8View {
  static constexpr int channels = kChannels;

  const std::uint8_t* pixels = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;

  Image8View() = default;
  Image8View(const std::uint8_t* data, int viewWidth, int viewHeight)
      : pixels(data), width(viewWidth), height(viewHeight), stride(viewWidth * kChannels) {}
  Image8View(const Image8<kChannels>& image)  // NOLINT: an image is its own view
      : pixels(image.pixels.data()),
        width(image.width),
        height(image.height),
        stride(image.stride) {}

  const std::uint8_t* Row(int y) const { return pixels + static_cast<std::ptrdiff_t>(y) * stride; }
};

using Rgb8View = Image8View<3>;

}  // namespace emtrust
