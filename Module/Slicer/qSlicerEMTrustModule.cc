#include "qSlicerEMTrustModule.h"

#include "qSlicerEMTrustModuleWidget.h"
#include "qSlicerEMTrustStartup.h"
#include "vtkSlicerEMTrustLogic.h"

class qSlicerEMTrustModulePrivate {};

qSlicerEMTrustModule::qSlicerEMTrustModule(QObject* parent)
    : Superclass(parent), d_ptr(new qSlicerEMTrustModulePrivate) {}

qSlicerEMTrustModule::~qSlicerEMTrustModule() = default;

QString qSlicerEMTrustModule::helpText() const {
  return "Detects and corrects electromagnetic tracking errors of a laparoscopic ultrasound "
         "transducer: a second EM sensor on the rigid shaft, also seen by the optical tracker, "
         "gives every EM sample a distrust value; the tip is corrected by redundancy and by "
         "the laparoscope video, and the B-scan is shown framed green (OK), red (DISTORTED), "
         "yellow (CORRECTED) or grey (UNKNOWN). Input: the transform and image nodes "
         "OpenIGTLinkIF makes from a PlusServer (ShaftBodyToTracker, EmBodyToTracker, "
         "ShaftToEmTracker, TipToEmTracker, Image_Image, Video_Video), or the module's own "
         "OpenIGTLink client. Output: ShaftToTracker, TipToTracker, TipRedundToTracker, "
         "TipVisionToTracker, ImageToTracker, the Ultrasound and Overlay volumes and the "
         "EMTrustStatus text node, with EMTrust.* attributes.";
}

QString qSlicerEMTrustModule::acknowledgementText() const {
  return "The method of M. Feuerstein, T. Reichl, J. Vogel, J. Traub and N. Navab: "
         "Magneto-optical tracking of flexible laparoscopic ultrasound: model-based online "
         "detection and correction of magnetic tracking errors. Computer Aided Surgery (2008).";
}

QStringList qSlicerEMTrustModule::contributors() const { return {"EMTrust contributors"}; }

QIcon qSlicerEMTrustModule::icon() const { return QIcon(":/Icons/EMTrust.png"); }

QStringList qSlicerEMTrustModule::categories() const { return {"IGT"}; }

// Its logic reads the message time stamps of OpenIGTLinkIF's connectors (OpenIgtLinkIfMessageTime).
QStringList qSlicerEMTrustModule::dependencies() const { return {"OpenIGTLinkIF"}; }

void qSlicerEMTrustModule::setup() {
  this->Superclass::setup();
  // Start-up work asked for by environment variables (scripts/slicer-demo.sh, the tests).
  qSlicerEMTrustStartup::InstallFromEnvironment(this);
}

qSlicerAbstractModuleRepresentation* qSlicerEMTrustModule::createWidgetRepresentation() {
  return new qSlicerEMTrustModuleWidget;
}

vtkMRMLAbstractLogic* qSlicerEMTrustModule::createLogic() { return vtkSlicerEMTrustLogic::New(); }
