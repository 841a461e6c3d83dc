#pragma once

#include "calibration/CalibrationDocument.h"
#include "calibration/Expected.h"
#include "calibration/SensorChain.h"
#include "core/access/Session.h"
#include "core/storage/Database.h"
#include "core/storage/Migration.h"

#include <QDateTime>
#include <QString>

#include <optional>
#include <vector>

namespace sc::core::storage {

/// @brief One stored (accepted) calibration without its document.
struct StoredCalibrationInfo
{
    qint64 id = 0;
    QString sensorSerial;
    int version = 0; ///< 1, 2, … per sensor serial
    QDateTime acceptedAt; ///< UTC
    QString acceptedBy; ///< Session::actor() of who accepted it
    QString technician;
    bool active = false;
    bool withinTolerance = false; ///< every element fit within its tolerance
};

/// @brief A stored calibration with its document.
struct StoredCalibration
{
    StoredCalibrationInfo info;
    calibration::CalibrationDocument document;
};

/**
 * @brief Accepted calibrations in the database (schema migration 2, "calibrations"): each
 * acceptance is a new version for its sensor serial; earlier versions stay retrievable; exactly
 * one calibration is active (the one the cell uses). Every write is one transaction: on any
 * error nothing is left half-written. Accepting and activating need Permission::AcceptCalibration
 * (technician), checked here in core, and each is written to the audit log in the same
 * transaction as the change.
 */
class CalibrationStore
{
public:
    explicit CalibrationStore(Database &database)
        : m_db(database)
    { }

    /// @brief Stores @p doc as the next version for its serial; makes it active when @p activate
    /// (which needs a document that converts volts to a wrench: six fits and M, or a voltage matrix).
    calibration::Expected<StoredCalibrationInfo> accept(const calibration::CalibrationDocument &doc,
                                                        const access::Session &by, bool activate = true);
    /// @brief All stored calibrations, newest first (optionally of one serial).
    calibration::Expected<std::vector<StoredCalibrationInfo>> list(const QString &serial = {}) const;
    /// @brief The calibration with row @p id and its document; an error when there is none or its
    /// stored document no longer parses.
    calibration::Expected<StoredCalibration> load(qint64 id) const;
    /// @brief Version @p version of sensor @p serial; errors as load().
    calibration::Expected<StoredCalibration> loadVersion(const QString &serial, int version) const;
    /// @brief The active calibration, or nullopt when none was accepted yet.
    calibration::Expected<std::optional<StoredCalibration>> active() const;
    /// @brief The sensor chain of the active calibration (its six element fits and M, read
    /// through @p adc), or nullopt when none is active or the active one does not convert
    /// element voltages (a voltage-matrix import).
    calibration::Expected<std::optional<calibration::SensorChain>>
    activeChain(calibration::SensorChain::Adc adc = calibration::AdcSpan {}) const;
    /// @brief Makes @p id the active one (the previous active one stops being active).
    calibration::Expected<void> activate(qint64 id, const access::Session &by);

    /// @brief Schema migration 2, "calibrations" (registered in Schema.cpp).
    static Migration migration();

private:
    Database &m_db;
};

} // namespace sc::core::storage
