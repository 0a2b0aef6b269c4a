#pragma once

#include <vtkCallbackCommand.h>
#include <vtkNew.h>

#include <QImage>
#include <QRect>
#include <QWidget>
#include <string>

class vtkRenderWindow;

namespace emtrust::testing {

// Shows `view` at `width` × `height` and waits until it is on screen.
void ShowAt(QWidget* view, int width, int height);
// Lets the event loop run: the views render from a zero-delay timer.
void ProcessEvents();
// The view's VTK render window (its QVTKOpenGLStereoWidget child's).
vtkRenderWindow* RenderWindowOf(QWidget* view);
// The renders of a view's VTK window from now on, as the window reports them (its EndEvent).
class RenderCount {
 public:
  explicit RenderCount(QWidget* view);
  int value() const { return renders_; }

 private:
  int renders_ = 0;
  vtkNew<vtkCallbackCommand> count_;
};
// What the view's OpenGL child shows, as RGB.
QImage Grab(QWidget* view);
// Saves `image` as NAME.png in the test's working folder, for a person to look at.
void SaveScreenshot(const QImage& image, const std::string& name);

struct Rgb {
  int red = 0;
  int green = 0;
  int blue = 0;
};
Rgb PixelAt(const QImage& image, int x, int y);
bool Near(const Rgb& a, const Rgb& b, int tolerance);
// Pixels of `region` (the whole image when empty) within `tolerance` of `colour` in every
// channel.
int CountNear(const QImage& image, const Rgb& colour, int tolerance, QRect region = {});
// Pixels that differ from `background` by more than `tolerance` in some channel, and their
// bounding box.
int CountUnlike(const QImage& image, const Rgb& background, int tolerance, QRect* box = nullptr);
// Grey pixels (r = g = b within 1) of level `level` ± `tolerance`.
int CountGrey(const QImage& image, int level, int tolerance);

}  // namespace emtrust::testing
