// Writes sample frames of the renderers as PNG files into the folder given as the argument
// (default: the working directory), to look at: laparoscope_720x576.png,
// laparoscope_1920x1080.png and, with the ultrasound renderer, bscan.png.
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "SampleScenes.h"
#include "Simulation/Render/LaparoscopeRenderer.h"
#include "Simulation/Render/UltrasoundRenderer.h"
#include "Vision/ImageBufferMat.h"

namespace {

bool WriteRgb(const std::string& path, const emtrust::Rgb8Image& image) {
  cv::Mat bgr;
  cv::cvtColor(emtrust::AsMat(image), bgr, cv::COLOR_RGB2BGR);
  const bool written = cv::imwrite(path, bgr);
  std::printf("%s %s\n", written ? "wrote" : "could not write", path.c_str());
  return written;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string folder = argc > 1 ? std::string(argv[1]) + "/" : std::string();
  const emtrust::CameraModel camera = emtrust::CameraModel::DefaultLaparoscope();
  const emtrust::LaparoscopeScene scene = emtrust::testing::SampleLaparoscopeScene();
  bool ok = true;
  for (const emtrust::CameraModel& size : {camera, camera.Scaled(1920, 1080)}) {
    const emtrust::LaparoscopeRenderer renderer(size, 7);
    emtrust::Rgb8Image frame;
    renderer.Render(scene, frame);
    ok &= WriteRgb(folder + "laparoscope_" + std::to_string(size.width_px()) + "x" +
                       std::to_string(size.height_px()) + ".png",
                   frame);
  }
  const emtrust::UltrasoundRenderer ultrasound(emtrust::BScanGeometry{},
                                               emtrust::testing::SampleWaterTank(), 7);
  emtrust::Gray8Image bscan;
  ultrasound.Render(emtrust::testing::SampleImageToPhantom(6.0, 0.0), bscan);
  const bool written = cv::imwrite(folder + "bscan.png", emtrust::AsMat(bscan));
  std::printf("%s %sbscan.png\n", written ? "wrote" : "could not write", folder.c_str());
  return ok && written ? 0 : 1;
}
