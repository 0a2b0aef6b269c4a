#include "qSlicerEMTrustStateWidget.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "Pipeline/OnlinePipeline.h"
#include "Scene/SceneModel.h"
#include "Vision/BScanOverlay.h"
#include "ui_qSlicerEMTrustStateWidget.h"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

QString Number(double value, const char* unit = "") {
  if (!std::isfinite(value)) return QString::fromUtf8("–");
  return QString::number(value, 'f', 2) + QString::fromUtf8(unit);
}

}  // namespace

class qSlicerEMTrustStateWidgetPrivate : public Ui_qSlicerEMTrustStateWidget {
 public:
  explicit qSlicerEMTrustStateWidgetPrivate(qSlicerEMTrustStateWidget& object) : q(object) {}

  void observe(emtrust::SceneModel* newModel);
  void read(const emtrust::SceneNode& node);
  void show();
  void placeRows();
  QString sentence() const;
  bool tipSetsState() const { return std::isfinite(tipThreshold_mm) && tipDistrustSetsState; }

  qSlicerEMTrustStateWidget& q;
  emtrust::SceneModel* model = nullptr;
  std::vector<int> observers;
  emtrust::TrustState state = emtrust::TrustState::kUnknown;
  QString reason;
  double distrust = kNaN;
  double translation_mm = kNaN;
  double rotation_deg = kNaN;
  double tipDistrust_mm = kNaN;  // with a bending calibration
  double fusedSigma_mm = kNaN;
  double threshold = kNaN;
  double tipThreshold_mm = kNaN;
  bool tipDistrustSetsState = false;
  double maxFusedSigma_mm = kNaN;
};

void qSlicerEMTrustStateWidgetPrivate::observe(emtrust::SceneModel* newModel) {
  if (model) {
    for (const int id : observers) model->Unobserve(id);
  }
  observers.clear();
  model = newModel;
  state = emtrust::TrustState::kUnknown;
  reason.clear();
  distrust = translation_mm = rotation_deg = tipDistrust_mm = fusedSigma_mm = kNaN;
  if (model) {
    for (const char* name :
         {emtrust::scene::kStatus, emtrust::outputs::kDistrust,
          emtrust::outputs::kDistrustTranslation, emtrust::outputs::kDistrustRotation,
          emtrust::outputs::kTipDistrust, emtrust::outputs::kTipFusedSigma}) {
      if (const auto node = model->Node(name)) read(*node);
      observers.push_back(model->Observe(name, [this](const emtrust::SceneNode& node) {
        read(node);
        show();
      }));
    }
  }
  show();
}

void qSlicerEMTrustStateWidgetPrivate::read(const emtrust::SceneNode& node) {
  if (node.kind == emtrust::NodeKind::kStatus) {
    state = node.state;
    reason = QString::fromStdString(node.reason);
  } else if (node.name == emtrust::outputs::kDistrust) {
    distrust = node.value;
  } else if (node.name == emtrust::outputs::kDistrustTranslation) {
    translation_mm = node.value;
  } else if (node.name == emtrust::outputs::kDistrustRotation) {
    rotation_deg = node.value;
  } else if (node.name == emtrust::outputs::kTipDistrust) {
    tipDistrust_mm = node.value;
  } else if (node.name == emtrust::outputs::kTipFusedSigma) {
    fusedSigma_mm = node.value;
  }
}

// The distrust that sets the state first, in large type, the other under it: with a bending
// calibration whose tip distrust sets the state, the tip's rows (its distrust and threshold,
// the fused tip's σ and its limit), then δ's; otherwise δ's, and the tip's after it.
void qSlicerEMTrustStateWidgetPrivate::placeRows() {
  QLabel* const tipRow[] = {tipDistrustCaption, tipDistrustLabel, tipThresholdCaption,
                            tipThresholdLabel};
  QLabel* const sigmaRow[] = {fusedSigmaCaption, fusedSigmaLabel, sigmaLimitCaption,
                              sigmaLimitLabel};
  QLabel* const deltaRow[] = {distrustCaption, distrustLabel, thresholdCaption, thresholdLabel};
  QLabel* const partsRow[] = {translationCaption, translationLabel, rotationCaption, rotationLabel};
  const bool tipFirst = tipSetsState();
  QLabel* const* const order[] = {tipFirst ? tipRow : deltaRow, tipFirst ? sigmaRow : partsRow,
                                  tipFirst ? deltaRow : tipRow, tipFirst ? partsRow : sigmaRow};
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      valuesLayout->removeWidget(order[row][column]);
      valuesLayout->addWidget(order[row][column], row, column);
    }
  }
  auto setSize = [](QLabel* label, int points, bool bold) {
    QFont font = label->font();
    font.setPointSize(points);
    font.setBold(bold);
    label->setFont(font);
  };
  setSize(tipDistrustLabel, tipFirst ? 14 : 12, tipFirst);
  setSize(tipThresholdLabel, tipFirst ? 14 : 12, false);
  setSize(distrustLabel, tipFirst ? 12 : 16, !tipFirst);
  setSize(thresholdLabel, tipFirst ? 12 : 16, false);
  distrustCaption->setText(tipFirst ? qSlicerEMTrustStateWidget::tr("Shaft δ")
                                    : qSlicerEMTrustStateWidget::tr("Distrust"));
}

QString qSlicerEMTrustStateWidgetPrivate::sentence() const {
  switch (state) {
    case emtrust::TrustState::kOk:
      return qSlicerEMTrustStateWidget::tr(
          "The EM sensors agree with the optical tracker: the tip is trusted.");
    case emtrust::TrustState::kDistorted:
      // With a bending calibration the raw tip is shown: nothing could vouch for a correction.
      if (std::isfinite(tipThreshold_mm)) {
        return qSlicerEMTrustStateWidget::tr(
            "The tip's pose is in error and no correction can be trusted: the tip shown is the "
            "measured one.");
      }
      return qSlicerEMTrustStateWidget::tr(
          "The EM field is distorted: the tip shown is corrected by the shaft sensor.");
    case emtrust::TrustState::kCorrected:
      // With a bending calibration every flagged sample is corrected by the fused tip.
      if (std::isfinite(fusedSigma_mm)) {
        return qSlicerEMTrustStateWidget::tr(
            "The tip's pose is off the poses it can reach: the tip shown is fused from the "
            "shaft's optical pose through the bending model, to within its σ.");
      }
      return qSlicerEMTrustStateWidget::tr(
          "The EM field is distorted: the tip shown is corrected from the laparoscope image.");
    case emtrust::TrustState::kUnknown:
      break;
  }
  return qSlicerEMTrustStateWidget::tr(
      "Trust cannot be judged: a needed stream is missing or stale.");
}

void qSlicerEMTrustStateWidgetPrivate::show() {
  const emtrust::OutlineStyle style = emtrust::OutlineStyleOf(state);
  QPalette palette = stateFrame->palette();
  palette.setColor(QPalette::Window, QColor(style.red, style.green, style.blue));
  palette.setColor(QPalette::WindowText, Qt::black);
  stateFrame->setPalette(palette);
  stateLabel->setText(QString::fromUtf8(emtrust::ToString(state)));
  sentenceLabel->setText(sentence());
  reasonLabel->setText(reason);
  reasonLabel->setVisible(!reason.isEmpty());
  const bool current = state != emtrust::TrustState::kUnknown;
  distrustLabel->setText(Number(current ? distrust : kNaN));
  translationLabel->setText(Number(current ? translation_mm : kNaN, " mm"));
  rotationLabel->setText(Number(current ? rotation_deg : kNaN, "°"));
  // The tip's rows only where a bending calibration gives its distrust.
  const bool tip = std::isfinite(tipDistrust_mm) || std::isfinite(tipThreshold_mm);
  for (QLabel* label :
       {tipDistrustCaption, tipDistrustLabel, tipThresholdCaption, tipThresholdLabel,
        fusedSigmaCaption, fusedSigmaLabel, sigmaLimitCaption, sigmaLimitLabel}) {
    label->setVisible(tip);
  }
  tipDistrustLabel->setText(Number(current ? tipDistrust_mm : kNaN, " mm"));
  tipThresholdLabel->setText(Number(tipThreshold_mm, " mm"));
  fusedSigmaLabel->setText(Number(current ? fusedSigma_mm : kNaN, " mm"));
  sigmaLimitLabel->setText(Number(maxFusedSigma_mm, " mm"));
  thresholdLabel->setText(Number(threshold));
}

qSlicerEMTrustStateWidget::qSlicerEMTrustStateWidget(QWidget* parent)
    : QWidget(parent), d_ptr(new qSlicerEMTrustStateWidgetPrivate(*this)) {
  Q_D(qSlicerEMTrustStateWidget);
  d->setupUi(this);
  d->show();
}

qSlicerEMTrustStateWidget::~qSlicerEMTrustStateWidget() { setSceneModel(nullptr); }

void qSlicerEMTrustStateWidget::setSceneModel(emtrust::SceneModel* model) {
  Q_D(qSlicerEMTrustStateWidget);
  d->observe(model);
}

emtrust::SceneModel* qSlicerEMTrustStateWidget::sceneModel() const {
  Q_D(const qSlicerEMTrustStateWidget);
  return d->model;
}

double qSlicerEMTrustStateWidget::threshold() const {
  Q_D(const qSlicerEMTrustStateWidget);
  return d->threshold;
}

void qSlicerEMTrustStateWidget::setThreshold(double threshold) {
  Q_D(qSlicerEMTrustStateWidget);
  d->threshold = threshold;
  d->show();
}

void qSlicerEMTrustStateWidget::setTipThresholds(double threshold_mm, bool setsState,
                                                 double maxFusedSigma_mm) {
  Q_D(qSlicerEMTrustStateWidget);
  d->tipThreshold_mm = threshold_mm;
  d->tipDistrustSetsState = setsState;
  d->maxFusedSigma_mm = maxFusedSigma_mm;
  d->placeRows();
  d->show();
}
