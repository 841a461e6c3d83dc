#include "ui/TuningProfileForm.h"

#include "calibration/Units.h"
#include "calibration/Wrench.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpressionValidator>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace sc::ui {

namespace {

using core::learning::kAxes;
using core::learning::kMaxLevel;
using core::learning::StartMoveDistribution;
using core::learning::TuningProfile;
namespace units = calibration::units;

constexpr double kToMm = 1.0 / units::kMetrePerMm;
constexpr double kToDeg = 1.0 / units::kRadPerDeg;
const char *kProblemStyle = "background-color: #ffd6d6;";
constexpr int kEdgeBoxPaddingPx = 14; ///< a spin box's frame and text margins

QString axisName(std::size_t a)
{
    return QString::fromLatin1(calibration::Wrench::kAxisNames[a]);
}

} // namespace

TuningProfileForm::TuningProfileForm(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("tuningProfileForm"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    auto *identity = new QFormLayout;
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("name"));
    m_editors[QStringLiteral("name")] = m_name;
    m_description = new QLineEdit(this);
    m_description->setObjectName(QStringLiteral("description"));
    m_editors[QStringLiteral("description")] = m_description;
    identity->addRow(tr("Name:"), m_name);
    identity->addRow(tr("Description:"), m_description);
    connect(m_name, &QLineEdit::textEdited, this, &TuningProfileForm::emitEdited);
    connect(m_description, &QLineEdit::textEdited, this, &TuningProfileForm::emitEdited);
    layout->addLayout(identity);
    layout->addWidget(buildEdges());
    layout->addWidget(buildSettings());
    layout->addStretch(1);
    setProfile(TuningProfile {});
}

TuningProfileForm::~TuningProfileForm() = default;

QDoubleSpinBox *TuningProfileForm::addDouble(const QString &field, std::function<double &(Profile &)> ref,
                                             double toFile, double min, double max, int decimals,
                                             const QString &suffix)
{
    auto *box = new QDoubleSpinBox(this);
    box->setObjectName(field);
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setSingleStep(std::pow(10.0, -std::min(decimals, 2)));
    box->setKeyboardTracking(true);
    box->setAccelerated(true);
    if (!suffix.isEmpty()) // "1.000°" but "0.5000 mm"
        box->setSuffix(suffix == QStringLiteral("°") ? suffix : QLatin1Char(' ') + suffix);
    box->setToolTip(field);
    box->setMaximumWidth(110);
    connect(box, &QDoubleSpinBox::valueChanged, this, &TuningProfileForm::emitEdited);
    m_doubles.push_back({box, std::move(ref), toFile});
    m_editors[field] = box;
    return box;
}

QSpinBox *TuningProfileForm::addInt(const QString &field, std::function<int &(Profile &)> ref, int min,
                                    int max)
{
    auto *box = new QSpinBox(this);
    box->setObjectName(field);
    box->setRange(min, max);
    box->setToolTip(field);
    connect(box, &QSpinBox::valueChanged, this, &TuningProfileForm::emitEdited);
    m_ints.push_back({box, std::move(ref)});
    m_editors[field] = box;
    return box;
}

QWidget *TuningProfileForm::buildEdges()
{
    auto *group = new QGroupBox(tr("Region edges (lowest magnitude of levels 1–5, §7.3.4)"), this);
    auto *grid = new QGridLayout(group);
    for (int k = 0; k < kMaxLevel; ++k)
        grid->addWidget(new QLabel(tr("level %1").arg(k + 1), group), 0, k + 1, Qt::AlignCenter);
    int row = 1;
    for (std::size_t a = 0; a < kAxes; ++a) {
        const bool moment = a >= 3;
        for (const bool negative : {true, false}) {
            const QString side = negative ? QStringLiteral("negative") : QStringLiteral("positive");
            grid->addWidget(
                new QLabel(QStringLiteral("%1 %2 (%3)")
                               .arg(axisName(a), negative ? QStringLiteral("−") : QStringLiteral("+"),
                                    moment ? QStringLiteral("N·m") : QStringLiteral("N")),
                           group),
                row, 0);
            for (std::size_t k = 0; k < static_cast<std::size_t>(kMaxLevel); ++k) {
                auto *box = addDouble(QStringLiteral("edges.%1.%2[%3]").arg(axisName(a), side).arg(k),
                                      [a, k, negative](Profile &p) -> double & {
                                          return negative ? p.edges[a].negative[k] : p.edges[a].positive[k];
                                      },
                                      1.0, 0.0, moment ? 100.0 : 10000.0, moment ? 5 : 3,
                                      {}); // unit in the row label
                // A table of 60 numbers, typed (or wheeled, or stepped with the arrow keys):
                // without arrow buttons the five columns leave the histograms beside the
                // form room in a 1280 px window.
                box->setButtonSymbols(QAbstractSpinBox::NoButtons);
                box->setAlignment(Qt::AlignRight);
                box->setMaximumWidth(box->fontMetrics().horizontalAdvance(
                                         moment ? QStringLiteral("100.00000") : QStringLiteral("10000.000"))
                                     + kEdgeBoxPaddingPx);
                grid->addWidget(box, row, static_cast<int>(k) + 1);
            }
            ++row;
        }
    }
    return group;
}

QWidget *TuningProfileForm::buildSettings()
{
    auto *box = new QWidget(this);
    auto *layout = new QGridLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);

    auto *weights = new QGroupBox(tr("Weights w(level), 0.5–1.0 (§6.7)"), box);
    // Two rows of three: one row of six is wider than the edge grid above and would widen the form.
    auto *wl = new QGridLayout(weights);
    constexpr int kWeightsPerRow = 3;
    for (std::size_t l = 0; l <= static_cast<std::size_t>(kMaxLevel); ++l) {
        const int r = static_cast<int>(l) / kWeightsPerRow;
        const int c = 2 * (static_cast<int>(l) % kWeightsPerRow);
        wl->addWidget(new QLabel(tr("level %1:").arg(l), weights), r, c, Qt::AlignRight);
        wl->addWidget(addDouble(QStringLiteral("weights[%1]").arg(l),
                                [l](Profile &p) -> double & { return p.weights[l]; }, 1.0, 0.0, 2.0, 3, {}),
                      r, c + 1);
    }
    wl->setColumnStretch(2 * kWeightsPerRow, 1);
    // One column of groups: side by side they made the form wider than the edge grid.
    layout->addWidget(weights, 0, 0);

    auto *thresholds = new QGroupBox(tr("Force thresholds (§7.3.1)"), box);
    auto *tl = new QFormLayout(thresholds);
    for (int a = 0; a < 3; ++a) {
        const QString base = QStringLiteral("thresholds_N.%1").arg(axisName(static_cast<std::size_t>(a)));
        auto ref = [a](Profile &p) -> core::learning::ForceThreshold & {
            return a == 0 ? p.fx : a == 1 ? p.fy : p.fz;
        };
        auto *row = new QHBoxLayout;
        row->addWidget(addDouble(
            base + QStringLiteral(".lower"), [ref](Profile &p) -> double & { return ref(p).lower; }, 1.0,
            -10000.0, 10000.0, 2, QStringLiteral("N")));
        row->addWidget(addDouble(
            base + QStringLiteral(".upper"), [ref](Profile &p) -> double & { return ref(p).upper; }, 1.0,
            -10000.0, 10000.0, 2, QStringLiteral("N")));
        tl->addRow(tr("%1 lower / upper:").arg(axisName(static_cast<std::size_t>(a))), row);
    }
    layout->addWidget(thresholds, 1, 0);

    auto *motion = new QGroupBox(tr("Increments and rotation search (§7.3.1, §5.6)"), box);
    auto *ml = new QFormLayout(motion);
    ml->addRow(tr("X/Y increment:"),
               addDouble(
                   QStringLiteral("increments.xy_mm"), [](Profile &p) -> double & { return p.increments.xy; },
                   kToMm, 0.0, 100.0, 4, QStringLiteral("mm")));
    ml->addRow(tr("Z increment:"),
               addDouble(
                   QStringLiteral("increments.z_mm"), [](Profile &p) -> double & { return p.increments.z; },
                   kToMm, 0.0, 100.0, 4, QStringLiteral("mm")));
    ml->addRow(tr("θ increment:"),
               addDouble(
                   QStringLiteral("increments.theta_deg"),
                   [](Profile &p) -> double & { return p.increments.theta; }, kToDeg, 0.0, 360.0, 3,
                   QStringLiteral("°")));
    ml->addRow(tr("Rotation step:"),
               addDouble(
                   QStringLiteral("rotation_search.step_deg"),
                   [](Profile &p) -> double & { return p.rotation.step; }, kToDeg, 0.0, 360.0, 3,
                   QStringLiteral("°")));
    ml->addRow(tr("Rotation limit:"),
               addDouble(
                   QStringLiteral("rotation_search.limit_deg"),
                   [](Profile &p) -> double & { return p.rotation.limit; }, kToDeg, 0.0, 720.0, 3,
                   QStringLiteral("°")));
    m_positiveFirst = new QCheckBox(tr("clockwise (+θ) first"), motion);
    m_positiveFirst->setObjectName(QStringLiteral("rotation_search.positive_first"));
    m_editors[m_positiveFirst->objectName()] = m_positiveFirst;
    connect(m_positiveFirst, &QCheckBox::toggled, this, &TuningProfileForm::emitEdited);
    ml->addRow(QString(), m_positiveFirst);
    layout->addWidget(motion, 2, 0);

    auto *spiral = new QGroupBox(tr("Spiral search (§5.6)"), box);
    auto *sl = new QFormLayout(spiral);
    sl->addRow(tr("Pitch:"),
               addDouble(
                   QStringLiteral("spiral.pitch_mm"), [](Profile &p) -> double & { return p.spiral.pitch; },
                   kToMm, 0.0, 100.0, 4, QStringLiteral("mm")));
    sl->addRow(tr("Arc step:"),
               addDouble(
                   QStringLiteral("spiral.arc_step_mm"),
                   [](Profile &p) -> double & { return p.spiral.arcStep; }, kToMm, 0.0, 100.0, 4,
                   QStringLiteral("mm")));
    sl->addRow(tr("Max radius:"),
               addDouble(
                   QStringLiteral("spiral.max_radius_mm"),
                   [](Profile &p) -> double & { return p.spiral.maxRadius; }, kToMm, 0.0, 100.0, 4,
                   QStringLiteral("mm")));
    sl->addRow(tr("Set move in Y:"),
               addDouble(
                   QStringLiteral("spiral.set_move_y_mm"),
                   [](Profile &p) -> double & { return p.spiral.setMoveY; }, kToMm, 0.0, 1000.0, 3,
                   QStringLiteral("mm")));
    sl->addRow(tr("Set moves:"),
               addInt(
                   QStringLiteral("spiral.max_set_moves"),
                   [](Profile &p) -> int & { return p.spiral.maxSetMoves; }, -1, 1000));
    layout->addWidget(spiral, 3, 0);

    auto *term = new QGroupBox(tr("Termination (§6.5, §5.6)"), box);
    auto *te = new QFormLayout(term);
    te->addRow(tr("Bottom tolerance:"),
               addDouble(
                   QStringLiteral("termination.bottom_tolerance_mm"),
                   [](Profile &p) -> double & { return p.termination.bottomTolerance; }, kToMm, 0.0, 100.0, 4,
                   QStringLiteral("mm")));
    te->addRow(tr("Point-contact force:"),
               addDouble(
                   QStringLiteral("termination.point_contact_force_N"),
                   [](Profile &p) -> double & { return p.termination.pointContactForce; }, 1.0, -1000.0,
                   1000.0, 2, QStringLiteral("N")));
    te->addRow(tr("Contact force factor:"),
               addDouble(QStringLiteral("termination.contact_force_factor"),
                         [](Profile &p) -> double & { return p.termination.contactForceFactor; }, 1.0, 0.0,
                         100.0, 2, {}));
    te->addRow(tr("Bottom slope dFz/dz:"),
               addDouble(
                   QStringLiteral("termination.bottom_slope_N_per_mm"),
                   [](Profile &p) -> double & { return p.termination.bottomSlope; }, units::kMetrePerMm,
                   -1000.0, 1000.0, 3, QStringLiteral("N/mm")));
    te->addRow(tr("Jam restarts:"),
               addInt(
                   QStringLiteral("termination.max_jam_restarts"),
                   [](Profile &p) -> int & { return p.termination.maxJamRestarts; }, -1, 100));
    te->addRow(tr("Retract:"),
               addDouble(
                   QStringLiteral("termination.retract_mm"),
                   [](Profile &p) -> double & { return p.termination.retractDistance; }, kToMm, 0.0, 1000.0,
                   3, QStringLiteral("mm")));
    te->addRow(tr("Max moves:"),
               addInt(
                   QStringLiteral("termination.max_moves"),
                   [](Profile &p) -> int & { return p.termination.maxMoves; }, 0, 1000000));
    layout->addWidget(term, 4, 0);

    auto *start = new QGroupBox(tr("Start moves and search (§6.5, §7.3.6, Fig. 6.4)"), box);
    auto *st = new QFormLayout(start);
    m_distribution = new QComboBox(start);
    m_distribution->setObjectName(QStringLiteral("start_moves.distribution"));
    m_distribution->addItem(tr("Gaussian"), QStringLiteral("gaussian"));
    m_distribution->addItem(tr("Uniform"), QStringLiteral("uniform"));
    m_editors[m_distribution->objectName()] = m_distribution;
    connect(m_distribution, &QComboBox::currentIndexChanged, this, &TuningProfileForm::emitEdited);
    st->addRow(tr("Distribution:"), m_distribution);
    st->addRow(tr("Lateral spread:"),
               addDouble(
                   QStringLiteral("start_moves.lateral_spread_mm"),
                   [](Profile &p) -> double & { return p.startMoves.lateralSpread; }, kToMm, -100.0, 100.0, 4,
                   QStringLiteral("mm")));
    st->addRow(tr("Angular spread:"),
               addDouble(
                   QStringLiteral("start_moves.angular_spread_deg"),
                   [](Profile &p) -> double & { return p.startMoves.angularSpread; }, kToDeg, -360.0, 360.0,
                   3, QStringLiteral("°")));
    m_seed = new QLineEdit(start);
    m_seed->setObjectName(QStringLiteral("start_moves.seed"));
    m_seed->setValidator(
        new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[0-9]{1,20}")), m_seed));
    m_editors[m_seed->objectName()] = m_seed;
    connect(m_seed, &QLineEdit::textEdited, this, &TuningProfileForm::emitEdited);
    st->addRow(tr("Seed:"), m_seed);
    m_searchSizes = new QLineEdit(start);
    m_searchSizes->setObjectName(QStringLiteral("search_sizes"));
    m_searchSizes->setToolTip(tr("Sizes of the corrective-move search, in increments, e.g. 1, 2"));
    m_editors[m_searchSizes->objectName()] = m_searchSizes;
    connect(m_searchSizes, &QLineEdit::textEdited, this, &TuningProfileForm::emitEdited);
    st->addRow(tr("Search sizes:"), m_searchSizes);
    st->addRow(tr("GI_S skips first:"),
               addInt(
                   QStringLiteral("grading.exclude_first"),
                   [](Profile &p) -> int & { return p.gradingExcludeFirst; }, -1, 100000));
    layout->addWidget(start, 5, 0);
    return box;
}

void TuningProfileForm::setProfile(const TuningProfile &profile)
{
    m_loading = true;
    m_base = profile;
    Profile copy = profile;
    for (auto &f : m_doubles)
        f.box->setValue(f.ref(copy) * f.toFile);
    for (auto &f : m_ints)
        f.box->setValue(f.ref(copy));
    m_name->setText(profile.name);
    m_description->setText(profile.description);
    m_positiveFirst->setChecked(profile.rotation.positiveFirst);
    m_distribution->setCurrentIndex(profile.startMoves.kind == StartMoveDistribution::Kind::Gaussian ? 0 : 1);
    m_seed->setText(QString::number(profile.startMoves.seed));
    QStringList sizes;
    for (int s : profile.searchSizes)
        sizes << QString::number(s);
    m_searchSizes->setText(sizes.join(QStringLiteral(", ")));
    m_loading = false;
}

TuningProfile TuningProfileForm::profile() const
{
    Profile p = m_base;
    for (const auto &f : m_doubles) {
        // An untouched value stays exactly as loaded: the spin box's rounding must not show as an edit.
        double &v = f.ref(p);
        if (std::fabs(v * f.toFile - f.box->value()) > 0.5 * std::pow(10.0, -f.box->decimals()))
            v = f.box->value() / f.toFile;
    }
    for (const auto &f : m_ints)
        f.ref(p) = f.box->value();
    p.name = m_name->text();
    p.description = m_description->text();
    p.rotation.positiveFirst = m_positiveFirst->isChecked();
    p.startMoves.kind = m_distribution->currentIndex() == 0 ? StartMoveDistribution::Kind::Gaussian
                                                            : StartMoveDistribution::Kind::Uniform;
    bool ok = false;
    const auto seed = m_seed->text().toULongLong(&ok);
    if (ok)
        p.startMoves.seed = seed;
    p.searchSizes.clear();
    for (const QString &part : m_searchSizes->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool isInt = false;
        const int s = part.trimmed().toInt(&isInt);
        p.searchSizes.push_back(isInt ? s : 0); // 0 is refused by the validator, naming the entry
    }
    return p;
}

void TuningProfileForm::setEdges(const std::array<core::learning::AxisEdges, kAxes> &edges)
{
    Profile p = profile();
    p.edges = edges;
    setProfile(p);
    Q_EMIT edited();
}

QWidget *TuningProfileForm::editor(const QString &field) const
{
    const auto it = m_editors.find(field);
    return it == m_editors.end() ? nullptr : it->second;
}

void TuningProfileForm::markProblems(const std::vector<calibration::Error> &problems)
{
    for (const QString &f : m_marked) {
        if (QWidget *w = editor(f)) {
            w->setStyleSheet(QString());
            w->setToolTip(f);
        }
    }
    m_marked.clear();
    for (const auto &e : problems) {
        // "thresholds_N.Fx" (both values non-finite) marks the lower and the upper editor.
        for (const auto &[field, w] : m_editors) {
            if (field == e.field || field.startsWith(e.field + QLatin1Char('.'))
                || e.field.startsWith(field + QLatin1Char('['))) {
                w->setStyleSheet(QString::fromLatin1(kProblemStyle));
                w->setToolTip(QStringLiteral("%1: %2").arg(field, e.message));
                if (!m_marked.contains(field))
                    m_marked << field;
            }
        }
    }
}

QStringList TuningProfileForm::markedFields() const
{
    return m_marked;
}

void TuningProfileForm::emitEdited()
{
    if (!m_loading)
        Q_EMIT edited();
}

} // namespace sc::ui
