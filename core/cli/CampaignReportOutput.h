#pragma once

#include "core/assembly/Campaign.h"
#include "core/cli/CliOutput.h"

#include <QString>

namespace sc::core::cli {

/**
 * @brief The issue-5 report of a batch of assemblies, shared by `learn` (simulated) and `run`
 * (serial cell): the JSON document or the summary table.
 */
class CampaignReportOutput
{
public:
    /// @brief The JSON document (every assembly and the summary) or, in text mode, the table under
    /// @p heading. @p excludeFirst only labels the GI_S line: pass the value the summary was made with.
    static void write(const assembly::Campaign::Report &report, const QString &heading, int excludeFirst,
                      CliOutput &out);
};

} // namespace sc::core::cli
