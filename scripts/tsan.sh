#!/usr/bin/env bash
# ThreadSanitizer run of the threaded code: configures build/tsan (Debug, -fsanitize=thread, no
# benchmarks, no widget tests), builds only the test programs that start threads (and the two
# programs the integration tests run), and runs them with any TSan report failing its test.
# Suppressions: tests/tsan.supp, only for reports wholly inside Qt, QtTest or glib (each entry
# says why). Two sets:
#   checked:    unit/device/canceltoken, unit/live/wrenchbuffer, unit/session/saferetract,
#               unit/storage/database, unit/access/{accountstore,auditlog,auditreader,pbkdf2},
#               integration/device/seriallinks (Emulator threads over real pseudo-terminals),
#               integration/cli/runcli (the same in splinecell-cli), fault/device/serialfaults.
#               Any report fails the script.
#   event loop: unit/live/csvrecorder and csvrecorderstall, integration/live/ptyrecording
#               (CsvRecorder's worker), unit/session/sessionoracle, integration/session/
#               serialbatch, unsavedbatch and sessionexperience (CellSession's worker). Their
#               data crosses threads in Qt's queued calls and signals, ordered by
#               QtCore's event-queue mutex: a futex that TSan cannot see in Debian's Qt, which is
#               not built with -fsanitize=thread. So TSan reports the hand-off itself (the
#               captures of a queued lambda read on the worker, a signal's copied arguments read
#               on the GUI thread), with our frames in the stacks, depending on timing. They are
#               not suppressed; the set is run and its reports shown, and it fails the script
#               only with SPLINECELL_TSAN_QT_DIR (the CMake prefix of a Qt configured with
#               -sanitize thread, built against instead) or SPLINECELL_TSAN_STRICT=1.
# TSAN_OPTIONS adds to the defaults here: halt_on_error=1, second_deadlock_stack=1 and
# die_after_fork=0 (QProcess forks after QtTest has started its watchdog thread). The programs
# the integration tests start inherit them: a report there makes them exit 66.
set -euo pipefail
cd "$(dirname "$0")/.."

build=${SPLINECELL_TSAN_BUILD_DIR:-build/tsan}
JOBS=$(nproc)

checked='^(unit/device/canceltoken|unit/live/wrenchbuffer|unit/session/saferetract|unit/storage/database|unit/access/(accountstore|auditlog|auditreader|pbkdf2)|integration/device/seriallinks|integration/cli/runcli|fault/device/serialfaults)$'
eventloop='^(unit/live/csvrecorder|unit/live/csvrecorderstall|integration/live/ptyrecording|unit/session/sessionoracle|integration/session/(serialbatch|unsavedbatch|sessionexperience))$'
targets=(
  tst_unit_device_canceltoken tst_unit_live_wrenchbuffer tst_unit_session_saferetract
  tst_unit_storage_database tst_unit_access_accountstore tst_unit_access_auditlog
  tst_unit_access_pbkdf2 tst_unit_access_auditreader tst_integration_device_seriallinks tst_integration_cli_runcli
  tst_fault_device_serialfaults
  tst_unit_live_csvrecorder tst_unit_live_csvrecorderstall tst_integration_live_ptyrecording
  tst_unit_session_sessionoracle tst_integration_session_serialbatch tst_integration_session_unsavedbatch
  tst_integration_session_sessionexperience
)

extra=()
strict=${SPLINECELL_TSAN_STRICT:-0}
if [ -n "${SPLINECELL_TSAN_QT_DIR:-}" ]; then
  extra+=("-DCMAKE_PREFIX_PATH=${SPLINECELL_TSAN_QT_DIR}")
  strict=1
fi

echo "== ThreadSanitizer build ($build)"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSPLINECELL_SANITIZE=thread \
  -DSPLINECELL_BUILD_BENCHMARKS=OFF -DSPLINECELL_BUILD_UI_TESTS=OFF "${extra[@]}" >/dev/null
cmake --build "$build" -j"$JOBS" --target "${targets[@]}"

export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:die_after_fork=0:suppressions=$PWD/tests/tsan.supp${TSAN_OPTIONS:+:$TSAN_OPTIONS}"

echo "== threaded tests under ThreadSanitizer: checked set"
ctest --test-dir "$build" --output-on-failure -j"$JOBS" --timeout 1800 -R "$checked"

echo "== threaded tests under ThreadSanitizer: event-loop set (strict: $strict)"
if ctest --test-dir "$build" --output-on-failure -j"$JOBS" --timeout 1800 -R "$eventloop"; then
  echo "tsan: event-loop set clean"
elif [ "$strict" = 1 ]; then
  exit 1
else
  echo "tsan: the event-loop set reported (see above); with an uninstrumented Qt these are expected to" \
    "include Qt's queued-call hand-offs, which only a Qt built with -sanitize thread can tell from races"
fi
echo "tsan: checked set clean"
