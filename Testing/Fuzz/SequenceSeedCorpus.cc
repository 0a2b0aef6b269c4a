// Writes the fuzzer's seed corpus into the folder given as argument: small sequence files of
// each kind the reader handles, made with the writer, and corrupt variants of them, so that
// fuzzing starts from deep inside the parser rather than from random bytes.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "IO/Sequence/SequenceWriter.h"

namespace {

using emtrust::ImageGeometry;
using emtrust::Sequence;
using emtrust::SequenceFormat;

Sequence MakeSequence(std::size_t width, std::size_t height, std::size_t components,
                      emtrust::ElementType type) {
  ImageGeometry geometry;
  geometry.width = width;
  geometry.height = height;
  geometry.components = components;
  geometry.elementType = type;
  Sequence sequence(geometry);
  sequence.headerFields() = {{"UltrasoundImageOrientation", "MFA"},
                             {"UltrasoundImageType", "BRIGHTNESS"}};
  std::vector<std::uint8_t> pixels(geometry.FrameBytes());
  for (int index = 0; index < 2; ++index) {
    emtrust::SequenceFrame frame;
    frame.timestamp_s = 345.627957 + 0.0781 * index;
    frame.unfilteredTimestamp_s = frame.timestamp_s - 1e-3;
    frame.frameNumber = 1449 + index;
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose(0, 3) = -190.886 + index;
    pose(1, 2) = -8.43482e-5;
    frame.transforms.push_back({"ProbeToTracker", pose, emtrust::TransformStatus::kOk});
    pose(0, 0) = std::nan("");
    frame.transforms.push_back({"StylusToTracker", pose, emtrust::TransformStatus::kInvalid});
    frame.imageStatus = emtrust::ImageStatus::kOk;
    frame.fields.push_back({"Comment", "seed"});
    for (std::size_t i = 0; i < pixels.size(); ++i)
      pixels[i] = static_cast<std::uint8_t>(i + index);
    sequence.AddFrame(frame, pixels.data());
  }
  return sequence;
}

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: SequenceSeedCorpus <folder>\n";
    return 2;
  }
  const std::string folder = argv[1];
  std::vector<std::pair<std::string, std::string>> seeds;
  const Sequence grey = MakeSequence(4, 3, 1, emtrust::ElementType::kUInt8);
  const Sequence rgb = MakeSequence(2, 2, 3, emtrust::ElementType::kUInt8);
  const Sequence wide = MakeSequence(2, 2, 1, emtrust::ElementType::kUInt16);
  const Sequence tracker = MakeSequence(0, 0, 1, emtrust::ElementType::kUInt8);
  for (const auto format : {SequenceFormat::kMetaImage, SequenceFormat::kNrrd}) {
    const std::string kind = format == SequenceFormat::kNrrd ? "nrrd" : "mha";
    for (const bool compress : {false, true}) {
      const std::string suffix = kind + (compress ? "-compressed" : "");
      seeds.emplace_back("grey-" + suffix, emtrust::FormatSequence(grey, format, {compress}));
      seeds.emplace_back("rgb-" + suffix, emtrust::FormatSequence(rgb, format, {compress}));
    }
    seeds.emplace_back("wide-" + kind, emtrust::FormatSequence(wide, format));
    seeds.emplace_back("tracker-" + kind, emtrust::FormatSequence(tracker, format));
  }
  const std::string mha = emtrust::FormatSequence(grey, SequenceFormat::kMetaImage);
  const std::string nrrd = emtrust::FormatSequence(grey, SequenceFormat::kNrrd);
  seeds.emplace_back("detached-mha", Replaced(mha, "= LOCAL", "= data.raw"));
  seeds.emplace_back("detached-nrrd",
                     Replaced(nrrd, "type: uint8\n", "type: uint8\ndata file: d.raw\n"));
  seeds.emplace_back("truncated-mha", mha.substr(0, mha.size() / 2));
  seeds.emplace_back("truncated-nrrd", nrrd.substr(0, nrrd.size() - 3));
  seeds.emplace_back("dimsize-mha", Replaced(mha, "DimSize = 4 3 2", "DimSize = 4 3 3"));
  seeds.emplace_back("no-edf-mha", Replaced(mha, "ElementDataFile = LOCAL\n", ""));
  seeds.emplace_back("abc-mha", Replaced(mha, "Transform = 1 0", "Transform = abc 0"));
  seeds.emplace_back("nan-mha", Replaced(mha, "Transform = 1 0", "Transform = nan 0"));
  seeds.emplace_back("crlf-mha", Replaced(Replaced(mha, "\n", "\r\n"), "\r\nElementDataFile",
                                          "\nElementDataFile"));
  for (const auto& [name, bytes] : seeds) {
    std::ofstream file(folder + "/" + name, std::ios::binary);
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!file) {
      std::cerr << "cannot write " << folder << "/" << name << "\n";
      return 1;
    }
  }
  std::cout << seeds.size() << " seeds in " << folder << "\n";
  return 0;
}
