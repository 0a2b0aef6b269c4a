#pragma once

#include <nlohmann/json.hpp>

class vtkMRMLScene;

namespace emtrust {

// What is in an MRML scene, as JSON, for a person or a test to read: one entry per node, keyed
// by its name (a name met again is keyed "name (ID)"), with its `Class`, `ID`, `Parent` (the
// name of its parent transform node, or null) and `Attributes` (every attribute, EMTrust's
// `EMTrust.*` and OpenIGTLinkIF's among them). Volumes add `Dimensions`, `Spacing` and
// `IJKToRAS` (row-major); linear transforms `MatrixToParent`.
nlohmann::json SceneNodesReport(vtkMRMLScene* scene);

}  // namespace emtrust
