// The top view pans and zooms (widgets/top_view/top_view_navigation.cpp): the mapping between
// the world and the widget changes, the point under the pointer stays put while zooming, and a
// drag on empty space pans instead of asking for a go-to.
#include <gtest/gtest.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include "tests/widgets/qt_test_app.hpp"
#include "widgets/top_view/top_view.hpp"

using ns::widgets::TopView;

namespace {

void mouse(QWidget& w, QEvent::Type type, const QPointF& pos, Qt::MouseButton button,
           Qt::MouseButtons buttons) {
    QMouseEvent e(type, pos, w.mapToGlobal(pos), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(&w, &e);
}

void expectNear(const QPointF& a, const QPointF& b, double tol, const char* what) {
    EXPECT_NEAR(a.x(), b.x(), tol) << what;
    EXPECT_NEAR(a.y(), b.y(), tol) << what;
}

}  // namespace

TEST(TopViewNavigation, ZoomKeepsThePointUnderThePointerAndScalesTheMapping) {
    ns::widgets::test::testApp();
    TopView view;
    view.resize(400, 400);
    view.setArea(QRectF(-2.0, -2.0, 4.0, 4.0));
    const QPointF anchor(300.0, 120.0);
    const QPointF world = view.widgetToWorld(anchor);
    const double span_before =
        view.worldToWidget(QPointF(1.0, 0.0)).x() - view.worldToWidget(QPointF(0.0, 0.0)).x();
    QWheelEvent wheel(anchor, view.mapToGlobal(anchor), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    EXPECT_NEAR(view.zoom(), 1.25 * 1.25, 1e-9);
    expectNear(view.widgetToWorld(anchor), world, 1e-9, "point under the pointer");
    const double span_after =
        view.worldToWidget(QPointF(1.0, 0.0)).x() - view.worldToWidget(QPointF(0.0, 0.0)).x();
    EXPECT_NEAR(span_after / span_before, 1.5625, 1e-9);
    EXPECT_LT(view.gridStep_m(), 0.5 + 1e-9);
    // Home: the whole area again.
    QKeyEvent home(QEvent::KeyPress, Qt::Key_Home, Qt::NoModifier);
    QApplication::sendEvent(&view, &home);
    EXPECT_DOUBLE_EQ(view.zoom(), 1.0);
    expectNear(view.viewCentre_m(), QPointF(0.0, 0.0), 1e-12, "centre after Home");
    for (int i = 0; i < 100; ++i) {
        view.zoomBy(2.0);
    }
    EXPECT_DOUBLE_EQ(view.zoom(), TopView::kMaxZoom);
}

TEST(TopViewNavigation, DraggingEmptySpacePansAndAsksForNoGoTo) {
    ns::widgets::test::testApp();
    TopView view;
    view.resize(400, 400);
    view.setArea(QRectF(-2.0, -2.0, 4.0, 4.0));
    ns::widgets::TopViewVehicle v;
    v.id = 1;
    v.position_m = QPointF(1.5, 1.5);
    view.setVehicles({v});
    int gotos = 0;
    QObject::connect(&view, &TopView::goToRequested, [&] { ++gotos; });
    const QPointF origin_px = view.worldToWidget(QPointF(0.0, 0.0));
    mouse(view, QEvent::MouseButtonPress, QPointF(200, 200), Qt::LeftButton, Qt::LeftButton);
    mouse(view, QEvent::MouseMove, QPointF(230, 200), Qt::NoButton, Qt::LeftButton);
    mouse(view, QEvent::MouseMove, QPointF(260, 180), Qt::NoButton, Qt::LeftButton);
    mouse(view, QEvent::MouseButtonRelease, QPointF(260, 180), Qt::LeftButton, Qt::NoButton);
    EXPECT_EQ(gotos, 0);
    // The picture moved with the pointer: the world origin is 60 px right, 20 px up.
    expectNear(view.worldToWidget(QPointF(0.0, 0.0)), origin_px + QPointF(60.0, -20.0), 1e-6,
               "origin after the pan");
    // Panned and zoomed, a vehicle is still hit where it is drawn.
    view.zoomBy(2.0);
    const QPointF at = view.worldToWidget(v.position_m);
    int clicked = 0;
    QObject::connect(&view, &TopView::vehicleClicked, [&](int id) { clicked = id; });
    mouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
    mouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
    EXPECT_EQ(clicked, 1);
}
