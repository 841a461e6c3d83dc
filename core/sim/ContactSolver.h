#pragma once

#include "calibration/Expected.h"
#include "calibration/Wrench.h"
#include "core/sim/ContactKind.h"
#include "core/sim/PartProfile.h"
#include "core/sim/PcdProfile.h"

#include <limits>

namespace sc::core::sim {

/**
 * @brief One commanded pose of the shaft relative to the hole, as the contact solver needs it.
 * Frames and signs: core/sim/FRAMES.md (hole frame H, sensor frame S).
 */
struct PoseQuery
{
    double offsetX = 0.0; ///< commanded shaft-axis offset from the hole axis at the tip, H frame, m
    double offsetY = 0.0;
    double depth = 0.0; ///< commanded tip depth below the hole's top face, m (negative: above it)
    double tiltX = 0.0; ///< shaft tilt relative to the hole axis: the tip's sideways lean, rad (H x)
    double tiltY = 0.0; ///<                                                                  (H y)
    double phase = 0.0; ///< shaft spline phase minus hole spline phase, rad (any value)
    double motionX = 0.0; ///< direction the shaft moves relative to the hole (sets friction), H frame
    double motionY = 0.0;
    double motionZ = -1.0;
    double sensorYaw = 0.0; ///< robot θ: S axes are H axes turned by this about z
    double latchDepth = std::numeric_limits<double>::infinity(); ///< wedge latch: tip depth it cannot pass
    bool dislocated = false; ///< PCD springs dislocated (§4.3 item 7)
    /// Previous solution of a nearby pose, to start from (the cell passes its last one); null: cold.
    const struct PoseSolution *warm = nullptr;
};

/**
 * @brief The quasi-static equilibrium of one pose: contact wrench, contact kind, PCD state.
 */
struct PoseSolution
{
    calibration::Wrench
        wrench; ///< wrench the sensor applies to the tool, at the S origin, S frame, gravity excluded
    ContactKind kind = ContactKind::Free;
    int contacts = 0; ///< active contact points
    double lateralX = 0.0; ///< PCD lateral deflection of the compliance centre, H frame, m
    double lateralY = 0.0;
    double tiltRad = 0.0; ///< PCD cocking deflection, rad (signed in the offset plane)
    double axialM = 0.0; ///< PCD axial deflection, m (positive: compressed)
    double torsionRad = 0.0; ///< PCD torsion deflection, rad (signed like the phase it corrects)
    double lateralForceN = 0.0; ///< PCD loads, for the capacities of Table IV
    double cockingMomentNm = 0.0;
    double axialForceN = 0.0; ///< positive: compression
    double torsionMomentNm = 0.0;
    double tipDepthM = 0.0; ///< actual tip depth below the top face
    double twoPointDepthM = 0.0; ///< l of Fig. 5.6/5.7 when in two-point contact, else 0
    bool wedgeCondition = false; ///< two-point contact with l < μ·d (Fig. 5.1, Eq. 5.3)
    bool overCapacity = false; ///< a Table IV capacity or the torsion range is exceeded
    bool meshed = false; ///< spline teeth engaged (or plain shaft inside the bore)
    bool converged = false;
    int iterations = 0;
    double planeX = 1.0; ///< unit direction of the solution plane (offset direction), H frame
    double planeY = 0.0;
};

/**
 * @brief Quasi-static shaft–hole contact with the PCD (Whitney/Hennessey, thesis §5.1–5.2).
 *
 * The model works in the plane that contains the hole axis and the lateral offset (the
 * symmetric plane of a round pair): the shaft is a rigid chamfered section hung from the PCD's
 * compliance centre by lateral, axial and cocking springs (with hard stops at Table IV's
 * ranges); the hole is two chamfered walls, a face and a floor (the bottom, or the spline
 * tooth ends when the phase is wrong, or a wedge latch). Contacts are stiff penalty contacts
 * between every vertex of one body and the faces of the other, with Coulomb friction μ
 * opposing the sliding direction (Eq. 5.4, 5.9, 5.13 are the equilibrium this reaches).
 * Equilibrium of spring and contact wrenches is found by damped Newton iterations on the three
 * PCD deflections. The spline's phase enters through the tooth-end floor and the tooth-chamfer
 * wedge, which turns the shaft against the PCD's torsion spring and produces Mz.
 *
 * solve() allocates nothing and keeps no state: the cell latches dislocation and wedging.
 */
class ContactSolver
{
public:
    /// @brief Validates both profiles.
    static Expected<ContactSolver> create(const PartProfile &part, const PcdProfile &pcd);

    /// @brief Solves @p query into @p out.
    void solve(const PoseQuery &query, PoseSolution &out) const;

    /// @brief The parts it was created with (a copy).
    const PartProfile &part() const { return m_part; }
    /// @brief The PCD it was created with (a copy).
    const PcdProfile &pcd() const { return m_pcd; }

    /// Contact stiffness of the penalty contacts (parts and fixture), N/m.
    static constexpr double kContactStiffness = 5.0e7;

private:
    ContactSolver(const PartProfile &part, const PcdProfile &pcd);
    /// Trust region of a Newton step (tip travel) and the iteration budget of a normal solve.
    static constexpr double kDefaultTrustM = 0.25e-3;
    static constexpr int kDefaultIterations = 60;
    void solveInto(const PoseQuery &query, PoseSolution &out, double initialTrustM, int maxIterations) const;

    PartProfile m_part;
    PcdProfile m_pcd;
    // Derived geometry (m).
    double m_r = 0, m_rb = 0, m_hs = 0, m_R = 0, m_wh = 0, m_hh = 0, m_chLen = 0, m_shChLen = 0;
    double m_lg = 0, m_hsc = 0, m_depth = 0, m_len = 0, m_mu = 0;
    // Spline (m, rad).
    double m_rm = 0, m_ct = 0, m_wct = 0, m_hct = 0, m_kf = 0, m_pitch = 0;
};

} // namespace sc::core::sim
