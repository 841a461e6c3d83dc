#pragma once

#include <QString>
#include <QStringList>

namespace sc::core::storage {

/**
 * @brief One schema step: a version number, a name, and the SQL statements that take the
 * schema from version-1 to version. Statements are kept to SQL that both QSQLITE and QPSQL
 * accept, so that a plant can share one experience database on a server later.
 */
struct Migration
{
    int version = 0;
    QString name;
    QStringList statements;
};

} // namespace sc::core::storage
