#pragma once

#include <QScopedPointer>
#include <QWidget>
#include <cstddef>
#include <vector>

namespace emtrust {
class SceneModel;
struct DistrustSample;
}  // namespace emtrust
class qSlicerEMTrustDistrustPlotWidgetPrivate;

// The last seconds of distrust (default 30) against the threshold line, the state of each update
// as a colour band under the plot (the overlay's colours, OutlineStyleOf), and the true tip error
// on a right-hand mm axis with its limit line while the samples carry it (the simulator's
// truth). With a bending calibration whose tip distrust sets the state, that distrust leads (mm,
// its threshold the line) and δ is drawn in grey on a scale that puts its threshold on the same
// line, so that above the line is flagged for either. Time runs in seconds relative to the newest
// sample; unknown values leave gaps. Every update the scene model's history delivers is drawn: each
// new sample's segment is drawn once into an off-screen ring of columns tied to time, and a repaint
// only composes that ring with the axes (an image of their own, drawn again only when they change),
// so that the cost per sample does not grow with the window. The whole window is drawn again only
// when its scale changes (size, window, threshold, the tip-error axis).
class qSlicerEMTrustDistrustPlotWidget : public QWidget {
  Q_OBJECT
 public:
  explicit qSlicerEMTrustDistrustPlotWidget(QWidget* parent = nullptr);
  ~qSlicerEMTrustDistrustPlotWidget() override;

  // Follows the model's history from its next dispatch on (another model starts the plot over);
  // null detaches. The model must outlive the widget or be replaced first.
  void setSceneModel(emtrust::SceneModel* model);
  emtrust::SceneModel* sceneModel() const;

  // What the history observer calls: each sample in order, none skipped. A sample older than
  // the window before the newest starts the plot over (a new session's clock).
  void appendSamples(const std::vector<emtrust::DistrustSample>& samples);
  void clear();

  double timeWindow_s() const;
  void setTimeWindow_s(double window_s);
  double threshold() const;            // NaN until set: no threshold line
  double tipThreshold() const;         // NaN: δ leads
  double distrustRange() const;        // the top of δ's axis: 3 × threshold, else 1
  double tipDistrustRange_mm() const;  // the top of the tip distrust's axis when it leads, else NaN
  double tipErrorRange_mm() const;     // the top of the tip-error axis: 3 × its limit
  double tipErrorLimit_mm() const;     // DetectionTable's error limit (2 mm)
  bool showsTipError() const;          // some sample in the window carries the true tip error
  std::size_t sampleCount() const;     // samples kept: those of the window and the one before it
  // Where values are drawn, in widget pixels: the newest sample on the right-hand column, the
  // window's oldest on the left; zero at the bottom row, distrustRange() at the top row.
  QRect plotArea() const;
  QRect bandArea() const;  // the state band under the plot, as wide as the plot

  QSize minimumSizeHint() const override;
  QSize sizeHint() const override;

 public slots:
  void setThreshold(double threshold);
  // The tip distrust's threshold when it sets the state (NaN: δ leads).
  void setTipThreshold(double threshold_mm);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;

  QScopedPointer<qSlicerEMTrustDistrustPlotWidgetPrivate> d_ptr;

 private:
  Q_DECLARE_PRIVATE(qSlicerEMTrustDistrustPlotWidget)
  Q_DISABLE_COPY(qSlicerEMTrustDistrustPlotWidget)
};
