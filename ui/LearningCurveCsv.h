#pragma once

#include "calibration/Expected.h"
#include "ui/LearningCurveRun.h"

#include <QString>

#include <span>
#include <vector>

namespace sc::ui {

/**
 * @brief The learning curves' data as CSV, one row per assembly, so that a run exported once
 * can be overlaid later (or read by a spreadsheet):
 *
 *     run,strategy,part,seed,index,success,abort_reason,moves,task_moves,visited_states,new_states,cycle_time_s,gi_s,gi_l,experience_states
 *
 * `run` numbers the runs of the file from 1; an empty gi_s / gi_l / seed means "none". The
 * table has no quoting (calibration::CsvTable), so commas and line breaks in an abort reason
 * are written as ';' and ' '. Reading checks every field and names file, line and column.
 */
class LearningCurveCsv
{
public:
    static QStringList columns();

    static QString toText(std::span<const LearningCurveRun> runs);
    static calibration::Expected<void> write(const QString &path, std::span<const LearningCurveRun> runs);

    /// @brief Runs of @p text (source: the name errors give); they come back as Source::Csv
    /// runs whose origin is @p origin.
    static calibration::Expected<std::vector<LearningCurveRun>>
    parse(const QString &text, const QString &source, const QString &origin);
    static calibration::Expected<std::vector<LearningCurveRun>> read(const QString &path);
};

} // namespace sc::ui
