#pragma once

#include <QString>

class QWidget;
class qSlicerAbstractCoreModule;

// What Slicer shows and holds at one moment, for a person or a test to check
// (EMTRUST_SLICER_SNAPSHOT, qSlicerEMTrustStartup):
//  - PATH: `window` as Slicer draws it (its views included), PNG;
//  - PATH.json, read from Slicer itself: `Application`, `Version`, `Revision`, the loaded
//    `Modules`, the file EMTrust's module was loaded from (`ModulePath`), EMTrust's `Input`
//    ("OpenIGTLinkIF" when running on OpenIGTLinkIF's nodes, "Client HOST:PORT" on its own client,
//    "None" when stopped) with the counts of messages it forwarded and of those stamped with their
//    own time, the `State` shown, the `Screenshot`'s size, and the scene's `Nodes`
//    (MrmlSceneReport: name -> Class, Parent, Attributes, ...).
class qSlicerEMTrustSceneReport {
 public:
  static bool WriteSnapshot(const QString& path, QWidget* window, qSlicerAbstractCoreModule* module,
                            QString* error);
};
