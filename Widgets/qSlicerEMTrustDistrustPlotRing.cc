#include "qSlicerEMTrustDistrustPlotRing.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

#include "Vision/BScanOverlay.h"

namespace {

constexpr int kPen_px = 2;

QColor StateColour(emtrust::TrustState state) {
  const emtrust::OutlineStyle style = emtrust::OutlineStyleOf(state);
  return QColor(style.red, style.green, style.blue);
}

}  // namespace

const QColor qSlicerEMTrustDistrustPlotRing::kDistrustColour(0, 90, 200);
const QColor qSlicerEMTrustDistrustPlotRing::kSecondColour(150, 150, 160);
const QColor qSlicerEMTrustDistrustPlotRing::kTipErrorColour(235, 120, 0);

bool qSlicerEMTrustDistrustPlotRing::Scale::operator==(const Scale& other) const {
  return width_px == other.width_px && plotHeight_px == other.plotHeight_px &&
         bandGap_px == other.bandGap_px && bandHeight_px == other.bandHeight_px &&
         window_s == other.window_s && distrustTop == other.distrustTop &&
         tipErrorTop_mm == other.tipErrorTop_mm && tipDistrustTop_mm == other.tipDistrustTop_mm;
}

void qSlicerEMTrustDistrustPlotRing::reset(const Scale& scale) {
  scale_ = scale;
  const int height = scale.plotHeight_px + scale.bandGap_px + scale.bandHeight_px;
  if (image_.width() != scale.width_px || image_.height() != height) {
    image_ = QImage(scale.width_px, height, QImage::Format_ARGB32_Premultiplied);
  }
  image_.fill(Qt::transparent);
  secondsPerColumn_ = scale.window_s / scale.width_px;
  started_ = false;
}

void qSlicerEMTrustDistrustPlotRing::draw(const std::deque<emtrust::DistrustSample>& samples,
                                          std::size_t from) {
  if (from >= samples.size() || image_.isNull()) return;
  QPainter painter(&image_);
  // Every pixel drawn is opaque, and clearing needs Source: no blending anywhere.
  painter.setCompositionMode(QPainter::CompositionMode_Source);
  for (std::size_t i = from; i < samples.size(); ++i) drawOne(painter, samples[i]);
}

void qSlicerEMTrustDistrustPlotRing::drawOne(QPainter& painter,
                                             const emtrust::DistrustSample& sample) {
  const int bandTop = scale_.plotHeight_px + scale_.bandGap_px;
  const QColor state = StateColour(sample.state);
  if (!started_) {
    started_ = true;
    origin_s_ = sample.time_s;
    head_ = 0;
    newest_s_ = sample.time_s;
    distrust_ = tipDistrust_ = tipError_ = End{};
    fillColumns(painter, 0, 0, bandTop, scale_.bandHeight_px, state);
  } else if (sample.time_s < newest_s_) {  // another writer's older update: its state only
    const long long column = columnOf(sample.time_s);
    if (head_ - column < scale_.width_px) {
      fillColumns(painter, column, column, bandTop, scale_.bandHeight_px, state);
    }
    return;
  } else {
    const long long column = columnOf(sample.time_s);
    advanceTo(painter, column);
    // The update colours the band from the one before, unless the source paused in between.
    const bool joined = sample.time_s - newest_s_ <= kMaxGap_s;
    fillColumns(painter, joined ? std::min(columnOf(newest_s_) + 1, column) : column, column,
                bandTop, scale_.bandHeight_px, state);
    newest_s_ = sample.time_s;
  }
  const bool tipLeads = scale_.tipDistrustTop_mm > 0.0;
  extend(painter, distrust_, sample, sample.distrust, scale_.distrustTop,
         tipLeads ? kSecondColour : kDistrustColour);
  if (tipLeads) {
    extend(painter, tipDistrust_, sample, sample.tipDistrust_mm, scale_.tipDistrustTop_mm,
           kDistrustColour);
  }
  extend(painter, tipError_, sample, sample.tipError_mm, scale_.tipErrorTop_mm, kTipErrorColour);
}

// A segment from the series' value before when it has one not too long ago, and a dot.
void qSlicerEMTrustDistrustPlotRing::extend(QPainter& painter, End& end,
                                            const emtrust::DistrustSample& sample, double value,
                                            double top, const QColor& colour) {
  if (!std::isfinite(value)) {
    if (sample.state == emtrust::TrustState::kUnknown) end.value = value;
    return;
  }
  const long long column = columnOf(sample.time_s);
  const int x = ringX(column);
  const int y = rowOf(value, top);
  // The dot also ends a segment: a flat-capped aliased line leaves its last pixel out. It reaches
  // back, not forward: the column after the newest shows the window's oldest.
  painter.fillRect(x - kPen_px + 1, y - kPen_px / 2, kPen_px, kPen_px, colour);
  if (std::isfinite(end.value) && sample.time_s - end.time_s <= kMaxGap_s) {
    painter.setPen(QPen(colour, kPen_px, Qt::SolidLine, Qt::FlatCap));
    const int yBefore = rowOf(end.value, top);
    const int xBefore = x - static_cast<int>(column - columnOf(end.time_s));
    painter.drawLine(xBefore, yBefore, x, y);
    // A segment across the ring's seam is drawn on both sides of it; the image clips the rest.
    if (xBefore < 0) painter.drawLine(xBefore + scale_.width_px, yBefore, x + scale_.width_px, y);
  }
  end = {sample.time_s, value};
}

long long qSlicerEMTrustDistrustPlotRing::columnOf(double time_s) const {
  return static_cast<long long>(std::floor((time_s - origin_s_) / secondsPerColumn_));
}

int qSlicerEMTrustDistrustPlotRing::rowOf(double value, double top) const {
  const int bottom = scale_.plotHeight_px - 1;
  return bottom - static_cast<int>(std::lround(std::clamp(value / top, 0.0, 1.0) * bottom));
}

int qSlicerEMTrustDistrustPlotRing::ringX(long long column) const {
  const long long width = scale_.width_px;
  return static_cast<int>(((column % width) + width) % width);
}

// The columns the newest sample moves over held the oldest ones: cleared before they are reused.
void qSlicerEMTrustDistrustPlotRing::advanceTo(QPainter& painter, long long column) {
  if (column <= head_) return;
  fillColumns(painter, head_ + 1, column, 0, image_.height(), Qt::transparent);
  head_ = column;
}

void qSlicerEMTrustDistrustPlotRing::fillColumns(QPainter& painter, long long from, long long to,
                                                 int top, int height, const QColor& colour) {
  const long long width = scale_.width_px;
  const long long count = std::min(to - from + 1, width);
  if (count <= 0) return;
  const int x = ringX(from);
  const int first = static_cast<int>(std::min<long long>(count, width - x));
  painter.fillRect(x, top, first, height, colour);
  if (first < count) painter.fillRect(0, top, static_cast<int>(count) - first, height, colour);
}

void qSlicerEMTrustDistrustPlotRing::compose(QPainter& painter, const QPoint& plotTopLeft) const {
  if (!started_) return;
  const int newest = ringX(head_);
  const int older = scale_.width_px - 1 - newest;  // the columns right of the newest, oldest first
  if (older > 0) {
    painter.drawImage(plotTopLeft, image_, QRect(newest + 1, 0, older, image_.height()));
  }
  painter.drawImage(plotTopLeft + QPoint(older, 0), image_,
                    QRect(0, 0, newest + 1, image_.height()));
}
