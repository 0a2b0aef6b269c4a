// The video view on the overlay of a real pipeline run: the frame's colours where they belong
// (top at the top), its aspect ratio kept in any widget shape, "no video" before the first
// frame, one buffer for same-size frames, one render per dispatch.
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTexture.h>

#include "ViewFeeds.h"
#include "ViewPixels.h"
#include "Views/qSlicerEMTrustVideoView.h"

namespace emtrust::testing {
namespace {

const Rgb kTop{30, 70, 220};
const Rgb kBottom{230, 140, 20};
const Rgb kMiddle{50, 50, 50};
const Rgb kBlack{0, 0, 0};

// A 720 × 576 frame: its top quarter blue, its bottom quarter orange, dark grey between, where
// the overlay draws the B-scan.
ImageMessage Frame(const OnlineRig& rig, double time_s) {
  ImageMessage frame = rig.VideoFrame(time_s);
  for (int y = 0; y < frame.height; ++y) {
    const Rgb& c = y < frame.height / 4 ? kTop : y >= 3 * frame.height / 4 ? kBottom : kMiddle;
    for (int x = 0; x < frame.width; ++x) {
      std::uint8_t* p = &frame.pixels[3 * (static_cast<std::size_t>(y) * frame.width + x)];
      p[0] = std::uint8_t(c.red);
      p[1] = std::uint8_t(c.green);
      p[2] = std::uint8_t(c.blue);
    }
  }
  return frame;
}

// The columns (or rows) of a line through the image that are not black.
int Extent(const QImage& image, bool alongRow, int at) {
  int count = 0;
  const int length = alongRow ? image.width() : image.height();
  for (int i = 0; i < length; ++i) {
    count += !Near(alongRow ? PixelAt(image, i, at) : PixelAt(image, at, i), kBlack, 8);
  }
  return count;
}

// The image data the view shows the frames in: its textured actor's.
vtkImageData* Picture(QWidget* view) {
  vtkRenderer* renderer = RenderWindowOf(view)->GetRenderers()->GetFirstRenderer();
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor()) {
    if (actor->GetTexture()) return vtkImageData::SafeDownCast(actor->GetTexture()->GetInput());
  }
  return nullptr;
}

class VideoView : public ::testing::Test {
 protected:
  // An OK run with a B-scan, then one video frame, dispatched.
  void FeedOneFrame(double time_s) {
    feed.Track(time_s - 0.1, 0.1);
    feed.BScan(time_s - 0.05, 255, 255);
    feed.Video(Frame(feed.rig, time_s));
    feed.feed.model.DispatchChanges();
  }

  RigFeed feed;
  qSlicerEMTrustVideoView view;
};

TEST_F(VideoView, ShowsNoVideoUntilTheFirstFrame) {
  view.setSceneModel(&feed.feed.model);
  ShowAt(&view, 640, 480);
  const QImage empty = Grab(&view);
  SaveScreenshot(empty, "VideoView_NoVideo");
  QRect text;
  EXPECT_GT(CountUnlike(empty, kBlack, 40, &text), 50) << "the words 'no video'";
  EXPECT_TRUE(QRect(220, 200, 200, 80).contains(text)) << "centred, small";
  EXPECT_EQ(view.framesShown(), 0u);
}

TEST_F(VideoView, ShowsTheOverlayTopUpWithItsAspectKeptInAWideWidget) {
  view.setSceneModel(&feed.feed.model);
  ShowAt(&view, 900, 500);
  FeedOneFrame(1.0);
  const QImage shown = Grab(&view);
  SaveScreenshot(shown, "VideoView_Wide");
  ASSERT_EQ(view.framesShown(), 1u);
  // 720 × 576 fitted to 500 rows: 625 columns, centred, black bars of 137 on either side.
  EXPECT_NEAR(Extent(shown, true, 20), 625, 3);
  EXPECT_EQ(Extent(shown, false, 450), 500);
  EXPECT_TRUE(Near(PixelAt(shown, 130, 20), kBlack, 8));
  EXPECT_TRUE(Near(PixelAt(shown, 770, 480), kBlack, 8));
  EXPECT_TRUE(Near(PixelAt(shown, 150, 20), kTop, 6));
  EXPECT_TRUE(Near(PixelAt(shown, 750, 20), kTop, 6));
  EXPECT_TRUE(Near(PixelAt(shown, 450, 480), kBottom, 6));
  // The B-scan as the pipeline drew it, outlined in the state's colour (OK: green).
  const OutlineStyle ok = OutlineStyleOf(TrustState::kOk);
  EXPECT_GT(CountNear(shown, {ok.red, ok.green, ok.blue}, 30), 500);
  // Nothing is left of the words.
  EXPECT_EQ(CountNear(shown, {153, 153, 153}, 30, QRect(0, 0, 137, 500)), 0);
}

TEST_F(VideoView, FitsATallWidgetByItsWidth) {
  view.setSceneModel(&feed.feed.model);
  ShowAt(&view, 400, 700);
  FeedOneFrame(1.0);
  const QImage shown = Grab(&view);
  SaveScreenshot(shown, "VideoView_Tall");
  // 720 × 576 fitted to 400 columns: 320 rows, centred between bars of 190.
  EXPECT_EQ(Extent(shown, true, 350), 400);
  EXPECT_NEAR(Extent(shown, false, 200), 320, 3);
  EXPECT_TRUE(Near(PixelAt(shown, 200, 185), kBlack, 8));
  EXPECT_TRUE(Near(PixelAt(shown, 200, 200), kTop, 6));
  EXPECT_TRUE(Near(PixelAt(shown, 200, 500), kBottom, 6));
}

TEST_F(VideoView, ReusesItsPictureForFramesOfTheSameSizeAndRendersOncePerDispatch) {
  view.setSceneModel(&feed.feed.model);
  ShowAt(&view, 640, 512);
  FeedOneFrame(1.0);
  ProcessEvents();
  vtkImageData* picture = Picture(&view);
  ASSERT_NE(picture, nullptr);
  void* buffer = picture->GetScalarPointer();
  const RenderCount renders(&view);
  for (int i = 1; i <= 3; ++i) {
    // Three frames between two dispatches: only the newest is drawn, once.
    for (int k = 0; k < 3; ++k) feed.Video(Frame(feed.rig, 1.0 + 0.04 * (3 * i + k)));
    feed.feed.model.DispatchChanges();
    ProcessEvents();
    EXPECT_EQ(renders.value(), i);
  }
  EXPECT_EQ(view.framesShown(), 4u);
  EXPECT_EQ(Picture(&view), picture);
  EXPECT_EQ(picture->GetScalarPointer(), buffer);
}

TEST_F(VideoView, StopsObservingAModelItNoLongerShows) {
  view.setSceneModel(&feed.feed.model);
  ShowAt(&view, 320, 256);
  FeedOneFrame(1.0);
  ProcessEvents();
  view.setSceneModel(nullptr);
  feed.Video(Frame(feed.rig, 1.2));
  feed.feed.model.DispatchChanges();
  ProcessEvents();
  EXPECT_EQ(view.framesShown(), 0u);
  EXPECT_GT(CountUnlike(Grab(&view), kBlack, 40), 50) << "no video again";
}

}  // namespace
}  // namespace emtrust::testing
