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
}
