#pragma once

namespace sc::core::cli {

/// Exit codes of splinecell-cli (and of splinecell's command-line handling).
enum ExitCode : int {
    kExitOk = 0,
    kExitFailure = 1, ///< the command ran and failed (bad file, refused database, failed check)
    kExitUsage = 2, ///< the command line itself is wrong
};

} // namespace sc::core::cli
