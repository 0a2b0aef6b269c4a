#include "SoakChain.h"

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <unordered_set>
#include <vector>

#include "ChildProcess.h"
#include "Host/SimulatorCalibration.h"
#include "IGTL/IgtlClient.h"
#include "IO/Sequence/SequenceStream.h"
#include "Pipeline/IgtlSceneSink.h"
#include "Pipeline/OnlinePipeline.h"

namespace emtrust::testing {
namespace {

namespace fs = std::filesystem;
using Wall = std::chrono::system_clock;

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("soak: " + what);
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// `attribute="…"` of the first `element` in `text` set to `value`.
std::string WithAttribute(std::string text, const std::string& element,
                          const std::string& attribute, const std::string& value) {
  const std::size_t at = text.find("<" + element + " ");
  Require(at != std::string::npos, "no <" + element + "> in the device set");
  const std::size_t name = text.find(" " + attribute + "=\"", at);
  const std::size_t open = name + attribute.size() + 3;
  text.replace(open, text.find('"', open) - open, value);
  return text;
}

// The project's device set with smaller images: the same lens, resampled (focal length and
// principal point with the size), the same B-scan field of view (pixels larger).
std::string WriteDeviceSet(const SoakOptions& options) {
  std::string text = Read(options.deviceSet);
  const double video = options.videoWidth / 720.0;
  const double bscan = 820.0 / options.bscanWidth;
  auto number = [](double x) {
    std::ostringstream out;
    out << x;
    return out.str();
  };
  text = WithAttribute(text, "Laparoscope", "Width", std::to_string(options.videoWidth));
  text = WithAttribute(text, "Laparoscope", "Height", std::to_string(options.videoHeight));
  text = WithAttribute(text, "Laparoscope", "FocalLengthPx",
                       number(620 * video) + " " + number(620 * video));
  text = WithAttribute(text, "Laparoscope", "PrincipalPointPx",
                       number(options.videoWidth / 2.0) + " " + number(options.videoHeight / 2.0));
  text = WithAttribute(text, "Ultrasound", "Width", std::to_string(options.bscanWidth));
  text = WithAttribute(text, "Ultrasound", "Height", std::to_string(options.bscanHeight));
  text = WithAttribute(text, "Ultrasound", "PixelSpacingMm",
                       number(0.05 * bscan) + " " + number(0.1 * 616.0 / options.bscanHeight));
  const fs::path path = options.folder / "soak-set.xml";
  std::ofstream(path) << text;
  return path.string();
}

// The true calibration, its device time offsets shortened as the simulated latencies are;
// returns the EM tracker's.
double WriteCalibration(const std::string& deviceSet, double speed, const fs::path& path) {
  PlusConfiguration calibration = SimulatorCalibration(deviceSet);
  double em_s = 0.0;
  for (const char* device :
       {"OpticalTrackerDevice", "EmTrackerDevice", "UltrasoundDevice", "VideoDevice"}) {
    const double offset_s = calibration.DeviceTimeOffset_s(device).value_or(0.0) / speed;
    calibration.SetDeviceTimeOffset_s(device, offset_s);
    if (std::string(device) == "EmTrackerDevice") em_s = offset_s;
  }
  calibration.Save(path.string());
  return em_s;
}

// A field of /proc/PID/status in kB ("VmRSS:", "RssAnon:"), 0 when it cannot be read.
double StatusKilobytes(pid_t pid, const std::string& field) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string word;
  while (status >> word) {
    double kB = 0.0;
    if (word == field && status >> kB) return kB;
  }
  return 0.0;
}

Memory MemoryOf(pid_t pid) {
  return {StatusKilobytes(pid, "VmRSS:"), StatusKilobytes(pid, "RssAnon:")};
}

double Now_s() { return std::chrono::duration<double>(Wall::now().time_since_epoch()).count(); }

long long Key_us(double stamp_s) { return std::llround(stamp_s * 1e6); }

// Both of run's ports, as a downstream client: each status's stamp and arrival, the Overlays.
class Downstream {
 public:
  explicit Downstream(const std::vector<std::uint16_t>& ports) {
    for (const std::uint16_t port : ports) {
      IgtlClientOptions options;
      options.port = port;
      options.maxQueued = 1 << 16;
      options.limits.maxBodyBytes = 64u << 20;
      clients_.push_back(std::make_unique<IgtlClient>(options));
      clients_.back()->Start();
    }
    for (const auto& client : clients_) {
      threads_.emplace_back([this, c = client.get()] { Run(*c); });
    }
  }
  ~Downstream() { Stop(); }
  bool WaitConnected() const {
    return std::all_of(clients_.begin(), clients_.end(),
                       [](const auto& c) { return c->WaitConnected(std::chrono::seconds(20)); });
  }
  void Stop() {
    stopping_ = true;
    for (std::thread& thread : threads_) {
      if (thread.joinable()) thread.join();
    }
    for (const auto& client : clients_) client->Stop();
  }
  struct Status {
    double stamp_s;
    double arrival_s;
  };
  std::vector<Status> statuses;  // after Stop()
  std::uint64_t overlays = 0;
  std::uint64_t dropped() const {
    std::uint64_t sum = 0;
    for (const auto& client : clients_) sum += client->stats().droppedMessages;
    return sum;
  }

 private:
  void Run(IgtlClient& client) {
    while (!stopping_) {
      const std::optional<Message> message = client.Pop(std::chrono::milliseconds(20));
      if (!message) continue;
      const double arrival_s = Now_s();
      std::lock_guard<std::mutex> lock(mutex_);
      if (const auto* text = std::get_if<StringMessage>(&*message)) {
        if (text->deviceName == kStatusDeviceName)
          statuses.push_back({text->timestamp_s, arrival_s});
      } else if (const auto* image = std::get_if<ImageMessage>(&*message)) {
        overlays += image->deviceName == outputs::kOverlay;
      }
    }
  }

  std::vector<std::unique_ptr<IgtlClient>> clients_;
  std::vector<std::thread> threads_;
  std::atomic<bool> stopping_{false};
  std::mutex mutex_;
};

// The line "emtrust devices: WHAT A 12, B 34" into {A: 12, B: 34}.
std::map<std::string, std::uint64_t> CountsOf(const std::string& errors, const std::string& what) {
  std::map<std::string, std::uint64_t> counts;
  const std::string prefix = "emtrust devices: " + what + " ";
  const std::size_t at = errors.rfind(prefix);
  if (at == std::string::npos) return counts;
  const std::size_t from = at + prefix.size();
  std::istringstream line(errors.substr(from, errors.find('\n', from) - from));
  std::string item;
  while (std::getline(line, item, ',')) {
    std::istringstream words(item);
    std::string name;
    std::uint64_t count = 0;
    if (words >> name >> count) counts[name] = count;
  }
  return counts;
}

// Every frame of an image recording read, pixels included: how many; 0 with a problem noted.
std::uint64_t ReadAllFrames(const fs::path& path, std::string* problems) {
  try {
    SequenceStream stream(path.string());
    for (std::size_t k = 0; k < stream.frameCount(); ++k) stream.FramePixels(k);
    return stream.frameCount();
  } catch (const std::exception& error) {
    *problems += std::string(error.what()) + "\n";
    return 0;
  }
}

LatencyWindow Window(std::vector<double> latencies_ms) {
  LatencyWindow window;
  window.samples = latencies_ms.size();
  if (latencies_ms.empty()) return window;
  std::sort(latencies_ms.begin(), latencies_ms.end());
  const auto at = [&](double q) {
    return latencies_ms[std::size_t(std::ceil(q * double(latencies_ms.size()))) - 1];
  };
  window.p50_ms = at(0.5);
  window.p99_ms = at(0.99);
  return window;
}

// The lines of a process's standard error that say something went wrong.
std::string Complaints(const std::string& errors, const char* who) {
  std::string found;
  std::istringstream in(errors);
  for (std::string line; std::getline(in, line);) {
    if (line.find("dropped") != std::string::npos ||
        line.find("not recorded") != std::string::npos ||
        line.find("skipped in processing") != std::string::npos || line.find("emtrust: ") == 0) {
      found += std::string(who) + ": " + line + "\n";
    }
  }
  return found;
}

}  // namespace

SoakResult RunSoak(const SoakOptions& options) {
  fs::create_directories(options.folder);
  const std::string deviceSet = WriteDeviceSet(options);
  const fs::path calibration = options.folder / "t.xml";
  const double emOffset_s = WriteCalibration(deviceSet, options.speed, calibration);
  char speed[32];
  std::snprintf(speed, sizeof speed, "%g", options.speed);
  ChildProcess devices(options.emtrust,
                       {"devices", "--config", deviceSet, "--scenario", options.scenario, "--seed",
                        std::to_string(options.seed), "--port", "0", "--speed", speed},
                       options.folder / "devices.txt");
  const std::vector<std::uint16_t> upstream = devices.Ports(2);
  Require(upstream.size() == 2, "devices did not listen on two ports: " + devices.Errors());
  const fs::path record = options.folder / "rec.igs.mha";
  ChildProcess run(options.emtrust,
                   {"run", "--upstream", "127.0.0.1:" + std::to_string(upstream[0]), "--upstream",
                    "127.0.0.1:" + std::to_string(upstream[1]), "--listen", "0", "--listen", "0",
                    "--calibration", calibration.string(), "--record", record.string()},
                   options.folder / "run.txt",
                   // At the end it joins each recording's header and data: minutes for hours.
                   std::chrono::minutes(15));
  const std::vector<std::uint16_t> ports = run.Ports(2);
  Require(ports.size() == 2, "run did not listen on two ports: " + run.Errors());
  Downstream client(ports);
  Require(client.WaitConnected(), "no connection to run");

  SoakResult result;
  const auto start = std::chrono::steady_clock::now();
  const auto at = [&](double simulated_s) {
    return start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(simulated_s / options.speed));
  };
  std::this_thread::sleep_until(at(options.warmup_s));
  result.runWarm = MemoryOf(run.pid());
  result.devicesWarm = MemoryOf(devices.pid());
  std::this_thread::sleep_until(at(options.simulated_s));
  result.runEnd = MemoryOf(run.pid());
  result.devicesEnd = MemoryOf(devices.pid());

  // The devices first, then what is on its way, then the bridge (which closes its files).
  devices.Signal(SIGTERM);
  Require(devices.Wait() == 0, "devices did not stop: " + devices.Errors());
  std::this_thread::sleep_for(std::chrono::seconds(2));
  run.Signal(SIGTERM);
  Require(run.Wait() == 0, "run did not stop: " + run.Errors());
  client.Stop();
  result.sent = CountsOf(devices.Errors(), "sent");
  result.delivered = CountsOf(devices.Errors(), "to a client");
  result.problems += Complaints(devices.Errors(), "devices") + Complaints(run.Errors(), "run");
  if (client.dropped() > 0) result.problems += "the client dropped messages\n";

  // What run recorded of what was sent, every frame read.
  std::unordered_set<long long> emStamps_us;
  {
    SequenceStream tracking(record.string());
    for (const SequenceFrame& frame : tracking.frames()) {
      if (FindTransform(frame, "ShaftToEmTracker") == nullptr) continue;
      ++result.emRecorded;
      emStamps_us.insert(Key_us(frame.timestamp_s));
    }
  }
  result.videoRecorded =
      ReadAllFrames(options.folder / "rec_Video_Video.igs.mha", &result.problems);
  result.bscansRecorded =
      ReadAllFrames(options.folder / "rec_Image_Image.igs.mha", &result.problems);

  // Each EM sample's status, found by its stamp (the status is stamped with the sample's time
  // plus the calibration's EM offset); its latency from the devices' send stamp.
  std::vector<double> first_ms, last_ms;
  const double t0_s = client.statuses.empty() ? 0.0 : client.statuses.front().stamp_s - emOffset_s;
  std::unordered_set<long long> matched;
  for (const Downstream::Status& status : client.statuses) {
    const double sent_s = status.stamp_s - emOffset_s;
    long long key = Key_us(sent_s);
    if (!emStamps_us.count(key)) key = emStamps_us.count(key - 1) ? key - 1 : key + 1;
    if (!emStamps_us.count(key) || !matched.insert(key).second) continue;
    const double simulated_s = (sent_s - t0_s) * options.speed;
    const double latency_ms = 1e3 * (status.arrival_s - sent_s);
    if (simulated_s >= options.warmup_s && simulated_s < options.warmup_s + 60.0) {
      first_ms.push_back(latency_ms);
    }
    if (simulated_s >= options.simulated_s - 60.0) last_ms.push_back(latency_ms);
  }
  result.statusesMatched = matched.size();
  // Dropped: a sample run received (and recorded) from the first status on whose status never
  // came (the client connects to run a moment after run to the devices).
  for (const long long stamp_us : emStamps_us) {
    if (stamp_us >= Key_us(t0_s) - 1 && !matched.count(stamp_us)) ++result.emDropped;
  }
  result.overlays = client.overlays;
  result.first = Window(std::move(first_ms));
  result.last = Window(std::move(last_ms));
  return result;
}

}  // namespace emtrust::testing
