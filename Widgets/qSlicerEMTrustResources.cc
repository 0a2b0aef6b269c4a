#include "qSlicerEMTrustResources.h"

#include <QtGlobal>

void qSlicerEMTrustInitResources() {
  // Q_INIT_RESOURCE declares its function in the enclosing namespace: this must stay global.
  static const bool registered = [] {
    Q_INIT_RESOURCE(qSlicerEMTrustModule);
    return true;
  }();
  static_cast<void>(registered);
}
