#pragma once

#include "calibration/Expected.h"

#include <QSqlDatabase>
#include <QString>

#include <cstdint>
#include <memory>
#include <optional>

struct sqlite3;
struct sqlite3_stmt;

namespace sc::core::storage {

/**
 * @brief One statement prepared straight on the SQLite handle under a Qt connection.
 *
 * For the rows every assembly writes: Qt 6.4's QSqlQuery builds a placeholder name and a
 * QVariant for each value it binds, which cost more than SQLite's own work (persisting a
 * 110-move assembly took 1.6 ms through QSqlQuery). The statement shares the connection, so it
 * runs inside the connection's transactions and sees its busy timeout. Use it on the
 * connection's thread and destroy it before the connection closes. Positions count from 0, as
 * QSqlQuery's do.
 */
class SqliteStatement
{
public:
    /// The sqlite3 handle under @p db, an open QSQLITE connection; nullptr for anything else.
    static sqlite3 *handleOf(const QSqlDatabase &db);
    /// Prepares @p sql on @p db; the error carries SQLite's message.
    static calibration::Expected<std::unique_ptr<SqliteStatement>> prepare(sqlite3 *db, const QString &sql);

    ~SqliteStatement();
    SqliteStatement(const SqliteStatement &) = delete;
    SqliteStatement &operator=(const SqliteStatement &) = delete;

    /// Binds position @p index (from 0). A bind SQLite refuses (an index out of range, say) fails
    /// the next exec() or queryInteger(), which then runs nothing.
    void bindInteger(int index, std::int64_t value);
    /// Binds a REAL at @p index; a NaN is stored as NULL by SQLite, so callers refuse one first.
    void bindReal(int index, double value);
    /// Binds @p value as UTF-8 (SQLite keeps its own copy).
    void bindText(int index, const QString &value);
    /// Binds NULL at @p index (an absent value, e.g. no abort reason).
    void bindNull(int index);
    /// The number of positions the statement has.
    int parameterCount() const;

    /// Runs the statement to its end and clears the bindings; false on failure (error()).
    bool exec();
    /// Runs a query of one row and returns its first column; nothing on failure or no row.
    std::optional<std::int64_t> queryInteger();
    /// SQLite's message for the last failure.
    QString error() const { return m_error; }

private:
    SqliteStatement(sqlite3 *db, sqlite3_stmt *statement);
    void fail();
    void checkBind(int index, int rc);
    /// A refused bind since the last run: takes its message into error() and resets the statement.
    bool bindFailed();

    sqlite3 *m_db;
    sqlite3_stmt *m_statement;
    QString m_error;
    std::optional<QString> m_bindError; ///< the first refused bind since the last run
};

} // namespace sc::core::storage
