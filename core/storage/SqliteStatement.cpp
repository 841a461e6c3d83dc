#include "core/storage/SqliteStatement.h"

#include <QSqlDriver>
#include <QVariant>

#include <sqlite3.h>

#include <cstring>

namespace sc::core::storage {

sqlite3 *SqliteStatement::handleOf(const QSqlDatabase &db)
{
    if (!db.isOpen() || !db.driver())
        return nullptr;
    // Qt's documented way to the native handle (QSqlDriver::handle()): a QVariant of "sqlite3*".
    const QVariant v = db.driver()->handle();
    if (!v.isValid() || std::strcmp(v.typeName(), "sqlite3*") != 0)
        return nullptr;
    return *static_cast<sqlite3 *const *>(v.constData());
}

calibration::Expected<std::unique_ptr<SqliteStatement>> SqliteStatement::prepare(sqlite3 *db,
                                                                                 const QString &sql)
{
    if (!db)
        return calibration::makeError(QStringLiteral("no SQLite connection to prepare on"));
    const QByteArray text = sql.toUtf8();
    sqlite3_stmt *statement = nullptr;
    if (sqlite3_prepare_v2(db, text.constData(), static_cast<int>(text.size()), &statement, nullptr)
            != SQLITE_OK
        || !statement) {
        const QString why = QString::fromUtf8(sqlite3_errmsg(db));
        sqlite3_finalize(statement);
        return calibration::makeError(why);
    }
    return std::unique_ptr<SqliteStatement>(new SqliteStatement(db, statement));
}

SqliteStatement::SqliteStatement(sqlite3 *db, sqlite3_stmt *statement)
    : m_db(db)
    , m_statement(statement)
{ }

SqliteStatement::~SqliteStatement()
{
    sqlite3_finalize(m_statement);
}

void SqliteStatement::bindInteger(int index, std::int64_t value)
{
    checkBind(index, sqlite3_bind_int64(m_statement, index + 1, value));
}

void SqliteStatement::bindReal(int index, double value)
{
    checkBind(index, sqlite3_bind_double(m_statement, index + 1, value));
}

void SqliteStatement::bindText(int index, const QString &value)
{
    const QByteArray utf8 = value.toUtf8();
    checkBind(index,
              sqlite3_bind_text(m_statement, index + 1, utf8.constData(), static_cast<int>(utf8.size()),
                                SQLITE_TRANSIENT));
}

void SqliteStatement::bindNull(int index)
{
    checkBind(index, sqlite3_bind_null(m_statement, index + 1));
}

int SqliteStatement::parameterCount() const
{
    return sqlite3_bind_parameter_count(m_statement);
}

void SqliteStatement::fail()
{
    // The message belongs to the step that failed; take it before reset() can replace it.
    m_error = QString::fromUtf8(sqlite3_errmsg(m_db));
}

void SqliteStatement::checkBind(int index, int rc)
{
    // Kept until the statement runs, so that a wrong position fails the row it belongs to
    // instead of writing the row with that value missing (NULL) or left from the last row.
    if (rc != SQLITE_OK && !m_bindError)
        m_bindError = QStringLiteral("binding position %1 of %2: %3")
                          .arg(index)
                          .arg(sqlite3_bind_parameter_count(m_statement))
                          .arg(QString::fromUtf8(sqlite3_errstr(rc)));
}

bool SqliteStatement::bindFailed()
{
    if (!m_bindError)
        return false;
    m_error = *m_bindError;
    m_bindError.reset();
    sqlite3_reset(m_statement);
    sqlite3_clear_bindings(m_statement);
    return true;
}

bool SqliteStatement::exec()
{
    if (bindFailed())
        return false;
    int rc = sqlite3_step(m_statement);
    while (rc == SQLITE_ROW) // an INSERT … RETURNING, or a query run for its effect
        rc = sqlite3_step(m_statement);
    const bool ok = rc == SQLITE_DONE;
    if (!ok)
        fail();
    sqlite3_reset(m_statement);
    sqlite3_clear_bindings(m_statement);
    return ok;
}

std::optional<std::int64_t> SqliteStatement::queryInteger()
{
    if (bindFailed())
        return std::nullopt;
    const int rc = sqlite3_step(m_statement);
    std::optional<std::int64_t> value;
    if (rc == SQLITE_ROW)
        value = sqlite3_column_int64(m_statement, 0);
    else if (rc == SQLITE_DONE)
        m_error = QStringLiteral("the query gave no row");
    else
        fail();
    sqlite3_reset(m_statement);
    sqlite3_clear_bindings(m_statement);
    return value;
}

} // namespace sc::core::storage
