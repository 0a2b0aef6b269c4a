#pragma once

#include <string>

#include "Host/OnlineSession.h"

class vtkMRMLScene;
class vtkMRMLScriptedModuleNode;

namespace emtrust {

// What the module's panel sets, kept in the scene's parameter node so that it is saved with the
// scene and comes back with it (ARCHITECTURE §3, Logic/MRML).
struct ModuleParameters {
  enum class Input {
    kNodes,     // the transform and volume nodes OpenIGTLinkIF makes (MrmlNodeInput)
    kUpstream,  // the module's own OpenIGTLink client to `upstream`
  };
  Input input = Input::kNodes;
  std::string upstream = "127.0.0.1:18944";  // HOST:PORT of a PlusServer or `emtrust devices`
  std::string calibrationPath;               // the PLUS configuration with the calibration
  PipelineTuning tuning;                     // threshold 0: the calibration's
};

const char* ToString(ModuleParameters::Input input);  // "nodes", "upstream"

// The scene's parameter node of EMTrust (a vtkMRMLScriptedModuleNode whose module name is
// "EMTrust", the singleton Slicer's modules use), made when it is not there yet.
vtkMRMLScriptedModuleNode* EMTrustParameterNode(vtkMRMLScene* scene);

// Parameters by name: Input, Upstream, CalibrationPath, Threshold, RotationWeight_mmPerDeg,
// RedundancyMethod, StaleLimit_s, VisionCorrection. Numbers are written so that they read back
// exactly.
void WriteParameters(const ModuleParameters& parameters, vtkMRMLScriptedModuleNode* node);
// Absent parameters keep their defaults. Throws InputError naming the node and the parameter for
// a value that is not what it should be ("Threshold: expected a number of at least 0, got x").
ModuleParameters ReadParameters(vtkMRMLScriptedModuleNode* node);

}  // namespace emtrust
