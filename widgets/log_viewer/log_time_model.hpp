#pragma once
// The one time axis every log panel follows: the recording's full span, the visible window and
// the cursor. Panels change it (zoom, pan, click) and redraw when it says so.
#include <QObject>

namespace ns::widgets {

class LogTimeModel : public QObject {
    Q_OBJECT
public:
    explicit LogTimeModel(QObject* parent = nullptr);

    void setFullRange(double t0_s, double t1_s);  // also shows all of it
    double fullStart() const { return full0_; }
    double fullEnd() const { return full1_; }
    double viewStart() const { return view0_; }
    double viewEnd() const { return view1_; }
    double viewSpan() const { return view1_ - view0_; }
    double cursor() const { return cursor_; }
    bool hasCursor() const { return has_cursor_; }

    // The window is kept inside the full range (a little margin allowed) and no narrower than
    // kMinSpan_s.
    void setView(double t0_s, double t1_s);
    void zoom(double factor, double anchor_s);  // factor < 1 zooms in around anchor
    void pan(double fraction);                  // of the visible span; + moves later
    void showAll();
    void setCursor(double t_s);
    void clearCursor();

    static constexpr double kMinSpan_s = 1e-3;

Q_SIGNALS:
    void viewChanged(double t0_s, double t1_s);
    void cursorChanged(double t_s);

private:
    double full0_ = 0.0;
    double full1_ = 1.0;
    double view0_ = 0.0;
    double view1_ = 1.0;
    double cursor_ = 0.0;
    bool has_cursor_ = false;
};

}  // namespace ns::widgets
