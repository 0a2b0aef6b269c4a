#pragma once

#include <optional>

class vtkMRMLNode;

namespace emtrust {

// The time stamp (seconds, as the sender stamped it) of the OpenIGTLink message the real
// OpenIGTLinkIF last updated `node` from, or nullopt when no connector of the node's scene has
// it as an incoming node. OpenIGTLinkIF keeps the stamp on the connector's device for the node
// (igtlioDevice::GetTimestamp), not on the node; it applies a message to the node and fires the
// node's events in the same pass of its timer, so that the stamp read from an observer of the
// node is that node's message's (MrmlNodeInput::MessageTime).
std::optional<double> OpenIgtLinkIfMessageTime(vtkMRMLNode* node);

}  // namespace emtrust
