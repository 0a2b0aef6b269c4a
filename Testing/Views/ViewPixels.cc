#include "ViewPixels.h"

#include <QVTKOpenGLStereoWidget.h>
#include <gtest/gtest.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkWindowToImageFilter.h>

#include <QCoreApplication>
#include <QTest>
#include <cstdlib>
#include <cstring>

namespace emtrust::testing {

void ShowAt(QWidget* view, int width, int height) {
  view->resize(width, height);
  view->show();
  if (!QTest::qWaitForWindowExposed(view)) ADD_FAILURE() << "the view never showed";
  ProcessEvents();
}

void ProcessEvents() {
  for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
}

vtkRenderWindow* RenderWindowOf(QWidget* view) {
  return view->findChild<QVTKOpenGLStereoWidget*>()->renderWindow();
}

RenderCount::RenderCount(QWidget* view) {
  count_->SetClientData(&renders_);
  count_->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  RenderWindowOf(view)->AddObserver(vtkCommand::EndEvent, count_);
}

// What the view's render window drew last, read back from its frame buffer (the views render into
// native child windows: a widget grab would not see them).
QImage Grab(QWidget* view) {
  ProcessEvents();
  vtkRenderWindow* window = RenderWindowOf(view);
  vtkNew<vtkWindowToImageFilter> reader;
  reader->SetInput(window);
  reader->SetInputBufferTypeToRGB();
  reader->ReadFrontBufferOff();
  reader->ShouldRerenderOn();
  reader->Update();
  vtkImageData* pixels = reader->GetOutput();
  int dimensions[3];
  pixels->GetDimensions(dimensions);
  QImage image(dimensions[0], dimensions[1], QImage::Format_RGB888);
  const auto* rows = static_cast<const unsigned char*>(pixels->GetScalarPointer());
  for (int y = 0; y < dimensions[1]; ++y) {  // VTK's rows run bottom-up
    std::memcpy(image.scanLine(dimensions[1] - 1 - y), rows + std::size_t(y) * dimensions[0] * 3,
                std::size_t(dimensions[0]) * 3);
  }
  return image;
}

void SaveScreenshot(const QImage& image, const std::string& name) {
  image.save(QString::fromStdString(name + ".png"));
}

Rgb PixelAt(const QImage& image, int x, int y) {
  const QRgb p = image.pixel(x, y);
  return {qRed(p), qGreen(p), qBlue(p)};
}

bool Near(const Rgb& a, const Rgb& b, int tolerance) {
  return std::abs(a.red - b.red) <= tolerance && std::abs(a.green - b.green) <= tolerance &&
         std::abs(a.blue - b.blue) <= tolerance;
}

int CountNear(const QImage& image, const Rgb& colour, int tolerance, QRect region) {
  if (region.isEmpty()) region = image.rect();
  int count = 0;
  for (int y = region.top(); y <= region.bottom(); ++y) {
    for (int x = region.left(); x <= region.right(); ++x) {
      count += Near(PixelAt(image, x, y), colour, tolerance);
    }
  }
  return count;
}

int CountUnlike(const QImage& image, const Rgb& background, int tolerance, QRect* box) {
  int count = 0;
  QRect bounds;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (Near(PixelAt(image, x, y), background, tolerance)) continue;
      ++count;
      bounds |= QRect(x, y, 1, 1);
    }
  }
  if (box) *box = bounds;
  return count;
}

int CountGrey(const QImage& image, int level, int tolerance) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const Rgb p = PixelAt(image, x, y);
      count += std::abs(p.red - p.green) <= 1 && std::abs(p.green - p.blue) <= 1 &&
               std::abs(p.red - level) <= tolerance;
    }
  }
  return count;
}

}  // namespace emtrust::testing
