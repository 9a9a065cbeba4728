#include "widgets/tuning/tuning_panel.hpp"

#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ns::widgets {

namespace {

std::vector<QString> xyz(const char* base) {
    const QString b = QString::fromLatin1(base);
    return {b + QLatin1Char('X'), b + QLatin1Char('Y'), b + QLatin1Char('Z')};
}

int decimalsFor(double max, bool integer) {
    if (integer) {
        return 0;
    }
    const double m = std::max(1e-9, std::fabs(max));
    return std::clamp(5 - static_cast<int>(std::floor(std::log10(m))), 2, 6);
}

// An editor without the vehicle's value shows a dash, not a made-up 0.00: QDoubleSpinBox
// shows its special value text while the value is at the minimum.
void showUnknown(QDoubleSpinBox* s) {
    s->setSpecialValueText(QStringLiteral("—"));
    s->setValue(s->minimum());
}

// "x  y  z" over the columns of a group that has per-axis gains.
void addAxisHeader(const GainGroupSpec& g, QWidget* box, QFormLayout* form) {
    const bool per_axis = std::any_of(g.rows.begin(), g.rows.end(),
                                      [](const GainRowSpec& r) { return r.params.size() == 3; });
    if (!per_axis) {
        return;
    }
    auto* row = new QHBoxLayout;
    for (const char* axis : {"x", "y", "z"}) {
        auto* label = new QLabel(QString::fromLatin1(axis), box);
        label->setAlignment(Qt::AlignCenter);
        label->setStyleSheet(QStringLiteral("QLabel { font-weight: bold; }"));
        row->addWidget(label, 1);
    }
    form->addRow(new QLabel(box), row);
}

}  // namespace

std::vector<GainGroupSpec> paperGainLayout() {
    return {
        {QCoreApplication::translate("ns::widgets::TuningPanel", "Attitude"),
         {{QCoreApplication::translate("ns::widgets::TuningPanel", "K_p"),
           QCoreApplication::translate("ns::widgets::TuningPanel", "Attitude stiffness (eq. 10)"),
           xyz("attCtl.kp")},
          {QCoreApplication::translate("ns::widgets::TuningPanel", "K_d"),
           QCoreApplication::translate("ns::widgets::TuningPanel", "Attitude damping (eq. 10)"),
           xyz("attCtl.kd")},
          {QCoreApplication::translate("ns::widgets::TuningPanel", "K_DO,a"),
           QCoreApplication::translate("ns::widgets::TuningPanel",
                                       "Torque observer gain (eq. 11–12)"),
           xyz("attObs.k")},
          {QCoreApplication::translate("ns::widgets::TuningPanel", "Prefilter ω²"),
           QCoreApplication::translate("ns::widgets::TuningPanel",
                                       "Quaternion prefilter stiffness, α of eq. 7–9"),
           {QStringLiteral("attFilt.stiffness")}},
          {QCoreApplication::translate("ns::widgets::TuningPanel", "Prefilter 2ζω"),
           QCoreApplication::translate("ns::widgets::TuningPanel",
                                       "Quaternion prefilter damping, α of eq. 7–9"),
           {QStringLiteral("attFilt.damping")}}}},
        {QCoreApplication::translate("ns::widgets::TuningPanel", "Position"),
         {{QCoreApplication::translate("ns::widgets::TuningPanel", "K_p"),
           QCoreApplication::translate("ns::widgets::TuningPanel", "Position stiffness (eq. 19)"),
           xyz("posCtl.kp")},
          {QCoreApplication::translate("ns::widgets::TuningPanel", "K_d"),
           QCoreApplication::translate("ns::widgets::TuningPanel", "Position damping (eq. 19)"),
           xyz("posCtl.kd")},
          {QCoreApplication::translate("ns::widgets::TuningPanel", "K_DO,p"),
           QCoreApplication::translate("ns::widgets::TuningPanel",
                                       "Force observer gain (eq. 22–24)"),
           xyz("posObs.k")},
          {QCoreApplication::translate("ns::widgets::TuningPanel", "Λ setpoint"),
           QCoreApplication::translate("ns::widgets::TuningPanel",
                                       "Third-order setpoint filter (eq. 18)"),
           {QStringLiteral("posFilt.lamSp")}},
          {QCoreApplication::translate("ns::widgets::TuningPanel", "Λ measurement"),
           QCoreApplication::translate("ns::widgets::TuningPanel",
                                       "Third-order measurement filter (eq. 18)"),
           {QStringLiteral("posFilt.lamMeas")}}}},
        {QCoreApplication::translate("ns::widgets::TuningPanel", "Detection"),
         {{QCoreApplication::translate("ns::widgets::TuningPanel", "Landing threshold"),
           QCoreApplication::translate("ns::widgets::TuningPanel",
                                       "Landing detector force threshold"),
           {QStringLiteral("land.thresh")}},
          {QCoreApplication::translate("ns::widgets::TuningPanel", "Collision threshold"),
           QCoreApplication::translate("ns::widgets::TuningPanel",
                                       "Collision detector force threshold (eq. 28–31)"),
           {QStringLiteral("coll.thresh")}}}},
        {QCoreApplication::translate("ns::widgets::TuningPanel", "Vehicle"),
         {{QCoreApplication::translate("ns::widgets::TuningPanel", "Nominal mass"),
           QCoreApplication::translate("ns::widgets::TuningPanel", "Nominal mass m"),
           {QStringLiteral("veh.mass")}}}},
    };
}

TuningPanel::TuningPanel(QWidget* parent)
    : QWidget(parent),
      vehicle_label_(new QLabel(this)),
      status_(new QLabel(this)),
      target_(new QComboBox(this)),
      apply_button_(new QPushButton(tr("Apply"), this)),
      revert_button_(new QPushButton(tr("Revert"), this)) {
    auto* body = new QWidget;
    auto* bodyLayout = new QVBoxLayout(body);
    for (const GainGroupSpec& g : paperGainLayout()) {
        auto* box = new QGroupBox(g.title, body);
        auto* form = new QFormLayout(box);
        addAxisHeader(g, box, form);
        for (const GainRowSpec& r : g.rows) {
            auto* row = new QHBoxLayout;
            for (const QString& name : r.params) {
                auto* s = new QDoubleSpinBox(box);
                s->setObjectName(name);
                s->setToolTip(r.tool_tip + QStringLiteral("\n") + name);
                s->setEnabled(false);  // until the vehicle's parameters arrive
                s->setKeyboardTracking(false);
                s->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
                showUnknown(s);
                editors_[name] = s;
                row->addWidget(s, 1);
                connect(s, &QDoubleSpinBox::valueChanged, this,
                        [this, name](double) { markDirty(name); });
            }
            auto* label = new QLabel(r.label, box);
            label->setToolTip(r.tool_tip);
            form->addRow(label, row);
        }
        bodyLayout->addWidget(box);
    }
    bodyLayout->addStretch(1);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(body);
    scroll->setWidgetResizable(true);

    target_->addItem(tr("This vehicle"), static_cast<int>(ApplyTarget::Vehicle));
    target_->addItem(tr("Selection"), static_cast<int>(ApplyTarget::Selection));
    target_->addItem(tr("All vehicles"), static_cast<int>(ApplyTarget::All));
    auto* save = new QPushButton(tr("Save profile…"), this);
    auto* load = new QPushButton(tr("Load profile…"), this);
    apply_button_->setToolTip(tr("Write the edited gains"));
    revert_button_->setToolTip(tr("Back to the values from before the edits"));

    auto* actions = new QHBoxLayout;
    actions->addWidget(new QLabel(tr("Apply to"), this));
    actions->addWidget(target_);
    actions->addWidget(apply_button_);
    actions->addWidget(revert_button_);
    actions->addStretch(1);
    auto* files = new QHBoxLayout;
    files->addWidget(save);
    files->addWidget(load);
    files->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(vehicle_label_);
    layout->addWidget(scroll, 1);
    layout->addLayout(actions);
    layout->addLayout(files);
    layout->addWidget(status_);
    status_->setWordWrap(true);

    connect(apply_button_, &QPushButton::clicked, this, &TuningPanel::apply);
    connect(revert_button_, &QPushButton::clicked, this, &TuningPanel::revert);
    connect(save, &QPushButton::clicked, this,
            [this] { Q_EMIT saveProfileRequested(editorValues()); });
    connect(load, &QPushButton::clicked, this, &TuningPanel::loadProfileRequested);
    setVehicle({});
}

void TuningPanel::setVehicle(const QString& name) {
    vehicle_label_->setText(name.isEmpty() ? tr("No vehicle selected")
                                           : tr("Gains of %1").arg(name));
}

void TuningPanel::setParams(const std::vector<TuningParam>& params) {
    loading_ = true;
    vehicle_.clear();
    snapshot_.clear();
    applied_.clear();
    for (auto& [name, s] : editors_) {
        s->setEnabled(false);
        showUnknown(s);
    }
    for (const TuningParam& p : params) {
        const auto it = editors_.find(p.fullName());
        if (it == editors_.end()) {
            continue;
        }
        QDoubleSpinBox* s = it->second;
        s->setDecimals(decimalsFor(p.max, p.integer));
        s->setRange(p.min, p.max);
        s->setSuffix(p.unit.isEmpty() ? QString() : QStringLiteral(" ") + p.unit);
        integer_[p.fullName()] = p.integer;
        if (p.value) {
            s->setSpecialValueText(QString());
            s->setValue(*p.value);
        } else {
            showUnknown(s);  // the default would look like the vehicle's value
        }
        s->setEnabled(!p.read_only && p.value.has_value());
        if (p.value) {
            vehicle_[p.fullName()] = *p.value;
            snapshot_[p.fullName()] = *p.value;
        }
        markDirty(p.fullName());
    }
    loading_ = false;
}

bool TuningPanel::differs(const QString& name, double v) const {
    const auto it = vehicle_.find(name);
    if (it == vehicle_.end()) {
        return false;
    }
    const QDoubleSpinBox* s = editors_.at(name);
    // Equal within the editor's resolution: a float read back need not match to the last digit.
    return std::fabs(it->second - v) > 0.5 * std::pow(10.0, -s->decimals());
}

void TuningPanel::markDirty(const QString& name) {
    QDoubleSpinBox* s = editors_.at(name);
    QFont f = s->font();
    f.setBold(differs(name, s->value()));
    s->setFont(f);
}

void TuningPanel::updateValue(const QString& fullName, double value) {
    const auto it = editors_.find(fullName);
    if (it == editors_.end()) {
        return;
    }
    QDoubleSpinBox* s = it->second;
    const bool wasEdited = differs(fullName, s->value());
    const bool first = vehicle_.count(fullName) == 0;
    vehicle_[fullName] = value;
    if (first) {
        snapshot_[fullName] = value;
        s->setSpecialValueText(QString());
        s->setEnabled(true);
    }
    if (!wasEdited || first) {
        loading_ = true;
        s->setValue(value);
        loading_ = false;
    }
    markDirty(fullName);
}

std::vector<QString> TuningPanel::setEditorValues(const std::vector<ParamValue>& values) {
    std::vector<QString> set;
    for (const ParamValue& v : values) {
        if (setEditorValue(v.name, v.value)) {
            set.push_back(v.name);
        }
    }
    return set;
}

bool TuningPanel::setEditorValue(const QString& fullName, double value) {
    const auto it = editors_.find(fullName);
    if (it == editors_.end() || !it->second->isEnabled()) {
        return false;
    }
    it->second->setValue(value);  // QDoubleSpinBox clamps to the limits
    markDirty(fullName);
    return true;
}

std::optional<double> TuningPanel::editorValue(const QString& fullName) const {
    const auto it = editors_.find(fullName);
    if (it == editors_.end()) {
        return std::nullopt;
    }
    return it->second->value();
}

QDoubleSpinBox* TuningPanel::editor(const QString& fullName) const {
    const auto it = editors_.find(fullName);
    return it == editors_.end() ? nullptr : it->second;
}

std::vector<ParamValue> TuningPanel::editorValues() const {
    std::vector<ParamValue> out;
    for (const auto& [name, s] : editors_) {
        if (s->isEnabled()) {
            out.push_back({name, s->value()});
        }
    }
    return out;
}

std::vector<ParamValue> TuningPanel::editedValues() const {
    std::vector<ParamValue> out;
    for (const auto& [name, s] : editors_) {
        if (s->isEnabled() && differs(name, s->value())) {
            out.push_back({name, s->value()});
        }
    }
    return out;
}

ApplyTarget TuningPanel::target() const {
    return static_cast<ApplyTarget>(target_->currentData().toInt());
}

void TuningPanel::setTarget(ApplyTarget t) {
    target_->setCurrentIndex(target_->findData(static_cast<int>(t)));
}

void TuningPanel::apply() {
    const std::vector<ParamValue> edits = editedValues();
    if (edits.empty()) {
        setStatusText(tr("Nothing to apply: no gain differs from the vehicle's."));
        return;
    }
    for (const ParamValue& v : edits) {
        if (std::find(applied_.begin(), applied_.end(), v.name) == applied_.end()) {
            applied_.push_back(v.name);
        }
    }
    applied_target_ = target();
    setStatusText(tr("Writing %n gain(s)…", nullptr, static_cast<int>(edits.size())));
    Q_EMIT applyRequested(applied_target_, edits);
}

void TuningPanel::revert() {
    std::vector<ParamValue> restore;
    for (const auto& [name, v] : snapshot_) {
        QDoubleSpinBox* s = editors_.at(name);
        s->setValue(v);
        markDirty(name);
        if (std::find(applied_.begin(), applied_.end(), name) != applied_.end()) {
            restore.push_back({name, v});
        }
    }
    applied_.clear();
    if (!restore.empty()) {
        setStatusText(tr("Writing back %n gain(s) from before the edits…", nullptr,
                         static_cast<int>(restore.size())));
        Q_EMIT applyRequested(applied_target_, restore);
    } else {
        setStatusText(tr("Edits discarded."));
    }
}

void TuningPanel::setStatusText(const QString& text) {
    status_->setText(text);
}

QString TuningPanel::statusText() const {
    return status_->text();
}

}  // namespace ns::widgets
