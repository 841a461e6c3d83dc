#pragma once

#include <QString>

namespace sc::core::storage {
class Database;
}
namespace sc::core::access {
class AccessControl;
}
namespace sc::core::session {
class CellSession;
}

namespace sc::ui {

/**
 * @brief What the GUI's panels are given at construction: the open database (GUI-thread
 * connection, for short reads only) and where things live. Passed in, never global.
 */
struct AppContext
{
    core::storage::Database *database = nullptr;
    QString databasePath;
    core::access::AccessControl *access = nullptr; ///< the GUI's session; may be null in tests
    core::session::CellSession *cell = nullptr; ///< the cell worker's handle; may be null in tests
};

} // namespace sc::ui
