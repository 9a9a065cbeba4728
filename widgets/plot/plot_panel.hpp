#pragma once
// A live plot: one Qt Charts chart whose traces are keyed by (vehicle, variable) and read from a
// TelemetryModel. A timer (30 Hz by default) drains the model, decimates every trace to min/max
// per pixel column over the time window and hands the points to the chart's trace item
// (widgets/plot_model/trace_item.hpp, the log viewer's too) once per frame; the chart's own
// series only carry the legend. The time axis is relative to the newest sample ("−10 … 0 s"), so
// it does not have to be laid out again every frame; y ranges snap to round numbers
// (widgets/plot_model/nice_ticks.hpp) and shrink only after a while. Raster drawing only.
#include <QColor>
#include <QList>
#include <QString>
#include <QWidget>
#include <functional>
#include <memory>
#include <vector>

#include "widgets/plot/telemetry_model.hpp"
#include "widgets/plot_model/decimate.hpp"
#include "widgets/plot_model/event_markers.hpp"
#include "widgets/plot_model/trace_item.hpp"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QValueAxis;
class QXYSeries;
class QLineSeries;
class QTimer;
class QToolButton;
class QComboBox;
class QCheckBox;
QT_END_NAMESPACE

namespace ns::widgets {

// Unit of a variable ("group.name" → "rad"); empty if unknown. The caller provides it, e.g. from
// the firmware's log table or a log TOC.
using UnitLookup = std::function<QString(const QString& variable)>;
// The name the station knows a vehicle by (its roster name, "cf5") from the id a plot keys it
// by; the ids are the host's (the console's index + 1, a recording's 0-based id), so a label
// never prints the id itself.
using VehicleNameLookup = std::function<QString(int vehicle)>;
// names(vehicle), or "cf<vehicle>" when there is no lookup or it knows no name.
QString vehicleLabel(const VehicleNameLookup& names, int vehicle);

enum class PlotAxis : uint8_t { Left, Right };

struct TraceSpec {
    int vehicle = 0;
    QString variable;  // firmware log name, "group.name"
    QString label;     // legend text; empty = "<vehicle's name> <variable>"
    QColor color;      // invalid = next colour of the panel's palette
    Qt::PenStyle style = Qt::SolidLine;
    PlotAxis axis = PlotAxis::Left;
    double scale = 1.0;  // shown value = value × scale
    QString unit;        // unit after scaling; empty = the lookup's unit
    bool visible = true;  // false: hidden by a click on its legend entry (kept in saved configs)
};

// A trajectory in the plane: x from one variable, y from another, paired by sample time.
struct XYTraceSpec {
    int vehicle = 0;
    QString x_variable;
    QString y_variable;
    QString label;
    QColor color;
    Qt::PenStyle style = Qt::SolidLine;
};

struct PlotPanelSpec {
    enum class Kind : uint8_t { Time, XY };
    QString title;
    Kind kind = Kind::Time;
    QList<TraceSpec> traces;                       // Kind::Time
    QList<XYTraceSpec> xy_traces;                  // Kind::XY
    QString left_title = QStringLiteral("value");  // quantity names for the axis titles
    QString right_title = QStringLiteral("value");
    double window_s = 10.0;
    bool show_events = true;  // landing / collision / e-stop markers of the panel's vehicles
    VehicleNameLookup vehicle_names;  // the markers' vehicle names (vehicleLabel)
    // Chosen log variables (not the presets' telemetry): the rate the station logs them at for
    // this plot. 0: the plot shows the presets' telemetry and asks for nothing.
    double log_rate_hz = 0.0;
};

class PlotPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlotPanel(TelemetryModel* model, UnitLookup units = {}, QWidget* parent = nullptr);
    ~PlotPanel() override;

    void setSpec(const PlotPanelSpec& spec);
    const PlotPanelSpec& spec() const { return spec_; }
    void addTrace(const TraceSpec& trace);
    void addXYTrace(const XYTraceSpec& trace);
    void clearTraces();

    bool isPaused() const { return paused_; }
    double timeWindow() const { return spec_.window_s; }
    void setAutoRange(PlotAxis axis, bool on);
    bool autoRange(PlotAxis axis) const;
    void setFixedRange(PlotAxis axis, double min, double max);  // also turns auto off
    QPair<double, double> range(PlotAxis axis) const;
    void setFrameRate(double hz);
    // After min/max decimation, points within this many device pixels of the line through their
    // neighbours are dropped (simplifyPolyline): the same picture with far fewer points for Qt
    // Charts to stroke. 0 turns it off. Default 0.5 px.
    void setSimplifyTolerance(double pixels) { simplify_px_ = pixels; }
    double simplifyTolerance() const { return simplify_px_; }
    void setControlsVisible(bool visible);
    void setTitleVisible(bool visible);  // the chart's own title (a dock shows it in its bar)
    // Whether GL is in use: never, the trace item draws raster (it is cheaper than Qt Charts'
    // GL series for these traces, and GL series crash under the offscreen platform). Kept for
    // callers that ask.
    bool setUseOpenGL(bool on);
    static bool openGLUsable();

    QChart* chart() const { return chart_; }
    QChartView* chartView() const { return view_; }
    // The series of a time trace / of an x–y trace (by its x variable): the points drawn in the
    // last frame and the pen; not in the chart (nothing is laid out). nullptr if absent.
    QXYSeries* series(int vehicle, const QString& variable) const;
    int visibleMarkerCount() const;
    const EventMarkers& markers() const { return *markers_; }
    // A click on a legend entry hides its trace (the entry fades) and a second click shows it;
    // a hidden trace neither draws nor widens the y range.
    void setTraceVisible(int vehicle, const QString& variable, bool visible);
    bool traceVisible(int vehicle, const QString& variable) const;
    int frameCount() const { return frames_; }
    QString axisTitle(PlotAxis axis) const;

public Q_SLOTS:
    void setPaused(bool paused);
    void clear();  // shows only samples that arrive from now on (other panels keep theirs)
    void setTimeWindow(double window_s);
    void renderFrame();

Q_SIGNALS:
    void pausedChanged(bool paused);
    void frameRendered();
    void specChanged();  // a trace was shown or hidden (the saved configuration follows)

private:
    struct Trace {
        TraceSpec spec;
        XYTraceSpec xy;
        bool is_xy = false;
        QLineSeries* legend = nullptr;  // in the chart, for the legend and axes; holds no points
        QLineSeries* series = nullptr;  // not in the chart: the drawn points and pen (series())
        bool visible = true;
    };
    struct AxisState {
        QValueAxis* axis = nullptr;
        bool automatic = true;
        double min = -1.0;
        double max = 1.0;
        int shrink_frames = 0;  // consecutive frames the data would fit a smaller range
    };

    void buildControls();
    void rebuildChart();
    void removeTraces();
    void attachSeries(Trace& t);
    void connectLegendMarker(Trace& t);
    void showVisibility(Trace& t);  // the legend entry's look
    void drawTraces();  // hands every trace's points to the trace item
    QColor nextColor();
    void updateTimeTraces(double now_s);
    void updateXYTraces(double now_s);
    void applyAutoRange(AxisState& a, const ValueRange& r, bool instant);
    void updateMarkers(double now_s);
    int plotColumns() const;
    bool hasRightAxis() const;
    void refreshAxisTitles();

    TelemetryModel* model_;
    UnitLookup units_;
    PlotPanelSpec spec_;
    std::vector<Trace> traces_;
    QChart* chart_ = nullptr;
    QChartView* view_ = nullptr;
    QValueAxis* x_axis_ = nullptr;
    TraceItem* trace_item_ = nullptr;
    AxisState left_;
    AxisState right_;
    AxisState xy_x_;  // Kind::XY: the horizontal value axis
    std::unique_ptr<EventMarkers> markers_;
    QTimer* timer_ = nullptr;
    QWidget* controls_ = nullptr;
    QToolButton* pause_button_ = nullptr;
    QComboBox* window_box_ = nullptr;
    QCheckBox* auto_box_ = nullptr;
    QList<QPointF> scratch_;
    bool paused_ = false;
    bool cleared_ = false;
    double cleared_at_s_ = 0.0;
    double last_now_s_ = 0.0;
    int palette_index_ = 0;
    int frames_ = 0;
    bool title_visible_ = true;
    double simplify_px_ = 0.5;
};

}  // namespace ns::widgets
