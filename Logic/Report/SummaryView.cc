#include "Report/SummaryView.h"

#include <algorithm>
#include <limits>

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

using nlohmann::json;
constexpr const char* kSource = "summary";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The object at `key`, nullptr when absent or null.
const json* Object(const json& parent, const std::string& key, const std::string& where) {
  const auto it = parent.find(key);
  if (it == parent.end() || it->is_null()) return nullptr;
  if (!it->is_object()) throw InputError(kSource, where, "an object", it->dump());
  return &*it;
}

double Number(const json& parent, const std::string& key, const std::string& where) {
  const auto it = parent.find(key);
  if (it == parent.end() || it->is_null()) return kNaN;
  if (!it->is_number()) {
    throw InputError(kSource, where.empty() ? key : where + "." + key, "a number", it->dump());
  }
  return it->get<double>();
}

// Keys in the order a reader expects, the rest in their own order, `last` at the end.
std::vector<std::string> Ordered(const json& object, std::vector<std::string> first,
                                 const std::string& last) {
  std::vector<std::string> keys;
  for (const std::string& key : first) {
    if (object.contains(key)) keys.push_back(key);
  }
  for (const auto& [key, value] : object.items()) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end() && key != last) keys.push_back(key);
  }
  if (object.contains(last)) keys.push_back(last);
  return keys;
}

DetectionView ReadDetection(const json& table, double threshold, const std::string& where) {
  DetectionView view{threshold, {}};
  for (const std::string& name : Ordered(table, {"none", "all", "static", "dynamic"}, "overall")) {
    const std::string at = where + "." + name;
    const json* row = Object(table, name, at);
    if (!row) continue;
    view.rows.push_back({name, Number(*row, "Samples", at), Number(*row, "TruePositive", at),
                         Number(*row, "FalsePositive", at), Number(*row, "TrueNegative", at),
                         Number(*row, "FalseNegative", at), Number(*row, "Correct", at),
                         Number(*row, "TipErrorRms_mm", at),
                         Number(*row, "TipRedundErrorRms_mm", at)});
  }
  return view;
}

std::vector<DetectionView> ReadDetections(const json& summary, double calibrated) {
  const json* detection = Object(summary, "Detection", "Detection");
  if (!detection) return {};
  std::vector<DetectionView> views;
  if (const json* table = Object(*detection, "Calibrated", "Detection.Calibrated")) {
    views.push_back(ReadDetection(*table, calibrated, "Detection.Calibrated"));
  }
  if (const json* table = Object(*detection, "Given", "Detection.Given")) {
    const double given = Number(*detection, "GivenThreshold", "Detection");
    if (!(given == given)) {
      throw InputError(kSource, "Detection.GivenThreshold", "the threshold of Detection.Given",
                       "none");
    }
    views.push_back(ReadDetection(*table, given, "Detection.Given"));
  }
  return views;
}

std::vector<RocRowView> ReadRocs(const json& rocs, const std::string& where) {
  std::vector<RocRowView> rows;
  for (const auto& [key, value] : rocs.items()) {
    const std::string at = where + "." + key;
    const json* r = Object(rocs, key, at);
    double criterion_mm = kNaN;
    try {
      criterion_mm = std::stod(key);
    } catch (const std::exception&) {
      throw InputError(kSource, at, "a criterion in mm as the key", key);
    }
    if (!r) continue;
    rows.push_back({criterion_mm, Number(*r, "Positives", at), Number(*r, "Negatives", at),
                    Number(*r, "AUC", at), Number(*r, "Jmax", at), Number(*r, "Threshold", at),
                    Number(*r, "TPR", at), Number(*r, "SPC", at), Number(*r, "FPmin", at),
                    Number(*r, "FNmax", at)});
  }
  std::sort(rows.begin(), rows.end(), [](const RocRowView& a, const RocRowView& b) {
    return a.criterion_mm < b.criterion_mm;
  });
  return rows;
}

std::vector<OverlayGroupView> ReadOverlay(const json& summary) {
  const json* overlay = Object(summary, "Overlay", "Overlay");
  if (!overlay) return {};
  std::vector<OverlayGroupView> groups;
  for (const std::string& name : Ordered(*overlay, {"Undistorted", "Distorted"}, "")) {
    const json* group = Object(*overlay, name, "Overlay." + name);
    if (!group) continue;
    OverlayGroupView view{name, {}};
    for (const std::string& estimator :
         Ordered(*group,
                 {"ProjectedOT", "ProjectedEMT", "RedundancyCorrection", "VisionCorrection",
                  "ModelBased", "Fused"},
                 "")) {
      const std::string at = "Overlay." + name + "." + estimator;
      const json* s = Object(*group, estimator, at);
      if (!s) continue;
      view.rows.push_back({estimator, Number(*s, "Samples", at), Number(*s, "Min", at),
                           Number(*s, "Mean", at), Number(*s, "SD", at), Number(*s, "RMS", at),
                           Number(*s, "Max", at)});
    }
    groups.push_back(view);
  }
  return groups;
}

EstimatorView ReadEstimators(const json& summary, const json& estimators) {
  EstimatorView view;
  if (const json* errors = Object(estimators, "ErrorRms_mm", "Estimators.ErrorRms_mm")) {
    for (const std::string& name :
         Ordered(*errors, {"none", "all", "static", "dynamic"}, "overall")) {
      const std::string at = "Estimators.ErrorRms_mm." + name;
      const json* e = Object(*errors, name, at);
      if (!e) continue;
      view.rows.push_back({name, Number(*e, "Samples", at), Number(*e, "TipToTracker", at),
                           Number(*e, "TipRedundToTracker", at),
                           Number(*e, "TipModelToTracker", at), Number(*e, "TipFusedToTracker", at),
                           Number(*e, "FusedSamples", at), Number(*e, "TipToTrackerWhereFused", at),
                           Number(*e, "TipShown", at), Number(*e, "TipFusedSigma", at)});
    }
  }
  const json* jitter = Object(estimators, "JitterHeld_mm", "Estimators.JitterHeld_mm");
  view.jitterRaw_mm = jitter ? Number(*jitter, "TipToTracker", "Estimators.JitterHeld_mm") : kNaN;
  view.jitterFused_mm =
      jitter ? Number(*jitter, "TipFusedToTracker", "Estimators.JitterHeld_mm") : kNaN;
  view.jitterPairs = jitter ? Number(*jitter, "Pairs", "Estimators.JitterHeld_mm") : kNaN;
  const json* tip = Object(summary, "TipDetection", "TipDetection");
  view.tipThreshold_mm = tip ? Number(*tip, "Threshold_mm", "TipDetection") : kNaN;
  if (tip) {
    const auto sets = tip->find("SetsTheState");
    if (sets != tip->end() && !sets->is_boolean())
      throw InputError(kSource, "TipDetection.SetsTheState", "true or false", sets->dump());
    view.tipSetsTheState = sets != tip->end() && sets->get<bool>();
  }
  const json* table = tip ? Object(*tip, "Table", "TipDetection.Table") : nullptr;
  if (table) view.tipDetection = ReadDetection(*table, view.tipThreshold_mm, "TipDetection.Table");
  return view;
}

std::vector<std::string> ReadRecordings(const json& summary) {
  std::vector<std::string> recordings;
  const auto it = summary.find("Recordings");
  if (it == summary.end() || it->is_null()) return recordings;
  if (!it->is_array()) throw InputError(kSource, "Recordings", "a list of paths", it->dump());
  for (const json& path : *it) {
    if (!path.is_string()) throw InputError(kSource, "Recordings", "paths", path.dump());
    recordings.push_back(path.get<std::string>());
  }
  return recordings;
}

}  // namespace

const std::vector<RocRowView>* SummaryView::TipRocs() const {
  for (const auto& [name, rocs] : rocsByDistrust)
    if (name == "TipDistrust_mm") return &rocs;
  return nullptr;
}

SummaryView ReadSummaryView(const json& summary) {
  if (!summary.is_object()) throw InputError(kSource, "", "a JSON object", summary.dump());
  SummaryView view;
  view.recordings = ReadRecordings(summary);
  view.samples = Number(summary, "Samples", "");
  view.calibratedThreshold = Number(summary, "DistrustThreshold", "");
  const json* detection = Object(summary, "Detection", "Detection");
  view.unknown = detection ? Number(*detection, "Unknown", "Detection") : kNaN;
  view.errorLimit_mm = detection ? Number(*detection, "ErrorLimit_mm", "Detection") : kNaN;
  view.detection = ReadDetections(summary, view.calibratedThreshold);
  if (const json* rocs = Object(summary, "ROC", "ROC")) view.rocs = ReadRocs(*rocs, "ROC");
  if (const json* byDistrust = Object(summary, "ROCByDistrust", "ROCByDistrust")) {
    for (const auto& [name, value] : byDistrust->items()) {
      const json* rocs = Object(*byDistrust, name, "ROCByDistrust." + name);
      if (rocs) view.rocsByDistrust.emplace_back(name, ReadRocs(*rocs, "ROCByDistrust." + name));
    }
  }
  view.overlay = ReadOverlay(summary);
  if (const json* estimators = Object(summary, "Estimators", "Estimators")) {
    view.estimators.push_back(ReadEstimators(summary, *estimators));
  }
  return view;
}

}  // namespace emtrust
