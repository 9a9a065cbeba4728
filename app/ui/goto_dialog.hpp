#pragma once
// Go to…: x, y, z and, if asked, a yaw, for one vehicle (absolute, in the mocap frame) or as a
// move relative to where each target vehicle is now (its setpoint when the station streams one,
// else its pose) for any number of them. Not modal, so the E-STOP stays clickable; Space and
// Esc stop the swarm as everywhere (estop_keys.hpp) and never confirm or close it.
#include <QDialog>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "app/station/station_engine.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;

namespace ns::ui {

// Where a target vehicle is now, as the go-to starts from it.
struct GoToStart {
    std::string name;
    ns::Vec3 position_m = ns::Vec3::Zero();
    float yaw_rad = 0.0f;
};

struct GoToRequest {
    ns::Vec3 value_m = ns::Vec3::Zero();  // absolute position, or the offset when relative
    std::optional<float> yaw_deg;         // none: keep the heading; relative: turn by
    bool relative = false;
};

// The station's go-to targets for `r`, one per vehicle of `from` (an absolute request takes
// the first vehicle only: two vehicles cannot be sent to one point). Yaw is wrapped to ±π.
std::vector<ns::station::GoToTarget> goToTargets(const GoToRequest& r,
                                                 const std::vector<GoToStart>& from);

class GoToDialog : public QDialog {
    Q_OBJECT
public:
    // `vehicles`: the command's targets, at least one; more than one allows relative moves only.
    explicit GoToDialog(std::vector<GoToStart> vehicles, QWidget* parent = nullptr);

    GoToRequest request() const;
    QDoubleSpinBox* axis(int k) const { return axes_[static_cast<std::size_t>(k)]; }
    QDoubleSpinBox* yawBox() const { return yaw_; }
    QCheckBox* yawCheck() const { return turn_; }
    QCheckBox* relativeCheck() const { return relative_; }

Q_SIGNALS:
    // On OK, the targets (goToTargets of request()).
    void goToRequested(const std::vector<ns::station::GoToTarget>& targets);

private:
    void showMode();  // the boxes' ranges and values for absolute or relative

    std::vector<GoToStart> vehicles_;
    std::array<QDoubleSpinBox*, 3> axes_{};
    QDoubleSpinBox* yaw_ = nullptr;
    QCheckBox* turn_ = nullptr;
    QCheckBox* relative_ = nullptr;
    QLabel* summary_ = nullptr;
};

}  // namespace ns::ui
