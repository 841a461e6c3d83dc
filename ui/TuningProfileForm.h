#pragma once

#include "calibration/Error.h"
#include "core/learning/TuningProfile.h"

#include <QString>
#include <QWidget>

#include <functional>
#include <map>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace sc::ui {

/**
 * @brief Editor of every tuning-profile setting an engineer tunes (issue 7): region edges per
 * axis and sign, weights, force thresholds, increments, rotation search, spiral, termination
 * and start moves, in the units of the profile file (N, N·m, mm, deg).
 *
 * Each editor's objectName is its JSON field path ("edges.Fz.negative[2]", "increments.z_mm"),
 * so that a validation message, a diff row and a test all name the same thing. Spin box ranges
 * are wide on purpose: a wrong value must be typeable so that the validation says why it is
 * wrong. Corrective moves are kept as loaded (edit them in the JSON file).
 */
class TuningProfileForm : public QWidget
{
    Q_OBJECT
public:
    explicit TuningProfileForm(QWidget *parent = nullptr);
    ~TuningProfileForm() override;

    /// @brief Shows @p profile (does not emit edited()).
    void setProfile(const core::learning::TuningProfile &profile);
    /// @brief The profile as edited.
    core::learning::TuningProfile profile() const;
    /// @brief Replaces the region edges (a proposal) and emits edited().
    void setEdges(const std::array<core::learning::AxisEdges, core::learning::kAxes> &edges);

    /// @brief Marks the editors named by @p problems (by field path) and clears the others.
    void markProblems(const std::vector<calibration::Error> &problems);
    /// @brief The editor of JSON field @p field, or null.
    QWidget *editor(const QString &field) const;
    /// @brief Field paths of the marked editors.
    QStringList markedFields() const;

Q_SIGNALS:
    /// @brief The user changed a value.
    void edited();

private:
    using Profile = core::learning::TuningProfile;
    struct DoubleField
    {
        QDoubleSpinBox *box = nullptr;
        std::function<double &(Profile &)> ref;
        double toFile = 1.0; ///< SI → file unit
    };
    struct IntField
    {
        QSpinBox *box = nullptr;
        std::function<int &(Profile &)> ref;
    };

    QDoubleSpinBox *addDouble(const QString &field, std::function<double &(Profile &)> ref, double toFile,
                              double min, double max, int decimals, const QString &suffix);
    QSpinBox *addInt(const QString &field, std::function<int &(Profile &)> ref, int min, int max);
    QWidget *buildEdges();
    QWidget *buildSettings();
    void emitEdited();

    Profile m_base; ///< what the form does not edit comes from here
    std::vector<DoubleField> m_doubles;
    std::vector<IntField> m_ints;
    std::map<QString, QWidget *> m_editors;
    QStringList m_marked;
    QLineEdit *m_name = nullptr;
    QLineEdit *m_description = nullptr;
    QLineEdit *m_seed = nullptr;
    QLineEdit *m_searchSizes = nullptr;
    QComboBox *m_distribution = nullptr;
    QCheckBox *m_positiveFirst = nullptr;
    bool m_loading = false;
};

} // namespace sc::ui
