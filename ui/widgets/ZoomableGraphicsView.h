#pragma once

#include <QGraphicsView>

namespace tmsarch::ui {

// A graphics view that zooms with Ctrl+wheel (or the +/- keys) around the
// cursor and pans with the middle mouse button or the scroll bars, as in
// drawing tools.
class ZoomableGraphicsView : public QGraphicsView {
  Q_OBJECT
 public:
  explicit ZoomableGraphicsView(QWidget* parent = nullptr);
  void zoomBy(double factor);
  double zoom() const { return transform().m11(); }
  void fitAll();

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  bool panning_ = false;
  QPoint lastPan_;
};

}  // namespace tmsarch::ui
