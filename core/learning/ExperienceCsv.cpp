#include "core/learning/ExperienceCsv.h"

#include "calibration/Wrench.h"

#include <QFile>
#include <QSaveFile>
#include <QSet>
#include <QTextStream>

#include <cmath>

namespace sc::core::learning {

using calibration::Expected;
using calibration::makeError;

namespace {
const QString kMagic = QStringLiteral("# splinecell-experience 1");
const QString kHeader = QStringLiteral("sequence,assembly,step,phase,Fx,Fy,Fz,Mx,My,Mz,move,e");
} // namespace

Expected<void> ExperienceCsv::write(const QString &path, const std::vector<ExampleSequence> &sequences)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
        return makeError(QStringLiteral("cannot be written: ") + file.errorString(), path);
    QTextStream out(&file);
    out << kMagic << '\n' << kHeader << '\n';
    for (const ExampleSequence &seq : sequences) {
        for (std::size_t i = 0; i < seq.steps.size(); ++i) {
            const SequenceStep &st = seq.steps[i];
            const auto state = State::fromKey(st.state);
            if (!state)
                return makeError(QStringLiteral("sequence %1 step %2 holds an invalid state key %3")
                                     .arg(seq.id)
                                     .arg(i)
                                     .arg(st.state),
                                 path);
            out << seq.id << ',' << seq.assemblyId << ',' << i << ',' << taskPhaseName(state->phase);
            for (int a = 0; a < kAxes; ++a)
                out << ',' << state->level(a);
            out << ',' << st.move.name() << ',' << QString::number(st.e, 'g', 17) << '\n';
        }
    }
    out.flush();
    if (!file.commit())
        return makeError(QStringLiteral("cannot be written: ") + file.errorString(), path);
    return {};
}

Expected<std::vector<ExampleSequence>> ExperienceCsv::read(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return makeError(QStringLiteral("cannot be read: ") + file.errorString(), path);
    QTextStream in(&file);
    std::vector<ExampleSequence> out;
    QSet<uint> seen;
    int lineNo = 0;
    bool sawHeader = false;
    QString line;
    const QStringList columns = kHeader.split(QLatin1Char(','));
    while (in.readLineInto(&line)) {
        ++lineNo;
        const QString trimmed = line.trimmed();
        if (lineNo == 1) {
            if (trimmed != kMagic)
                return makeError(
                    QStringLiteral("is not a SplineCell experience export (first line must be '%1')")
                        .arg(kMagic),
                    path, lineNo);
            continue;
        }
        if (trimmed.isEmpty() || trimmed.startsWith(QLatin1Char('#')))
            continue;
        if (!sawHeader) {
            if (trimmed != kHeader)
                return makeError(QStringLiteral("the header must be '%1'").arg(kHeader), path, lineNo);
            sawHeader = true;
            continue;
        }
        const QStringList f = trimmed.split(QLatin1Char(','));
        if (f.size() != columns.size())
            return makeError(QStringLiteral("has %1 fields, expected %2").arg(f.size()).arg(columns.size()),
                             path, lineNo);
        bool ok = false;
        const uint seqId = f[0].toUInt(&ok);
        if (!ok || seqId == 0)
            return makeError(QStringLiteral("'%1' is not a sequence number (1 or more)").arg(f[0]), path,
                             lineNo, columns[0]);
        const qlonglong assembly = f[1].toLongLong(&ok);
        if (!ok || assembly < 0)
            return makeError(QStringLiteral("'%1' is not an assembly id").arg(f[1]), path, lineNo,
                             columns[1]);
        const uint step = f[2].toUInt(&ok);
        if (!ok)
            return makeError(QStringLiteral("'%1' is not a step number").arg(f[2]), path, lineNo, columns[2]);
        const auto phase = taskPhaseFromName(f[3]);
        if (!phase)
            return makeError(
                QStringLiteral("'%1' is not a phase (approach, fine-motion, insertion)").arg(f[3]), path,
                lineNo, columns[3]);
        State state;
        state.phase = *phase;
        for (int a = 0; a < kAxes; ++a) {
            const QString &cell = f[4 + a];
            const int l = cell.toInt(&ok);
            if (!ok || l < -kMaxLevel || l > kMaxLevel)
                return makeError(QStringLiteral("'%1' is not a level −5…+5").arg(cell), path, lineNo,
                                 columns[4 + a]);
            state.levels[static_cast<std::size_t>(a)] = static_cast<std::int8_t>(l);
        }
        const auto move = Move::parse(f[10]);
        if (!move)
            return makeError(QStringLiteral("'%1' is not a move").arg(f[10]), path, lineNo, columns[10]);
        const double e = f[11].toDouble(&ok);
        if (!ok || !std::isfinite(e) || e < 0.0)
            return makeError(QStringLiteral("'%1' is not an E value (a number ≥ 0)").arg(f[11]), path, lineNo,
                             columns[11]);

        if (out.empty() || out.back().id != seqId) {
            if (seen.contains(seqId))
                return makeError(
                    QStringLiteral("sequence %1 continues after another sequence began").arg(seqId), path,
                    lineNo, columns[0]);
            seen.insert(seqId);
            ExampleSequence seq;
            seq.id = seqId;
            seq.assemblyId = assembly;
            out.push_back(std::move(seq));
        }
        ExampleSequence &seq = out.back();
        if (step != seq.steps.size())
            return makeError(QStringLiteral("step %1 of sequence %2 out of order (expected %3)")
                                 .arg(step)
                                 .arg(seqId)
                                 .arg(seq.steps.size()),
                             path, lineNo, columns[2]);
        seq.steps.push_back(SequenceStep {state.key(), *move, e});
    }
    if (!sawHeader)
        return makeError(QStringLiteral("has no header line '%1'").arg(kHeader), path, lineNo);
    return out;
}

} // namespace sc::core::learning
