#pragma once

#include "core/access/Session.h"
#include "core/session/BatchRequest.h"

#include <QString>

namespace sc::core::session {
class CellSession;
}

namespace sc::ui {

/**
 * @brief Runs one batch on a CellSession and waits for it, processing events, with a bound:
 * what the screenshot mode needs so that the panels show real data (issue 5). The GUI stays
 * alive meanwhile: the batch runs on the worker thread and its signals are delivered here.
 */
class ProductionBatchRunner
{
public:
    struct Outcome
    {
        bool finished = false; ///< batchFinished arrived before the deadline
        int assemblies = 0;
        int successes = 0;
        QString reason; ///< batchFinished's reason, or why no batch ran
    };

    /// @brief Waits (within @p timeoutMs) for a connecting cell to become idle, starts
    /// @p request and waits for batchFinished. A refusal (an error before the batch runs) or
    /// an e-stopped / faulted cell ends the wait at once.
    static Outcome runAndWait(core::session::CellSession &cell, const core::session::BatchRequest &request,
                              const core::access::Session &session, int timeoutMs);
};

} // namespace sc::ui
