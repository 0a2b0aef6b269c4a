#include "qSlicerEMTrustThresholds.h"

#include <limits>

#include "Host/OnlineSession.h"
#include "qSlicerEMTrustDistrustPlotWidget.h"
#include "qSlicerEMTrustStateWidget.h"

void qSlicerEMTrustShowThresholds(const emtrust::PipelineTuning& tuning,
                                  qSlicerEMTrustStateWidget* state,
                                  qSlicerEMTrustDistrustPlotWidget* plot) {
  state->setThreshold(tuning.threshold);
  state->setTipThresholds(tuning.tipThreshold_mm, tuning.tipDistrustSetsState,
                          tuning.maxFusedSigma_mm);
  plot->setThreshold(tuning.threshold);
  plot->setTipThreshold(tuning.tipDistrustSetsState ? tuning.tipThreshold_mm
                                                    : std::numeric_limits<double>::quiet_NaN());
}
