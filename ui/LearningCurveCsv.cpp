#include "ui/LearningCurveCsv.h"

#include "calibration/CsvTable.h"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <cmath>
#include <limits>
#include <map>

namespace sc::ui {

using calibration::CsvTable;
using calibration::Expected;
using calibration::makeError;

namespace {

QString optionalNumber(const std::optional<double> &v)
{
    return v ? QString::number(*v, 'g', 17) : QString();
}

QString flat(QString text)
{
    text.replace(QLatin1Char(','), QLatin1Char(';'));
    text.replace(QLatin1Char('\r'), QLatin1Char(' '));
    text.replace(QLatin1Char('\n'), QLatin1Char(' '));
    return text;
}

/// Reads the cells of one row against the header, naming file, line and column on error.
class RowReader
{
public:
    RowReader(const CsvTable &table, const CsvTable::Row &row, const std::map<QString, int> &columns)
        : m_table(table)
        , m_row(row)
        , m_columns(columns)
    { }

    QString text(const QString &name) const { return m_row.cells.at(m_columns.at(name)); }

    Expected<long long> integer(const QString &name, long long min) const
    {
        const QString cell = text(name);
        bool ok = false;
        const long long v = cell.toLongLong(&ok);
        if (!ok)
            return fail(QStringLiteral("'%1' is not an integer").arg(cell), name);
        if (v < min)
            return fail(QStringLiteral("%1 is below the least allowed value %2").arg(v).arg(min), name);
        return v;
    }

    Expected<double> number(const QString &name, double min, double max) const
    {
        const auto v = m_table.number(m_row, m_columns.at(name));
        if (!v)
            return v.error();
        if (*v < min || *v > max)
            return fail(QStringLiteral("%1 is outside [%2, %3]").arg(*v).arg(min).arg(max), name);
        return *v;
    }

    Expected<std::optional<double>> optionalNumber(const QString &name, double min, double max) const
    {
        if (text(name).isEmpty())
            return std::optional<double> {};
        const auto v = number(name, min, max);
        if (!v)
            return v.error();
        return std::optional<double> {*v};
    }

    Expected<bool> boolean(const QString &name) const
    {
        const QString cell = text(name).toLower();
        if (cell == QLatin1String("1") || cell == QLatin1String("true"))
            return true;
        if (cell == QLatin1String("0") || cell == QLatin1String("false"))
            return false;
        return fail(QStringLiteral("'%1' is not a truth value (0, 1, true or false)").arg(text(name)), name);
    }

    calibration::Error fail(const QString &message, const QString &name) const
    {
        return makeError(message, m_table.source(), m_row.line, name);
    }

private:
    const CsvTable &m_table;
    const CsvTable::Row &m_row;
    const std::map<QString, int> &m_columns;
};

} // namespace

QStringList LearningCurveCsv::columns()
{
    return {QStringLiteral("run"),
            QStringLiteral("strategy"),
            QStringLiteral("part"),
            QStringLiteral("seed"),
            QStringLiteral("index"),
            QStringLiteral("success"),
            QStringLiteral("abort_reason"),
            QStringLiteral("moves"),
            QStringLiteral("task_moves"),
            QStringLiteral("visited_states"),
            QStringLiteral("new_states"),
            QStringLiteral("cycle_time_s"),
            QStringLiteral("gi_s"),
            QStringLiteral("gi_l"),
            QStringLiteral("experience_states")};
}

QString LearningCurveCsv::toText(std::span<const LearningCurveRun> runs)
{
    QString out = QStringLiteral("# SplineCell learning curves: one row per assembly\n");
    out += columns().join(QLatin1Char(',')) + QLatin1Char('\n');
    int runNumber = 0;
    for (const LearningCurveRun &run : runs) {
        ++runNumber;
        for (const LearningCurveRun::Point &p : run.points) {
            const QStringList cells {QString::number(runNumber),
                                     flat(run.strategy),
                                     flat(run.part),
                                     run.seed ? QString::number(*run.seed) : QString(),
                                     QString::number(p.index),
                                     p.success ? QStringLiteral("1") : QStringLiteral("0"),
                                     flat(p.abortReason),
                                     QString::number(p.moves),
                                     QString::number(p.taskMoves),
                                     QString::number(p.visitedStates),
                                     QString::number(p.newStates),
                                     QString::number(p.cycleTimeS, 'g', 17),
                                     optionalNumber(p.giS),
                                     optionalNumber(p.giL),
                                     QString::number(p.experienceStates)};
            out += cells.join(QLatin1Char(',')) + QLatin1Char('\n');
        }
    }
    return out;
}

Expected<void> LearningCurveCsv::write(const QString &path, std::span<const LearningCurveRun> runs)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
        return makeError(QStringLiteral("cannot write: %1").arg(file.errorString()), path);
    file.write(toText(runs).toUtf8());
    if (!file.commit())
        return makeError(QStringLiteral("cannot write: %1").arg(file.errorString()), path);
    return {};
}

Expected<std::vector<LearningCurveRun>> LearningCurveCsv::parse(const QString &text, const QString &source,
                                                                const QString &origin)
{
    const auto table = CsvTable::parse(text, source);
    if (!table)
        return table.error();
    std::map<QString, int> columns;
    for (const QString &name : LearningCurveCsv::columns()) {
        const int c = table->column(name);
        if (c < 0)
            return makeError(QStringLiteral("the header has no column '%1'").arg(name), source,
                             table->headerLine(), name);
        columns[name] = c;
    }
    if (table->rows().empty())
        return makeError(QStringLiteral("has no assemblies: no rows after the header"), source);

    std::vector<LearningCurveRun> runs;
    std::map<long long, std::size_t> runIndex; // run number → position in runs
    for (const CsvTable::Row &row : table->rows()) {
        const RowReader r(*table, row, columns);
        const auto number = r.integer(QStringLiteral("run"), 1);
        if (!number)
            return number.error();
        const QString strategy = r.text(QStringLiteral("strategy"));
        const QString part = r.text(QStringLiteral("part"));
        if (strategy.isEmpty())
            return r.fail(QStringLiteral("missing value"), QStringLiteral("strategy"));
        if (part.isEmpty())
            return r.fail(QStringLiteral("missing value"), QStringLiteral("part"));
        std::optional<std::uint64_t> seed;
        if (const QString s = r.text(QStringLiteral("seed")); !s.isEmpty()) {
            bool ok = false;
            seed = s.toULongLong(&ok);
            if (!ok)
                return r.fail(QStringLiteral("'%1' is not a seed (an unsigned integer)").arg(s),
                              QStringLiteral("seed"));
        }
        auto found = runIndex.find(*number);
        if (found == runIndex.end()) {
            LearningCurveRun run;
            run.source = LearningCurveRun::Source::Csv;
            run.origin = origin;
            run.strategy = strategy;
            run.part = part;
            run.seed = seed;
            found = runIndex.emplace(*number, runs.size()).first;
            runs.push_back(std::move(run));
        }
        LearningCurveRun &run = runs[found->second];
        if (run.strategy != strategy)
            return r.fail(QStringLiteral("run %1 changes strategy from '%2' to '%3'")
                              .arg(*number)
                              .arg(run.strategy, strategy),
                          QStringLiteral("strategy"));
        if (run.part != part)
            return r.fail(
                QStringLiteral("run %1 changes part from '%2' to '%3'").arg(*number).arg(run.part, part),
                QStringLiteral("part"));

        LearningCurveRun::Point p;
        const auto index = r.integer(QStringLiteral("index"), 0);
        if (!index)
            return index.error();
        if (!run.points.empty() && *index <= run.points.back().index)
            return r.fail(QStringLiteral("index %1 does not follow %2 in run %3")
                              .arg(*index)
                              .arg(run.points.back().index)
                              .arg(*number),
                          QStringLiteral("index"));
        const auto success = r.boolean(QStringLiteral("success"));
        if (!success)
            return success.error();
        const auto moves = r.integer(QStringLiteral("moves"), 0);
        if (!moves)
            return moves.error();
        const auto taskMoves = r.integer(QStringLiteral("task_moves"), 0);
        if (!taskMoves)
            return taskMoves.error();
        if (*taskMoves > *moves)
            return r.fail(QStringLiteral("%1 task moves exceed the %2 moves").arg(*taskMoves).arg(*moves),
                          QStringLiteral("task_moves"));
        const auto visited = r.integer(QStringLiteral("visited_states"), 0);
        if (!visited)
            return visited.error();
        const auto fresh = r.integer(QStringLiteral("new_states"), 0);
        if (!fresh)
            return fresh.error();
        if (*fresh > *visited)
            return r.fail(
                QStringLiteral("%1 new states exceed the %2 visited states").arg(*fresh).arg(*visited),
                QStringLiteral("new_states"));
        const auto cycle = r.number(QStringLiteral("cycle_time_s"), 0.0, std::numeric_limits<double>::max());
        if (!cycle)
            return cycle.error();
        const auto giS = r.optionalNumber(QStringLiteral("gi_s"), 0.0, 1.0);
        if (!giS)
            return giS.error();
        const auto giL = r.optionalNumber(QStringLiteral("gi_l"), 0.0, 1.0);
        if (!giL)
            return giL.error();
        const auto states = r.integer(QStringLiteral("experience_states"), 0);
        if (!states)
            return states.error();
        p.index = static_cast<int>(*index);
        p.success = *success;
        p.abortReason = r.text(QStringLiteral("abort_reason"));
        p.moves = static_cast<int>(*moves);
        p.taskMoves = static_cast<int>(*taskMoves);
        p.visitedStates = static_cast<int>(*visited);
        p.newStates = static_cast<int>(*fresh);
        p.cycleTimeS = *cycle;
        p.giS = *giS;
        p.giL = *giL;
        p.experienceStates = *states;
        run.points.push_back(std::move(p));
    }
    return runs;
}

Expected<std::vector<LearningCurveRun>> LearningCurveCsv::read(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return makeError(QStringLiteral("cannot read: %1").arg(file.errorString()), path);
    return parse(QString::fromUtf8(file.readAll()), path, QFileInfo(path).fileName());
}

} // namespace sc::ui
