#pragma once

#include <QScopedPointer>
#include <QWidget>

#include "Host/OnlineSession.h"

class qSlicerEMTrustConnectionWidgetPrivate;

// Where the session's messages come from and where its results go: the upstream (a PlusServer
// or `emtrust devices` at host and port, or the built-in simulator with a scenario and seed) with
// Connect and Disconnect; the link's state, connection count and last error, and each upstream
// stream's messages, rate and age, read from the session's status() a few times a second; the
// downstream server, as `emtrust run --listen` serves it, so that Slicer's OpenIGTLinkIF can
// connect to the application. What the session refuses (an unknown scenario, a port that cannot
// be bound) is shown in the panel.
class qSlicerEMTrustConnectionWidget : public QWidget {
  Q_OBJECT
 public:
  static constexpr int kRefreshInterval_ms = 333;

  explicit qSlicerEMTrustConnectionWidget(QWidget* parent = nullptr);
  ~qSlicerEMTrustConnectionWidget() override;

  // The session must outlive the widget or be replaced first; null detaches (controls disabled).
  void setSession(emtrust::OnlineSession* session);
  emtrust::OnlineSession* session() const;

  // The upstream the form describes, and the form set from one (the host's command line); the
  // form edits the first server, the device set's others (a video port) are kept as set.
  emtrust::UpstreamSpec upstream() const;
  void setUpstream(const emtrust::UpstreamSpec& upstream);

 public slots:
  void connectUpstream();  // OnlineSession::Connect(upstream())
  void disconnectUpstream();
  void refreshStatus();

 signals:
  // After a Connect or Disconnect the session accepted (the host may clear its plot).
  void upstreamChanged();

 protected:
  QScopedPointer<qSlicerEMTrustConnectionWidgetPrivate> d_ptr;

 private:
  Q_DECLARE_PRIVATE(qSlicerEMTrustConnectionWidget)
  Q_DISABLE_COPY(qSlicerEMTrustConnectionWidget)
};
