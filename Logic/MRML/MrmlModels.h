#pragma once

class vtkMRMLScene;

namespace emtrust {

class SceneModel;

// The module's models (the panel's "Create models"), as model nodes under the output transform
// nodes so that Slicer moves them with every pose: `EMTrustShaft` (the rigid shaft behind the
// shaft sensor) under ShaftToTracker, `EMTrustTip` (the rigid tip along the tip axis) under
// TipToTracker, `EMTrustFusedTip` (the tip as the bending model fuses it, in the fused marker's
// colour) under TipFusedToTracker, `EMTrustBScanFrame` (the outline of the B-scan, of the latest
// Ultrasound frame's size, else the simulator's 820 × 616 at 0.08 mm) and `EMTrustBScan` (that
// rectangle, to show the picture on) under ImageToTracker. Shapes from Scene/SceneShapes.h (the
// simulator's transducer). Made once; calling again replaces their geometry. Transform nodes not
// made yet are made, as the scene writer will fill them.
void CreateTransducerAndFrameModels(vtkMRMLScene* scene, const SceneModel* model);

// Once both are there: `EMTrustBScan` textured with the Ultrasound volume's voxels (the volume's
// image data itself, so that each new frame shows without a copy): the B-scan in place in 3D.
void UpdateBScanTexture(vtkMRMLScene* scene);

// The B-scan frame in the colour of the state shown (OutlineStyleOf: green OK, red DISTORTED,
// yellow CORRECTED, grey UNKNOWN), as the overlay outlines it; the fused tip shown only where it
// is the measured tip's own sample's (a sample whose fused tip cannot be trusted has none).
void UpdateModelColours(vtkMRMLScene* scene, const SceneModel& model);

}  // namespace emtrust
