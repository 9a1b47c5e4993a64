package org.tafbm.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.tafbm.bench.internal.Json;

/** The report reads JMH's JSON as JMH 1.37 writes it (a shortened real entry) and merges runs. */
class ReportTest {
    static final String ENTRY = """
            {
                "jmhVersion" : "1.37",
                "benchmark" : "org.tafbm.bench.MorphBenchmark.%s",
                "mode" : "avgt",
                "threads" : 1,
                "forks" : 1,
                "jvmArgs" : [ "-Xms3g", "-Xmx3g" ],
                "params" : { "pairs" : "1000" },
                "primaryMetric" : {
                    "score" : %s,
                    "scoreError" : %s,
                    "scoreConfidence" : [ "NaN", "NaN" ],
                    "scorePercentiles" : { "0.0" : 200.0, "50.0" : 230.5, "100.0" : 260.0 },
                    "scoreUnit" : "ns/op",
                    "rawData" : [ [ 200.0, 230.5, 260.0 ] ]
                },
                "secondaryMetrics" : {
                    "gc.alloc.rate.norm" : { "score" : 1020.5, "scoreError" : 0.25, "scoreUnit" : "B/op" }
                }
            }""";

    @Test
    void readsScoreErrorMedianParamsAndAllocation(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("r.json");
        Files.writeString(f, "[" + ENTRY.formatted("copyFloor", "231.25", "21.5") + "]");
        List<Report.Result> r = Report.read(f);
        assertThat(r).hasSize(1);
        Report.Result x = r.get(0);
        assertThat(x.name()).isEqualTo("MorphBenchmark.copyFloor");
        assertThat(x.params()).containsEntry("pairs", "1000");
        assertThat(x.score()).isEqualTo(231.25);
        assertThat(x.error()).isEqualTo(21.5);
        assertThat(x.median()).isEqualTo(230.5);
        assertThat(x.alloc()).isEqualTo(1020.5);
    }

    @Test
    void jmhNaNErrorIsNaN(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("r.json");
        Files.writeString(f, "[" + ENTRY.formatted("at", "4000", "\"NaN\"") + "]");
        assertThat(Report.read(f).get(0).error()).isNaN();
    }

    @Test
    void ratioErrorAddsRelativeErrorsInQuadrature() {
        Report.Value q = new Report.Value(300, 30).over(new Report.Value(100, 10));
        assertThat(q.v()).isEqualTo(3.0);
        assertThat(q.err()).isCloseTo(3.0 * Math.sqrt(0.01 + 0.01), org.assertj.core.data.Offset.offset(1e-12));
    }

    @Test
    void mergeKeepsEveryResultOfEveryRun(@TempDir Path dir) throws Exception {
        Path a = dir.resolve("a.json");
        Path b = dir.resolve("b.json");
        Path out = dir.resolve("m.json");
        Files.writeString(a, "[" + ENTRY.formatted("at", "4000", "100") + "," + ENTRY.formatted("plan", "30000", "9")
                + "]\n");
        Files.writeString(b, "[" + ENTRY.formatted("copyFloor", "230", "2") + "]");
        Report.merge(new String[] {"--merge-json", out.toString(), a.toString(), b.toString()});
        assertThat(Report.read(out)).extracting(Report.Result::name)
                .containsExactly("MorphBenchmark.at", "MorphBenchmark.plan", "MorphBenchmark.copyFloor");
    }

    @Test
    void mergeRefusesAFileThatIsNotJson(@TempDir Path dir) throws Exception {
        Path a = dir.resolve("a.json");
        Files.writeString(a, "[{\"benchmark\": ");
        assertThatThrownBy(() -> Report.merge(new String[] {"--merge-json", dir.resolve("m").toString(),
            a.toString()})).isInstanceOf(IllegalArgumentException.class).hasMessageContaining("JSON");
    }

    @Test
    void stackBlocksAreTheRunnableSectionsOfEachBenchmark() {
        List<String> log = List.of(
                "Result \"org.tafbm.bench.MorphBenchmark.at\":",
                "Secondary result \"org.tafbm.bench.MorphBenchmark.at:stack\":",
                "Stack profiler:",
                "....[Thread state: RUNNABLE]......",
                " 13.2%  19.7% org.tafbm.internal.Validity.isSimple",
                "....[Thread state: TIMED_WAITING]......",
                " 33.3% 100.0% java.lang.Object.wait",
                "Secondary result \"org.tafbm.bench.MorphBenchmark.plan:stack\":",
                " 6.0%   9.0% org.tafbm.internal.Validity.isSimple",
                "# Run complete. Total time: 00:00:44");
        List<String> blocks = Report.stackBlocks(log);
        assertThat(blocks).hasSize(2);
        assertThat(blocks.get(0)).contains("MorphBenchmark.at:stack", "Validity.isSimple").doesNotContain("wait");
        assertThat(blocks.get(1)).contains("MorphBenchmark.plan:stack").doesNotContain("Run complete");
    }

    @Test
    void jsonReaderHandlesEscapesAndNesting() {
        Object v = Json.parse("{\"a\": [1, -2.5e3, true, null, \"x\\\"y\\u00e9\"], \"b\": {}}");
        assertThat(Json.array(Json.object(v).get("a"))).containsExactly(1.0, -2500.0, true, null, "x\"yé");
        assertThatThrownBy(() -> Json.parse("[1,]")).isInstanceOf(IllegalArgumentException.class);
    }

    /** A JMH 1.37 entry of any benchmark, with its own unit and secondary metrics (name, score, error). */
    static String entry(String benchmark, String params, double score, double error, String unit,
            String... secondaries) {
        StringBuilder sec = new StringBuilder();
        for (int i = 0; i < secondaries.length; i += 3) {
            sec.append(sec.length() == 0 ? "" : ", ").append("\"").append(secondaries[i]).append("\" : { \"score\" : ")
                    .append(secondaries[i + 1]).append(", \"scoreError\" : ").append(secondaries[i + 2])
                    .append(", \"scoreUnit\" : \"").append(unit).append("\" }");
        }
        return """
                { "jmhVersion" : "1.37", "benchmark" : "org.tafbm.bench.%s", "mode" : "avgt", "threads" : 1,
                  "forks" : 1, "jvmArgs" : [ "-Xms3g" ], "params" : { %s },
                  "primaryMetric" : { "score" : %s, "scoreError" : %s,
                    "scorePercentiles" : { "0.0" : %s, "50.0" : %s, "100.0" : %s }, "scoreUnit" : "%s" },
                  "secondaryMetrics" : { %s } }""".formatted(benchmark, params, score, error, score, score, score,
                unit, sec);
    }

    @Test
    void theWholeMapRowsCarryTheirRatiosWithPropagatedErrorsInOneUnit(@TempDir Path dir) throws Exception {
        String pairs = "\"pairs\" : \"1000\"";
        Path f = dir.resolve("r.json");
        Files.writeString(f, "[" + String.join(",",
                entry("MorphBenchmark.at", pairs, 2000, 100, "ns/op"),
                entry("MorphBenchmark.plan", pairs, 40000, 4000, "ns/op"),
                // MapMorphBenchmark's plan and match are in µs: 20 µs per building is half a pair plan
                entry("MapMorphBenchmark.plan", "", 20, 2, "us/op"),
                entry("MapMorphBenchmark.match", "", 4, 0.4, "us/op"),
                entry("MapMorphBenchmark.at", "", 1000, 50, "ns/op"),
                entry("TransformationBenchmark.morphWarm", "", 2000, 200, "ns/op"),
                entry("TransformationBenchmark.mapPlainIteration", "", 1e6, 1e5, "ns/op", "rows", "500", "50"),
                entry("TransformationBenchmark.mapMorphWarm", "", 5e6, 5e5, "ns/op", "rows", "2000", "200",
                        "drawn", "2500", "250")) + "]");
        Path md = dir.resolve("BENCHMARKS.md");
        Report.main(new String[] {"--out", md.toString(), f.toString()});
        String text = Files.readString(md);
        assertThat(text).contains("## The whole map: MapMorphBenchmark and tafbm:Morph's whole-map mode")
                .contains("| `MapMorphBenchmark.plan` | building | 20,000 ± 2,000 | 20,000 | 50,000 | n/a |")
                .contains("| `MapMorphBenchmark.at` | map feature | 1,000 ± 50.0 |")
                .contains("| `TransformationBenchmark.mapMorphWarm` | request | 5,000,000 ± 500,000 |")
                .contains("|  | row of the view | 2,000 ± 200 |  | 500,000 |  |")
                .contains("|  | drawn feature | 2,500 ± 250 |  | 400,000 |  |")
                .contains("The map-level plan: 20.0 ± 2.00 ms per 1,000 buildings (46.6 ± 4.66 ms for the 2,328).")
                // 1000/2000, relative errors 5% and 5%: 0.5 × √(0.05² + 0.05²)
                .contains("| MapMorphBenchmark.at per map feature / MorphBenchmark.at (1,000 pairs) | 0.500 ± 0.035 |")
                // 20 µs over 40,000 ns, 10% and 10%
                .contains("| MapMorphBenchmark.plan per building / MorphBenchmark.plan (1,000 pairs) | 0.500 ± 0.071")
                .contains("| MapMorphBenchmark.match per building / MorphBenchmark.plan (1,000 pairs) | 0.100 ± 0.014")
                .contains("| mapMorphWarm / mapPlainIteration (per request, the same view) | 5.00 ± 0.707 |")
                // 2500 / 2000: 10% and 5%
                .contains("| mapMorphWarm per drawn feature / MorphBenchmark.at (1,000 pairs) | 1.25 ± 0.140 |")
                .contains("| mapMorphWarm per drawn feature / MapMorphBenchmark.at: the process over the bare "
                        + "map-feature evaluation | 2.50 ± 0.280 |")
                .contains("| mapMorphWarm per drawn feature / morphWarm per feature (the pair layer) | 1.25 ± 0.177 |")
                .contains("drawn over the sweep: mean");
    }

    @Test
    void topologyKindsAreSetAgainstPlainPairs(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("r.json");
        Files.writeString(f, "[" + String.join(",",
                entry("MorphBenchmark.planKind", "\"kind\" : \"plain\"", 40000, 4000, "ns/op"),
                entry("MorphBenchmark.planKind", "\"kind\" : \"slot\"", 400000, 40000, "ns/op"),
                entry("MorphBenchmark.atKind", "\"kind\" : \"plain\"", 500, 25, "ns/op"),
                entry("MorphBenchmark.atKind", "\"kind\" : \"slot\"", 1000, 50, "ns/op"),
                entry("MapMorphBenchmark.atKind", "\"relation\" : \"n:1\"", 600, 60, "us/op")) + "]");
        Path md = dir.resolve("BENCHMARKS.md");
        Report.main(new String[] {"--out", md.toString(), f.toString()});
        assertThat(Files.readString(md)).contains("## What courtyards, gates and slots cost")
                .contains("| `plain` | 40,000 ± 4,000 | 1.00 ± 0.141 | 500 ± 25.0 | 1.00 ± 0.071 |")
                // 10 × plain for the plan (10% and 10%), 2 × for at (5% and 5%); courtyard and gate not run
                .contains("| `slot` | 400,000 ± 40,000 | 10.0 ± 1.41 | 1,000 ± 50.0 | 2.00 ± 0.141 |")
                .contains("| `courtyard` |  |  |  |  |  |")
                .contains("| `MapMorphBenchmark.atKind` n:1 | map feature of that relation | 600,000 ± 60,000 |");
    }

    @Test
    void everyBundledPairHasOneTopologyKind() {
        int total = 0;
        for (String kv : MorphBenchmark.kindCounts().split(",")) {
            int n = Integer.parseInt(kv.substring(kv.indexOf('=') + 1));
            assertThat(n).as(kv).isPositive();
            total += n;
        }
        assertThat(total).isEqualTo(574);
    }

    @Test
    void aRunWithoutTheWholeMapSaysSo(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("r.json");
        Files.writeString(f, "[" + entry("MorphBenchmark.at", "\"pairs\" : \"1000\"", 2000, 100, "ns/op") + "]");
        Path md = dir.resolve("BENCHMARKS.md");
        Report.main(new String[] {"--out", md.toString(), f.toString()});
        assertThat(Files.readString(md)).contains("Not in this run: no `MapMorphBenchmark` or whole-map "
                + "`TransformationBenchmark` results in the JSON.").doesNotContain("MapMorphBenchmark.at per map");
    }

    @Test
    void theDrawingPairIsContextBesideAnUnchangedVerdict(@TempDir Path dir) throws Exception {
        String text = report(dir, List.of(
                entry("TransformationBenchmark.plainIteration", "", 1000, 100, "ns/op"),
                entry("TransformationBenchmark.morphWarm", "", 5000, 500, "ns/op"),
                entry("TransformationBenchmark.plainDraw", "", 4000, 400, "ns/op"),
                // in µs, converted: 8,000 ns
                entry("TransformationBenchmark.morphWarmDraw", "", 8, 0.4, "us/op")));
        // the verdict: 5.00 × with relative errors 10% and 10%, still morphWarm against plainIteration
        assertThat(text).contains("| morphWarm ≤ 3 × plainIteration | 5.00 ± 0.707 × | **missed** (beyond error) |")
                .contains("| `plainDraw` | 4,000 ± 400 |")
                // the table in ns too, whatever unit the run gave
                .contains("| `morphWarmDraw` | 8,000 ± 400 |")
                .contains("| context (not the verdict) | value |")
                // 8,000 / 4,000 with 5% and 10%: 2 × √(0.05² + 0.1²)
                .contains("| morphWarmDraw / plainDraw | 2.00 ± 0.224 |")
                // 8,000 − 4,000 ± √(400² + 400²)
                .contains("| (morphWarmDraw − plainDraw) per feature: what the morph adds to a request that draws "
                        + "(the morph, and drawing its output instead of the detailed footprint) | 4,000 ± 566 ns |")
                .doesNotContain("morphWarmDraw ≤");
    }

    @Test
    void aRunWithoutTheDrawingPairSaysNotMeasured(@TempDir Path dir) throws Exception {
        String text = report(dir, List.of(
                entry("TransformationBenchmark.plainIteration", "", 1000, 100, "ns/op"),
                entry("TransformationBenchmark.morphWarm", "", 2000, 200, "ns/op")));
        assertThat(text)
                .contains("| morphWarm ≤ 3 × plainIteration | 2.00 ± 0.283 × | **met** (beyond error) |")
                .contains("| morphWarmDraw / plainDraw | not measured: no plainDraw and morphWarmDraw result in "
                        + "this run |")
                .contains("| (morphWarmDraw − plainDraw) per feature: what the morph adds to a request that draws "
                        + "(the morph, and drawing its output instead of the detailed footprint) | not measured: no "
                        + "plainDraw and morphWarmDraw result in this run |")
                .doesNotContain("| `plainDraw` |");
    }

    @Test
    void aRunWithOneOfTheDrawingPairNamesTheMissingOne(@TempDir Path dir) throws Exception {
        String text = report(dir, List.of(
                entry("TransformationBenchmark.plainIteration", "", 1000, 100, "ns/op"),
                entry("TransformationBenchmark.plainDraw", "", 4000, 400, "ns/op")));
        assertThat(text)
                .contains("| morphWarmDraw / plainDraw | not measured: no morphWarmDraw result in this run |")
                .contains("| `plainDraw` | 4,000 ± 400 |");
    }

    /** BENCHMARKS.md as Report writes it from a JSON file of the given entries. */
    private static String report(Path dir, List<String> entries) throws Exception {
        Path f = dir.resolve("r.json");
        Files.writeString(f, "[" + String.join(",", entries) + "]");
        Path md = dir.resolve("BENCHMARKS.md");
        Report.main(new String[] {"--out", md.toString(), f.toString()});
        return Files.readString(md);
    }

    @Test
    void unitsOtherThanNanosecondsAreConverted() {
        assertThat(Report.nsPer("us/op")).isEqualTo(1e3);
        assertThat(Report.nsPer("ms/op")).isEqualTo(1e6);
        assertThatThrownBy(() -> Report.nsPer("ops/s")).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("ops/s");
    }
}
