#include "qSlicerEMTrustSettingsWidget.h"

#include <exception>
#include <functional>

#include "ui_qSlicerEMTrustSettingsWidget.h"

class qSlicerEMTrustSettingsWidgetPrivate : public Ui_qSlicerEMTrustSettingsWidget {
 public:
  explicit qSlicerEMTrustSettingsWidgetPrivate(qSlicerEMTrustSettingsWidget& object) : q(object) {}

  void show(const emtrust::PipelineTuning& tuning);
  // Applies the session's tuning with one field changed by `edit`.
  void apply(const std::function<void(emtrust::PipelineTuning&)>& edit);

  qSlicerEMTrustSettingsWidget& q;
  emtrust::OnlineSession* session = nullptr;
};

void qSlicerEMTrustSettingsWidgetPrivate::show(const emtrust::PipelineTuning& tuning) {
  const QSignalBlocker blockThreshold(thresholdSpinBox);
  const QSignalBlocker blockWeight(rotationWeightSpinBox);
  const QSignalBlocker blockMethod(redundancyMethodComboBox);
  const QSignalBlocker blockStale(staleLimitSpinBox);
  const QSignalBlocker blockVision(visionCorrectionCheckBox);
  const QSignalBlocker blockTip(tipThresholdSpinBox);
  const QSignalBlocker blockSigma(maxFusedSigmaSpinBox);
  thresholdSpinBox->setValue(tuning.threshold);
  rotationWeightSpinBox->setValue(tuning.rotationWeight_mmPerDeg);
  redundancyMethodComboBox->setCurrentIndex(
      redundancyMethodComboBox->findData(static_cast<int>(tuning.redundancyMethod)));
  staleLimitSpinBox->setValue(tuning.staleLimit_s);
  visionCorrectionCheckBox->setChecked(tuning.visionCorrection);
  // The tip's settings only with a bending calibration.
  for (QWidget* widget :
       {static_cast<QWidget*>(tipThresholdCaption), static_cast<QWidget*>(tipThresholdSpinBox),
        static_cast<QWidget*>(maxFusedSigmaCaption), static_cast<QWidget*>(maxFusedSigmaSpinBox)}) {
    widget->setEnabled(tuning.hasTip());
  }
  if (tuning.hasTip()) tipThresholdSpinBox->setValue(tuning.tipThreshold_mm);
  maxFusedSigmaSpinBox->setValue(tuning.maxFusedSigma_mm);
}

void qSlicerEMTrustSettingsWidgetPrivate::apply(
    const std::function<void(emtrust::PipelineTuning&)>& edit) {
  if (!session) return;
  emtrust::PipelineTuning tuning = session->tuning();
  edit(tuning);
  try {
    session->Apply(tuning);
    errorLabel->clear();
  } catch (const std::exception& error) {
    errorLabel->setText(QString::fromStdString(error.what()));
  }
  tuning = session->tuning();
  show(tuning);
  emit q.tuningApplied(tuning);
}

qSlicerEMTrustSettingsWidget::qSlicerEMTrustSettingsWidget(QWidget* parent)
    : QWidget(parent), d_ptr(new qSlicerEMTrustSettingsWidgetPrivate(*this)) {
  Q_D(qSlicerEMTrustSettingsWidget);
  qRegisterMetaType<emtrust::PipelineTuning>();
  d->setupUi(this);
  for (const auto method : {emtrust::RedundancyMethod::kPaper, emtrust::RedundancyMethod::kRigid}) {
    d->redundancyMethodComboBox->addItem(QString::fromUtf8(emtrust::ToString(method)),
                                         static_cast<int>(method));
  }
  using Tuning = emtrust::PipelineTuning;
  connect(d->thresholdSpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          [d](double value) { d->apply([value](Tuning& t) { t.threshold = value; }); });
  connect(
      d->rotationWeightSpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
      [d](double value) { d->apply([value](Tuning& t) { t.rotationWeight_mmPerDeg = value; }); });
  connect(d->redundancyMethodComboBox, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [d](int index) {
            const auto method = static_cast<emtrust::RedundancyMethod>(
                d->redundancyMethodComboBox->itemData(index).toInt());
            d->apply([method](Tuning& t) { t.redundancyMethod = method; });
          });
  connect(d->staleLimitSpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          [d](double value) { d->apply([value](Tuning& t) { t.staleLimit_s = value; }); });
  connect(d->visionCorrectionCheckBox, &QCheckBox::toggled, this,
          [d](bool on) { d->apply([on](Tuning& t) { t.visionCorrection = on; }); });
  connect(d->tipThresholdSpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          [d](double value) { d->apply([value](Tuning& t) { t.tipThreshold_mm = value; }); });
  connect(d->maxFusedSigmaSpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          [d](double value) { d->apply([value](Tuning& t) { t.maxFusedSigma_mm = value; }); });
  setSession(nullptr);
}

qSlicerEMTrustSettingsWidget::~qSlicerEMTrustSettingsWidget() = default;

void qSlicerEMTrustSettingsWidget::setSession(emtrust::OnlineSession* session) {
  Q_D(qSlicerEMTrustSettingsWidget);
  d->session = session;
  d->errorLabel->clear();
  setEnabled(session != nullptr);
  refresh();
}

emtrust::OnlineSession* qSlicerEMTrustSettingsWidget::session() const {
  Q_D(const qSlicerEMTrustSettingsWidget);
  return d->session;
}

void qSlicerEMTrustSettingsWidget::refresh() {
  Q_D(qSlicerEMTrustSettingsWidget);
  d->show(d->session ? d->session->tuning() : emtrust::PipelineTuning{});
}
