#pragma once

#include <QString>

namespace sc::core::storage {
class Database;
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
};

} // namespace sc::ui
