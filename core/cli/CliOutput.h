#pragma once

#include "calibration/Error.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QTextStream>

#include <cstdio>

namespace sc::core::cli {

/**
 * @brief Where a command writes: human text or one JSON document on stdout, errors and
 * progress on stderr. With --json nothing but the JSON document goes to stdout.
 */
class CliOutput
{
public:
    CliOutput(FILE *out = stdout, FILE *err = stderr)
        : m_out(out)
        , m_err(err)
    { }

    void setJson(bool json) { m_json = json; }
    bool json() const { return m_json; }

    /// Human text on stdout (suppressed in JSON mode).
    void text(const QString &line)
    {
        if (!m_json)
            m_out << line << Qt::endl;
    }
    /// The command's one JSON document.
    void document(const QJsonObject &object)
    {
        m_out << QString::fromUtf8(QJsonDocument(object).toJson(QJsonDocument::Indented));
        m_out.flush();
    }
    /// An error message on stderr, prefixed with the program name.
    void error(const QString &message) { m_err << "splinecell-cli: " << message << Qt::endl; }
    void error(const calibration::Error &e) { error(e.toString()); }
    /// Progress and notes on stderr (never pollutes the JSON on stdout).
    void progress(const QString &message)
    {
        m_err << message;
        m_err.flush();
    }

private:
    QTextStream m_out;
    QTextStream m_err;
    bool m_json = false;
};

} // namespace sc::core::cli
