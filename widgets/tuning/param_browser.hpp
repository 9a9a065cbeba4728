#pragma once
// The parameter browser: the vehicle's TOC as a tree by group with a filter box, type, access,
// unit, current and default value; the value is edited in place (a spin box held to the
// parameter's limits) and the edit becomes a write request. "Read all" asks for fresh values.
#include <QWidget>

#include "widgets/tuning/param_tree_model.hpp"

class QLabel;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QTreeView;

namespace ns::widgets {

class ParamBrowser : public QWidget {
    Q_OBJECT

public:
    explicit ParamBrowser(QWidget* parent = nullptr);

    void setVehicle(const QString& name);  // shown in the header; "" = none
    void setParams(const std::vector<TuningParam>& params);
    bool updateValue(const QString& fullName, double value) {
        return model_->updateValue(fullName, value);
    }
    void writeFailed(const QString& fullName, const QString& why);
    void setStatusText(const QString& text);
    void setFilterText(const QString& text);

    ParamTreeModel* model() { return model_; }
    QSortFilterProxyModel* proxy() { return proxy_; }
    QTreeView* view() { return view_; }
    QLineEdit* filterEdit() { return filter_; }
    QString statusText() const;
    int visibleParamCount() const;  // parameters (not groups) that pass the filter

Q_SIGNALS:
    void writeRequested(const QString& fullName, double value);
    void readAllRequested();

private:
    ParamTreeModel* model_;
    QSortFilterProxyModel* proxy_;
    QTreeView* view_;
    QLineEdit* filter_;
    QLabel* vehicle_;
    QLabel* status_;
    QPushButton* read_all_;
};

}  // namespace ns::widgets
