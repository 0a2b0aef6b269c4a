#pragma once

#include <gtest/gtest.h>

#include <QColor>
#include <QImage>
#include <QRect>
#include <QString>
#include <QWidget>

#include "Core/Tracking/TrustState.h"

namespace emtrust::testing {

// The child control of `widget` named `name` (its objectName, as the form names it), failing the
// test when there is none.
template <typename Control>
Control* Find(QWidget& widget, const char* name) {
  Control* control = widget.findChild<Control*>(name);
  EXPECT_NE(control, nullptr) << name;
  return control;
}

// The widget as it is on screen (shown, laid out, painted), one RGB32 pixel per widget pixel.
QImage Grab(QWidget& widget);
// Saves `image` as <build>/Testing/Widgets/screenshots/<name>.png, for a person to look at.
void SaveScreenshot(const QImage& image, const QString& name);

QColor StateColour(TrustState state);  // OutlineStyleOf, as a QColor
// Pixels of exactly `colour` inside `area`.
int CountColour(const QImage& image, const QRect& area, const QColor& colour);
// The rows of column `x` within [top, bottom] holding `colour`, as a range; -1 when none.
struct RowRange {
  int first = -1;
  int last = -1;
};
RowRange RowsOf(const QImage& image, int x, int top, int bottom, const QColor& colour);

}  // namespace emtrust::testing
