#!/usr/bin/env bash
# Full mode, about 35 minutes on 2 cores (measured 33 min on 2026-12-21 with the per-kind benchmarks, before the drawing pair). Runs, each with -prof gc (bytes allocated per operation):
#   1. MorphBenchmark, MapMorphBenchmark and TransformationBenchmark in one JMH run, -f 1 -wi 8 -i 5 -w 2s -r 2s
#      (plan: 1,000 / 10,000 / 100,000 pairs; at, copyFloor, linearAt, simplify: 1,000 / 10,000 pairs; the
#      whole bundled map: plan, match, at; one 1,000-feature pair layer and the whole map's view);
#   2. ScalingBenchmark, -f 1 -wi 5 -i 5 -w 1s -r 1s (10 / 100 / 1,000 / 10,000 vertices × rectangle / coarse);
#   3. BreakdownBenchmark (diagnostic), same settings as 2;
# merges their JSON into tafbm-bench/results/jmh-result.json, then a short -prof stack run of the NLS and process
# benchmarks into tafbm-bench/results/stack-profile.txt, then writes BENCHMARKS.md at the project root
# (org.tafbm.bench.Report), including tafbm-bench/results/notes.md when present.
#
#   MAIN_OPTS="..." SCALING_OPTS="..." tafbm-bench/run-report.sh   # other iteration settings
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
  MAIN_OPTS=${MAIN_OPTS:--f 1 -wi 8 -i 5 -w 2s -r 2s}
  SCALING_OPTS=${SCALING_OPTS:--f 1 -wi 5 -i 5 -w 1s -r 1s}
  MAIN_REGEX='org\.tafbm\.bench\.(MorphBenchmark|MapMorphBenchmark|TransformationBenchmark)\.'
  STACK_OPTS="-f 1 -wi 3 -i 2 -w 2s -r 2s -p pairs=1000"
  STACK_PROF="stack:lines=4;top=12;detailLine=false"
  STACK_REGEX='\.MorphBenchmark\.(plan|at|copyFloor|linearAt)$|MapMorphBenchmark\.at$|TransformationBenchmark\.(morphWarm|mapMorphWarm)$'
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
  load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
  started="$(date -u +%Y-%m-%dT%H:%MZ)"
  commit="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  if ! git diff --quiet HEAD 2>/dev/null; then
    commit="$commit with uncommitted changes"
  fi
  # shellcheck disable=SC2086
  {
    java -jar "$JAR" "$MAIN_REGEX" $MAIN_OPTS -prof gc -rf json -rff "$tmp/main.json"
    java -jar "$JAR" 'org\.tafbm\.bench\.ScalingBenchmark\.' $SCALING_OPTS -prof gc -rf json -rff "$tmp/scaling.json"
    java -jar "$JAR" 'org\.tafbm\.bench\.BreakdownBenchmark\.' $SCALING_OPTS -prof gc -rf json -rff "$tmp/breakdown.json"
  } 2>&1 | tee "$OUT/jmh-log.txt"
  java -cp "$JAR" org.tafbm.bench.Report --merge-json "$OUT/jmh-result.json" \
    "$tmp/main.json" "$tmp/scaling.json" "$tmp/breakdown.json"
  # shellcheck disable=SC2086
  java -jar "$JAR" "$STACK_REGEX" $STACK_OPTS -prof "$STACK_PROF" 2>&1 | tee "$OUT/stack-profile.txt"
  load_after="$(cut -d' ' -f1-3 /proc/loadavg)"
  ended="$(date -u +%Y-%m-%dT%H:%MZ)"
  {
    echo "LOAD=1/5/15-min load averages: $load_before at the start ($started), $load_after at the end ($ended)"
    echo "COMMIT=git commit $commit (benchmarks.jar built from it)"
    echo "COMMAND=java -jar $JAR '$MAIN_REGEX' $MAIN_OPTS -prof gc; java -jar $JAR 'org\\.tafbm\\.bench\\.(ScalingBenchmark|BreakdownBenchmark)\\.' $SCALING_OPTS -prof gc (two runs); java -jar $JAR '$STACK_REGEX' $STACK_OPTS -prof '$STACK_PROF'"
  } > "$OUT/run-info.txt"
fi

load="$(sed -n 's/^LOAD=//p' "$OUT/run-info.txt")"
command="$(sed -n 's/^COMMAND=//p' "$OUT/run-info.txt")"
commit="$(sed -n 's/^COMMIT=//p' "$OUT/run-info.txt")"
notes=()
if [[ -f "$OUT/notes.md" ]]; then
  notes=(--notes "$OUT/notes.md")
fi
java -cp "$JAR" org.tafbm.bench.Report --out BENCHMARKS.md --stack "$OUT/stack-profile.txt" "${notes[@]}" \
  --load "$load" --command "$command" --commit "$commit" "$OUT/jmh-result.json"
