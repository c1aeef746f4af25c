#!/usr/bin/env bash
# Runs the libFuzzer targets built in BUILD_DIR (make fuzz-build), each for SECONDS of
# fuzzing, and prints one line per target with its executions. Usage:
#
#   fuzz/run.sh BUILD_DIR SECONDS [target ...]      (default: every target)
#
# Each target starts from its seed corpus (fuzz/corpus/<target>/, and studies/ for the
# targets that read study text and the evaluation log's, as before) plus every
# input kept in fuzz/regressions/<target>/ (each runs first, so a fixed finding that
# comes back fails at once); new coverage goes to BUILD_DIR/corpus/<target>/ (kept
# between runs, never committed). A finding (crash, uncaught exception, sanitizer
# report, leak, timeout of 10 s, more than 2 GB) is written to
# BUILD_DIR/findings/<target>/ and makes the script exit 1 after the other targets ran.
set -uo pipefail
if [ $# -lt 2 ]; then echo "usage: $0 BUILD_DIR SECONDS [target ...]" >&2; exit 2; fi
build=$1
seconds=$2
shift 2
src=$(cd "$(dirname "$0")/.." && pwd)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(study_parser set_override evaluation_log cost_input run_files)

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
failed=0
total=0
for t in "${targets[@]}"; do
  bin=$build/fuzz_$t
  if [ ! -x "$bin" ]; then echo "fuzz: $bin not built (make fuzz-build)" >&2; exit 2; fi
  case $t in
    study_parser|set_override) dict=$src/fuzz/study.dict ;;
    evaluation_log) dict=$src/fuzz/evaluation_log.dict ;;
    cost_input) dict=$src/fuzz/cost_input.dict ;;
    run_files) dict=$src/fuzz/run_files.dict ;;
    *) echo "fuzz: unknown target $t" >&2; exit 2 ;;
  esac
  work=$build/corpus/$t
  findings=$build/findings/$t
  log=$build/fuzz-$t.log
  mkdir -p "$work" "$findings"
  seeds=()
  for d in "$src/fuzz/corpus/$t" "$src/fuzz/regressions/$t" "$src/studies"; do
    # studies/ seeds the targets that read study text; the others read other formats.
    case $t:$d in cost_input:$src/studies|run_files:$src/studies) continue ;; esac
    [ -d "$d" ] && seeds+=("$d")
  done
  "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -dict="$dict" -print_final_stats=1 -artifact_prefix="$findings/" \
    "$work" "${seeds[@]}" >"$log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  execs=${execs:-0}
  total=$((total + execs))
  if [ $rc -eq 72 ]; then  # libFuzzer's exit code after SIGINT
    failed=1
    echo "fuzz: $t: interrupted after $execs executions, no finding" >&2
  elif [ $rc -ne 0 ]; then
    failed=1
    echo "fuzz: $t: FINDING after $execs executions (exit $rc); input in $findings/, log $log" >&2
    grep -m 5 -E "ERROR|runtime error|SUMMARY|terminate called|what\(\)" "$log" >&2
  else
    echo "fuzz: $t: $execs executions in ${seconds} s, no finding (corpus $(ls "$work" | wc -l) inputs)"
  fi
done
echo "fuzz: $total executions in total"
exit $failed
