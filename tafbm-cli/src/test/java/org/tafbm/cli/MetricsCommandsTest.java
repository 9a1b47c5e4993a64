package org.tafbm.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.json.simple.JSONArray;
import org.json.simple.JSONObject;
import org.json.simple.parser.JSONParser;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.cli.format.Csv;
import org.tafbm.io.PairsCsv;
import org.tafbm.metrics.MorphEvaluation;
import org.tafbm.metrics.TurningFunctionDistance;
import org.tafbm.morph.LinearMorpher;
import org.tafbm.morph.MorphPlan;
import org.tafbm.scale.ScaleMapping;

/** {@code tafbm tfd}, {@code tafbm eval} and {@code --method linear}, against the library on the bundled pairs. */
class MetricsCommandsTest {
    @TempDir
    Path dir;

    private static List<Csv.Record> read(Path file) throws IOException {
        try (Reader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            return Csv.read(r, file.toString());
        }
    }

    @Test
    void tfdIsTheArkinDistanceOfEachPair_inInputOrder() throws Exception {
        Path out = dir.resolve("tfd.csv");
        Cli.Result r = Cli.run("tfd", "--pairs", Cli.pairs().toString(), "--out", out.toString());
        assertThat(r.code()).as(r.err()).isZero();
        List<Csv.Record> rows = read(out);
        List<PairsCsv.Row> pairs = Cli.pairRows();
        assertThat(rows.get(0).fields()).containsExactly("id", "tfd", "status");
        assertThat(rows).hasSize(1 + pairs.size());
        WKTReader wkt = new WKTReader();
        for (int i = 0; i < pairs.size(); i++) {
            Csv.Record rec = rows.get(1 + i);
            assertThat(rec.field(0)).isEqualTo(pairs.get(i).id());
            assertThat(rec.field(2)).isEqualTo("ok");
            double expected = TurningFunctionDistance.distance((Polygon) wkt.read(pairs.get(i).wktDetailed()),
                    (Polygon) wkt.read(pairs.get(i).wktGeneralized()));
            assertThat(Double.parseDouble(rec.field(1))).isEqualTo(expected);
        }
    }

    @Test
    void tfdBadRowsAreErrorRows() throws IOException {
        PairsCsv.Row good = Cli.pairRows().get(0);
        Path in = dir.resolve("bad.csv");
        Files.writeString(in, "id,wkt_detailed,wkt_generalized\n"
                + "ok,\"" + good.wktDetailed() + "\",\"" + good.wktGeneralized() + "\"\n"
                + "pt,\"POINT (1 1)\",\"" + good.wktGeneralized() + "\"\n"
                + "junk,\"" + good.wktDetailed() + "\",\"POLYGON ((\"\n");
        Path out = dir.resolve("bad-tfd.csv");
        Cli.Result r = Cli.run("tfd", "--pairs", in.toString(), "--out", out.toString());
        assertThat(r.code()).as(r.err()).isZero();
        List<Csv.Record> rows = read(out);
        assertThat(rows).extracting(x -> x.field(0) + " " + x.field(2)).containsExactly("id status", "ok ok",
                "pt error:not-polygonal-detailed", "junk error:unparsable-generalized");
        assertThat(rows.get(2).field(1)).isEmpty();
    }

    @Test
    void evalPrintsTable2AsTheLibraryComputesIt_andWritesJson() throws Exception {
        List<PairsCsv.Row> some = Cli.pairRows().subList(0, 40);
        Path in = dir.resolve("some.csv");
        StringBuilder sb = new StringBuilder("id,wkt_detailed,wkt_generalized\n");
        for (PairsCsv.Row p : some) {
            sb.append(p.id()).append(",\"").append(p.wktDetailed()).append("\",\"").append(p.wktGeneralized())
                    .append("\"\n");
        }
        Files.writeString(in, sb);
        Path json = dir.resolve("eval.json");
        Cli.Result r = Cli.run("eval", "--pairs", in.toString(), "--g", "0.1,0.5,0.9", "--method", "linear",
                "--json", json.toString());
        assertThat(r.code()).as(r.err()).isZero();
        MorphEvaluation.Result expected = MorphEvaluation.of(new LinearMorpher()).withGs(List.of(0.1, 0.5, 0.9))
                .withScaleMapping(ScaleMapping.linear(10000, 50000)).evaluateRows(PairsCsv.read(in));
        assertThat(r.out()).contains(expected.toTable());
        assertThat(r.out()).contains("a_degree").contains("b_degree").contains("46,000");
        JSONObject doc = (JSONObject) new JSONParser().parse(Files.readString(json));
        assertThat(doc.get("method")).isEqualTo("linear");
        assertThat((JSONArray) doc.get("rows")).hasSize(3);
    }

    @Test
    void evalWithoutArgumentsUsesTheBundledPairs_andThePapersG() {
        Cli.Result r = Cli.run("eval", "--pairs", Cli.pairs().toString(), "--method", "linear");
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out()).contains("574 pairs").containsPattern("g\\s+0\\.10\\s+0\\.20.*0\\.90");
    }

    @Test
    void methodLinearMorphsWithTheLinearBaseline() throws Exception {
        Path out = dir.resolve("linear.csv");
        Cli.Result r = Cli.run("morph", "--pairs", Cli.pairs().toString(), "--method", "linear", "--g", "0.5",
                "--out", out.toString());
        assertThat(r.code()).as(r.err()).isZero();
        List<Csv.Record> rows = read(out);
        List<PairsCsv.Row> pairs = Cli.pairRows();
        WKTReader wkt = new WKTReader();
        LinearMorpher linear = new LinearMorpher();
        for (int i = 0; i < pairs.size(); i++) {
            MorphPlan plan = linear.plan(wkt.read(pairs.get(i).wktDetailed()), wkt.read(pairs.get(i).wktGeneralized()));
            Csv.Record rec = rows.get(1 + i);
            assertThat(rec.field(2)).isEqualTo(plan.evaluate(0.5).status());
            assertThat(wkt.read(rec.field(3)).equalsExact(plan.at(0.5), 1e-9)).isTrue();
        }
        Cli.Result warn = Cli.run("morph", "--pairs", Cli.pairs().toString(), "--method", "linear", "--g", "0.5",
                "--angle-tolerance", "10", "--out", out.toString());
        assertThat(warn.code()).isZero();
        assertThat(warn.err()).contains("apply to tafbm only");
    }
}
