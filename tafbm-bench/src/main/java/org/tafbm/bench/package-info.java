/**
 * JMH benchmarks of tafbm: {@link org.tafbm.bench.MorphBenchmark} (plan and evaluate on the bundled NLS Helsinki
 * 1:50k pairs and a tiled scale series, against a copy floor, the linear baseline and JTS simplification),
 * {@link org.tafbm.bench.ScalingBenchmark} (cost against vertex count) and {@link org.tafbm.bench.Report}, which
 * turns JMH's JSON into BENCHMARKS.md. Run with {@code java -jar tafbm-bench/target/benchmarks.jar}.
 *
 * <p>Class and method names are read by outside checks from the JMH JSON: do not rename them.
 */
package org.tafbm.bench;
