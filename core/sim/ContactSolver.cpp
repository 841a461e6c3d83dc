#include "core/sim/ContactSolver.h"
#include "calibration/Units.h"

#include <algorithm>
#include <cmath>

namespace sc::core::sim {

namespace {

constexpr double kPi = calibration::units::kPi;

struct V2
{
    double u = 0.0;
    double z = 0.0;
};

inline V2 operator+(V2 a, V2 b)
{
    return {a.u + b.u, a.z + b.z};
}
inline V2 operator-(V2 a, V2 b)
{
    return {a.u - b.u, a.z - b.z};
}
inline V2 operator*(double k, V2 a)
{
    return {k * a.u, k * a.z};
}
inline double dot(V2 a, V2 b)
{
    return a.u * b.u + a.z * b.z;
}
/// Moment (counter-clockwise in the u–z plane) of force f at arm r.
inline double cross(V2 r, V2 f)
{
    return r.u * f.z - r.z * f.u;
}

/// Which feature carries a contact: decides the contact kind.
enum class Feature { Face, Chamfer, Wall, Floor };

struct Contact
{
    V2 point; ///< on the shaft
    V2 normal; ///< unit, force direction on the shaft
    bool holeVertex = false; ///< the point is a hole vertex (fixed), the normal the shaft's (turns with it)
    double pen = 0.0;
    Feature feature = Feature::Face;
    int side = 0; ///< +1 / -1: which wall of the hole, 0 for the floor
    double heightAboveTip = 0.0;
};

constexpr int kMaxContacts = 16;

struct Eval
{
    double r[3] {};
    double j[3][3] {};
    Contact c[kMaxContacts];
    int n = 0;
};

enum class FloorKind { None, Teeth, Bottom, Latch };

struct Plane
{
    double cu0 = 0.0, cz0 = 0.0; // undeflected compliance centre
    double e = 0.0; // commanded offset of the tip along û
    double alpha0 = 0.0; // initial tilt in the plane (tip toward +û positive)
    double d0 = 0.0; // commanded tip depth
    double vu = 0.0, vz = -1.0;
    double floorZ = -1e9;
    double kx = 0, kz = 0, kth = 0; // spring stiffness
    double rx = 0, rz = 0, rth = 0; // ranges (hard stops), <= 0 disables
    double stop = 0.0; // hard-stop factor
};

inline double springForce(double k, double range, double stopFactor, double x, double &dfdx)
{
    double f = -k * x;
    dfdx = -k;
    if (range > 0.0) {
        const double over = std::abs(x) - range;
        if (over > 0.0) {
            f -= k * stopFactor * over * (x > 0 ? 1.0 : -1.0);
            dfdx -= k * stopFactor;
        }
    }
    return f;
}

} // namespace

Expected<ContactSolver> ContactSolver::create(const PartProfile &part, const PcdProfile &pcd)
{
    if (auto ok = part.validate(); !ok)
        return ok.error();
    if (auto ok = pcd.validate(); !ok)
        return ok.error();
    return ContactSolver(part, pcd);
}

ContactSolver::ContactSolver(const PartProfile &part, const PcdProfile &pcd)
    : m_part(part)
    , m_pcd(pcd)
{
    m_r = part.shaftRadiusM();
    m_rb = m_r - part.shaftChamferWidthM;
    m_hs = part.shaftChamferWidthM / std::tan(part.shaftChamferAngleRad);
    m_shChLen = std::hypot(part.shaftChamferWidthM, m_hs);
    m_R = part.holeRadiusM();
    m_wh = part.holeChamferWidthM;
    m_hh = part.holeChamferWidthM / std::tan(part.holeChamferAngleRad);
    m_chLen = std::hypot(m_wh, m_hh);
    m_lg = pcd.complianceCentreToTipM;
    m_hsc = pcd.sensorToComplianceCentreM;
    m_depth = part.holeDepthM;
    m_len = part.shaftLengthM;
    m_mu = part.frictionCoefficient;
    if (part.isSpline()) {
        m_rm = part.toothMeanRadiusM();
        m_ct = part.diametralClearanceM / 2.0;
        m_wct = 2.0 * part.toothChamferWidthM;
        m_hct = m_wct / std::tan(part.toothChamferAngleRad);
        // Tangential over axial force on a sliding tooth chamfer (shaft moving down the flank).
        m_kf = std::max(0.0, (m_hct - m_mu * m_wct) / (m_wct + m_mu * m_hct));
        m_pitch = part.splinePitchRad();
    }
}

namespace {

struct Geometry
{
    double r, rb, hs, shChLen, R, wh, hh, chLen, lg, len, mu;
};

/**
 * Coulomb friction along the tangent t, as a multiple of the normal force. It opposes the
 * shaft's sliding (Eq. 5.4, 5.9, 5.13 assume sliding). When the motion points into the surface
 * (inside the friction cone, e.g. pressing down on the face) the contact sticks and the
 * tangential force is what equilibrium needs, which we take as none: the factor ramps from 0 to
 * ±μ as the motion's tangential part grows to μ times its normal part, so a tiny tilt of a flat
 * contact never produces a full-μ side force.
 */
inline double frictionFactor(V2 n, V2 t, const Plane &pl, double mu)
{
    const double vt = pl.vu * t.u + pl.vz * t.z;
    const double vn = std::abs(pl.vu * n.u + pl.vz * n.z);
    if (mu <= 0.0 || std::abs(vt) < 1e-12)
        return 0.0;
    const double ramp = std::min(1.0, std::abs(vt) / (mu * vn + 1e-12));
    return vt > 0.0 ? -mu * ramp : mu * ramp;
}

inline void addContact(Eval &ev, const Contact &c, V2 centre, const Plane &pl, double mu)
{
    if (ev.n >= kMaxContacts)
        return;
    ev.c[ev.n++] = c;
    const V2 t {-c.normal.z, c.normal.u};
    const double fr = frictionFactor(c.normal, t, pl, mu);
    const V2 dir = c.normal + fr * t;
    const V2 arm = c.point - centre;
    const double fn = ContactSolver::kContactStiffness * c.pen;
    const double w[3] = {dir.u, dir.z, cross(arm, dir)};
    const double wn[3] = {c.normal.u, c.normal.z, cross(arm, c.normal)};
    for (int i = 0; i < 3; ++i) {
        ev.r[i] += fn * w[i];
        for (int k = 0; k < 3; ++k)
            ev.j[i][k] -= ContactSolver::kContactStiffness * w[i] * wn[k];
    }
    // Geometric stiffness: how the arm and the direction change with the deflections (matters
    // under large loads, where it keeps Newton quadratic).
    const V2 f = fn * dir;
    if (c.holeVertex) {
        ev.j[2][0] -= f.z;
        ev.j[2][1] += f.u;
        const V2 dd {-dir.z, dir.u};
        ev.j[0][2] += fn * dd.u;
        ev.j[1][2] += fn * dd.z;
        ev.j[2][2] += fn * cross(arm, dd);
    } else {
        const V2 parm {-arm.z, arm.u};
        ev.j[2][2] += cross(parm, f);
    }
}

/// sin and cos of the shaft's tilt: within the PCD's 2° cocking range the Taylor series to a⁸
/// is exact to double precision (the next term is below 1e-17) and far cheaper than libm, which
/// the solver's evaluations spent a fifth of a campaign's time in.
inline void sinCos(double a, double &s, double &c)
{
    if (std::abs(a) < 0.05) {
        const double a2 = a * a;
        s = a * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0)));
        c = 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0 * (1.0 - a2 / 56.0)));
        return;
    }
    s = std::sin(a);
    c = std::cos(a);
}

void evaluate(const Geometry &g, const Plane &pl, const double q[3], Eval &ev)
{
    ev.n = 0;
    double dfu = 0, dfz = 0, dft = 0;
    ev.r[0] = springForce(pl.kx, pl.rx, pl.stop, q[0], dfu);
    ev.r[1] = springForce(pl.kz, pl.rz, pl.stop, q[1], dfz);
    ev.r[2] = springForce(pl.kth, pl.rth, pl.stop, q[2], dft);
    for (auto &row : ev.j)
        row[0] = row[1] = row[2] = 0.0;
    ev.j[0][0] = dfu;
    ev.j[1][1] = dfz;
    ev.j[2][2] = dft;

    const V2 centre {pl.cu0 + q[0], pl.cz0 + q[1]};
    const double alpha = pl.alpha0 + q[2];
    double sa = 0.0, ca = 1.0;
    sinCos(alpha, sa, ca);
    const V2 down {sa, -ca}; // along the axis, compliance centre → tip
    const V2 side {ca, sa}; // across the shaft, +û when upright
    const V2 up {-sa, ca};
    const V2 tip = centre + g.lg * down;

    // 1. Shaft vertices against the hole's walls (convex solids: face, chamfer, wall half-planes)
    //    and against the floor.
    const double sv[4][2] = {{g.rb, 0.0}, {-g.rb, 0.0}, {g.r, g.hs}, {-g.r, g.hs}};
    for (const auto &v : sv) {
        const V2 p = tip + v[0] * side + v[1] * up;
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            const double s = sgn;
            const double dFace = -p.z;
            const double dWall = s * p.u - g.R;
            const V2 nCh {-s * g.hh / g.chLen, g.wh / g.chLen};
            const V2 e {s * (g.R + g.wh), 0.0};
            const double dCh = -dot(nCh, p - e);
            if (dFace <= 0.0 || dWall <= 0.0 || dCh <= 0.0)
                continue;
            Contact c;
            c.point = p;
            c.side = sgn;
            c.heightAboveTip = v[1];
            if (dFace <= dWall && dFace <= dCh) {
                c.pen = dFace;
                c.normal = {0.0, 1.0};
                c.feature = Feature::Face;
            } else if (dCh <= dWall) {
                c.pen = dCh;
                c.normal = nCh;
                c.feature = Feature::Chamfer;
            } else {
                c.pen = dWall;
                c.normal = {-s, 0.0};
                c.feature = Feature::Wall;
            }
            addContact(ev, c, centre, pl, g.mu);
        }
        if (std::abs(p.u) < g.R && p.z < pl.floorZ) {
            Contact c;
            c.point = p;
            c.pen = pl.floorZ - p.z;
            c.normal = {0.0, 1.0};
            c.feature = Feature::Floor;
            c.heightAboveTip = v[1];
            addContact(ev, c, centre, pl, g.mu);
        }
    }

    // 2. Hole vertices (the rim E and the chamfer's lower edge G) against the shaft's faces.
    for (int sgn = -1; sgn <= 1; sgn += 2) {
        const double s = sgn;
        const V2 hv[2] = {{s * (g.R + g.wh), 0.0}, {s * g.R, -g.hh}};
        for (int k = 0; k < 2; ++k) {
            const V2 d = hv[k] - centre;
            const double ls = dot(d, side);
            const double la = g.lg - dot(d, down);
            // Signed distances inside the shaft section (all positive = inside).
            const double dBottom = la;
            const double dTop = g.len - la;
            const double dSidePos = g.r - ls;
            const double dSideNeg = g.r + ls;
            const double dChPos = (g.rb * g.hs + la * (g.r - g.rb) - ls * g.hs) / g.shChLen;
            const double dChNeg = (g.rb * g.hs + la * (g.r - g.rb) + ls * g.hs) / g.shChLen;
            if (dBottom <= 0.0 || dTop <= 0.0 || dSidePos <= 0.0 || dSideNeg <= 0.0 || dChPos <= 0.0
                || dChNeg <= 0.0)
                continue;
            double pen = dBottom;
            // Outward normal of the face, body (s, a) coordinates.
            double ns = 0.0, na = -1.0;
            Feature f = k == 0 ? Feature::Face : Feature::Chamfer;
            auto pick = [&](double dist, double bs, double ba, Feature feat) {
                if (dist < pen) {
                    pen = dist;
                    ns = bs;
                    na = ba;
                    f = feat;
                }
            };
            pick(dSidePos, 1.0, 0.0, Feature::Wall);
            pick(dSideNeg, -1.0, 0.0, Feature::Wall);
            pick(dChPos, g.hs / g.shChLen, -(g.r - g.rb) / g.shChLen, Feature::Chamfer);
            pick(dChNeg, -g.hs / g.shChLen, -(g.r - g.rb) / g.shChLen, Feature::Chamfer);
            const V2 outward = ns * side + na * up;
            Contact c;
            c.point = hv[k];
            c.holeVertex = true;
            c.normal = -1.0 * outward;
            c.pen = pen;
            c.feature = f;
            c.side = sgn;
            c.heightAboveTip = la;
            addContact(ev, c, centre, pl, g.mu);
        }
    }
}

inline double residualNorm(const Eval &ev, double lg)
{
    return std::abs(ev.r[0]) + std::abs(ev.r[1]) + std::abs(ev.r[2]) / lg;
}

/// Solves the 3×3 system J·x = b by Cramer's rule; false when singular.
inline bool solve3(const double j[3][3], const double b[3], double x[3])
{
    const double det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1])
        - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0])
        + j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
    if (!(std::abs(det) > 1e-300))
        return false;
    const double inv = 1.0 / det;
    x[0] = inv
        * (b[0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) - j[0][1] * (b[1] * j[2][2] - j[1][2] * b[2])
           + j[0][2] * (b[1] * j[2][1] - j[1][1] * b[2]));
    x[1] = inv
        * (j[0][0] * (b[1] * j[2][2] - j[1][2] * b[2]) - b[0] * (j[1][0] * j[2][2] - j[1][2] * j[2][0])
           + j[0][2] * (j[1][0] * b[2] - b[1] * j[2][0]));
    x[2] = inv
        * (j[0][0] * (j[1][1] * b[2] - b[1] * j[2][1]) - j[0][1] * (j[1][0] * b[2] - b[1] * j[2][0])
           + b[0] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]));
    return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
}

} // namespace

void ContactSolver::solve(const PoseQuery &query, PoseSolution &out) const
{
    PoseQuery local = query;
    PoseSolution warm;
    if (query.warm == &out) {
        // The caller warm-starts from the very object being overwritten.
        warm = out;
        local.warm = &warm;
    }
    solveInto(local, out, kDefaultTrustM, kDefaultIterations);
    if (!out.converged && local.warm) {
        // Contacts are piecewise linear: from the last equilibrium a full Newton step can land on
        // a far branch (a chamfer switching to a face) and stall there. Again from the same start,
        // with short steps only: slower, but it follows the branch the shaft is on. (A cold start
        // would not do: it may put a shaft that rests on the face inside the bore.)
        PoseSolution careful;
        solveInto(local, careful, 0.2 * kDefaultTrustM, 400);
        if (careful.converged)
            out = careful;
    }
    // An iteration that did not converge is no load: only an equilibrium can exceed a capacity.
    if (!out.converged)
        out.overCapacity = false;
}

void ContactSolver::solveInto(const PoseQuery &query, PoseSolution &out, double initialTrustM,
                              int maxIterations) const
{
    out = PoseSolution {};
    const Geometry g {m_r, m_rb, m_hs, m_shChLen, m_R, m_wh, m_hh, m_chLen, m_lg, m_len, m_mu};

    // The plane of the offset (or of the tilt when centred).
    const double e = std::hypot(query.offsetX, query.offsetY);
    double cb = 1.0, sb = 0.0;
    if (e > 1e-12) {
        cb = query.offsetX / e;
        sb = query.offsetY / e;
    } else if (const double t = std::hypot(query.tiltX, query.tiltY); t > 1e-12) {
        cb = query.tiltX / t;
        sb = query.tiltY / t;
    }

    Plane pl;
    pl.e = e;
    pl.alpha0 = query.tiltX * cb + query.tiltY * sb;
    pl.d0 = query.depth;
    // The commanded tip is where the tip is when nothing touches; a tilted shaft (misgrip) leans
    // about it.
    pl.cu0 = e - m_lg * std::sin(pl.alpha0);
    pl.cz0 = -pl.d0 + m_lg * std::cos(pl.alpha0);
    {
        const double vu = query.motionX * cb + query.motionY * sb;
        const double vn = std::hypot(vu, query.motionZ);
        pl.vu = vn > 0 ? vu / vn : 0.0;
        pl.vz = vn > 0 ? query.motionZ / vn : 0.0;
    }
    const double soft = query.dislocated ? m_pcd.residualStiffnessFraction : 1.0;
    pl.kx = m_pcd.lateralStiffnessNPerM * soft;
    pl.kz = m_pcd.axialStiffnessNPerM * soft;
    pl.kth = m_pcd.cockingStiffnessNmPerRad * soft;
    const double kpsi = m_pcd.torsionStiffnessNmPerRad * soft;
    if (!query.dislocated) {
        pl.rx = m_pcd.lateralRangeM;
        pl.rz = m_pcd.axialRangeM;
        pl.rth = m_pcd.cockingRangeRad;
        pl.stop = m_pcd.hardStopFactor;
    }

    // Spline phase: the tooth-end floor and the tooth-chamfer wedge (§6.6, Fig. 5.11).
    const double bottomZ = -m_depth;
    const double latchZ = std::isfinite(query.latchDepth) ? -query.latchDepth : -1e9;
    double teethZ = -1e9;
    double phaseW = 0.0;
    double wound = 0.0; // torsion wound by meshing (rad), spline engaged
    bool toothChamfer = false; // the tooth chamfers carry the axial load
    bool meshed = true;
    if (m_part.isSpline()) {
        phaseW = std::remainder(query.phase, m_pitch);
        const double s0 = m_rm * std::abs(phaseW) - m_ct; // tangential overlap of the teeth
        const double zt = -m_hh; // top of the hole's tooth ends
        const double dcmd = query.depth + zt; // commanded tip depth below them
        if (s0 > 0.0) {
            const double g1 = m_hct / m_wct;
            if (s0 >= m_wct || m_kf <= 0.0) {
                teethZ = zt - m_hct * std::max(0.0, 1.0 - s0 / m_wct);
                meshed = false;
            } else {
                // Axial descent dt = A + B·ψ on the flank; the torsion spring K_ψ·ψ balances the
                // tangential flank force r_m·k_f·K_z·(dcmd - dt).
                const double a = m_hct - g1 * s0;
                const double b = g1 * m_rm;
                const double c = m_rm * m_kf * pl.kz / kpsi;
                const double psi = c * (dcmd - a) / (1.0 + c * b);
                if (psi * m_rm >= s0) {
                    wound = s0 / m_rm; // turned into the grooves: engaged
                } else {
                    meshed = false;
                    toothChamfer = psi > 0.0;
                    teethZ = zt - (a + b * std::max(0.0, psi));
                }
            }
        }
    }
    FloorKind floorKind = FloorKind::Bottom;
    pl.floorZ = bottomZ;
    if (teethZ > pl.floorZ) {
        pl.floorZ = teethZ;
        floorKind = FloorKind::Teeth;
    }
    if (latchZ > pl.floorZ) {
        pl.floorZ = latchZ;
        floorKind = FloorKind::Latch;
    }

    // Damped Newton on the PCD deflections (δu, δz, δα).
    double q[3] = {0.0, 0.0, 0.0};
    Eval ev;
    if (query.warm) {
        // Start from the previous solution, projected on this pose's plane.
        const PoseSolution &w = *query.warm;
        q[0] = w.lateralX * cb + w.lateralY * sb;
        q[1] = w.axialM;
        q[2] = w.tiltRad * (w.planeX * cb + w.planeY * sb);
        evaluate(g, pl, q, ev);
    } else {
        // Cold start. A tip commanded below the chamfers with an offset the chamfers can take up
        // has crossed them: start with the shaft inside the bore.
        if (pl.d0 > m_hh && e < m_part.chamferSumM() + (m_R - m_r))
            q[0] = -std::max(0.0, e - 0.5 * (m_R - m_r));
        evaluate(g, pl, q, ev);
        // Then lift it straight up until the faces it rests on just touch: the robot came down
        // vertically, and Newton stays on that branch instead of a deep-penetration one.
        for (int lift = 0; lift < 4 && ev.n > 0; ++lift) {
            double up = 0.0;
            for (int i = 0; i < ev.n; ++i)
                if (ev.c[i].normal.z > 0.5)
                    up = std::max(up, ev.c[i].pen / ev.c[i].normal.z);
            if (up <= 1e-9)
                break;
            q[1] += up;
            evaluate(g, pl, q, ev);
        }
    }
    double norm = residualNorm(ev, m_lg);
    int it = 0;
    // Piecewise-linear contacts: plain Newton first, then damped (the careful retry damps from
    // the start).
    const int fullSteps = initialTrustM < kDefaultTrustM ? 0 : 4;
    double trust = initialTrustM;
    constexpr double kTolerance = 1e-6;
    Eval spare;
    Eval *cur = &ev;
    Eval *next = &spare;
    while (norm > kTolerance && it < maxIterations) {
        ++it;
        double dx[3];
        const double rhs[3] = {-cur->r[0], -cur->r[1], -cur->r[2]};
        if (!solve3(cur->j, rhs, dx)) {
            for (int i = 0; i < 3; ++i)
                dx[i] = -cur->r[i] / cur->j[i][i];
        }
        // Trust region: contacts switch on and off, so a Newton step is only trusted over a
        // fraction of a millimetre (of the tip) at a time.
        double step = 1.0;
        bool limited = false;
        {
            const double tipMove = std::max({std::abs(dx[0]), std::abs(dx[1]), std::abs(dx[2]) * m_lg});
            if (tipMove > trust) {
                step = trust / tipMove;
                limited = true;
            }
        }
        const double firstStep = step;
        double trial[3];
        double nextNorm = 0.0;
        for (int ls = 0; ls < 12; ++ls) {
            for (int i = 0; i < 3; ++i)
                trial[i] = q[i] + step * dx[i];
            evaluate(g, pl, trial, *next);
            nextNorm = residualNorm(*next, m_lg);
            if (nextNorm < norm || it <= fullSteps)
                break;
            step *= 0.5;
        }
        // Grow the region while limited steps succeed (long, smooth travel), shrink it when the
        // step had to be cut back (contacts switching).
        if (step < firstStep)
            trust = std::max(0.25 * initialTrustM, 0.5 * trust);
        else if (limited && nextNorm < norm)
            trust = std::min(64.0 * initialTrustM, 2.0 * trust);
        for (int i = 0; i < 3; ++i)
            q[i] = trial[i];
        std::swap(cur, next);
        norm = nextNorm;
    }
    if (cur != &ev)
        ev = *cur;
    out.converged = norm <= 1e-4;
    out.iterations = it;

    // Contact wrench about the sensor origin, and the contact kind.
    const V2 sensor {pl.cu0, pl.cz0 + m_hsc};
    double fu = 0, fz = 0, my = 0, floorForce = 0;
    bool face = false, chamfer = false, floor = false;
    bool wallPos = false, wallNeg = false;
    double upperHeight = 0.0;
    for (int i = 0; i < ev.n; ++i) {
        const Contact &c = ev.c[i];
        const V2 t {-c.normal.z, c.normal.u};
        const double fr = frictionFactor(c.normal, t, pl, m_mu);
        const double fn = kContactStiffness * c.pen;
        const V2 f = fn * (c.normal + fr * t);
        fu += f.u;
        fz += f.z;
        my += cross(c.point - sensor, f);
        switch (c.feature) {
        case Feature::Face:
            face = true;
            break;
        case Feature::Chamfer:
            chamfer = true;
            break;
        case Feature::Wall:
            (c.side > 0 ? wallPos : wallNeg) = true;
            upperHeight = std::max(upperHeight, c.heightAboveTip);
            break;
        case Feature::Floor:
            floor = true;
            floorForce += f.z;
            break;
        }
    }
    out.contacts = ev.n;

    // Torsion: tooth-chamfer torque, or the spring wound when the teeth engaged.
    const double phaseSign = phaseW >= 0.0 ? 1.0 : -1.0;
    double torqueOnShaft = 0.0;
    if (toothChamfer && floor && floorKind == FloorKind::Teeth)
        torqueOnShaft = -phaseSign * m_rm * m_kf * floorForce;
    const double tipDepth = -(pl.cz0 + q[1] - m_lg * std::cos(pl.alpha0 + q[2]));
    const bool inSpline = m_part.isSpline() && meshed && tipDepth > m_hh;
    if (inSpline && wound > 0.0)
        torqueOnShaft = -phaseSign * kpsi * wound;

    // The sensor applies the opposite of the contact wrench to the tool (quasi-static).
    const double fx = fu * cb, fy = fu * sb;
    const double mx = my * sb, myy = -my * cb;
    const double cy = std::cos(query.sensorYaw), sy = std::sin(query.sensorYaw);
    out.wrench.v[0] = -(cy * fx + sy * fy);
    out.wrench.v[1] = -(-sy * fx + cy * fy);
    out.wrench.v[2] = -fz;
    out.wrench.v[3] = -(cy * mx + sy * myy);
    out.wrench.v[4] = -(-sy * mx + cy * myy);
    out.wrench.v[5] = -torqueOnShaft;

    // Contact kind, by precedence.
    const bool twoPoint = wallPos && wallNeg;
    if (floor && floorKind == FloorKind::Latch)
        out.kind = ContactKind::Wedged;
    else if (floor && floorKind == FloorKind::Bottom)
        out.kind = ContactKind::Bottom;
    else if ((floor && floorKind == FloorKind::Teeth) || (std::abs(torqueOnShaft) > 0.0 && !inSpline))
        out.kind = ContactKind::Teeth;
    else if (twoPoint)
        out.kind = ContactKind::TwoPoint;
    else if (wallPos || wallNeg)
        out.kind = ContactKind::OnePoint;
    else if (chamfer)
        out.kind = ContactKind::Chamfer;
    else if (face)
        out.kind = ContactKind::Face;
    else
        out.kind = ContactKind::Free;

    out.twoPointDepthM = twoPoint ? upperHeight : 0.0;
    out.wedgeCondition = twoPoint && upperHeight < m_mu * 2.0 * m_r;
    out.planeX = cb;
    out.planeY = sb;
    out.lateralX = q[0] * cb;
    out.lateralY = q[0] * sb;
    out.tiltRad = q[2];
    out.axialM = q[1];
    out.torsionRad = kpsi > 0 ? -torqueOnShaft / kpsi : 0.0;
    out.lateralForceN = std::abs(pl.kx * q[0]);
    out.cockingMomentNm = std::abs(pl.kth * q[2]);
    double dummy = 0;
    out.axialForceN = -springForce(pl.kz, pl.rz, pl.stop, q[1], dummy);
    out.torsionMomentNm = std::abs(torqueOnShaft);
    out.tipDepthM = tipDepth;
    out.meshed = meshed && tipDepth > (m_part.isSpline() ? m_hh : 0.0);
    if (!query.dislocated) {
        out.overCapacity = out.axialForceN > m_pcd.compressionCapacityN
            || -out.axialForceN > m_pcd.tensionCapacityN || out.lateralForceN > m_pcd.lateralCapacityN
            || out.cockingMomentNm > m_pcd.cockingCapacityNm
            || std::abs(out.torsionRad) > m_pcd.torsionRangeRad;
    }
    (void)kPi;
}

} // namespace sc::core::sim
