#pragma once

#include "calibration/Error.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QTextStream>

#include <cstdio>
#include <optional>

namespace sc::core::cli {

/**
 * @brief Where a command writes: human text or one JSON document on stdout, errors and
 * progress on stderr. With --json nothing but the JSON document goes to stdout, and a command
 * that fails before writing its document gets one all the same (finish()): the error, so that
 * a script always reads exactly one document.
 */
class CliOutput
{
public:
    CliOutput(FILE *out = stdout, FILE *err = stderr)
        : m_out(out)
        , m_err(err)
    { }

    /// JSON mode (--json): text() is dropped and stdout carries one document. Set before run().
    void setJson(bool json) { m_json = json; }
    /// Whether --json was given: the command writes one document() and no text().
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
        m_wroteDocument = true;
    }
    /// An error message on stderr, prefixed with the program name.
    void error(const QString &message)
    {
        calibration::Error e;
        e.message = message;
        error(e);
    }
    /// The error's text on stderr, control characters replaced by U+FFFD; the first one is kept for
    /// finish().
    void error(const calibration::Error &e)
    {
        // A message may quote the input, and the input may be binary: no control characters
        // (a NUL, an escape sequence) reach the terminal or the log.
        QString text = e.toString();
        for (QChar &c : text)
            if (c.category() == QChar::Other_Control && c != QLatin1Char('\n') && c != QLatin1Char('\t'))
                c = QChar(0xFFFD);
        m_err << "splinecell-cli: " << text << Qt::endl;
        if (!m_firstError)
            m_firstError = e;
    }
    /// @brief Ends the command: in JSON mode, a failure (@p exitCode ≠ 0) that wrote no document
    /// writes `{"error": {message, file, line, field}, "exit_code": N}` with its first error.
    void finish(int exitCode)
    {
        if (!m_json || m_wroteDocument || exitCode == 0)
            return;
        QJsonObject error {{QStringLiteral("message"), m_firstError ? m_firstError->message : QString()}};
        if (m_firstError && !m_firstError->file.isEmpty())
            error.insert(QStringLiteral("file"), m_firstError->file);
        if (m_firstError && m_firstError->line > 0)
            error.insert(QStringLiteral("line"), m_firstError->line);
        if (m_firstError && !m_firstError->field.isEmpty())
            error.insert(QStringLiteral("field"), m_firstError->field);
        document({{QStringLiteral("error"), error}, {QStringLiteral("exit_code"), exitCode}});
    }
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
    bool m_wroteDocument = false;
    std::optional<calibration::Error> m_firstError;
};

} // namespace sc::core::cli
