#pragma once

class qSlicerEMTrustDistrustPlotWidget;
class qSlicerEMTrustStateWidget;

namespace emtrust {
struct PipelineTuning;
}  // namespace emtrust

// Gives the trust panel and the distrust plot the session's thresholds: δ's, and with a bending
// calibration the tip distrust's, which leads both where it sets the state, with the fused
// tip's σ limit. EMTrustHost and the Slicer module call it on start and on every new tuning.
void qSlicerEMTrustShowThresholds(const emtrust::PipelineTuning& tuning,
                                  qSlicerEMTrustStateWidget* state,
                                  qSlicerEMTrustDistrustPlotWidget* plot);
