#!/usr/bin/env bash
# Full mode: all benchmarks at their default sizes with -prof gc, JSON to tafbm-bench/results/jmh-result.json,
# a short -prof stack run of the NLS and process benchmarks to tafbm-bench/results/stack-profile.txt, then
# BENCHMARKS.md at the project root from both (org.tafbm.bench.Report). About 10-12 minutes on 2 cores.
#
# Sizes (the @Param defaults): MorphBenchmark.plan 1,000 / 10,000 / 100,000 pairs, the other MorphBenchmark
# methods 1,000 / 10,000, ScalingBenchmark 10 / 100 / 1,000 / 10,000 vertices × rectangle / coarse,
# TransformationBenchmark one 1,000-feature layer.
#
#   JMH_OPTS="-f 1 -wi 3 -i 10 -w 2s -r 2s" tafbm-bench/run-report.sh   # other iteration settings
#   REPORT_ONLY=1 tafbm-bench/run-report.sh    # rewrite BENCHMARKS.md from the last run's files (e.g. after
#                                              # editing tafbm-bench/results/notes.md), no benchmarks
set -euo pipefail
cd "$(dirname "$0")/.."
JAR=tafbm-bench/target/benchmarks.jar
OUT=tafbm-bench/results
mkdir -p "$OUT"
if [[ ! -f "$JAR" ]]; then
  mvn -B -q -pl tafbm-bench -am package -DskipTests
fi

if [[ -z "${REPORT_ONLY:-}" ]]; then
  JMH_OPTS=${JMH_OPTS:--f 1 -wi 2 -i 5 -w 2s -r 2s}
  STACK_OPTS="-f 1 -wi 1 -i 2 -w 2s -r 2s -p pairs=1000"
  STACK_PROF="stack:lines=4;top=12;detailLine=false"
  STACK_REGEX='MorphBenchmark\.(plan|at|copyFloor|linearAt)$|TransformationBenchmark\.morphWarm$'
  load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
  started="$(date -u +%Y-%m-%dT%H:%MZ)"
  # shellcheck disable=SC2086
  java -jar "$JAR" $JMH_OPTS -prof gc -rf json -rff "$OUT/jmh-result.json" 2>&1 | tee "$OUT/jmh-log.txt"
  # shellcheck disable=SC2086
  java -jar "$JAR" "$STACK_REGEX" $STACK_OPTS -prof "$STACK_PROF" 2>&1 | tee "$OUT/stack-profile.txt"
  load_after="$(cut -d' ' -f1-3 /proc/loadavg)"
  ended="$(date -u +%Y-%m-%dT%H:%MZ)"
  {
    echo "LOAD=1/5/15-min load averages: $load_before at the start ($started), $load_after at the end ($ended)"
    echo "COMMAND=java -jar $JAR $JMH_OPTS -prof gc -rf json -rff $OUT/jmh-result.json; java -jar $JAR '$STACK_REGEX' $STACK_OPTS -prof '$STACK_PROF'"
  } > "$OUT/run-info.txt"
fi

load="$(sed -n 's/^LOAD=//p' "$OUT/run-info.txt")"
command="$(sed -n 's/^COMMAND=//p' "$OUT/run-info.txt")"
notes=()
if [[ -f "$OUT/notes.md" ]]; then
  notes=(--notes "$OUT/notes.md")
fi
java -cp "$JAR" org.tafbm.bench.Report --out BENCHMARKS.md --stack "$OUT/stack-profile.txt" "${notes[@]}" \
  --load "$load" --command "$command" "$OUT/jmh-result.json"
