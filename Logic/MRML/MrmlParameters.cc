#include "MRML/MrmlParameters.h"

#include <vtkMRMLScene.h>
#include <vtkMRMLScriptedModuleNode.h>
#include <vtkNew.h>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/MatrixText.h"

namespace emtrust {

namespace {

constexpr const char* kModuleName = "EMTrust";

// The parameter's value as a number within [minimum, ∞); nullopt when absent.
std::optional<double> Number(vtkMRMLScriptedModuleNode* node, const char* name, double minimum) {
  const std::string text = node->GetParameter(name);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  if (!ParseNumber(text, &value) || !(value >= minimum)) {
    throw InputError(std::string("parameter node ") + node->GetName(), name,
                     "a number of at least " + FormatNumber(minimum), text);
  }
  return value;
}

std::optional<bool> Flag(vtkMRMLScriptedModuleNode* node, const char* name) {
  const std::string text = node->GetParameter(name);
  if (text.empty()) return std::nullopt;
  if (text == "true" || text == "false") return text == "true";
  throw InputError(std::string("parameter node ") + node->GetName(), name, "true or false", text);
}

void ReadInput(vtkMRMLScriptedModuleNode* node, ModuleParameters* parameters) {
  const std::string text = node->GetParameter("Input");
  if (text.empty()) return;
  if (text == "nodes" || text == "upstream") {
    parameters->input =
        text == "nodes" ? ModuleParameters::Input::kNodes : ModuleParameters::Input::kUpstream;
    return;
  }
  throw InputError(std::string("parameter node ") + node->GetName(), "Input", "nodes or upstream",
                   text);
}

void ReadRedundancy(vtkMRMLScriptedModuleNode* node, PipelineTuning* tuning) {
  const std::string text = node->GetParameter("RedundancyMethod");
  if (text.empty() || ParseRedundancyMethod(text.c_str(), &tuning->redundancyMethod)) return;
  throw InputError(std::string("parameter node ") + node->GetName(), "RedundancyMethod",
                   "a redundancy method", text);
}

}  // namespace

const char* ToString(ModuleParameters::Input input) {
  return input == ModuleParameters::Input::kUpstream ? "upstream" : "nodes";
}

vtkMRMLScriptedModuleNode* EMTrustParameterNode(vtkMRMLScene* scene) {
  const int count = scene->GetNumberOfNodesByClass("vtkMRMLScriptedModuleNode");
  for (int i = 0; i < count; ++i) {
    auto* node = vtkMRMLScriptedModuleNode::SafeDownCast(
        scene->GetNthNodeByClass(i, "vtkMRMLScriptedModuleNode"));
    if (node && node->GetModuleName() && std::string(node->GetModuleName()) == kModuleName) {
      return node;
    }
  }
  vtkNew<vtkMRMLScriptedModuleNode> node;
  node->SetModuleName(kModuleName);
  node->SetName("EMTrust");
  node->SetSingletonTag(kModuleName);
  return vtkMRMLScriptedModuleNode::SafeDownCast(scene->AddNode(node));
}

void WriteParameters(const ModuleParameters& parameters, vtkMRMLScriptedModuleNode* node) {
  const int wasModifying = node->StartModify();
  node->SetParameter("Input", ToString(parameters.input));
  node->SetParameter("Upstream", parameters.upstream);
  node->SetParameter("CalibrationPath", parameters.calibrationPath);
  const PipelineTuning& tuning = parameters.tuning;
  node->SetParameter("Threshold", FormatNumber(tuning.threshold));
  node->SetParameter("RotationWeight_mmPerDeg", FormatNumber(tuning.rotationWeight_mmPerDeg));
  node->SetParameter("RedundancyMethod", ToString(tuning.redundancyMethod));
  node->SetParameter("StaleLimit_s", FormatNumber(tuning.staleLimit_s));
  node->SetParameter("VisionCorrection", tuning.visionCorrection ? "true" : "false");
  node->EndModify(wasModifying);
}

ModuleParameters ReadParameters(vtkMRMLScriptedModuleNode* node) {
  ModuleParameters parameters;
  ReadInput(node, &parameters);
  if (const std::string upstream = node->GetParameter("Upstream"); !upstream.empty()) {
    parameters.upstream = upstream;
  }
  parameters.calibrationPath = node->GetParameter("CalibrationPath");
  PipelineTuning& tuning = parameters.tuning;
  tuning.threshold = Number(node, "Threshold", 0.0).value_or(tuning.threshold);
  tuning.rotationWeight_mmPerDeg =
      Number(node, "RotationWeight_mmPerDeg", 0.0).value_or(tuning.rotationWeight_mmPerDeg);
  ReadRedundancy(node, &tuning);
  tuning.staleLimit_s = Number(node, "StaleLimit_s", 0.0).value_or(tuning.staleLimit_s);
  tuning.visionCorrection = Flag(node, "VisionCorrection").value_or(tuning.visionCorrection);
  return parameters;
}

}  // namespace emtrust
