#!/usr/bin/env bash
# Quick mode: every benchmark once at its smallest sizes (1,000 pairs; 10 and 100 vertices), 1 s warmup and
# 2 × 1 s measurement in one fork. A smoke test of the numbers' order of magnitude (under 3 minutes on 2 cores),
# not a measurement: use run-report.sh for that. Extra arguments go to JMH (e.g. a benchmark regex).
set -euo pipefail
cd "$(dirname "$0")/.."
JAR=tafbm-bench/target/benchmarks.jar
if [[ ! -f "$JAR" ]]; then
  mvn -B -q -pl tafbm-bench -am package -DskipTests
fi
exec java -jar "$JAR" -f 1 -wi 1 -i 2 -w 1s -r 1s -p pairs=1000 -p vertices=10,100 "$@"
