#pragma once
// The mapping editor's model (Qt Core; the view comes with the main window): one row per action,
// columns action | input | invert | deadband | expo. Capture mode binds the next input the
// operator uses. The e-stop can never be left unbound, and no other action can take its input.
#include <QAbstractTableModel>
#include <QString>

#include "app/station/gamepad/action_mapping.hpp"
#include "app/station/gamepad/binding_capture.hpp"

namespace ns::station {
// actionLabel(a) in the operator's language (context ns::station::GamepadAction).
QString actionText(GamepadAction a);
}  // namespace ns::station

namespace ns::station {

class MappingEditorModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        ActionColumn,
        InputColumn,
        InvertColumn,
        DeadbandColumn,
        ExpoColumn,
        ColumnCount
    };

    explicit MappingEditorModel(QObject* parent = nullptr);

    const ActionMapping& mapping() const { return mapping_; }
    void setMapping(const ActionMapping& m);
    void resetToDefaults() { setMapping(ActionMapping::defaults()); }

    static GamepadAction actionAt(int row) { return static_cast<GamepadAction>(row); }

    // Capture: the next input used on the gamepad binds to `row`'s action.
    void startCapture(int row, const GamepadState& baseline);
    void cancelCapture();
    int captureRow() const;  // −1 when not capturing
    // Feed every fresh state while capturing. True when this state completed a capture.
    bool feed(const GamepadState& s);
    // Binds directly (what a finished capture does). False, with the reason, if refused.
    bool bind(int row, const CapturedInput& input, QString* message = nullptr);
    bool clearBinding(int row, QString* message = nullptr);

    bool load(const QString& path, QString* error = nullptr);
    bool save(const QString& path, QString* error = nullptr) const;

    // A line for each pair of actions sharing an input; empty when there are none.
    QString conflictText() const;

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

Q_SIGNALS:
    void mappingChanged();
    void captureStarted(int row);
    void captureFinished(int row, bool bound, const QString& message);

private:
    void rowChanged(int row);

    ActionMapping mapping_;
    BindingCapture capture_;
};

}  // namespace ns::station
