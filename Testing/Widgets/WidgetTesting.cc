#include "WidgetTesting.h"

#include <QApplication>
#include <QDir>
#include <QWidget>

#include "Vision/BScanOverlay.h"

namespace emtrust::testing {

QImage Grab(QWidget& widget) {
  if (!widget.isVisible()) widget.show();
  QApplication::processEvents();
  return widget.grab().toImage().convertToFormat(QImage::Format_RGB32);
}

void SaveScreenshot(const QImage& image, const QString& name) {
  const QString folder = QStringLiteral(EMTRUST_SCREENSHOT_DIR);
  QDir().mkpath(folder);
  image.save(folder + "/" + name + ".png");
}

QColor StateColour(TrustState state) {
  const OutlineStyle style = OutlineStyleOf(state);
  return QColor(style.red, style.green, style.blue);
}

int CountColour(const QImage& image, const QRect& area, const QColor& colour) {
  const QRect inside = area.intersected(image.rect());
  const QRgb wanted = colour.rgb();
  int count = 0;
  for (int y = inside.top(); y <= inside.bottom(); ++y) {
    for (int x = inside.left(); x <= inside.right(); ++x) count += image.pixel(x, y) == wanted;
  }
  return count;
}

RowRange RowsOf(const QImage& image, int x, int top, int bottom, const QColor& colour) {
  RowRange rows;
  const QRgb wanted = colour.rgb();
  for (int y = top; y <= bottom; ++y) {
    if (image.pixel(x, y) != wanted) continue;
    if (rows.first < 0) rows.first = y;
    rows.last = y;
  }
  return rows;
}

}  // namespace emtrust::testing
