// Writes the message fuzzer's seed corpus into the folder given as argument: one encoded message
// of each type the codec decodes, header v1 and header v2 (extended header and metadata, as
// OpenIGTLink 3 sends; COMMAND and RTS_COMMAND), a stream of several, and damaged variants, so
// that fuzzing starts inside the body and metadata parsers rather than at the header check.
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

#include "IGTL/MessageCodec.h"

namespace {

void Write(const std::string& folder, const std::string& name, const emtrust::Bytes& bytes) {
  std::ofstream(folder + "/" + name, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: IgtlSeedCorpus FOLDER\n";
    return 2;
  }
  const std::string folder = argv[1];
  emtrust::Rigid3 pose = emtrust::Rigid3::Identity();
  pose.translation() << 10.0, -20.0, 30.0;
  emtrust::ImageMessage gray;
  gray.deviceName = "Image";
  gray.width = 4;
  gray.height = 3;
  gray.spacing_mm << 0.5, 0.5, 1.0;
  gray.pixels.assign(12, 9);
  emtrust::ImageMessage rgb = gray;
  rgb.format = emtrust::PixelFormat::kRgb8;
  rgb.pixels.assign(36, 200);
  emtrust::TransformMessage tagged{"ProbeToTracker", pose, 3.5};
  tagged.metadata = {{"TransformStatus", "OK"}, {"MRMLNodeName", "Probe\xc3\xa9"}};
  emtrust::ImageMessage taggedImage = gray;
  taggedImage.metadata = {{"Probe", "L14-5"}};
  emtrust::CommandMessage command;
  command.deviceName = "Slicer";
  command.commandId = 17;
  command.commandName = "StartRecording";
  command.text = "<Command Name=\"StartRecording\" CaptureDeviceId=\"CaptureDevice\" />";
  emtrust::CommandMessage reply = command;
  reply.reply = true;
  reply.text = "<CommandReply Name=\"StartRecording\" Status=\"SUCCESS\" Message=\"ok\"/>";
  reply.metadata = {{"Status", "SUCCESS"}, {"Message", "ok"}};
  const emtrust::Bytes messages[] = {
      emtrust::Encode(emtrust::TransformMessage{"ShaftToEmTracker", pose, 12.5}),
      emtrust::Encode(gray),
      emtrust::Encode(rgb),
      emtrust::Encode(emtrust::StringMessage{
          "EMTrustStatus", 1.0,
          "{\"Timestamp\": 1.0, \"State\": \"DISTORTED\", \"Distrust\": 6.2, "
          "\"DistrustTranslation_mm\": 2.1, \"DistrustRotation_deg\": null, \"Reason\": \"\"}"}),
      emtrust::Encode(emtrust::StatusMessage{"Tracker", 2.0, 1, 0, "", "fine"}),
      emtrust::Encode(emtrust::StringMessage{
          "CMD_4", 2.0, "<Command Name=\"RequestDeviceIds\" DeviceType=\"VirtualCapture\"/>"}),
      emtrust::Encode(tagged),
      emtrust::Encode(taggedImage),
      emtrust::Encode(command),
      emtrust::Encode(reply),
  };
  emtrust::Bytes stream;
  int index = 0;
  for (const emtrust::Bytes& message : messages) {
    Write(folder, "message" + std::to_string(index), message);
    emtrust::Bytes damaged = message;
    damaged[damaged.size() / 2] ^= 0xff;
    Write(folder, "damaged" + std::to_string(index), damaged);
    Write(folder, "truncated" + std::to_string(index),
          emtrust::Bytes(message.begin(), message.end() - 3));
    stream.insert(stream.end(), message.begin(), message.end());
    ++index;
  }
  Write(folder, "stream", stream);
  return 0;
}
