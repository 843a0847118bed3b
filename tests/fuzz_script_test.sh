#!/usr/bin/env bash
# scripts/fuzz refuses every FUZZ_SECONDS that is not a whole number of seconds in [1, 86400] with
# one line naming FUZZ_SECONDS and exit 2 (libFuzzer would take a malformed value as "run for
# ever"). Run from the repository root (CTest sets it).
set -u
for value in abc 0 -5 1.5 0x10 86401 99999999999999999999; do
  out=$(FUZZ_SECONDS="$value" scripts/fuzz build-fuzz-none 2>&1)
  rc=$?
  if ((rc != 2)); then echo "FUZZ_SECONDS='$value': exit $rc, expected 2" >&2; exit 1; fi
  if [[ $(printf '%s\n' "$out" | wc -l) -ne 1 || "$out" != *FUZZ_SECONDS* ]]; then
    echo "FUZZ_SECONDS='$value': expected one line naming FUZZ_SECONDS, got: $out" >&2
    exit 1
  fi
done
echo "ok"
