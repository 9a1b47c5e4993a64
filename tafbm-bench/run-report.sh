#!/usr/bin/env bash
# Full mode: all benchmarks at their default sizes with -prof gc, JSON to tafbm-bench/results/jmh-result.json,
# a short -prof stack run of the NLS benchmarks to tafbm-bench/results/stack-profile.txt, then BENCHMARKS.md at
# the project root from both (org.tafbm.bench.Report). About 10-12 minutes on 2 cores.
#
# Sizes (the @Param defaults): MorphBenchmark.plan 1,000 / 10,000 / 100,000 pairs, the other MorphBenchmark
# methods 1,000 / 10,000, ScalingBenchmark 10 / 100 / 1,000 / 10,000 vertices × rectangle / coarse.
# JMH_OPTS overrides the iteration settings, e.g. JMH_OPTS="-f 1 -wi 3 -i 10 -w 2s -r 2s".
set -euo pipefail
cd "$(dirname "$0")/.."
JAR=tafbm-bench/target/benchmarks.jar
OUT=tafbm-bench/results
mkdir -p "$OUT"
if [[ ! -f "$JAR" ]]; then
  mvn -B -q -pl tafbm-bench -am package -DskipTests
fi
JMH_OPTS=${JMH_OPTS:--f 1 -wi 2 -i 5 -w 2s -r 2s}
STACK_OPTS="-f 1 -wi 1 -i 2 -w 2s -r 2s -p pairs=1000"
STACK_PROF="stack:lines=4;top=12;detailLine=false"
STACK_REGEX='MorphBenchmark\.(plan|at|copyFloor|linearAt)$'
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
started="$(date -u +%Y-%m-%dT%H:%MZ)"

# shellcheck disable=SC2086
java -jar "$JAR" $JMH_OPTS -prof gc -rf json -rff "$OUT/jmh-result.json" | tee "$OUT/jmh-log.txt"
# shellcheck disable=SC2086
java -jar "$JAR" "$STACK_REGEX" $STACK_OPTS -prof "$STACK_PROF" | tee "$OUT/stack-profile.txt"

load_after="$(cut -d' ' -f1-3 /proc/loadavg)"
notes=()
if [[ -f "$OUT/notes.md" ]]; then
  notes=(--notes "$OUT/notes.md")
fi
java -cp "$JAR" org.tafbm.bench.Report --out BENCHMARKS.md --stack "$OUT/stack-profile.txt" "${notes[@]}" \
  --load "1/5/15-min load averages: $load_before at the start ($started), $load_after at the end" \
  --command "java -jar $JAR $JMH_OPTS -prof gc -rf json -rff $OUT/jmh-result.json; java -jar $JAR '$STACK_REGEX' $STACK_OPTS -prof '$STACK_PROF'" \
  "$OUT/jmh-result.json"
