#include "MRML/MrmlModels.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLModelDisplayNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScalarVolumeNode.h>
#include <vtkMRMLScene.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <string>
#include <vector>

#include "Pipeline/OnlinePipeline.h"
#include "Scene/SceneModel.h"
#include "Scene/SceneShapes.h"
#include "Scene/SceneStyle.h"
#include "Scene/SlicerNodes.h"
#include "Vision/BScanOverlay.h"

namespace emtrust {

namespace {

constexpr const char* kShaftModel = "EMTrustShaft";
constexpr const char* kTipModel = "EMTrustTip";
constexpr const char* kFrameModel = "EMTrustBScanFrame";
constexpr const char* kFusedTipModel = "EMTrustFusedTip";
constexpr const char* kBScanModel = "EMTrustBScan";
constexpr int kTubeSides = 16;

// A tube of the transducer's diameter from `from` to `to` (the frame's coordinates).
vtkNew<vtkPolyData> Tube(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius_mm) {
  const Eigen::Vector3d centre[2] = {from, to};
  std::vector<Eigen::Vector3d> ring;
  std::vector<Eigen::Vector3d> normals;
  TubeSurface(centre, 2, radius_mm, kTubeSides, &ring, &normals);
  vtkNew<vtkPoints> points;
  for (const Eigen::Vector3d& p : ring) points->InsertNextPoint(p.x(), p.y(), p.z());
  vtkNew<vtkCellArray> quads;
  for (int k = 0; k < kTubeSides; ++k) {
    const vtkIdType next = (k + 1) % kTubeSides;
    const vtkIdType quad[4] = {k, next, kTubeSides + next, kTubeSides + k};
    quads->InsertNextCell(4, quad);
  }
  vtkNew<vtkPolyData> tube;
  tube->SetPoints(points);
  tube->SetPolys(quads);
  return tube;
}

vtkNew<vtkPolyData> Outline(const Box& rectangle) {
  const std::vector<Eigen::Vector3d> ends = OutlineSegments(rectangle, false, 0.0);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (std::size_t i = 0; i + 1 < ends.size(); i += 2) {
    const vtkIdType a = points->InsertNextPoint(ends[i].x(), ends[i].y(), ends[i].z());
    const vtkIdType b = points->InsertNextPoint(ends[i + 1].x(), ends[i + 1].y(), ends[i + 1].z());
    const vtkIdType segment[2] = {a, b};
    lines->InsertNextCell(2, segment);
  }
  vtkNew<vtkPolyData> outline;
  outline->SetPoints(points);
  outline->SetLines(lines);
  return outline;
}

// The B-scan's rectangle as one quad whose texture coordinates put the image's first voxel at
// (0, 0): textured with the Ultrasound volume's voxels, it is the picture in place.
vtkNew<vtkPolyData> TexturedRectangle(const Box& rectangle) {
  const Eigen::Vector3d& a = rectangle.min_mm;
  const Eigen::Vector3d& c = rectangle.max_mm;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(a.x(), a.y(), 0.0);
  points->InsertNextPoint(c.x(), a.y(), 0.0);
  points->InsertNextPoint(c.x(), c.y(), 0.0);
  points->InsertNextPoint(a.x(), c.y(), 0.0);
  vtkNew<vtkFloatArray> texture;
  texture->SetName("TextureCoordinates");
  texture->SetNumberOfComponents(2);
  const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const float* corner : uv) texture->InsertNextTuple(corner);
  vtkNew<vtkCellArray> quad;
  const vtkIdType corners[4] = {0, 1, 2, 3};
  quad->InsertNextCell(4, corners);
  vtkNew<vtkPolyData> plane;
  plane->SetPoints(points);
  plane->SetPolys(quad);
  plane->GetPointData()->SetTCoords(texture);
  return plane;
}

// The output transform node of `name`, made as the scene writer makes its own when it is not
// there yet (with the attribute that says it is EMTrust's, so the writer fills it).
vtkMRMLLinearTransformNode* OutputTransform(vtkMRMLScene* scene, const char* name) {
  if (auto* found = vtkMRMLLinearTransformNode::SafeDownCast(
          scene->GetFirstNode(name, "vtkMRMLLinearTransformNode"))) {
    return found;
  }
  vtkNew<vtkMRMLLinearTransformNode> made;
  made->SetName(name);
  made->SetAttribute((std::string(kSlicerAttributePrefix) + "Origin").c_str(), "output");
  scene->AddNode(made);
  return made;
}

void PlaceModel(vtkMRMLScene* scene, const char* name, vtkPolyData* shape, const char* parent) {
  auto* model = vtkMRMLModelNode::SafeDownCast(scene->GetFirstNode(name, "vtkMRMLModelNode"));
  if (!model) {
    vtkNew<vtkMRMLModelNode> made;
    made->SetName(name);
    scene->AddNode(made);
    made->CreateDefaultDisplayNodes();
    model = made;
  }
  model->SetAndObservePolyData(shape);
  model->SetAndObserveTransformNodeID(OutputTransform(scene, parent)->GetID());
}

vtkMRMLModelDisplayNode* DisplayOf(vtkMRMLScene* scene, const char* name) {
  auto* model = vtkMRMLModelNode::SafeDownCast(scene->GetFirstNode(name, "vtkMRMLModelNode"));
  return model ? model->GetModelDisplayNode() : nullptr;
}

SceneColour FusedMarkerColour() {
  for (const TipMarkerStyle& style : TipMarkerStyles()) {
    if (std::string(style.node) == outputs::kTipFusedToTracker) return style.colour;
  }
  return {};
}

Box BScanRectangle(const SceneModel* model) {
  const std::optional<SceneNode> bscan = model ? model->Node(outputs::kUltrasound) : std::nullopt;
  if (bscan && bscan->image) {
    return ImageRectangle(bscan->image->width, bscan->image->height, bscan->image->spacing_mm);
  }
  return ImageRectangle(820, 616, Eigen::Vector3d(0.08, 0.08, 1.0));
}

}  // namespace

void CreateTransducerAndFrameModels(vtkMRMLScene* scene, const SceneModel* model) {
  const TransducerShape shape;
  const double radius_mm = 0.5 * shape.diameter_mm;
  PlaceModel(scene, kShaftModel,
             Tube(shape.shaftAxisPoint_mm - shape.shaftLength_mm * shape.shaftAxisDirection,
                  shape.shaftAxisPoint_mm, radius_mm),
             outputs::kShaftToTracker);
  PlaceModel(scene, kTipModel,
             Tube(shape.tipAxisBase_mm,
                  shape.tipAxisBase_mm + shape.tipLength_mm * shape.tipAxisDirection, radius_mm),
             outputs::kTipToTracker);
  // The fused tip as a thinner tube of the fused marker's colour, shown only while it is the
  // current sample's (UpdateModelColours).
  PlaceModel(
      scene, kFusedTipModel,
      Tube(shape.tipAxisBase_mm, shape.tipAxisBase_mm + shape.tipLength_mm * shape.tipAxisDirection,
           0.6 * radius_mm),
      outputs::kTipFusedToTracker);
  if (vtkMRMLModelDisplayNode* display = DisplayOf(scene, kFusedTipModel)) {
    const SceneColour colour = FusedMarkerColour();
    display->SetColor(colour.red / 255.0, colour.green / 255.0, colour.blue / 255.0);
    display->SetVisibility(false);
  }
  PlaceModel(scene, kFrameModel, Outline(BScanRectangle(model)), outputs::kImageToTracker);
  PlaceModel(scene, kBScanModel, TexturedRectangle(BScanRectangle(model)),
             outputs::kImageToTracker);
  if (vtkMRMLModelDisplayNode* display = DisplayOf(scene, kFrameModel)) display->SetLineWidth(3);
}

void UpdateBScanTexture(vtkMRMLScene* scene) {
  auto* plane =
      vtkMRMLModelNode::SafeDownCast(scene->GetFirstNode(kBScanModel, "vtkMRMLModelNode"));
  vtkMRMLModelDisplayNode* display = plane ? plane->GetModelDisplayNode() : nullptr;
  if (!display || display->GetTextureImageDataConnection()) return;
  auto* bscan = vtkMRMLScalarVolumeNode::SafeDownCast(
      scene->GetFirstNode(outputs::kUltrasound, "vtkMRMLScalarVolumeNode"));
  if (!bscan || !bscan->GetImageData()) return;
  display->SetTextureImageDataConnection(bscan->GetImageDataConnection());
  display->SetBackfaceCulling(0);
  display->SetAmbient(1.0);  // the picture as it is, whatever the light
  display->SetDiffuse(0.0);
}

void UpdateModelColours(vtkMRMLScene* scene, const SceneModel& model) {
  if (vtkMRMLModelDisplayNode* display = DisplayOf(scene, kFusedTipModel)) {
    const std::optional<SceneNode> fused = model.Node(outputs::kTipFusedToTracker);
    const std::optional<SceneNode> tip = model.Node(outputs::kTipToTracker);
    const bool shown = fused && tip && MarkerShown(fused->time_s, tip->time_s, kSameSample_s);
    if (display->GetVisibility() != int(shown)) display->SetVisibility(shown);
  }
  vtkMRMLModelDisplayNode* display = DisplayOf(scene, kFrameModel);
  if (!display) return;
  const std::optional<SceneNode> status = model.Node(scene::kStatus);
  const OutlineStyle style = OutlineStyleOf(status ? status->state : TrustState::kUnknown);
  display->SetColor(style.red / 255.0, style.green / 255.0, style.blue / 255.0);
}

}  // namespace emtrust
