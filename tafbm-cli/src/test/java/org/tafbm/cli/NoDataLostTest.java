package org.tafbm.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Geometry;
import org.tafbm.cli.format.Csv;
import org.tafbm.cli.format.Formats;
import org.tafbm.cli.format.GeoPackageFormat;
import org.tafbm.io.PairsCsv;
import org.tafbm.morph.MorphPlan;
import org.tafbm.morph.MorphStrategy;
import org.tafbm.morph.TafbmMorpher;

/**
 * Issue 14, item 1: no command writes over one of its inputs (same path, symbolic link, hard link), and an
 * error, an exception nobody expected or an interrupt leaves an existing output exactly as it was, with no
 * temporary file behind.
 */
class NoDataLostTest {
    @TempDir
    Path dir;

    private Path copyOfPairs() throws IOException {
        Path p = dir.resolve("pairs.csv");
        Files.copy(Cli.pairs(), p);
        return p;
    }

    private void assertNoTemporaryFiles() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            assertThat(s.map(p -> p.getFileName().toString())).noneMatch(n -> n.endsWith(".tmp")
                    || n.contains("-journal"));
        }
    }

    private static void assertRefused(Cli.Result r, Path input, byte[] before, String option) throws IOException {
        assertThat(r.code()).as(r.err()).isEqualTo(2);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.errLines().get(0)).contains(option).contains("does not write over its input")
                .doesNotContain("\tat ");
        assertThat(Files.readAllBytes(input)).isEqualTo(before);
    }

    @Test
    void tfdAndEvalRefuseToWriteOverTheirPairsFile_samePath() throws IOException {
        Path pairs = copyOfPairs();
        byte[] before = Files.readAllBytes(pairs);
        assertRefused(Cli.run("tfd", "--pairs", pairs.toString(), "--out", pairs.toString()), pairs, before, "--out");
        assertRefused(Cli.run("eval", "--pairs", pairs.toString(), "--json", pairs.toString()), pairs, before,
                "--json");
        assertRefused(Cli.run("morph", "--pairs", pairs.toString(), "--g", "0.5", "--out", pairs.toString()), pairs,
                before, "--out");
    }

    @Test
    void everyOutputOptionRefusesASymbolicOrHardLinkToAnInput() throws IOException {
        Path pairs = copyOfPairs();
        byte[] before = Files.readAllBytes(pairs);
        Path hard = Files.createLink(dir.resolve("hard.csv"), pairs);
        Path soft = Files.createSymbolicLink(dir.resolve("soft.json"), pairs);
        Path png = Files.createSymbolicLink(dir.resolve("strip.png"), pairs);
        Path gif = Files.createLink(dir.resolve("zoom.gif"), pairs);
        assertRefused(Cli.run("tfd", "--pairs", pairs.toString(), "--out", hard.toString()), pairs, before, "--out");
        assertRefused(Cli.run("eval", "--pairs", pairs.toString(), "--json", soft.toString()), pairs, before,
                "--json");
        assertRefused(Cli.run("morph", "--pairs", pairs.toString(), "--g", "0.5", "--out", hard.toString()), pairs,
                before, "--out");
        assertRefused(Cli.run("morph", "--detailed", hard.toString(), "--generalized", pairs.toString(),
                "--match-by", "id", "--g", "0.5", "--out", soft.toString()), pairs, before, "--out");
        assertRefused(Cli.run("render", "--pairs", pairs.toString(), "--strip", png.toString()), pairs, before,
                "--strip");
        assertRefused(Cli.run("render", "--pairs", pairs.toString(), "--gif", gif.toString()), pairs, before,
                "--gif");
        Path demo = Files.createDirectory(dir.resolve("demo"));
        Files.createLink(demo.resolve("index.html"), pairs);
        assertRefused(Cli.run("demo", "--pairs", pairs.toString(), "--out", demo.toString()), pairs, before,
                "--out");
    }

    @Test
    void anOutputThatIsASymbolicLinkReplacesTheFileItPointsTo_andTheLinkStays() throws IOException {
        Path real = Files.writeString(dir.resolve("real.csv"), "old\n");
        Path link = Files.createSymbolicLink(dir.resolve("link.csv"), real);
        Cli.Result r = Cli.run("tfd", "--pairs", Cli.pairs().toString(), "--out", link.toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(Files.isSymbolicLink(link)).isTrue();
        assertThat(Files.readString(real)).startsWith("id,tfd,status");
        assertNoTemporaryFiles();
    }

    /** A strategy that fails like the JVM does when the heap runs out, on the 100th pair. */
    private static void registerFailingStrategy(String name) {
        Methods.register(name, options -> new MorphStrategy() {
            private final TafbmMorpher real = new TafbmMorpher(options);
            private final AtomicInteger calls = new AtomicInteger();

            @Override
            public String name() {
                return name;
            }

            @Override
            public MorphPlan plan(Geometry detailed, Geometry generalized) {
                if (calls.incrementAndGet() == 100) {
                    throw new OutOfMemoryError("simulated");
                }
                return real.plan(detailed, generalized);
            }
        });
    }

    @Test
    void aFailureMidRunLeavesTheOldCsvAndGeoPackageExactlyAsTheyWere() throws IOException {
        registerFailingStrategy("test-oom-at-100");
        for (String name : List.of("old.csv", "old.geojson", "old.gpkg")) {
            Path out = dir.resolve(name);
            Cli.Result first = Cli.run("morph", "--pairs", Cli.pairs().toString(), "--g", "0.5", "--out",
                    out.toString());
            assertThat(first.code()).as(first.err()).isZero();
            byte[] before = Files.readAllBytes(out);
            Cli.Result r = Cli.run("morph", "--pairs", Cli.pairs().toString(), "--g", "0,1", "--method",
                    "test-oom-at-100", "--out", out.toString());
            assertThat(r.code()).isEqualTo(1);
            assertThat(r.errLines()).hasSize(1);
            assertThat(r.errLines().get(0)).startsWith("tafbm: out of memory").contains("-Xmx")
                    .doesNotContain("\tat ");
            assertThat(Files.readAllBytes(out)).as(name).isEqualTo(before);
        }
        assertThat(GeoPackageFormat.featureLayers(dir.resolve("old.gpkg"))).containsExactly("old");
        assertNoTemporaryFiles();
    }

    @Test
    void aWriterAbandonedBeforeCommitLeavesATwoLayerGeoPackageIntact() throws Exception {
        Path gpkg = dir.resolve("two.gpkg");
        Files.copy(Cli.gpkg(), gpkg);
        byte[] before = Files.readAllBytes(gpkg);
        List<String> layers = GeoPackageFormat.featureLayers(gpkg);
        assertThat(layers).hasSizeGreaterThanOrEqualTo(2);
        var layer = Formats.read(Cli.gpkg(), layers.get(0), null);
        var schema = new org.tafbm.cli.format.LayerWriter.Schema("x", layer.columns(), layer.geometryIndex(),
                layer.crs(), "GEOMETRY");
        try (var w = Formats.open(gpkg, schema)) {
            for (int i = 0; i < 50; i++) {
                w.write(layer.features().get(i));
            }
            // no commit: the caller's loop failed here
        }
        assertThat(Files.readAllBytes(gpkg)).isEqualTo(before);
        assertThat(GeoPackageFormat.featureLayers(gpkg)).isEqualTo(layers);
        assertNoTemporaryFiles();
    }

    @Test
    void anUnwritableFolderIsOneLine_andNothingIsLeftBehind() throws IOException {
        Path ro = Files.createDirectory(dir.resolve("ro"));
        Files.writeString(ro.resolve("tfd.csv"), "old\n");
        assertThat(ro.toFile().setWritable(false)).isTrue();
        try {
            // as root every folder is writable: then this case is skipped (reported), not passed
            Assumptions.assumeFalse(Files.isWritable(ro), "running as root: a folder cannot be made unwritable");
            Cli.Result r = Cli.run("tfd", "--pairs", Cli.pairs().toString(), "--out", ro.resolve("tfd.csv")
                    .toString());
            assertThat(r.code()).isEqualTo(1);
            assertThat(r.errLines()).containsExactly("tafbm tfd: " + ro.resolve("tfd.csv")
                    + ": cannot be written: permission denied");
            assertThat(Files.readString(ro.resolve("tfd.csv"))).isEqualTo("old\n");
        } finally {
            ro.toFile().setWritable(true);
        }
    }

    @Test
    void anInterruptMidWriteLeavesTheOldFileAndNoTemporaryFile() throws Exception {
        // a build started in the background without job control (`nohup mvn verify &`) ignores SIGINT, and so do
        // its children: the JVM then installs no handler for it and Ctrl-C cannot reach the forked run (seen on a
        // clean-clone run of .ci/run started so: the morph ran to its end, exit 0)
        Assumptions.assumeFalse(sigintIgnored(), "SIGINT is ignored in this build's processes: it cannot be sent");
        // a pairs file long enough that the forked run is still writing when it is interrupted
        Path pairs = dir.resolve("many.csv");
        List<PairsCsv.Row> rows = Cli.pairRows();
        try (Writer w = Files.newBufferedWriter(pairs, StandardCharsets.UTF_8)) {
            Csv.writeRecord(w, List.of("id", "wkt_detailed", "wkt_generalized"));
            for (int k = 0; k < 40; k++) {
                for (PairsCsv.Row row : rows) {
                    Csv.writeRecord(w, List.of(k + "-" + row.id(), row.wktDetailed(), row.wktGeneralized()));
                }
            }
        }
        Path out = Files.writeString(dir.resolve("out.csv"), "id,g,status,wkt\r\nold,1,ok,\r\n");
        byte[] before = Files.readAllBytes(out);
        List<String> cmd = new ArrayList<>(ForkedCli.java("256m"));
        cmd.addAll(List.of("morph", "--pairs", pairs.toString(), "--g", "0:0.05:1", "--out", out.toString()));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        boolean writing = false;
        while (!writing && p.isAlive() && System.nanoTime() < deadline) {
            try (Stream<Path> s = Files.list(dir)) {
                writing = s.anyMatch(f -> f.getFileName().toString().startsWith(".out.csv.")
                        && f.toFile().length() > 0);
            }
            Thread.sleep(20);
        }
        assertThat(writing).as("the forked morph started writing its temporary file").isTrue();
        new ProcessBuilder("kill", "-INT", Long.toString(p.pid())).inheritIO().start().waitFor();
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        String said = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.exitValue()).as(said).isEqualTo(130);
        assertThat(said).contains("interrupted: " + out + " not written");
        assertThat(Files.readAllBytes(out)).isEqualTo(before);
        assertNoTemporaryFiles();
    }

    /** Whether this process ignores SIGINT (Linux: bit 2 of SigIgn in /proc/self/status), as its children will. */
    private static boolean sigintIgnored() throws IOException {
        Path status = Path.of("/proc/self/status");
        if (!Files.isReadable(status)) {
            return false;
        }
        for (String line : Files.readAllLines(status)) {
            if (line.startsWith("SigIgn:")) {
                return (Long.parseUnsignedLong(line.substring("SigIgn:".length()).trim(), 16) & 0x2) != 0;
            }
        }
        return false;
    }
}
