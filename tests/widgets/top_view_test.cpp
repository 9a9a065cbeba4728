#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QPointingDevice>

#include "tests/widgets/qt_test_app.hpp"
#include "widgets/top_view/top_view.hpp"

namespace ns::widgets {
namespace {

void mouse(QWidget& w, QEvent::Type type, const QPointF& pos, Qt::MouseButton button,
           Qt::MouseButtons buttons, Qt::KeyboardModifiers mods = Qt::NoModifier) {
    QMouseEvent e(type, pos, w.mapToGlobal(pos), button, buttons, mods);
    QApplication::sendEvent(&w, &e);
}

void click(QWidget& w, const QPointF& pos, Qt::KeyboardModifiers mods = Qt::NoModifier) {
    mouse(w, QEvent::MouseButtonPress, pos, Qt::LeftButton, Qt::LeftButton, mods);
    mouse(w, QEvent::MouseButtonRelease, pos, Qt::LeftButton, Qt::NoButton, mods);
}

void drag(QWidget& w, const QPointF& from, const QPointF& to) {
    mouse(w, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    const int steps = 5;
    for (int i = 1; i <= steps; ++i) {
        mouse(w, QEvent::MouseMove, from + (to - from) * (double(i) / steps), Qt::NoButton,
              Qt::LeftButton);
    }
    mouse(w, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
}

TopViewVehicle at(int id, double x, double y, double z) {
    TopViewVehicle v;
    v.id = id;
    v.position_m = {x, y};
    v.altitude_m = z;
    return v;
}

class TopViewTest : public ::testing::Test {
protected:
    void SetUp() override {
        view.setArea(QRectF(-2.0, -1.0, 4.0, 2.0));  // 4 m × 2 m
        view.resize(456, 456);
        TopViewVehicle a = at(1, 1.0, 0.5, 0.6);
        TopViewVehicle b = at(2, -1.0, -0.5, 0.0);
        b.has_setpoint = true;
        b.setpoint_m = {-1.5, 0.5};
        view.setVehicles({a, b});
        view.show();
        QApplication::processEvents();
        QObject::connect(&view, &TopView::vehicleClicked, [this](int id) { clicked << id; });
        QObject::connect(&view, &TopView::goToRequested, [this](int id, double x, double y) {
            gotos << GoTo{id, x, y};
        });
    }
    struct GoTo {
        int id;
        double x, y;
    };
    QApplication& app = test::testApp();  // before any widget member
    TopView view;
    QList<int> clicked;
    QList<GoTo> gotos;
};

TEST_F(TopViewTest, WorldAndWidgetCoordinatesAreInverseWithYUp) {
    const QPointF c = view.worldToWidget({0.0, 0.0});
    EXPECT_NEAR(c.x(), 228.0, 1e-9);
    EXPECT_NEAR(c.y(), 228.0, 1e-9);
    const QPointF right_up = view.worldToWidget({1.0, 1.0});
    EXPECT_GT(right_up.x(), c.x());
    EXPECT_LT(right_up.y(), c.y()) << "world y grows upwards";
    // Equal scale on both axes, the 4 m width fills the view.
    EXPECT_NEAR(right_up.x() - c.x(), c.y() - right_up.y(), 1e-9);
    EXPECT_NEAR(view.worldToWidget({2.0, 0.0}).x() - view.worldToWidget({-2.0, 0.0}).x(),
                456.0 - 2 * 28.0, 1e-9);
    const QPointF back = view.widgetToWorld(view.worldToWidget({0.7, -0.3}));
    EXPECT_NEAR(back.x(), 0.7, 1e-12);
    EXPECT_NEAR(back.y(), -0.3, 1e-12);
}

TEST_F(TopViewTest, ClickSelectsAndEmptyClickClears) {
    click(view, view.worldToWidget({1.0, 0.5}) + QPointF(3, -2));
    EXPECT_EQ(clicked, QList<int>{1});
    EXPECT_EQ(view.selectedIds(), QList<int>{1});
    click(view, view.worldToWidget({-1.0, -0.5}), Qt::ControlModifier);
    EXPECT_EQ(view.selectedIds(), (QList<int>{1, 2}));
    click(view, view.worldToWidget({-1.0, -0.5}));
    EXPECT_EQ(view.selectedIds(), QList<int>{2});
    click(view, view.worldToWidget({0.0, 0.0}));
    EXPECT_TRUE(view.selectedIds().isEmpty());
    EXPECT_TRUE(gotos.isEmpty()) << "clicks are not go-tos";
}

TEST_F(TopViewTest, DraggingASetpointRequestsAGoToThere) {
    const QPointF target = view.worldToWidget({0.5, -0.25});
    drag(view, view.worldToWidget({-1.5, 0.5}), target);
    ASSERT_EQ(gotos.size(), 1);
    EXPECT_EQ(gotos[0].id, 2);
    EXPECT_NEAR(gotos[0].x, 0.5, 1e-9);
    EXPECT_NEAR(gotos[0].y, -0.25, 1e-9);
    EXPECT_TRUE(clicked.isEmpty());
    EXPECT_NEAR(view.vehicle(2)->setpoint_m.x(), 0.5, 1e-9);
}

TEST_F(TopViewTest, DraggingAVehicleWithoutSetpointAlsoRequestsAGoToClampedToTheArea) {
    // Far outside the 4 m × 2 m area (the widget is square, so there is room above it).
    drag(view, view.worldToWidget({1.0, 0.5}), view.worldToWidget({1.5, 1.9}));
    ASSERT_EQ(gotos.size(), 1);
    EXPECT_EQ(gotos[0].id, 1);
    EXPECT_NEAR(gotos[0].x, 1.5, 1e-9);
    EXPECT_NEAR(gotos[0].y, 1.0, 1e-9) << "clamped to the area's edge";
}

TEST_F(TopViewTest, ATinyMoveIsStillAClick) {
    const QPointF p = view.worldToWidget({1.0, 0.5});
    drag(view, p, p + QPointF(1, 1));
    EXPECT_TRUE(gotos.isEmpty());
    EXPECT_EQ(clicked, QList<int>{1});
}

TEST_F(TopViewTest, TrailsAreShortAndDrawn) {
    view.setTrailPoints(20);
    for (int i = 0; i < 100; ++i) {
        view.updateVehicle(at(1, -1.5 + 0.03 * i, 0.0, 0.5));
    }
    const QList<QPointF> trail = view.trail(1);
    ASSERT_EQ(trail.size(), 20);
    EXPECT_NEAR(trail.back().x(), -1.5 + 0.03 * 99, 1e-9);
    const QImage img = view.grab().toImage();
    EXPECT_GT(test::greyStdDev(img), 0.05);
    view.removeVehicle(1);
    EXPECT_TRUE(view.trail(1).isEmpty());
    EXPECT_EQ(view.vehicleIds(), QList<int>{2});
}

}  // namespace
}  // namespace ns::widgets
