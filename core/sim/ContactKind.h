#pragma once

#include <QString>

namespace sc::core::sim {

/**
 * @brief The contact situation of one quasi-static pose (thesis §5.1, Fig. 5.3), in the order
 * of precedence used to name a pose that has several contacts at once.
 */
enum class ContactKind {
    Free, ///< no contact
    Face, ///< the shaft end rests on the hole's top face (laterally off beyond the chamfers)
    Chamfer, ///< chamfer crossing: the shaft's or the hole's chamfer carries the load
    OnePoint, ///< one-point contact inside the hole (Fig. 5.6)
    TwoPoint, ///< two-point contact, both walls (Fig. 5.7)
    Teeth, ///< spline tooth ends on tooth ends (phase wrong), incl. tooth-chamfer contact
    Bottom, ///< the shaft has bottomed out: insertion complete
    Wedged, ///< two-point contact began with l < μd (Fig. 5.1): trapped part way in
};

/// @brief The CLI/JSON name: free, face, chamfer, one_point, two_point, teeth, bottom, wedged.
QString contactKindName(ContactKind kind);

} // namespace sc::core::sim
