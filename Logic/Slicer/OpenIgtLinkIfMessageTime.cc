#include "OpenIgtLinkIfMessageTime.h"

#include <igtlioDevice.h>
#include <vtkMRMLIGTLConnectorNode.h>
#include <vtkMRMLScene.h>

namespace emtrust {

std::optional<double> OpenIgtLinkIfMessageTime(vtkMRMLNode* node) {
  vtkMRMLScene* scene = node ? node->GetScene() : nullptr;
  if (!scene || !node->GetID()) return std::nullopt;
  const char* connectorClass = "vtkMRMLIGTLConnectorNode";
  const int connectors = scene->GetNumberOfNodesByClass(connectorClass);
  for (int i = 0; i < connectors; ++i) {
    auto* connector =
        vtkMRMLIGTLConnectorNode::SafeDownCast(scene->GetNthNodeByClass(i, connectorClass));
    if (!connector) continue;
    auto* device =
        static_cast<igtlioDevice*>(connector->GetDeviceFromIncomingMRMLNode(node->GetID()));
    // A device made from a message has its stamp; 0 is a device no message has filled yet.
    if (device && device->GetTimestamp() > 0.0) return device->GetTimestamp();
  }
  return std::nullopt;
}

}  // namespace emtrust
