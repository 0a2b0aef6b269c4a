#pragma once

#include <QScopedPointer>
#include <QWidget>

#include "Host/OnlineSession.h"

class qSlicerEMTrustSettingsWidgetPrivate;

// What of the running pipeline a user may change: the distrust threshold, the rotation weight,
// the redundancy method, the stale limit, the vision-based correction. It shows the session's
// tuning() and applies each edit at once through OnlineSession::Apply, changing only the field
// edited; tuningApplied tells the host (which passes the threshold on to the state indicator and
// the plot). Without a session the controls show the defaults, disabled.
class qSlicerEMTrustSettingsWidget : public QWidget {
  Q_OBJECT
 public:
  explicit qSlicerEMTrustSettingsWidget(QWidget* parent = nullptr);
  ~qSlicerEMTrustSettingsWidget() override;

  // The session must outlive the widget or be replaced first; null detaches.
  void setSession(emtrust::OnlineSession* session);
  emtrust::OnlineSession* session() const;

 public slots:
  // Shows the session's tuning again (after a calibration was loaded, say).
  void refresh();

 signals:
  void tuningApplied(const emtrust::PipelineTuning& tuning);

 protected:
  QScopedPointer<qSlicerEMTrustSettingsWidgetPrivate> d_ptr;

 private:
  Q_DECLARE_PRIVATE(qSlicerEMTrustSettingsWidget)
  Q_DISABLE_COPY(qSlicerEMTrustSettingsWidget)
};

Q_DECLARE_METATYPE(emtrust::PipelineTuning)
