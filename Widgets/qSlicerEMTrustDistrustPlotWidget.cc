#include "qSlicerEMTrustDistrustPlotWidget.h"

#include <QEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "Core/Tracking/DetectionStatistics.h"
#include "Scene/SceneModel.h"
#include "qSlicerEMTrustDistrustPlotRing.h"

namespace {

using Ring = qSlicerEMTrustDistrustPlotRing;

// Margins around the plot, in pixels: the axes' numbers left and right, the legend on top, the
// state band and the time axis under it.
constexpr int kLeft_px = 50;
constexpr int kRightWithAxis_px = 50;
constexpr int kRightPlain_px = 22;
constexpr int kTop_px = 22;
constexpr int kBandGap_px = 3;
constexpr int kBand_px = 12;
constexpr int kBottom_px = kBandGap_px + kBand_px + 20;
constexpr int kValueTicks = 6;

const QColor kThresholdColour(200, 0, 160);
const QColor kGrid(228, 228, 228);
const QColor kInk(70, 70, 70);

// A tick step of 1, 2 or 5 × 10^k s giving at most about six ticks over the window.
double TimeStep_s(double window_s) {
  double step = std::pow(10.0, std::floor(std::log10(window_s / 6.0)));
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    if (window_s / (factor * step) <= 6.0) return factor * step;
  }
  return 10.0 * step;
}

QString Tick(double value) { return QString::number(value, 'g', 3); }

// The top of a value axis: kValueTicks round steps (1, 2, 2.5 or 5 × 10^k) reaching at least
// 2.5 × `reference` (the threshold, the error limit), so that the ticks read as round numbers
// and what goes beyond the reference has room.
double AxisTop(double reference) {
  const double wanted = 2.5 * reference / kValueTicks;
  const double decade = std::pow(10.0, std::floor(std::log10(wanted)));
  for (const double factor : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (factor * decade >= wanted * (1.0 - 1e-12)) return kValueTicks * factor * decade;
  }
  return kValueTicks * 10.0 * decade;
}

}  // namespace

class qSlicerEMTrustDistrustPlotWidgetPrivate {
 public:
  explicit qSlicerEMTrustDistrustPlotWidgetPrivate(qSlicerEMTrustDistrustPlotWidget& object)
      : q(object) {}

  Ring::Scale wantedScale() const;
  QRect plotArea() const;
  bool rescale();       // draws the whole window again when the scale changed
  std::size_t prune();  // returns how many samples it dropped
  int rowOf(double value, double top) const;
  int xOfAge(double age_s) const;
  const QImage& background();  // all but the ring, drawn again only when it changes
  void paintGrid(QPainter& painter) const;
  void paintLimits(QPainter& painter) const;
  void paintLabels(QPainter& painter) const;

  qSlicerEMTrustDistrustPlotWidget& q;
  emtrust::SceneModel* model = nullptr;
  int observer = 0;
  double window_s = 30.0;
  double threshold = std::numeric_limits<double>::quiet_NaN();
  double tipThreshold_mm = std::numeric_limits<double>::quiet_NaN();
  bool tipLeads() const { return tipThreshold_mm > 0.0; }
  // The lead series' threshold and axis top: the tip distrust's when it leads, else δ's.
  double leadThreshold() const { return tipLeads() ? tipThreshold_mm : threshold; }
  double tipErrorLimit_mm = emtrust::DetectionTable().errorLimit_mm();
  std::deque<emtrust::DistrustSample> samples;  // arrival order
  double newest_s = -std::numeric_limits<double>::infinity();
  std::size_t tipErrors = 0;  // samples kept that carry the true tip error
  Ring ring;
  QImage backgroundImage;
  bool backgroundDrawn = false;
};

Ring::Scale qSlicerEMTrustDistrustPlotWidgetPrivate::wantedScale() const {
  const QRect area = plotArea();
  Ring::Scale scale;
  scale.width_px = area.width();
  scale.plotHeight_px = area.height();
  scale.bandGap_px = kBandGap_px;
  scale.bandHeight_px = kBand_px;
  scale.window_s = window_s;
  scale.distrustTop = threshold > 0.0 ? AxisTop(threshold) : 1.0;
  scale.tipErrorTop_mm = AxisTop(tipErrorLimit_mm);
  if (tipLeads()) {
    scale.tipDistrustTop_mm = AxisTop(tipThreshold_mm);
    // δ's threshold on the tip's threshold line.
    if (threshold > 0.0) scale.distrustTop = scale.tipDistrustTop_mm * threshold / tipThreshold_mm;
  }
  return scale;
}

QRect qSlicerEMTrustDistrustPlotWidgetPrivate::plotArea() const {
  const int right = tipErrors > 0 ? kRightWithAxis_px : kRightPlain_px;
  return QRect(kLeft_px, kTop_px, std::max(2, q.width() - kLeft_px - right),
               std::max(2, q.height() - kTop_px - kBottom_px));
}

bool qSlicerEMTrustDistrustPlotWidgetPrivate::rescale() {
  const Ring::Scale scale = wantedScale();
  if (scale == ring.scale()) return false;
  backgroundDrawn = false;
  ring.reset(scale);
  ring.draw(samples, 0);
  return true;
}

// Keeps the samples of the window and the one before it, which the window's first segment
// starts from.
std::size_t qSlicerEMTrustDistrustPlotWidgetPrivate::prune() {
  std::size_t dropped = 0;
  while (samples.size() > 1 && samples[1].time_s < newest_s - window_s) {
    if (std::isfinite(samples.front().tipError_mm)) --tipErrors;
    samples.pop_front();
    ++dropped;
  }
  return dropped;
}

int qSlicerEMTrustDistrustPlotWidgetPrivate::rowOf(double value, double top) const {
  const QRect area = plotArea();
  const int bottom = area.height() - 1;
  return area.top() + bottom -
         static_cast<int>(std::lround(std::clamp(value / top, 0.0, 1.0) * bottom));
}

int qSlicerEMTrustDistrustPlotWidgetPrivate::xOfAge(double age_s) const {
  const QRect area = plotArea();
  return area.right() - static_cast<int>(std::lround(age_s / window_s * area.width()));
}

const QImage& qSlicerEMTrustDistrustPlotWidgetPrivate::background() {
  const qreal ratio = q.devicePixelRatioF();
  const QSize size = q.size() * ratio;
  if (backgroundDrawn && backgroundImage.size() == size) return backgroundImage;
  backgroundImage = QImage(size, QImage::Format_ARGB32_Premultiplied);
  backgroundImage.setDevicePixelRatio(ratio);
  backgroundImage.fill(q.palette().window().color());
  QPainter painter(&backgroundImage);
  paintGrid(painter);
  paintLimits(painter);
  paintLabels(painter);
  backgroundDrawn = true;
  return backgroundImage;
}

void qSlicerEMTrustDistrustPlotWidgetPrivate::paintGrid(QPainter& painter) const {
  const QRect area = plotArea();
  painter.fillRect(area, Qt::white);
  painter.fillRect(q.bandArea(), Qt::white);
  painter.setPen(kGrid);
  for (int k = 1; k < kValueTicks; ++k) {
    const int y = rowOf(k * 1.0 / kValueTicks, 1.0);
    painter.drawLine(area.left(), y, area.right(), y);
  }
  const double step_s = TimeStep_s(window_s);
  for (double age_s = step_s; age_s < window_s - 1e-9; age_s += step_s) {
    const int x = xOfAge(age_s);
    painter.drawLine(x, area.top(), x, area.bottom());
  }
}

// Both axes reach three times their limit, so that the threshold and the tip-error limit share a
// row: above it the distrust flags a sample, and the tip is off by more than the limit. The
// limit is dashed over the threshold, so both show.
void qSlicerEMTrustDistrustPlotWidgetPrivate::paintLimits(QPainter& painter) const {
  const QRect area = plotArea();
  if (leadThreshold() > 0.0) {
    painter.setPen(QPen(kThresholdColour, 1));
    const int y = tipLeads() ? rowOf(tipThreshold_mm, ring.scale().tipDistrustTop_mm)
                             : rowOf(threshold, ring.scale().distrustTop);
    painter.drawLine(area.left(), y, area.right(), y);
  }
  if (tipErrors > 0) {
    QPen dashed(Ring::kTipErrorColour, 1, Qt::CustomDashLine, Qt::FlatCap);
    dashed.setDashPattern({6.0, 6.0});
    painter.setPen(dashed);
    const int y = rowOf(tipErrorLimit_mm, ring.scale().tipErrorTop_mm);
    painter.drawLine(area.left(), y, area.right(), y);
  }
}

void qSlicerEMTrustDistrustPlotWidgetPrivate::paintLabels(QPainter& painter) const {
  const QRect area = plotArea();
  const QRect band = q.bandArea();
  const int textHeight = painter.fontMetrics().height();
  painter.setPen(kInk);
  painter.drawRect(area.adjusted(-1, -1, 0, 0));
  for (int k = 0; k <= kValueTicks; ++k) {
    const double fraction = k * 1.0 / kValueTicks;
    const int y = rowOf(fraction, 1.0);
    const QRect left(0, y - textHeight / 2, kLeft_px - 6, textHeight);
    painter.setPen(Ring::kDistrustColour);
    painter.drawText(
        left, Qt::AlignRight | Qt::AlignVCenter,
        Tick(fraction * (tipLeads() ? ring.scale().tipDistrustTop_mm : ring.scale().distrustTop)));
    if (tipErrors > 0) {
      const QRect right(area.right() + 6, y - textHeight / 2, kRightWithAxis_px - 6, textHeight);
      painter.setPen(Ring::kTipErrorColour);
      painter.drawText(right, Qt::AlignLeft | Qt::AlignVCenter,
                       Tick(fraction * ring.scale().tipErrorTop_mm));
    }
  }
  painter.setPen(kInk);
  const double step_s = TimeStep_s(window_s);
  for (double age_s = 0.0; age_s < window_s + 1e-9; age_s += step_s) {
    const QRect label(xOfAge(age_s) - 30, band.bottom() + 2, 60, textHeight);
    const QString text = age_s == 0.0 ? qSlicerEMTrustDistrustPlotWidget::tr("0 s")
                                      : QString::fromUtf8("−%1").arg(Tick(age_s));
    painter.drawText(label, Qt::AlignHCenter | Qt::AlignTop, text);
  }
  // The legend from the left, one entry after the other: the lead series, its threshold, and
  // δ in grey when the tip distrust leads; the true tip error on the right.
  const QRect legend(area.left(), 0, area.width(), kTop_px - 2);
  int left = legend.left();
  const auto put = [&](const QString& text, const QColor& colour) {
    painter.setPen(colour);
    painter.drawText(QRect(left, legend.top(), legend.right() - left, legend.height()),
                     Qt::AlignLeft | Qt::AlignVCenter, text);
    left += painter.fontMetrics().horizontalAdvance(text) + 14;
  };
  using Widget = qSlicerEMTrustDistrustPlotWidget;
  put(tipLeads() ? Widget::tr("tip distrust (mm)") : Widget::tr("distrust"), Ring::kDistrustColour);
  if (tipLeads()) {
    put(Widget::tr("threshold %1 mm").arg(tipThreshold_mm, 0, 'f', 2), kThresholdColour);
    put(threshold > 0.0 ? Widget::tr("δ (threshold %1 on the same line)").arg(threshold, 0, 'f', 2)
                        : Widget::tr("δ"),
        Ring::kSecondColour);
  } else if (threshold > 0.0) {
    put(Widget::tr("threshold %1").arg(threshold, 0, 'f', 2), kThresholdColour);
  }
  if (tipErrors > 0) {
    painter.setPen(Ring::kTipErrorColour);
    painter.drawText(legend, Qt::AlignRight | Qt::AlignVCenter,
                     qSlicerEMTrustDistrustPlotWidget::tr("true tip error (mm), limit %1 mm")
                         .arg(Tick(tipErrorLimit_mm)));
  }
  if (ring.empty()) {
    painter.setPen(kInk);
    painter.drawText(area, Qt::AlignCenter, qSlicerEMTrustDistrustPlotWidget::tr("no samples yet"));
  }
}

qSlicerEMTrustDistrustPlotWidget::qSlicerEMTrustDistrustPlotWidget(QWidget* parent)
    : QWidget(parent), d_ptr(new qSlicerEMTrustDistrustPlotWidgetPrivate(*this)) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

qSlicerEMTrustDistrustPlotWidget::~qSlicerEMTrustDistrustPlotWidget() { setSceneModel(nullptr); }

void qSlicerEMTrustDistrustPlotWidget::setSceneModel(emtrust::SceneModel* model) {
  Q_D(qSlicerEMTrustDistrustPlotWidget);
  if (d->model) d->model->Unobserve(d->observer);
  if (d->model != model) clear();
  d->model = model;
  if (model) {
    d->observer = model->ObserveHistory(
        [this](const std::vector<emtrust::DistrustSample>& samples) { appendSamples(samples); });
  }
}

emtrust::SceneModel* qSlicerEMTrustDistrustPlotWidget::sceneModel() const {
  Q_D(const qSlicerEMTrustDistrustPlotWidget);
  return d->model;
}

void qSlicerEMTrustDistrustPlotWidget::appendSamples(
    const std::vector<emtrust::DistrustSample>& samples) {
  Q_D(qSlicerEMTrustDistrustPlotWidget);
  if (samples.empty()) return;
  if (d->ring.empty()) d->backgroundDrawn = false;  // it says there are no samples yet
  std::size_t from = d->samples.size();
  for (const emtrust::DistrustSample& sample : samples) {
    if (sample.time_s < d->newest_s - d->window_s) {  // a new clock: start over
      d->samples.clear();
      d->tipErrors = 0;
      d->newest_s = -std::numeric_limits<double>::infinity();
      d->ring.reset(d->ring.scale());
      from = 0;
    }
    d->samples.push_back(sample);
    d->newest_s = std::max(d->newest_s, sample.time_s);
    if (std::isfinite(sample.tipError_mm)) ++d->tipErrors;
  }
  const std::size_t pruned = d->prune();
  from -= std::min(from, pruned);
  // A first tip error brings its axis and narrows the plot (the last one gone, the axis goes):
  // then all of the window is drawn again.
  if (!d->rescale()) d->ring.draw(d->samples, from);
  update();
}

void qSlicerEMTrustDistrustPlotWidget::clear() {
  Q_D(qSlicerEMTrustDistrustPlotWidget);
  d->samples.clear();
  d->tipErrors = 0;
  d->newest_s = -std::numeric_limits<double>::infinity();
  if (!d->rescale()) d->ring.reset(d->ring.scale());
  d->backgroundDrawn = false;
  update();
}

double qSlicerEMTrustDistrustPlotWidget::timeWindow_s() const {
  Q_D(const qSlicerEMTrustDistrustPlotWidget);
  return d->window_s;
}

void qSlicerEMTrustDistrustPlotWidget::setTimeWindow_s(double window_s) {
  Q_D(qSlicerEMTrustDistrustPlotWidget);
  if (!(window_s > 0.0)) return;
  d->window_s = window_s;
  d->prune();
  d->rescale();
  update();
}

double qSlicerEMTrustDistrustPlotWidget::tipThreshold() const {
  Q_D(const qSlicerEMTrustDistrustPlotWidget);
  return d->tipThreshold_mm;
}

void qSlicerEMTrustDistrustPlotWidget::setTipThreshold(double threshold_mm) {
  Q_D(qSlicerEMTrustDistrustPlotWidget);
  d->tipThreshold_mm = threshold_mm;
  d->backgroundDrawn = false;
  d->rescale();
  update();
}

double qSlicerEMTrustDistrustPlotWidget::threshold() const {
  Q_D(const qSlicerEMTrustDistrustPlotWidget);
  return d->threshold;
}

void qSlicerEMTrustDistrustPlotWidget::setThreshold(double threshold) {
  Q_D(qSlicerEMTrustDistrustPlotWidget);
  d->threshold = threshold;
  d->backgroundDrawn = false;
  d->rescale();
  update();
}

double qSlicerEMTrustDistrustPlotWidget::distrustRange() const {
  Q_D(const qSlicerEMTrustDistrustPlotWidget);
  return d->wantedScale().distrustTop;
}

double qSlicerEMTrustDistrustPlotWidget::tipDistrustRange_mm() const {
  Q_D(const qSlicerEMTrustDistrustPlotWidget);
  return d->tipLeads() ? d->wantedScale().tipDistrustTop_mm
                       : std::numeric_limits<double>::quiet_NaN();
}

double qSlicerEMTrustDistrustPlotWidget::tipErrorRange_mm() const {
  Q_D(const qSlicerEMTrustDistrustPlotWidget);
  return d->wantedScale().tipErrorTop_mm;
}

double qSlicerEMTrustDistrustPlotWidget::tipErrorLimit_mm() const {
  Q_D(const qSlicerEMTrustDistrustPlotWidget);
  return d->tipErrorLimit_mm;
}

bool qSlicerEMTrustDistrustPlotWidget::showsTipError() const {
  Q_D(const qSlicerEMTrustDistrustPlotWidget);
  return d->tipErrors > 0;
}

std::size_t qSlicerEMTrustDistrustPlotWidget::sampleCount() const {
  Q_D(const qSlicerEMTrustDistrustPlotWidget);
  return d->samples.size();
}

QRect qSlicerEMTrustDistrustPlotWidget::plotArea() const {
  Q_D(const qSlicerEMTrustDistrustPlotWidget);
  return d->plotArea();
}

QRect qSlicerEMTrustDistrustPlotWidget::bandArea() const {
  const QRect area = plotArea();
  return QRect(area.left(), area.bottom() + 1 + kBandGap_px, area.width(), kBand_px);
}

QSize qSlicerEMTrustDistrustPlotWidget::minimumSizeHint() const {
  return QSize(kLeft_px + kRightWithAxis_px + 120, kTop_px + kBottom_px + 60);
}

QSize qSlicerEMTrustDistrustPlotWidget::sizeHint() const { return QSize(640, 240); }

void qSlicerEMTrustDistrustPlotWidget::paintEvent(QPaintEvent*) {
  Q_D(qSlicerEMTrustDistrustPlotWidget);
  QPainter painter(this);
  painter.drawImage(0, 0, d->background());
  d->ring.compose(painter, d->plotArea().topLeft());
}

void qSlicerEMTrustDistrustPlotWidget::resizeEvent(QResizeEvent* event) {
  Q_D(qSlicerEMTrustDistrustPlotWidget);
  QWidget::resizeEvent(event);
  d->rescale();
}

void qSlicerEMTrustDistrustPlotWidget::changeEvent(QEvent* event) {
  Q_D(qSlicerEMTrustDistrustPlotWidget);
  if (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange) {
    d->backgroundDrawn = false;
  }
  QWidget::changeEvent(event);
}
