#pragma once
// The tuning panel for the paper's gains: attitude K_p, K_d, K_DO,a and the quaternion
// prefilter (its stiffness and damping, ω² and 2ζω); position K_p, K_d, K_DO,p and the two
// third-order filters' Λ (setpoint and measurement); the landing and collision thresholds; the
// nominal mass. Every editor takes its unit and limits from the parameter it edits (the
// vehicle's catalogue, which the firmware table describes) — nothing numeric is written here.
//
// Edits stay local until Apply, which asks for writes to the shown vehicle, the selection or all
// vehicles. Revert puts the editors back to the values from before the edits (the vehicle's
// values when it was loaded) and, if edits were applied meanwhile, asks for those old values to
// be written where the edits went. Profiles are saved from / loaded into the editors.
#include <QWidget>

#include <map>
#include <vector>

#include "widgets/tuning/tuning_types.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace ns::widgets {

struct GainRowSpec {
    QString label;                // e.g. "K_p"
    QString tool_tip;             // what it is, with the equation
    std::vector<QString> params;  // one, or x/y/z
};
struct GainGroupSpec {
    QString title;
    std::vector<GainRowSpec> rows;
};
// The paper's gains as the firmware names them.
std::vector<GainGroupSpec> paperGainLayout();

class TuningPanel : public QWidget {
    Q_OBJECT

public:
    explicit TuningPanel(QWidget* parent = nullptr);

    void setVehicle(const QString& name);
    // The vehicle's parameters: limits, units and values. Resets the editors and what Revert
    // goes back to.
    void setParams(const std::vector<TuningParam>& params);
    // A value the vehicle confirmed; an editor without a pending edit follows it.
    void updateValue(const QString& fullName, double value);
    // Profile values into the editors (clamped to the limits; unknown names ignored). Returns
    // the names that were set.
    std::vector<QString> setEditorValues(const std::vector<ParamValue>& values);

    std::vector<ParamValue> editorValues() const;  // every editor
    std::vector<ParamValue> editedValues() const;  // editors that differ from the vehicle
    std::optional<double> editorValue(const QString& fullName) const;
    bool setEditorValue(const QString& fullName, double value);
    ApplyTarget target() const;
    void setTarget(ApplyTarget t);
    void setStatusText(const QString& text);
    QString statusText() const;
    QDoubleSpinBox* editor(const QString& fullName) const;

public Q_SLOTS:
    void apply();
    void revert();

Q_SIGNALS:
    void applyRequested(ns::widgets::ApplyTarget target,
                        const std::vector<ns::widgets::ParamValue>& values);
    void saveProfileRequested(const std::vector<ns::widgets::ParamValue>& values);
    void loadProfileRequested();

private:
    void markDirty(const QString& name);
    bool differs(const QString& name, double v) const;

    std::map<QString, QDoubleSpinBox*> editors_;
    std::map<QString, double> vehicle_;   // what the vehicle has
    std::map<QString, double> snapshot_;  // before the edits
    std::map<QString, bool> integer_;
    std::vector<QString> applied_;  // names written since the snapshot
    ApplyTarget applied_target_ = ApplyTarget::Vehicle;
    bool loading_ = false;
    QLabel* vehicle_label_;
    QLabel* status_;
    QComboBox* target_;
    QPushButton* apply_button_;
    QPushButton* revert_button_;
};

}  // namespace ns::widgets
