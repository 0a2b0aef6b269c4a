// The module's parameter node in Slicer's real scene: written, read back exactly, saved with the
// scene and loaded again; bad values named.
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLScriptedModuleNode.h>
#include <vtkNew.h>

#include <filesystem>

#include "Core/Geometry/InputError.h"
#include "MRML/MrmlParameters.h"

namespace emtrust {
namespace {

ModuleParameters Unusual() {
  ModuleParameters parameters;
  parameters.input = ModuleParameters::Input::kUpstream;
  parameters.upstream = "192.168.1.20:18944";
  parameters.calibrationPath = "/data/EMTrust calibration.xml";
  parameters.tuning.threshold = 0.1 + 0.2;  // a number with all its digits
  parameters.tuning.rotationWeight_mmPerDeg = 2.5;
  parameters.tuning.redundancyMethod = RedundancyMethod::kRigid;
  parameters.tuning.staleLimit_s = 0.4;
  parameters.tuning.visionCorrection = false;
  return parameters;
}

void ExpectSame(const ModuleParameters& a, const ModuleParameters& b) {
  EXPECT_EQ(a.input, b.input);
  EXPECT_EQ(a.upstream, b.upstream);
  EXPECT_EQ(a.calibrationPath, b.calibrationPath);
  EXPECT_EQ(a.tuning.threshold, b.tuning.threshold);
  EXPECT_EQ(a.tuning.rotationWeight_mmPerDeg, b.tuning.rotationWeight_mmPerDeg);
  EXPECT_EQ(a.tuning.redundancyMethod, b.tuning.redundancyMethod);
  EXPECT_EQ(a.tuning.staleLimit_s, b.tuning.staleLimit_s);
  EXPECT_EQ(a.tuning.visionCorrection, b.tuning.visionCorrection);
}

TEST(MrmlParameters, OneNodePerSceneWrittenAndReadBackExactly) {
  vtkNew<vtkMRMLScene> scene;
  vtkMRMLScriptedModuleNode* node = EMTrustParameterNode(scene);
  ASSERT_TRUE(node);
  EXPECT_EQ(EMTrustParameterNode(scene), node);
  ExpectSame(ReadParameters(node), ModuleParameters{});  // nothing written: the defaults
  WriteParameters(Unusual(), node);
  ExpectSame(ReadParameters(node), Unusual());
}

TEST(MrmlParameters, SavedWithTheSceneAndLoadedAgain) {
  const std::filesystem::path url = std::filesystem::temp_directory_path() /
                                    ("emtrust_parameters_" + std::to_string(getpid()) + ".mrml");
  {
    vtkNew<vtkMRMLScene> scene;
    WriteParameters(Unusual(), EMTrustParameterNode(scene));
    scene->SetURL(url.string().c_str());
    ASSERT_TRUE(scene->Commit());
  }
  vtkNew<vtkMRMLScene> loaded;
  loaded->SetURL(url.string().c_str());
  ASSERT_TRUE(loaded->Connect());
  EXPECT_EQ(loaded->GetNumberOfNodesByClass("vtkMRMLScriptedModuleNode"), 1);
  ExpectSame(ReadParameters(EMTrustParameterNode(loaded)), Unusual());
  std::filesystem::remove(url);
}

TEST(MrmlParameters, ABadValueIsRefusedNamingTheParameter) {
  vtkNew<vtkMRMLScene> scene;
  vtkMRMLScriptedModuleNode* node = EMTrustParameterNode(scene);
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, std::string>>{{"Threshold", "-1"},
                                                        {"StaleLimit_s", "soon"},
                                                        {"RedundancyMethod", "magic"},
                                                        {"VisionCorrection", "yes"},
                                                        {"Input", "both"}}) {
    WriteParameters(ModuleParameters{}, node);
    node->SetParameter(name, value);
    try {
      ReadParameters(node);
      ADD_FAILURE() << name << "=" << value << " was accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find(value), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace emtrust
