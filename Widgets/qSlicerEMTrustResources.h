#pragma once

// Registers the icons of Resources/qSlicerEMTrustModule.qrc (":/Icons/EMTrust.png", ...). The
// resources are compiled into the static emtrust_widgets library, where nothing would otherwise
// pull them into a program: the widgets that show icons call this, and a host calls it before it
// uses an icon itself (the window icon). Calls after the first do nothing.
void qSlicerEMTrustInitResources();
