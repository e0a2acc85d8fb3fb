#!/bin/sh
# run_short.sh EXE WORK_DIR SEEDS_DIR REGRESSIONS_DIR [libFuzzer flags...]
# The CTest short run of one fuzz target: WORK_DIR (emptied first) takes the new corpus
# entries; the seeds and the regression inputs (when the folder exists) are read only.
# libFuzzer exits non-zero on any crash, leak, UB report, timeout or OOM.
set -eu
exe=$1 work=$2 seeds=$3 regressions=$4
shift 4
rm -rf "$work"
mkdir -p "$work"
for a in "$@"; do
  case "$a" in -artifact_prefix=*) mkdir -p "${a#-artifact_prefix=}" ;; esac
done
if [ -d "$regressions" ]; then
  exec "$exe" "$@" "$work" "$seeds" "$regressions"
else
  exec "$exe" "$@" "$work" "$seeds"
fi
