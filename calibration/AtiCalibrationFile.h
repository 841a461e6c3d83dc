#pragma once

#include "calibration/AtiCalibration.h"
#include "calibration/CalibrationDocument.h"
#include "calibration/Expected.h"

#include <QByteArray>
#include <QString>

namespace sc::calibration {

/**
 * @brief Reads and writes ATI `.cal` calibration files with QXmlStreamReader/Writer.
 *
 * Reading follows ATI's own advice in its files: the `<UserAxis>` rows are the calibration
 * matrix. Older files without UserAxis carry only `<Axis values= scale=>`; then the matrix is
 * rebuilt as (Axis row / scale) moved by the negative BasicTransform offset, the reading public
 * tools use. Refused with a message naming the file, line and element/attribute: not XML, no
 * <FTSensor>/<Calibration>, missing or unknown units, missing axes, a values list that is not
 * NumGages numbers, non-numbers, duplicate axes, NumGages other than 6.
 */
class AtiCalibrationFile
{
public:
    static Expected<AtiCalibration> readFile(const QString &path);
    static Expected<AtiCalibration> parse(const QByteArray &xml, const QString &sourceName);
    /// XML in ATI's layout (UserAxis rows; BasicTransform when set).
    static QByteArray write(const AtiCalibration &cal);
    static Expected<void> writeFile(const AtiCalibration &cal, const QString &path);

    /// @brief A calibration document holding the imported matrix (SI) as its voltage matrix.
    static CalibrationDocument toDocument(const AtiCalibration &cal);
    /// @brief ATI form of a document's effective voltage matrix, in N, N-m, m. Fails when the
    /// document cannot convert volts to a wrench. The ATI format has no offset (a sensor is
    /// biased before use); when the document has one, @p warning (if given) says it was dropped.
    static Expected<AtiCalibration> fromDocument(const CalibrationDocument &doc, QString *warning = nullptr);
};

} // namespace sc::calibration
