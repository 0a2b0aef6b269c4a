#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace emtrust::testing {

// One transform as Slicer's reader loads it: a vtkMRMLSequenceNode of linear transform nodes,
// its items in index order.
struct SlicerTransformSequence {
  std::string nodeName;                   // the sequence node's name in the scene
  std::vector<std::string> indexValues;   // the frames' timestamps as Slicer prints them
  std::vector<Eigen::Matrix4d> matrices;  // each data node's matrix to parent
};

// What Slicer v5.2.2's vtkMRMLLinearTransformSequenceStorageNode::ReadSequenceFileTransforms,
// the reader behind the Sequences module's "Add data", loads from a PLUS sequence file into a new
// scene: one sequence per transform, keyed by its "Sequences.Source" attribute (the field's name
// without "Transform", e.g. "ProbeToTracker"). `nrrd` picks Slicer's NRRD_SEQUENCE_FILE parsing,
// as Slicer does for .igs.nrrd.
struct SlicerLoadedSequences {
  int createdNodes = 0;        // what ReadSequenceFileTransforms returned
  int sceneSequenceNodes = 0;  // vtkMRMLSequenceNode's in the scene afterwards
  std::map<std::string, SlicerTransformSequence> bySource;
};

SlicerLoadedSequences ReadWithSlicer(const std::string& path, bool nrrd);

}  // namespace emtrust::testing
