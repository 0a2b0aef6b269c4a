#pragma once

#include "qSlicerEMTrustModuleExport.h"
#include "qSlicerLoadableModule.h"

class qSlicerEMTrustModulePrivate;

// EMTrust in Slicer's module list (category IGT): the factory of its logic and panel. Built only
// with a Slicer build tree (Slicer_DIR) and SlicerOpenIGTLink.
class Q_SLICER_QTMODULES_EMTRUST_EXPORT qSlicerEMTrustModule : public qSlicerLoadableModule {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID "org.slicer.modules.loadable.qSlicerLoadableModule/1.0");
  Q_INTERFACES(qSlicerLoadableModule);

 public:
  typedef qSlicerLoadableModule Superclass;
  explicit qSlicerEMTrustModule(QObject* parent = nullptr);
  ~qSlicerEMTrustModule() override;

  qSlicerGetTitleMacro(QTMODULE_TITLE);

  QString helpText() const override;
  QString acknowledgementText() const override;
  QStringList contributors() const override;
  QIcon icon() const override;
  QStringList categories() const override;
  QStringList dependencies() const override;

 protected:
  void setup() override;
  qSlicerAbstractModuleRepresentation* createWidgetRepresentation() override;
  vtkMRMLAbstractLogic* createLogic() override;

  QScopedPointer<qSlicerEMTrustModulePrivate> d_ptr;

 private:
  Q_DECLARE_PRIVATE(qSlicerEMTrustModule)
  Q_DISABLE_COPY(qSlicerEMTrustModule)
};
