#pragma once
// Top view of the flight area (world x to the right, y up, equal scale): grid, every vehicle
// with its setpoint, a short trail and its altitude. Click a vehicle to select it (Ctrl toggles);
// drag a vehicle or its setpoint to ask for a go-to. The view only reports the request; the
// station decides whether the plan is safe and moves the setpoint.
//
// The view pans and zooms over the area (top_view_navigation.cpp): the wheel or + / − zooms
// about the pointer, dragging empty space (or with the middle or right button) pans, 0 or Home
// shows the whole area again. The grid pitch follows the zoom. Go-to drags stay inside the
// area.
#include <QHash>
#include <QList>
#include <QPointF>
#include <QRectF>
#include <QSet>
#include <QWidget>
#include <deque>
#include <optional>

#include "widgets/swarm_table/vehicle_status.hpp"

class QPainter;

namespace ns::widgets {

struct TopViewVehicle {
    int id = 0;
    QString name;  // empty = "cf<id>"
    bool position_valid = true;
    QPointF position_m;
    double altitude_m = 0.0;
    bool has_setpoint = false;
    QPointF setpoint_m;
    double setpoint_altitude_m = 0.0;
    StatusSeverity severity = StatusSeverity::Ok;
};

// A path to preview (an uploaded trajectory as one vehicle would fly it), drawn dashed under the
// vehicles; the view draws it and nothing else.
struct TopViewPath {
    int id = 0;  // the vehicle's, for its label; 0: none
    QList<QPointF> points_m;
};

class TopView : public QWidget {
    Q_OBJECT
public:
    explicit TopView(QWidget* parent = nullptr);

    void setArea(const QRectF& bounds_m);  // x: left…right, y: top() = y_min … bottom() = y_max
    QRectF area() const { return area_; }
    void setGridSpacing(double spacing_m);
    void setTrailPoints(int points);  // positions kept per vehicle

    void setVehicles(const QList<TopViewVehicle>& vehicles);  // trails of known ids survive
    void updateVehicle(const TopViewVehicle& vehicle);
    void removeVehicle(int id);
    QList<int> vehicleIds() const;
    const TopViewVehicle* vehicle(int id) const;
    QList<QPointF> trail(int id) const;

    void setPreviewPaths(const QList<TopViewPath>& paths);  // replaces the previous ones
    void clearPreview() { setPreviewPaths({}); }
    const QList<TopViewPath>& previewPaths() const { return preview_; }

    QList<int> selectedIds() const;
    void setSelectedIds(const QList<int>& ids);

    QPointF worldToWidget(const QPointF& world_m) const;
    QPointF widgetToWorld(const QPointF& widget_px) const;

    // 1: the whole area fits the widget; larger: closer. Kept within kMinZoom .. kMaxZoom.
    double zoom() const { return zoom_; }
    static constexpr double kMinZoom = 0.25;
    static constexpr double kMaxZoom = 40.0;
    // Zooms by `factor`, keeping the world point under `anchor_px` where it is (the widget's
    // centre when none).
    void zoomBy(double factor, std::optional<QPointF> anchor_px = std::nullopt);
    void panBy(const QPointF& delta_px);  // the picture moves by delta_px
    void resetView();                     // the whole area, centred
    QPointF viewCentre_m() const { return area_.center() + pan_m_; }
    double gridStep_m() const;  // the grid pitch drawn at this zoom
    bool isDragging() const { return dragging_; }

    QSize sizeHint() const override { return {480, 480}; }
    QSize minimumSizeHint() const override { return {160, 160}; }

Q_SIGNALS:
    void vehicleClicked(int id);
    void selectionChanged(const QList<int>& ids);
    void goToRequested(int id, double x_m, double y_m);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    struct Entry {
        TopViewVehicle v;
        std::deque<QPointF> trail;
    };
    enum class Hit : uint8_t { None, Vehicle, Setpoint };

    double scale() const;  // px per m
    bool navigationKey(QKeyEvent* event);
    Hit hitTest(const QPointF& px, int& id) const;
    QPointF clampToArea(const QPointF& world_m) const;
    void appendTrail(Entry& e);
    void emitSelection();
    // paintEvent's layers, back to front.
    void paintGrid(QPainter& p, const QRectF& area_px) const;
    void paintGridLines(QPainter& p, const QRectF& area_px, double lo_m, double hi_m,
                        bool vertical) const;
    void paintVehicle(QPainter& p, int id) const;
    void paintPreview(QPainter& p) const;
    void paintTrail(QPainter& p, const std::deque<QPointF>& trail, const QColor& accent) const;
    void paintSetpoint(QPainter& p, int id, const TopViewVehicle& v, const QColor& accent) const;
    void paintMarker(QPainter& p, const TopViewVehicle& v, bool selected,
                     const QColor& accent) const;

    QRectF area_{-2.0, -2.0, 4.0, 4.0};
    double grid_m_ = 0.5;
    int trail_points_ = 150;
    QList<int> order_;  // draw order (ids in insertion order)
    QHash<int, Entry> vehicles_;
    QSet<int> selected_;
    QList<TopViewPath> preview_;

    // Pointer state: a press on a vehicle or setpoint becomes a drag once it moves far enough.
    Hit press_hit_ = Hit::None;
    int press_id_ = 0;
    QPointF press_px_;
    bool dragging_ = false;
    QPointF drag_world_m_;

    double zoom_ = 1.0;
    QPointF pan_m_;  // view centre minus area centre
    // A press on empty space (or with the middle / right button) pans once it moves.
    bool pan_press_ = false;
    bool panning_ = false;
    QPointF pan_last_px_;
};

}  // namespace ns::widgets
