# Logic/MRML: the scene model on Slicer's MRML (the scene writer, the input that observes the
# nodes OpenIGTLinkIF makes, the parameter node, the models, the module's core, the scene's
# report); needs only Slicer's MRML core.
find_package(nlohmann_json 3 REQUIRED)
emtrust_add_library(emtrust_mrml
  SOURCES
    MrmlModels.cc
    MrmlModuleCore.cc
    MrmlNodeInput.cc
    MrmlParameters.cc
    MrmlSceneReport.cc
    MrmlSceneWriter.cc
  DEPENDS emtrust_scene emtrust_host MRMLCore nlohmann_json::nlohmann_json)
# MRML's headers are not ours to keep warning-free.
target_include_directories(emtrust_mrml SYSTEM PUBLIC ${SlicerMRMLCore_INCLUDE_DIRS})
