#include "Report/HtmlTables.h"

#include <algorithm>
#include <cmath>

#include "Report/HtmlText.h"
#include "Report/PaperTables.h"

namespace emtrust::html {
namespace {

// Ours and the paper's, side by side where the page is wide enough.
std::string Pair(const std::string& ours, const std::string& paper) {
  return "<div class=\"pair\"><div class=\"block\">" + ours + "</div><div class=\"block paper\">" +
         paper + "</div></div>\n";
}

std::string Table(const std::string& head, const std::string& rows) {
  return "<table class=\"data\">\n" + head + rows + "</table>\n";
}

std::string Caption(const std::string& text) { return "<p class=\"caption\">" + text + "</p>\n"; }

// The outcome columns of Table 1, ours and the paper's.
constexpr const char* kOutcomeHead =
    "true<br>positive</th><th>false<br>positive</th><th>true<br>negative</th><th>false<br>"
    "negative</th><th>correct";

// `distrust` names the distrust flagged on, `corrected` the correction the last column shows.
std::string OurDetection(const DetectionView& table, double errorLimit_mm, const char* which,
                         const char* distrust = "δ",
                         const char* corrected = "the redundancy-based correction") {
  std::string rows;
  for (const DetectionRowView& r : table.rows) {
    rows += Row({Escape(r.distortion), Integer(r.samples), Percent(r.truePositive),
                 Percent(r.falsePositive), Percent(r.trueNegative), Percent(r.falseNegative),
                 Percent(r.correct), Fixed(r.tipRms_mm), Fixed(r.tipCorrectedRms_mm)},
                r.distortion == "overall" ? "total" : nullptr);
  }
  return "<h3>This evaluation, " + std::string(which) + " threshold " + distrust + " = " +
         Fixed(table.threshold) + "</h3>\n" +
         Table(HeaderRow({"distortion", "samples", kOutcomeHead, "tip RMS<br>raw (mm)",
                          "tip RMS<br>corrected (mm)"}),
               rows) +
         Caption("Positive: distrust above " + std::string(distrust) +
                 " (flagged); erroneous: true tip error over " + Fixed(errorLimit_mm) +
                 " mm. Shares of each row's samples. Corrected: the tip after " + corrected + ".");
}

std::string PaperDetection() {
  std::string rows;
  for (const PaperDetectionRow& r : kPaperTable1) {
    rows += Row({r.distortion, Percent(r.truePositive_percent / 100),
                 Percent(r.falsePositive_percent / 100), Percent(r.trueNegative_percent / 100),
                 Percent(r.falseNegative_percent / 100),
                 Percent((r.truePositive_percent + r.trueNegative_percent) / 100)},
                std::string(r.distortion) == "average" ? "total" : nullptr);
  }
  return "<h3>" + std::string(kPaperReference) +
         ", Table 1 (δ = " + Fixed(kPaperDetectionThreshold, 0) + ", " +
         Fixed(kPaperErrorLimit_mm, 0) + " mm)</h3>\n" +
         Table(HeaderRow({"distortion", kOutcomeHead}), rows) +
         Caption(
             "The paper's \"without\" is our \"none\"; its average is the mean of the rows, "
             "our overall pools the samples.");
}

std::string RocCells(const RocRowView& r) {
  return "<td>" + Fixed(r.auc) + "</td><td>" + Fixed(r.jMax) + "</td><td>" + Fixed(r.threshold) +
         "</td><td>" + Fixed(r.truePositiveRate) + "</td><td>" + Fixed(r.specificity) +
         "</td><td>" + Fixed(r.falsePositiveMin_mm) + "</td><td>" + Fixed(r.falseNegativeMax_mm) +
         "</td>";
}

const std::vector<std::string> kRocHead{
    "AUC", "J<sub>max</sub>",          "δ<sub>thresh</sub>",      "TPR",
    "SPC", "FP<sub>min</sub><br>(mm)", "FN<sub>max</sub><br>(mm)"};

// `title`: which distrust ranks the samples; the tip's threshold column is in mm.
std::string OurRoc(const std::vector<RocRowView>& rocs,
                   const std::string& title = "This evaluation", bool tipDistrust = false) {
  std::vector<std::string> head{"criterion", "above", "below"};
  head.insert(head.end(), kRocHead.begin(), kRocHead.end());
  if (tipDistrust) head[5] = "threshold<br>(mm)";
  std::string rows;
  for (const RocRowView& r : rocs) {
    rows += "<tr><td class=\"label\">≥ " + Criterion(r.criterion_mm) + " mm</td><td>" +
            Integer(r.positives) + "</td><td>" + Integer(r.negatives) + "</td>" + RocCells(r) +
            "</tr>\n";
  }
  return "<h3>" + title + "</h3>\n" + Table(HeaderRow(head), rows) +
         Caption(
             "Above, below: samples with a true tip error at or above the criterion, and "
             "under it. At J<sub>max</sub>: its threshold, sensitivity (TPR), specificity "
             "(SPC), the smallest error flagged wrongly (FP<sub>min</sub>) and the largest "
             "missed (FN<sub>max</sub>). – : one class only, or none such.");
}

std::string PaperRoc() {
  std::vector<std::string> head{"criterion"};
  head.insert(head.end(), kRocHead.begin(), kRocHead.end());
  std::string rows;
  for (const PaperRocRow& p : kPaperTable2) {
    const RocRowView r{p.criterion_mm,
                       0.0,
                       0.0,
                       p.auc,
                       p.jMax,
                       p.threshold,
                       p.truePositiveRate,
                       p.specificity,
                       p.falsePositiveMin_mm,
                       p.falseNegativeMax_mm};
    rows += "<tr><td class=\"label\">≥ " + Criterion(r.criterion_mm) + " mm</td>" + RocCells(r) +
            "</tr>\n";
  }
  return "<h3>" + std::string(kPaperReference) + ", Table 2</h3>\n" + Table(HeaderRow(head), rows) +
         Caption("The redundancy-based distrust on the paper's distorted measurements.");
}

std::string EstimatorName(const std::string& key) {
  if (key == "ProjectedOT") return "Projected OT";
  if (key == "ProjectedEMT") return "Projected EMT";
  if (key == "RedundancyCorrection") return "Redundancy-based correction";
  if (key == "VisionCorrection") return "Vision-based correction";
  if (key == "ModelBased") return "Bending model";
  if (key == "Fused") return "Fused";
  return Escape(key);
}

std::string OverlayRow(const std::string& estimator, const std::string& samples, double min_mm,
                       double mean_mm, double sd_mm, double rms_mm, double max_mm) {
  return Row({EstimatorName(estimator), samples, Fixed(min_mm), Fixed(mean_mm), Fixed(sd_mm),
              Fixed(rms_mm), Fixed(max_mm)});
}

const std::vector<std::string> kOverlayHead{"estimator", "samples", "min", "mean",
                                            "SD",        "RMS",     "max"};

std::string OurOverlay(const std::vector<OverlayGroupView>& groups) {
  std::string rows;
  for (const OverlayGroupView& group : groups) {
    rows += "<tr class=\"group\"><td colspan=\"7\">" + Escape(group.name) + " (mm)</td></tr>\n";
    for (const OverlayRowView& r : group.rows) {
      rows += OverlayRow(r.estimator, Integer(r.samples), r.min_mm, r.mean_mm, r.sd_mm, r.rms_mm,
                         r.max_mm);
    }
  }
  return "<h3>This evaluation</h3>\n" + Table(HeaderRow(kOverlayHead), rows) +
         Caption(
             "Distance in the image plane, in mm at the marker's depth (eq. 10–11), from the "
             "segmented reference marker to each estimator's projected tip body marker.");
}

template <std::size_t N>
std::string PaperOverlayGroup(const char* name, int samples,
                              const std::array<PaperOverlayRow, N>& rows) {
  std::string html =
      "<tr class=\"group\"><td colspan=\"7\">" + std::string(name) + " (mm)</td></tr>\n";
  for (const PaperOverlayRow& r : rows) {
    html +=
        OverlayRow(r.estimator, Integer(samples), r.min_mm, r.mean_mm, r.sd_mm, r.rms_mm, r.max_mm);
  }
  return html;
}

std::string PaperOverlay() {
  return "<h3>" + std::string(kPaperReference) + ", Table 3</h3>\n" +
         Table(HeaderRow(kOverlayHead),
               PaperOverlayGroup("Undistorted", kPaperOverlayUndistortedSamples,
                                 kPaperTable3Undistorted) +
                   PaperOverlayGroup("Distorted", kPaperOverlayDistortedSamples,
                                     kPaperTable3Distorted)) +
         Caption("The paper's distortion here: a steel rod of 10 mm diameter near the transducer.");
}

}  // namespace

// Where the tip's own distrust sets the state, its table leads, beside the paper's, and δ's
// follows it: the page says first what decides what a user is shown.
std::string DetectionTables(const SummaryView& s) {
  if (s.detection.empty()) return "";
  const std::string delta = OurDetection(s.detection.front(), s.errorLimit_mm, "calibrated");
  std::string html;
  if (s.TipLeads() && !s.estimators.front().tipDetection.rows.empty()) {
    html = Pair(OurDetection(s.estimators.front().tipDetection, s.errorLimit_mm,
                             "the tip's own distrust, which sets the state, at its",
                             "TipDistrust_mm", "the fusion (where its fused tip is given)"),
                PaperDetection()) +
           delta;
  } else {
    html = Pair(delta, PaperDetection());
  }
  if (s.detection.size() > 1) html += OurDetection(s.detection[1], s.errorLimit_mm, "given");
  return html;
}

std::string RocTables(const SummaryView& s) {
  if (s.rocs.empty()) return "";
  const std::vector<RocRowView>* tip = s.TipRocs();
  if (!s.TipLeads() || tip == nullptr || tip->empty()) return Pair(OurRoc(s.rocs), PaperRoc());
  return Pair(OurRoc(*tip, "This evaluation, the tip's own distrust (it sets the state)", true),
              PaperRoc()) +
         OurRoc(s.rocs, "This evaluation, δ (the paper's distrust)");
}

std::string DistrustComparison(const SummaryView& s) {
  if (s.rocsByDistrust.empty()) return "";
  std::vector<double> criteria;
  for (const auto& [name, rocs] : s.rocsByDistrust) {
    for (const RocRowView& r : rocs) {
      if (std::find(criteria.begin(), criteria.end(), r.criterion_mm) == criteria.end())
        criteria.push_back(r.criterion_mm);
    }
  }
  std::sort(criteria.begin(), criteria.end());
  std::string head = "<tr><th rowspan=\"2\">criterion</th>", sub = "<tr>";
  for (const auto& [name, rocs] : s.rocsByDistrust) {
    head += "<th colspan=\"2\">" + Escape(name) + "</th>";
    sub += "<th>AUC</th><th>J<sub>max</sub></th>";
  }
  std::string rows;
  for (const double criterion : criteria) {
    // The best of each figure over the distrusts is set in bold.
    const auto value = [&](const std::vector<RocRowView>& rocs, bool auc) {
      for (const RocRowView& r : rocs) {
        if (r.criterion_mm == criterion) return auc ? r.auc : r.jMax;
      }
      return std::nan("");
    };
    double bestAuc = -1.0, bestJ = -1.0;
    for (const auto& [name, rocs] : s.rocsByDistrust) {
      bestAuc = std::max(bestAuc, std::isfinite(value(rocs, true)) ? value(rocs, true) : -1.0);
      bestJ = std::max(bestJ, std::isfinite(value(rocs, false)) ? value(rocs, false) : -1.0);
    }
    rows += "<tr><td class=\"label\">≥ " + Criterion(criterion) + " mm</td>";
    for (const auto& [name, rocs] : s.rocsByDistrust) {
      for (const bool auc : {true, false}) {
        const double v = value(rocs, auc);
        const bool best = std::isfinite(v) && v == (auc ? bestAuc : bestJ);
        rows += best ? "<td><b>" + Fixed(v) + "</b></td>" : "<td>" + Fixed(v) + "</td>";
      }
    }
    rows += "</tr>\n";
  }
  return "<h3>Distrusts compared</h3>\n" + Table(head + "</tr>\n" + sub + "</tr>\n", rows) +
         Caption(
             "The ROC of each distrust the project computes, on the same samples; the best "
             "AUC and J<sub>max</sub> per criterion in bold. Higher is better.");
}

std::string EstimatorTables(const SummaryView& s) {
  if (s.estimators.empty()) return "";
  const EstimatorView& e = s.estimators.front();
  std::string rows;
  for (const EstimatorRowView& r : e.rows) {
    rows += Row({Escape(r.distortion), Integer(r.samples), Fixed(r.raw_mm), Fixed(r.redundancy_mm),
                 Fixed(r.model_mm), Fixed(r.fused_mm), Integer(r.fusedSamples),
                 Fixed(r.rawWhereFused_mm), Fixed(r.shown_mm), Fixed(r.fusedSigma_mm)},
                r.distortion == "overall" ? "total" : nullptr);
  }
  std::string html =
      "<h3>Tip position error of every estimate, RMS (mm)</h3>\n" +
      Table(HeaderRow({"distortion", "samples", "raw EM", "redundancy", "bending model", "fused",
                       "fused<br>samples", "raw EM<br>there", "tip<br>shown", "fused σ<br>stated"}),
            rows) +
      Caption(
          "Each EM sample's tip against the truth: raw, corrected by redundancy (eq. 3–4), "
          "the reachable pose nearest the raw one from the shaft's optical pose, and the "
          "fused tip where it is given (some estimate fits the model and its σ is within the "
          "limit), with the raw tip on those same samples, and the tip a user is shown (the "
          "fused one where CORRECTED, else the raw one). The last column is no error: the RMS "
          "of the 1-σ the fused tip states for itself (TipFusedSigma_mm), beside the RMS it "
          "achieves." +
          (std::isfinite(e.jitterFused_mm)
               ? " Frame-to-frame jitter while held: raw " + Fixed(e.jitterRaw_mm) + " mm, fused " +
                     Fixed(e.jitterFused_mm) + " mm (" + Integer(e.jitterPairs) +
                     " pairs of samples)."
               : std::string()));
  // Where it sets the state, Table 1 already leads with it.
  if (!e.tipDetection.rows.empty() && !s.TipLeads()) {
    html += OurDetection(e.tipDetection, s.errorLimit_mm, "the tip's own distrust at its",
                         "TipDistrust_mm", "the fusion");
  }
  return html;
}

std::string OverlayTables(const SummaryView& s) {
  return s.overlay.empty() ? "" : Pair(OurOverlay(s.overlay), PaperOverlay());
}

}  // namespace emtrust::html
