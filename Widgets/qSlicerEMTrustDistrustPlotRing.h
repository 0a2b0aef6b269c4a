#pragma once

#include <QColor>
#include <QImage>
#include <cstddef>
#include <deque>
#include <limits>

#include "Scene/DistrustHistory.h"

class QPainter;
class QPoint;

// The distrust plot's off-screen image (qSlicerEMTrustDistrustPlotWidget): one column per
// window/width seconds, the columns reused round as time goes on, so that a new sample costs the
// columns between it and the one before, whatever the window holds. Rows: the plot's, then a gap,
// then the state band. Not a widget: the plot composes it with its axes on paint.
class qSlicerEMTrustDistrustPlotRing {
 public:
  struct Scale {
    int width_px = 0;  // the plot's width: one column each
    int plotHeight_px = 0;
    int bandGap_px = 0;
    int bandHeight_px = 0;
    double window_s = 30.0;
    double distrustTop = 1.0;     // the value on the plot's top row
    double tipErrorTop_mm = 6.0;  // the same for the tip error
    // With a bending calibration whose tip distrust sets the state, the same for it: it is then
    // the lead series, and δ is drawn under it in grey. 0: δ leads, the tip's is not drawn.
    double tipDistrustTop_mm = 0.0;
    bool operator==(const Scale& other) const;
    bool operator!=(const Scale& other) const { return !(*this == other); }
  };
  // Further apart than this, two samples are not joined (a pause of the source).
  static constexpr double kMaxGap_s = 0.5;
  static const QColor kDistrustColour;  // the lead series: the distrust that sets the state
  static const QColor kSecondColour;    // δ, when the tip's distrust leads
  static const QColor kTipErrorColour;

  // Empty, at this scale.
  void reset(const Scale& scale);
  const Scale& scale() const { return scale_; }
  bool empty() const { return !started_; }
  // Draws `samples[from]` on, in order: each value joined to the series' value before it. An
  // UNKNOWN update without a value breaks the series; another without one (a CORRECTED
  // announcement) only colours the band, as does an update older than the newest.
  void draw(const std::deque<emtrust::DistrustSample>& samples, std::size_t from);
  // The image with its newest column on the right-hand column of a plot at `plotTopLeft`.
  void compose(QPainter& painter, const QPoint& plotTopLeft) const;

 private:
  void drawOne(QPainter& painter, const emtrust::DistrustSample& sample);
  long long columnOf(double time_s) const;
  int rowOf(double value, double top) const;
  int ringX(long long column) const;
  void advanceTo(QPainter& painter, long long column);
  void fillColumns(QPainter& painter, long long from, long long to, int top, int height,
                   const QColor& colour);
  // A series' newest known value; NaN after an UNKNOWN update, which leaves a gap.
  struct End {
    double time_s = 0.0;
    double value = std::numeric_limits<double>::quiet_NaN();
  };
  void extend(QPainter& painter, End& end, const emtrust::DistrustSample& sample, double value,
              double top, const QColor& colour);

  Scale scale_;
  QImage image_;
  double secondsPerColumn_ = 1.0;
  double origin_s_ = 0.0;  // time of column 0
  long long head_ = 0;     // column of the newest sample
  bool started_ = false;
  double newest_s_ = 0.0;  // time of the newest sample
  End distrust_;
  End tipDistrust_;
  End tipError_;
};
