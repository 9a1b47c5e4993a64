package org.tafbm.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.bench.internal.Crenellation;
import org.tafbm.bench.internal.Json;
import org.tafbm.bench.internal.NlsMap;
import org.tafbm.bench.internal.NlsPairs;
import org.tafbm.map.MapFeature;
import org.tafbm.map.MapMatcher;
import org.tafbm.map.MapMatching;
import org.tafbm.map.MapMorpher;
import org.tafbm.map.MapPlan;
import org.tafbm.map.MapRelation;
import org.tafbm.morph.MorphPlan;
import org.tafbm.morph.MorphResult;
import org.tafbm.morph.MorphStrategy;
import org.tafbm.morph.TafbmMorpher;

/**
 * Writes BENCHMARKS.md from JMH JSON result files: per-footprint costs with JMH's 99.9% error, footprints per
 * second, the ratios the targets are stated in, the cost per pair across the scale series, the vertex-count
 * series, bytes allocated per footprint ({@code -prof gc}'s gc.alloc.rate.norm), the machine and the JMH
 * settings, and for each target whether this run met it.
 *
 * <pre>
 * java -cp tafbm-bench/target/benchmarks.jar org.tafbm.bench.Report --out BENCHMARKS.md \
 *     [--stack stack-profile.txt] [--notes notes.md] [--load "text"] [--command "text"] [--commit "text"]
 *     result.json...
 * java -cp tafbm-bench/target/benchmarks.jar org.tafbm.bench.Report --merge-json out.json in.json...
 * </pre>
 *
 * <p>Errors are JMH's: the half-width of the 99.9% confidence interval of the mean over the measurement
 * iterations (Student's t). A ratio's error is propagated to first order from its two parts' relative errors
 * (in quadrature). A verdict is "met"/"missed" on the score, and says whether the error interval lies wholly on
 * one side of the target. The report also recomputes a few facts about the data (vertex counts, fallback
 * shares over the g sweep) with the same classes the benchmarks ran.
 */
public final class Report {
    private static final String MORPH = "MorphBenchmark.";
    private static final String SCALING = "ScalingBenchmark.";
    private static final String TRANSFORM = "TransformationBenchmark.";
    private static final String MAP = "MapMorphBenchmark.";

    /** One JMH result (one benchmark at one parameter combination). */
    record Result(String name, Map<String, String> params, double score, double error, double median, double min,
            double max, String unit, double alloc, double allocError, Map<String, Object> raw) {

        double relError() {
            return Double.isFinite(error) && score != 0 ? Math.abs(error / score) : Double.NaN;
        }
    }

    /** A value with an absolute error (NaN when unknown). */
    record Value(double v, double err) {
        static Value of(Result r) {
            return new Value(r.score(), r.error());
        }

        /** The score in ns per operation, whatever JMH's unit (ns/op, us/op, ms/op, s/op). */
        static Value ns(Result r) {
            double f = nsPer(r.unit());
            return new Value(r.score() * f, r.error() * f);
        }

        Value over(Value o) {
            double q = v / o.v;
            double re = Math.sqrt(sq(rel()) + sq(o.rel()));
            return new Value(q, q * re);
        }

        double rel() {
            return Double.isFinite(err) && v != 0 ? Math.abs(err / v) : Double.NaN;
        }

        private static double sq(double x) {
            return x * x;
        }
    }

    /** How many ns one unit of a JMH time unit (ns/op, us/op, ms/op, s/op) is. */
    static double nsPer(String unit) {
        return switch (unit) {
            case "ns/op" -> 1;
            case "us/op" -> 1e3;
            case "ms/op" -> 1e6;
            case "s/op" -> 1e9;
            default -> throw new IllegalArgumentException("not an average-time unit: " + unit);
        };
    }

    /** A secondary metric of a result (e.g. a JMH auxiliary counter) in ns per counted item, if present. */
    static Optional<Value> secondary(Result r, String metric) {
        Object sm = r.raw().get("secondaryMetrics");
        if (sm == null || !Json.object(sm).containsKey(metric)) {
            return Optional.empty();
        }
        Map<String, Object> m = Json.object(Json.object(sm).get(metric));
        double f = nsPer(String.valueOf(m.get("scoreUnit")));
        return Optional.of(new Value(Json.number(m.get("score")) * f, Json.number(m.get("scoreError")) * f));
    }

    private final List<Result> results;
    private final List<String> files;
    private final StringBuilder out = new StringBuilder();

    private Report(List<Result> results, List<String> files) {
        this.results = results;
        this.files = files;
    }

    public static void main(String[] args) throws IOException {
        if (args.length > 0 && args[0].equals("--merge-json")) {
            merge(args);
            return;
        }
        Path outFile = Path.of("BENCHMARKS.md");
        Path stack = null;
        Path notes = null;
        String load = null;
        String command = null;
        String commit = null;
        List<Path> jsons = new ArrayList<>();
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--out" -> outFile = Path.of(value(args, ++i, "--out"));
                case "--stack" -> stack = Path.of(value(args, ++i, "--stack"));
                case "--notes" -> notes = Path.of(value(args, ++i, "--notes"));
                case "--load" -> load = value(args, ++i, "--load");
                case "--command" -> command = value(args, ++i, "--command");
                case "--commit" -> commit = value(args, ++i, "--commit");
                default -> {
                    if (args[i].startsWith("--")) {
                        throw new IllegalArgumentException("Unknown option " + args[i]
                                + " (use --out, --stack, --notes, --load, --command, --commit, then JSON files)");
                    }
                    jsons.add(Path.of(args[i]));
                }
            }
        }
        if (jsons.isEmpty()) {
            System.err.println("usage: Report [--out BENCHMARKS.md] [--stack file] [--notes file] [--load text]"
                    + " [--command text] jmh-result.json...");
            System.exit(2);
        }
        List<Result> results = new ArrayList<>();
        List<String> names = new ArrayList<>();
        for (Path p : jsons) {
            results.addAll(read(p));
            names.add(p.toString());
        }
        Report r = new Report(results, names);
        String md = r.render(stack, notes, load, command, commit);
        Files.writeString(outFile, md, StandardCharsets.UTF_8);
        System.out.println("Wrote " + outFile + " from " + results.size() + " JMH results");
    }

    /**
     * {@code --merge-json out.json in.json...}: one JMH JSON array holding the results of several runs, in order
     * (JMH writes one array per run).
     */
    static void merge(String[] args) throws IOException {
        if (args.length < 3) {
            throw new IllegalArgumentException("usage: Report --merge-json out.json in.json...");
        }
        List<String> parts = new ArrayList<>();
        for (int i = 2; i < args.length; i++) {
            String t = Files.readString(Path.of(args[i]), StandardCharsets.UTF_8).strip();
            Json.array(Json.parse(t)); // fails loudly on a file that is not JSON
            if (!t.startsWith("[") || !t.endsWith("]")) {
                throw new IllegalArgumentException(args[i] + ": not a JMH result array");
            }
            String body = t.substring(1, t.length() - 1).strip();
            if (!body.isEmpty()) {
                parts.add(body);
            }
        }
        String merged = "[\n    " + String.join(",\n    ", parts) + "\n]\n";
        Json.parse(merged);
        Files.writeString(Path.of(args[1]), merged, StandardCharsets.UTF_8);
        System.out.println("Merged " + (args.length - 2) + " JMH result files into " + args[1]);
    }

    private static String value(String[] args, int i, String option) {
        if (i >= args.length) {
            throw new IllegalArgumentException(option + " needs a value");
        }
        return args[i];
    }

    static List<Result> read(Path file) {
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(file + ": " + e.getMessage(), e);
        }
        List<Result> out = new ArrayList<>();
        for (Object o : Json.array(Json.parse(text))) {
            Map<String, Object> e = Json.object(o);
            String full = String.valueOf(e.get("benchmark"));
            String name = full.substring(full.lastIndexOf('.', full.lastIndexOf('.') - 1) + 1);
            Map<String, String> params = new LinkedHashMap<>();
            Json.object(e.get("params")).forEach((k, v) -> params.put(k, String.valueOf(v)));
            Map<String, Object> pm = Json.object(e.get("primaryMetric"));
            Map<String, Object> pct = Json.object(pm.get("scorePercentiles"));
            double alloc = Double.NaN;
            double allocErr = Double.NaN;
            for (Map.Entry<String, Object> s : Json.object(e.get("secondaryMetrics")).entrySet()) {
                // JMH 1.37 names it "gc.alloc.rate.norm"; older versions prefixed "·"
                if (s.getKey().replace("\u00b7", "").equals("gc.alloc.rate.norm")) {
                    alloc = Json.number(Json.object(s.getValue()).get("score"));
                    allocErr = Json.number(Json.object(s.getValue()).get("scoreError"));
                }
            }
            out.add(new Result(name, params, Json.number(pm.get("score")), Json.number(pm.get("scoreError")),
                    Json.number(pct.get("50.0")), Json.number(pct.get("0.0")), Json.number(pct.get("100.0")),
                    String.valueOf(pm.get("scoreUnit")), alloc, allocErr, e));
        }
        return out;
    }

    Optional<Result> find(String name, String... keyValues) {
        outer:
        for (Result r : results) {
            if (!r.name().equals(name)) {
                continue;
            }
            for (int i = 0; i < keyValues.length; i += 2) {
                if (!keyValues[i + 1].equals(r.params().get(keyValues[i]))) {
                    continue outer;
                }
            }
            return Optional.of(r);
        }
        return Optional.empty();
    }

    /** The values a parameter takes among a benchmark's results, numerically sorted where numeric. */
    Set<String> paramValues(String name, String param) {
        Set<String> vals = new TreeSet<>((x, y) -> {
            try {
                return Long.compare(Long.parseLong(x), Long.parseLong(y));
            } catch (NumberFormatException e) {
                return x.compareTo(y);
            }
        });
        for (Result r : results) {
            if (r.name().equals(name) && r.params().containsKey(param)) {
                vals.add(r.params().get(param));
            }
        }
        return vals;
    }

    private String render(Path stack, Path notes, String load, String command, String commit) throws IOException {
        line("# Benchmarks");
        line();
        line("Generated by `org.tafbm.bench.Report` from " + String.join(", ", files.stream()
                .map(f -> "`" + f + "`").toList()) + " (JMH JSON). Do not edit by hand: rerun "
                + "`tafbm-bench/run-report.sh`. All benchmarks run on one thread, so per second means per core.");
        line();
        line("Scores are JMH's average time per operation with its error (half-width of the 99.9% confidence "
                + "interval, Student's t over the measurement iterations); \"median\" is the median iteration. "
                + "With few iterations on a shared machine the errors are wide: read them. Ratios carry a "
                + "first-order propagated error. Verdicts are on the score; \"beyond error\" means the whole "
                + "interval is on the same side of the target.");
        line();
        howToRun();
        machine(load, command, commit);
        settings();
        data();
        targets();
        if (notes != null && Files.exists(notes)) {
            line("## Analysis");
            line();
            line(Files.readString(notes, StandardCharsets.UTF_8).strip());
            line();
        }
        morphTables();
        topologyKinds();
        scaleSeries();
        scaling();
        holeScaling();
        transformation();
        wholeMap();
        evidence(stack);
        breakdown();
        return out.toString();
    }

    // ---- sections -------------------------------------------------------------------------------------------

    private void howToRun() {
        line("## How to run");
        line();
        line("```sh");
        line("mvn -B -pl tafbm-bench -am package -DskipTests   # or mvn package at the root: builds "
                + "tafbm-bench/target/benchmarks.jar");
        line("java -jar tafbm-bench/target/benchmarks.jar       # everything, the JMH defaults of each class "
                + "(long)");
        line("java -jar tafbm-bench/target/benchmarks.jar 'MorphBenchmark.at$' -p pairs=1000 -prof gc   # one "
                + "benchmark");
        line("tafbm-bench/run-quick.sh        # smoke test, small sizes only, under 3 minutes on 2 cores");
        line("tafbm-bench/run-report.sh       # the full run behind this file (-prof gc, JSON, -prof stack), then "
                + "this file");
        line("REPORT_ONLY=1 tafbm-bench/run-report.sh   # rewrite this file from the last run's results");
        line("```");
        line();
        line("Results: `tafbm-bench/results/jmh-result.json` (JMH JSON), `jmh-log.txt` (JMH's log of the same run), "
                + "`stack-profile.txt` (the `-prof stack` run). Benchmarks: `MorphBenchmark` (plan, at, copyFloor, "
                + "linearAt, simplify), `MapMorphBenchmark` (the whole map: plan, match, at), `ScalingBenchmark` "
                + "(plan, at, planHoles, atHoles), `TransformationBenchmark` (morphWarm, morphCold, plainIteration; "
                + "drawn, as context: plainDraw, morphWarmDraw; the whole map: mapMorphWarm, mapPlainIteration), "
                + "and the diagnostic `BreakdownBenchmark` (at by subset, the validity checks alone).");
        line();
    }

    private void machine(String load, String command, String commit) {
        line("## Machine");
        line();
        line("| | |");
        line("|---|---|");
        line("| CPU | " + cpuModel() + " |");
        line("| processors (nproc) | " + Runtime.getRuntime().availableProcessors() + " |");
        line("| memory | " + memTotal() + " |");
        line("| OS | " + System.getProperty("os.name") + " " + System.getProperty("os.version") + " ("
                + System.getProperty("os.arch") + ") |");
        if (!results.isEmpty()) {
            Map<String, Object> e = results.get(0).raw();
            line("| JVM (benchmarks) | " + e.get("vmName") + " " + e.get("vmVersion") + " (JDK " + e.get("jdkVersion")
                    + ") |");
        }
        if (load != null) {
            line("| load | " + load + " |");
        }
        if (command != null) {
            line("| command | `" + command + "` |");
        }
        if (commit != null) {
            line("| code | " + commit + " |");
        }
        line();
        line("The machine is shared: other people's builds and tests may have been running during the run (see the "
                + "load averages), which widens the errors and can inflate any single score; ratios between "
                + "benchmarks run minutes apart are affected most.");
        line();
    }

    private void settings() {
        line("## JMH settings");
        line();
        Set<String> seen = new LinkedHashSet<>();
        for (Result r : results) {
            Map<String, Object> e = r.raw();
            seen.add("JMH " + e.get("jmhVersion") + ", mode " + e.get("mode") + ", " + num(e.get("forks"))
                    + " fork(s), " + num(e.get("threads")) + " thread(s), warmup " + num(e.get("warmupIterations"))
                    + " × " + e.get("warmupTime") + ", measurement " + num(e.get("measurementIterations")) + " × "
                    + e.get("measurementTime") + ", JVM args " + Json.array(e.get("jvmArgs")));
        }
        for (String s : seen) {
            line("- " + s);
        }
        boolean gc = results.stream().anyMatch(r -> Double.isFinite(r.alloc()));
        line("- profiler: " + (gc ? "`-prof gc` (bytes allocated per operation = gc.alloc.rate.norm)"
                : "none (no allocation figures in this run)"));
        line();
    }

    private void data() {
        line("## Data");
        line();
        List<NlsPairs.Pair> pairs = NlsPairs.bundled();
        int[] va = new int[pairs.size()];
        int[] vb = new int[pairs.size()];
        int holes = 0;
        int holesB = 0;
        for (int i = 0; i < pairs.size(); i++) {
            va[i] = pairs.get(i).detailed().getNumPoints() - 1 - pairs.get(i).detailed().getNumInteriorRing();
            vb[i] = pairs.get(i).generalized().getNumPoints() - 1 - pairs.get(i).generalized().getNumInteriorRing();
            holes += pairs.get(i).detailed().getNumInteriorRing();
            holesB += pairs.get(i).generalized().getNumInteriorRing();
        }
        line("- NLS Helsinki 1:50k pairs (`data/nls-helsinki/pairs-50k.csv`, inside the jar as `"
                + NlsPairs.RESOURCE + "`): " + pairs.size() + " pairs; vertices of a: mean "
                + fmt(mean(va)) + ", median " + median(va) + ", max " + Arrays.stream(va).max().orElse(0)
                + "; of b: mean " + fmt(mean(vb)) + ", max " + Arrays.stream(vb).max().orElse(0) + "; " + holes
                + " holes in a, " + holesB + " in b.");
        line("- Scale series (`NlsPairs.tiled`): the first n pairs of the set repeated as copies translated on a "
                + "grid (cells = the set's envelope + 100 m), so they never overlap; n = 1,000 is the 574 pairs "
                + "plus the first 426 again.");
        line("- g sweep: every evaluation benchmark cycles g through 0.05, 0.10, …, 0.95.");
        sweepFacts(pairs, new TafbmMorpher());
        sweepFacts(pairs, MorphBenchmark.baseline());
        mapFacts();
        line("- Vertex-count series (`Crenellation`): a square with 1 m × 1 m teeth; generalized to its minimum-area "
                + "rectangle or to its teeth merged in tens:");
        line();
        line("| vertices | a | rectangle | coarse | TAFBM fallbacks over the sweep (rectangle / coarse) |");
        line("|---:|---:|---:|---:|---|");
        Set<String> sizes = paramValues(SCALING + "plan", "vertices");
        sizes.addAll(paramValues(SCALING + "at", "vertices"));
        for (String v : sizes.isEmpty() ? List.of("10", "100", "1000", "10000") : sizes) {
            int n = Integer.parseInt(v);
            Polygon a = Crenellation.detailed(n);
            Polygon rect = Crenellation.rectangle(n);
            Polygon coarse = Crenellation.coarse(n);
            line("| " + n + " | " + (a.getNumPoints() - 1) + " | " + (rect.getNumPoints() - 1) + " | "
                    + (coarse.getNumPoints() - 1) + " | " + fallbacks(a, rect) + " / " + fallbacks(a, coarse) + " |");
        }
        line();
    }

    private static String fallbacks(Polygon a, Polygon b) {
        MorphPlan p = new TafbmMorpher().plan(a, b);
        int f = 0;
        for (double g : MorphBenchmark.SWEEP) {
            if (p.evaluate(g).isFallback()) {
                f++;
            }
        }
        return f + "/" + MorphBenchmark.SWEEP.length;
    }

    private void sweepFacts(List<NlsPairs.Pair> pairs, MorphStrategy s) {
        long evals = 0;
        long fallbacks = 0;
        long vertices = 0;
        int failed = 0;
        Map<String, Integer> reasons = new LinkedHashMap<>();
        for (NlsPairs.Pair p : pairs) {
            MorphPlan plan;
            try {
                plan = s.plan(p.detailed(), p.generalized());
            } catch (RuntimeException e) {
                failed++;
                continue;
            }
            for (double g : MorphBenchmark.SWEEP) {
                MorphResult r = plan.evaluate(g);
                evals++;
                vertices += r.geometry().getNumPoints() - 1 - r.geometry().getNumInteriorRing();
                if (r.isFallback()) {
                    fallbacks++;
                    reasons.merge(r.reason(), 1, Integer::sum);
                }
            }
        }
        line("- " + s.name() + " on the " + pairs.size() + " pairs over the sweep: " + evals + " evaluations, "
                + fallbacks + " fallbacks (" + fmt(100.0 * fallbacks / Math.max(1, evals)) + "%" + (reasons.isEmpty()
                        ? "" : ": " + reasons) + "), mean " + fmt((double) vertices / Math.max(1, evals))
                + " vertices per result" + (failed > 0 ? ", " + failed + " pairs not planned (input rejected)" : "")
                + ". An invalid-intermediate fallback returns a copy of the nearer end (cheaper than a regular "
                + "result); hole-shrunk and hole-dropped run the hole repair (far dearer: see the breakdown).");
    }

    /** The whole map the map benchmarks run on: its relations, the view's rows, what is drawn over the sweep. */
    private void mapFacts() {
        List<MapFeature> detailed = NlsMap.detailed();
        List<MapFeature> generalized = NlsMap.generalized();
        MapMatching matching = MapMatcher.byOverlap(detailed, generalized);
        MapPlan plan = new MapMorpher().plan(detailed, generalized, matching);
        int rows = 0;
        for (MapRelation r : matching.relations()) {
            rows += Math.max(1, r.detailedIds().size());
        }
        int min = Integer.MAX_VALUE;
        int max = 0;
        long sum = 0;
        for (double g : MorphBenchmark.SWEEP) {
            int n = plan.evaluate(g).size();
            min = Math.min(min, n);
            max = Math.max(max, n);
            sum += n;
        }
        line("- Whole map (`NlsMap`: `data/nls-helsinki/source.csv` and `generalized-50k.csv`, matched by largest "
                + "overlap): " + big(detailed.size()) + " detailed buildings, " + big(generalized.size())
                + " generalized features, " + big(plan.features().size()) + " map features (" + matching.summary()
                + "); the FULL JOIN view (`NlsMapView`) has " + big(rows) + " rows; drawn over the sweep: mean "
                + fmt((double) sum / MorphBenchmark.SWEEP.length) + " map features per g (" + big(min) + "–"
                + big(max) + ").");
    }

    private void targets() {
        line("## Targets");
        line();
        line("| target | measured | verdict |");
        line("|---|---|---|");
        for (String n : paramValues(MORPH + "at", "pairs")) {
            Optional<Result> at = find(MORPH + "at", "pairs", n);
            Optional<Result> floor = find(MORPH + "copyFloor", "pairs", n);
            Optional<Result> lin = find(MORPH + "linearAt", "pairs", n);
            if (at.isPresent() && floor.isPresent()) {
                target("at / copyFloor ≤ 4 (" + pairsLabel(n) + ")",
                        Value.of(at.get()).over(Value.of(floor.get())), 4, "×");
            }
            if (at.isPresent() && lin.isPresent()) {
                target("at ≤ linearAt (" + pairsLabel(n) + ")", Value.of(at.get()).over(Value.of(lin.get())), 1,
                        "× linearAt");
            }
            at.ifPresent(r -> {
                Value perSecond = new Value(1e9 / r.score(), 1e9 / r.score() * r.relError());
                targetAtLeast("at ≥ 1,000,000 footprints/s per core (" + pairsLabel(n) + ")", perSecond, 1e6, "/s");
            });
        }
        for (String n : paramValues(MORPH + "plan", "pairs")) {
            find(MORPH + "plan", "pairs", n).ifPresent(r -> {
                Value perSecond = new Value(1e9 / r.score(), 1e9 / r.score() * r.relError());
                targetAtLeast("plan ≥ 50,000 pairs/s per core (" + pairsLabel(n) + ")", perSecond, 5e4, "/s");
            });
        }
        Set<String> planSizes = paramValues(MORPH + "plan", "pairs");
        if (planSizes.size() >= 2) {
            String first = planSizes.iterator().next();
            String last = planSizes.stream().reduce((x, y) -> y).get();
            Value ratio = Value.of(find(MORPH + "plan", "pairs", last).get())
                    .over(Value.of(find(MORPH + "plan", "pairs", first).get()));
            target("plan cost per pair flat from " + pairsLabel(first) + " to " + pairsLabel(last)
                    + " (cost ratio ≤ 1.2)", ratio, 1.2,
                    "×");
        }
        Optional<Result> warm = find(TRANSFORM + "morphWarm");
        Optional<Result> plain = find(TRANSFORM + "plainIteration");
        if (warm.isPresent() && plain.isPresent()) {
            target("morphWarm ≤ 3 × plainIteration", Value.of(warm.get()).over(Value.of(plain.get())), 3, "×");
        } else {
            line("| morphWarm ≤ 3 × plainIteration | not measured: no TransformationBenchmark results in this run "
                    + "| not measured |");
        }
        line();
    }

    private void target(String what, Value v, double limit, String unit) {
        String verdict;
        if (!Double.isFinite(v.err())) {
            verdict = (v.v() <= limit ? "**met**" : "**missed**") + " (no error estimate)";
        } else if (v.v() <= limit) {
            verdict = Double.isFinite(v.err()) && v.v() + v.err() <= limit ? "**met** (beyond error)"
                    : "**met** on the score (within error)";
        } else {
            verdict = Double.isFinite(v.err()) && v.v() - v.err() > limit ? "**missed** (beyond error)"
                    : "**missed** on the score (within error)";
        }
        line("| " + what + " | " + fmt(v.v()) + " ± " + fmt(v.err()) + " " + unit + " | " + verdict + " |");
    }

    private void targetAtLeast(String what, Value v, double limit, String unit) {
        String verdict;
        if (!Double.isFinite(v.err())) {
            verdict = (v.v() >= limit ? "**met**" : "**missed**") + " (no error estimate)";
        } else if (v.v() >= limit) {
            verdict = Double.isFinite(v.err()) && v.v() - v.err() >= limit ? "**met** (beyond error)"
                    : "**met** on the score (within error)";
        } else {
            verdict = Double.isFinite(v.err()) && v.v() + v.err() < limit ? "**missed** (beyond error)"
                    : "**missed** on the score (within error)";
        }
        line("| " + what + " | " + big(v.v()) + " ± " + big(v.err()) + " " + unit + " | " + verdict + " |");
    }

    private void morphTables() {
        line("## MorphBenchmark: per footprint");
        line();
        line("One footprint (or pair, for `plan`) per operation.");
        line();
        line("| benchmark | pairs | ns per footprint | median | footprints/s | B allocated per footprint |");
        line("|---|---:|---:|---:|---:|---:|");
        for (String b : List.of("plan", "at", "linearAt", "copyFloor", "simplify")) {
            for (String n : paramValues(MORPH + b, "pairs")) {
                Result r = find(MORPH + b, "pairs", n).get();
                line("| `" + b + "` | " + big(Double.parseDouble(n)) + " | " + fmt(r.score()) + " ± " + fmt(r.error())
                        + " | " + fmt(r.median()) + " | " + big(1e9 / r.score()) + " | " + alloc(r) + " |");
            }
        }
        line();
        line("| ratio | pairs | value |");
        line("|---|---:|---:|");
        for (String n : paramValues(MORPH + "at", "pairs")) {
            ratio("at / copyFloor", MORPH + "at", MORPH + "copyFloor", n);
            ratio("at / linearAt", MORPH + "at", MORPH + "linearAt", n);
            ratio("plan / at", MORPH + "plan", MORPH + "at", n);
            ratio("at / simplify", MORPH + "at", MORPH + "simplify", n);
        }
        line();
    }

    /** Issue 12's topology changes: plan and at over the bundled pairs of one kind, against plain pairs. */
    private void topologyKinds() {
        if (paramValues(MORPH + "planKind", "kind").isEmpty() && paramValues(MORPH + "atKind", "kind").isEmpty()) {
            return;
        }
        line("## What courtyards, gates and slots cost (MorphBenchmark.planKind, atKind)");
        line();
        line("`plan` and `at` over the bundled pairs of one topology kind only (`MorphBenchmark.Kind`; pairs per "
                + "kind: " + MorphBenchmark.kindCounts().replace(",", ", ").replace("=", " ") + "): `plain` no hole, "
                + "gate or slot; `courtyard` holes (matched, or on one side only) but no gate or slot; `gate` a "
                + "courtyard whose gate shuts or opens between the scales (the ring joined to the hole by a slit, cut "
                + "near the end where the courtyard is closed); `slot` a slot of a that b fills, closed across its "
                + "width by a spike (issue 12). The cost of a topology change is the kind's row over `plain`'s.");
        line();
        line("| kind | plan, ns per pair | plan / plain | at, ns per footprint | at / plain | at, B allocated |");
        line("|---|---:|---:|---:|---:|---:|");
        Optional<Result> planPlain = find(MORPH + "planKind", "kind", "plain");
        Optional<Result> atPlain = find(MORPH + "atKind", "kind", "plain");
        for (String k : List.of("plain", "courtyard", "gate", "slot")) {
            Optional<Result> plan = find(MORPH + "planKind", "kind", k);
            Optional<Result> at = find(MORPH + "atKind", "kind", k);
            line("| `" + k + "` | " + plan.map(r -> fmtV(Value.of(r))).orElse("") + " | "
                    + kindRatio(plan, planPlain) + " | " + at.map(r -> fmtV(Value.of(r))).orElse("") + " | "
                    + kindRatio(at, atPlain) + " | " + at.map(Report::alloc).orElse("") + " |");
        }
        line();
    }

    private static String kindRatio(Optional<Result> num, Optional<Result> den) {
        return num.isPresent() && den.isPresent() ? fmtV(Value.of(num.get()).over(Value.of(den.get()))) : "";
    }

    private void ratio(String label, String num, String den, String pairs) {
        Optional<Result> a = find(num, "pairs", pairs);
        Optional<Result> b = find(den, "pairs", pairs);
        if (a.isPresent() && b.isPresent()) {
            Value v = Value.of(a.get()).over(Value.of(b.get()));
            line("| " + label + " | " + big(Double.parseDouble(pairs)) + " | " + fmt(v.v()) + " ± " + fmt(v.err())
                    + " |");
        }
    }

    private void scaleSeries() {
        Set<String> sizes = paramValues(MORPH + "plan", "pairs");
        if (sizes.isEmpty()) {
            return;
        }
        line("## Cost per pair across the scale series");
        line();
        String first = sizes.iterator().next();
        Result base = find(MORPH + "plan", "pairs", first).get();
        line("| pairs | plan, ns per pair | relative to " + big(Double.parseDouble(first)) + " | at, ns per footprint |"
                + " relative |");
        line("|---:|---:|---:|---:|---:|");
        Optional<Result> atBase = find(MORPH + "at", "pairs", first);
        for (String n : sizes) {
            Result r = find(MORPH + "plan", "pairs", n).get();
            Value rel = Value.of(r).over(Value.of(base));
            Optional<Result> at = find(MORPH + "at", "pairs", n);
            String atCell = at.map(x -> fmt(x.score()) + " ± " + fmt(x.error())).orElse("not run (plan only)");
            String atRel = at.isPresent() && atBase.isPresent()
                    ? fmtV(Value.of(at.get()).over(Value.of(atBase.get()))) : "";
            line("| " + big(Double.parseDouble(n)) + " | " + fmt(r.score()) + " ± " + fmt(r.error()) + " | "
                    + fmtV(rel) + " | " + atCell + " | " + atRel + " |");
        }
        line();
    }

    private void scaling() {
        Set<String> vs = paramValues(SCALING + "plan", "vertices");
        vs.addAll(paramValues(SCALING + "at", "vertices"));
        if (vs.isEmpty()) {
            return;
        }
        line("## ScalingBenchmark: cost against vertex count");
        line();
        line("One synthetic footprint; ns per plan or per evaluation, and the same per vertex of a. The exponent "
                + "k is the local slope log(cost ratio) / log(vertex ratio) from the previous size: 1 is linear, "
                + "2 quadratic.");
        line();
        Set<String> gens = new TreeSet<>(paramValues(SCALING + "plan", "generalization"));
        gens.addAll(paramValues(SCALING + "at", "generalization"));
        for (String bench : List.of("plan", "at")) {
            line("| " + bench + " | generalization | vertices | ns | ns per vertex | k | B allocated |");
            line("|---|---|---:|---:|---:|---:|---:|");
            for (String g : gens) {
                Result prev = null;
                for (String v : vs) {
                    Optional<Result> r = find(SCALING + bench, "vertices", v, "generalization", g);
                    if (r.isEmpty()) {
                        continue;
                    }
                    int n = Integer.parseInt(v);
                    String k = "";
                    if (prev != null) {
                        int pn = Integer.parseInt(prev.params().get("vertices"));
                        k = fmt(Math.log(r.get().score() / prev.score()) / Math.log((double) n / pn));
                    }
                    line("| `" + bench + "` | " + g + " | " + big(n) + " | " + fmt(r.get().score()) + " ± "
                            + fmt(r.get().error()) + " | " + fmt(r.get().score() / n) + " | " + k + " | "
                            + alloc(r.get()) + " |");
                    prev = r.get();
                }
            }
            line();
        }
    }

    /** The courtyard-count series of ScalingBenchmark: ns per plan or evaluation and per courtyard, with k. */
    private void holeScaling() {
        Set<String> hs = paramValues(SCALING + "planHoles", "holes");
        hs.addAll(paramValues(SCALING + "atHoles", "holes"));
        if (hs.isEmpty()) {
            return;
        }
        line("## ScalingBenchmark: cost against courtyard count");
        line();
        line("A square building with k 4 m courtyards at a 10 m pitch (`Courtyards`; 5k + 5 vertices) against "
                + "`moved` (every courtyard moved 0.5 m: all matched), `plain` (the shell alone: all one-sided), "
                + "`apart` (courtyards moved 4.5 m and halved: all one-sided on both sides) and `repair` (an annex "
                + "with one more courtyard: the hole repair at most g). ns per plan or evaluation and per "
                + "courtyard; k is the local slope against the courtyard count: 1 is linear, 2 quadratic.");
        line();
        Set<String> kinds = new TreeSet<>(paramValues(SCALING + "planHoles", "courtyards"));
        kinds.addAll(paramValues(SCALING + "atHoles", "courtyards"));
        for (String bench : List.of("planHoles", "atHoles")) {
            line("| " + bench + " | generalization | courtyards | ns | ns per courtyard | k | B allocated |");
            line("|---|---|---:|---:|---:|---:|---:|");
            for (String kind : kinds) {
                Result prev = null;
                for (String h : hs) {
                    Optional<Result> r = find(SCALING + bench, "holes", h, "courtyards", kind);
                    if (r.isEmpty()) {
                        continue;
                    }
                    int n = Integer.parseInt(h);
                    String k = "";
                    if (prev != null) {
                        int pn = Integer.parseInt(prev.params().get("holes"));
                        k = fmt(Math.log(r.get().score() / prev.score()) / Math.log((double) n / pn));
                    }
                    line("| `" + bench + "` | " + kind + " | " + big(n) + " | " + fmt(r.get().score()) + " ± "
                            + fmt(r.get().error()) + " | " + fmt(r.get().score() / n) + " | " + k + " | "
                            + alloc(r.get()) + " |");
                    prev = r.get();
                }
            }
            line();
        }
    }

    private void transformation() {
        line("## TransformationBenchmark: the GeoTools process tafbm:Morph");
        line();
        List<Result> t = results.stream().filter(r -> r.name().startsWith(TRANSFORM)).toList();
        if (t.isEmpty()) {
            line("Not in this run: no `TransformationBenchmark` results in the JSON.");
            line();
            return;
        }
        line("Per feature of a " + big(TransformationBenchmark.FEATURES) + "-feature MemoryDataStore layer (one "
                + "`execute` per map request, then one pass reading every default geometry).");
        line();
        line("| benchmark | ns per feature | median | features/s | B allocated per feature |");
        line("|---|---:|---:|---:|---:|");
        for (String b : List.of("plainIteration", "morphWarm", "morphCold", "plainDraw", "morphWarmDraw")) {
            find(TRANSFORM + b).ifPresent(r -> {
                Value v = Value.ns(r); // in ns whatever unit the run reported
                line("| `" + b + "` | " + fmtV(v) + " | " + fmt(r.median() * nsPer(r.unit())) + " | "
                        + big(1e9 / v.v()) + " | " + alloc(r) + " |");
            });
        }
        line();
        Optional<Result> plain = find(TRANSFORM + "plainIteration");
        Optional<Result> warm = find(TRANSFORM + "morphWarm");
        Optional<Result> cold = find(TRANSFORM + "morphCold");
        Optional<Result> at = find(MORPH + "at", "pairs", "1000");
        Optional<Result> plan = find(MORPH + "plan", "pairs", "1000");
        line("| ratio | value |");
        line("|---|---:|");
        if (warm.isPresent() && plain.isPresent()) {
            line("| morphWarm / plainIteration | " + fmtV(Value.of(warm.get()).over(Value.of(plain.get()))) + " |");
        }
        if (cold.isPresent() && warm.isPresent()) {
            line("| morphCold / morphWarm | " + fmtV(Value.of(cold.get()).over(Value.of(warm.get()))) + " |");
        }
        if (warm.isPresent() && plain.isPresent() && at.isPresent()) {
            Value extra = new Value(warm.get().score() - plain.get().score(),
                    Math.hypot(warm.get().error(), plain.get().error()));
            line("| (morphWarm − plainIteration) / MorphBenchmark.at (1,000 pairs): the process's cost per feature "
                    + "over a bare evaluation | " + fmtV(extra.over(Value.of(at.get()))) + " |");
        }
        if (cold.isPresent() && plan.isPresent() && at.isPresent()) {
            Value bare = new Value(plan.get().score() + at.get().score(),
                    Math.hypot(plan.get().error(), at.get().error()));
            line("| morphCold / (MorphBenchmark.plan + at, 1,000 pairs) | " + fmtV(Value.of(cold.get()).over(bare))
                    + " |");
        }
        line();
        drawContext();
    }

    /**
     * The drawing pair's rows: context for GeoServer administrators, not issue 13's verdict (that is morphWarm
     * against plainIteration, in the targets table).
     */
    private static final String DRAW_DIFFERENCE = "(morphWarmDraw − plainDraw) per feature: what the morph adds to "
            + "a request that draws (the morph, and drawing its output instead of the detailed footprint)";

    private void drawContext() {
        line("Context, not issue 13's verdict (the verdict is \"morphWarm ≤ 3 × plainIteration\" in Targets): "
                + "`plainDraw` and `morphWarmDraw` draw every feature as a WMS GetMap draws a polygon symbolizer "
                + "(a new transparent image per request over the layer at the request's scale, OGC's 0.28 mm pixel, "
                + "vertices thinned by 0.8 px as StreamingRenderer thins them, fill and 1 px outline, antialiased), "
                + "the input layer and tafbm:Morph's output (plans cached), one request at each scale of the sweep "
                + "per invocation. An approximation of a renderer's work, not GeoServer's: no labels, no "
                + "reprojection, no style evaluation, no encoding. Their bytes allocated per feature are mostly the "
                + "request's image.");
        line();
        line("| context (not the verdict) | value |");
        line("|---|---:|");
        Optional<Result> plain = find(TRANSFORM + "plainDraw");
        Optional<Result> warm = find(TRANSFORM + "morphWarmDraw");
        if (warm.isPresent() && plain.isPresent()) {
            Value w = Value.ns(warm.get());
            Value p = Value.ns(plain.get());
            line("| morphWarmDraw / plainDraw | " + fmtV(w.over(p)) + " |");
            Value extra = new Value(w.v() - p.v(), Math.hypot(w.err(), p.err()));
            line("| " + DRAW_DIFFERENCE + " | " + fmtV(extra) + " ns |");
        } else {
            String missing = plain.isEmpty() && warm.isEmpty() ? "plainDraw and morphWarmDraw"
                    : plain.isEmpty() ? "plainDraw" : "morphWarmDraw";
            String why = "not measured: no " + missing + " result in this run";
            line("| morphWarmDraw / plainDraw | " + why + " |");
            line("| " + DRAW_DIFFERENCE + " | " + why + " |");
        }
        line();
    }

    private void wholeMap() {
        line("## The whole map: MapMorphBenchmark and tafbm:Morph's whole-map mode");
        line();
        List<Result> m = results.stream().filter(r -> r.name().startsWith(MAP)
                || r.name().startsWith(TRANSFORM + "map")).toList();
        if (m.isEmpty()) {
            line("Not in this run: no `MapMorphBenchmark` or whole-map `TransformationBenchmark` results in the "
                    + "JSON.");
            line();
            return;
        }
        line("The bundled NLS Helsinki map (see Data). `MapMorphBenchmark`: `plan` (the map-level plan from the "
                + "relations) and `match` (the relations by largest overlap) per detailed building, `at` per map "
                + "feature evaluated (drawn or vanished). `TransformationBenchmark.map*`: one request over the "
                + "FULL JOIN view in the process's whole-map mode, plans cached, then a pass over the output "
                + "(`mapPlainIteration`: the pass over the view alone); per request, and from JMH's auxiliary "
                + "counters per row of the view and per drawn map feature.");
        line();
        line("| benchmark | per | ns | median | per second | B allocated per op |");
        line("|---|---|---:|---:|---:|---:|");
        for (String b : List.of("plan", "match", "at")) {
            find(MAP + b).ifPresent(r -> mapRow("`" + MAP + b + "`", b.equals("at") ? "map feature" : "building",
                    Value.ns(r), r.median() * nsPer(r.unit()), alloc(r)));
        }
        for (String k : paramValues(MAP + "atKind", "relation")) {
            find(MAP + "atKind", "relation", k).ifPresent(r -> mapRow("`" + MAP + "atKind` " + k, "map feature of "
                    + "that relation", Value.ns(r), r.median() * nsPer(r.unit()), alloc(r)));
        }
        for (String b : List.of("mapPlainIteration", "mapMorphWarm")) {
            find(TRANSFORM + b).ifPresent(r -> {
                mapRow("`" + TRANSFORM + b + "`", "request", Value.ns(r), r.median() * nsPer(r.unit()), alloc(r));
                secondary(r, "rows").ifPresent(v -> mapRow("", "row of the view", v, Double.NaN, ""));
                if (b.equals("mapMorphWarm")) {
                    secondary(r, "drawn").ifPresent(v -> mapRow("", "drawn feature", v, Double.NaN, ""));
                }
            });
        }
        line();
        find(MAP + "plan").ifPresent(r -> line("The map-level plan: " + fmtV(scaled(Value.ns(r), 1e-3))
                + " ms per 1,000 buildings (" + fmtV(scaled(Value.ns(r), MapMorphBenchmark.BUILDINGS * 1e-6))
                + " ms for the " + big(MapMorphBenchmark.BUILDINGS) + ")."));
        line();
        mapRatios();
    }

    private void mapRatios() {
        Optional<Value> at = find(MORPH + "at", "pairs", "1000").map(Value::ns);
        Optional<Value> plan = find(MORPH + "plan", "pairs", "1000").map(Value::ns);
        Optional<Value> mapAt = find(MAP + "at").map(Value::ns);
        Optional<Result> warm = find(TRANSFORM + "mapMorphWarm");
        Optional<Value> drawn = warm.flatMap(r -> secondary(r, "drawn"));
        line("| ratio | value |");
        line("|---|---:|");
        ratioRow("MapMorphBenchmark.at per map feature / MorphBenchmark.at (1,000 pairs)", mapAt, at);
        ratioRow("MapMorphBenchmark.plan per building / MorphBenchmark.plan (1,000 pairs)",
                find(MAP + "plan").map(Value::ns), plan);
        ratioRow("MapMorphBenchmark.match per building / MorphBenchmark.plan (1,000 pairs)",
                find(MAP + "match").map(Value::ns), plan);
        ratioRow("mapMorphWarm / mapPlainIteration (per request, the same view)", warm.map(Value::ns),
                find(TRANSFORM + "mapPlainIteration").map(Value::ns));
        ratioRow("mapMorphWarm per drawn feature / MorphBenchmark.at (1,000 pairs)", drawn, at);
        ratioRow("mapMorphWarm per drawn feature / MapMorphBenchmark.at: the process over the bare map-feature "
                + "evaluation", drawn, mapAt);
        ratioRow("mapMorphWarm per drawn feature / morphWarm per feature (the pair layer)", drawn,
                find(TRANSFORM + "morphWarm").map(Value::ns));
        line();
    }

    private void mapRow(String name, String per, Value v, double median, String alloc) {
        line("| " + name + " | " + per + " | " + fmtV(v) + " | " + (Double.isFinite(median) ? fmt(median) : "")
                + " | " + big(1e9 / v.v()) + " | " + alloc + " |");
    }

    private void ratioRow(String label, Optional<Value> num, Optional<Value> den) {
        if (num.isPresent() && den.isPresent()) {
            line("| " + label + " | " + fmtV(num.get().over(den.get())) + " |");
        }
    }

    private static Value scaled(Value v, double factor) {
        return new Value(v.v() * factor, v.err() * factor);
    }

    private void evidence(Path stack) throws IOException {
        line("## Evidence: allocation");
        line();
        line("Bytes allocated per operation (`-prof gc`, gc.alloc.rate.norm), next to the copy floor's:");
        line();
        line("| pairs | at | copyFloor | linearAt | at − copyFloor |");
        line("|---:|---:|---:|---:|---:|");
        for (String n : paramValues(MORPH + "at", "pairs")) {
            Optional<Result> at = find(MORPH + "at", "pairs", n);
            Optional<Result> fl = find(MORPH + "copyFloor", "pairs", n);
            Optional<Result> li = find(MORPH + "linearAt", "pairs", n);
            String diff = at.isPresent() && fl.isPresent() && Double.isFinite(at.get().alloc())
                    ? fmt(at.get().alloc() - fl.get().alloc()) + " B" : "";
            line("| " + big(Double.parseDouble(n)) + " | " + at.map(Report::alloc).orElse("") + " | "
                    + fl.map(Report::alloc).orElse("") + " | " + li.map(Report::alloc).orElse("") + " | " + diff
                    + " |");
        }
        line();
        if (stack != null && Files.exists(stack)) {
            line("## Evidence: stack profile");
            line();
            line("JMH `-prof stack` (a separate short run, see `" + stack + "`): where the benchmark threads were "
                    + "sampled. Samples with no Java frames (JIT compiler and GC threads) show as `<stack is empty, "
                    + "everything is filtered?>`; the TIMED_WAITING Cleaner thread is the JVM's.");
            line();
            for (String block : stackBlocks(Files.readAllLines(stack, StandardCharsets.UTF_8))) {
                line("```");
                line(block.strip());
                line("```");
                line();
            }
        }
    }

    private void breakdown() {
        String bd = "BreakdownBenchmark.";
        if (results.stream().noneMatch(r -> r.name().startsWith(bd))) {
            return;
        }
        line("## Evidence: where at's time goes (BreakdownBenchmark, diagnostic)");
        line();
        line("TafbmPlan.evaluate checks every regular result: the shell for simplicity (`RingPlan.isSimple`: only "
                + "the side pairs whose plan-time vertex boxes meet, and the full all-pairs scan "
                + "`Validity.isSimpleShell` when a vertex leaves its box), a result with holes as a whole with "
                + "`Validity.isValidPolygon` (the shell and the matched holes their plans found simple are not scanned "
                + "again: it tests the other holes' sides, and hole against shell or hole only for sides that reach "
                + "into the other ring's envelope); where that fails, the hole repair "
                + "fits each hole with JTS `IsValidOp` (bisection on a shrink factor) and reports a fallback. Here "
                + "the evaluations of the 1,000 pairs over the sweep are split into three subsets and each is timed "
                + "alone; `shellCheck` times the full all-pairs scan alone (what the shell check costs without the "
                + "candidate pairs) and `polygonCheck` the polygon scan alone, on precomputed results.");
        line();
        line("| benchmark | subset | evaluations in the sweep | ns per evaluation | share of at's time "
                + "| B allocated |");
        line("|---|---|---:|---:|---:|---:|");
        Map<String, Integer> counts = new LinkedHashMap<>();
        double total = 0;
        for (String sub : BreakdownBenchmark.SUBSETS) {
            counts.put(sub, BreakdownBenchmark.items(sub).size());
            Optional<Result> r = find(bd + "at", "subset", sub);
            if (r.isPresent()) {
                total += counts.get(sub) * r.get().score();
            }
        }
        for (String sub : BreakdownBenchmark.SUBSETS) {
            double sum = total;
            find(bd + "at", "subset", sub).ifPresent(r -> line("| `at` | " + sub + " | " + big(counts.get(sub))
                    + " | " + fmt(r.score()) + " ± " + fmt(r.error()) + " | "
                    + fmt(100 * counts.get(sub) * r.score() / sum) + "% | " + alloc(r) + " |"));
        }
        find(bd + "shellCheck").ifPresent(r -> line("| `shellCheck` (full ring scan alone) | noHoles | "
                + big(counts.get("noHoles")) + " | " + fmt(r.score()) + " ± " + fmt(r.error()) + " | | " + alloc(r)
                + " |"));
        find(bd + "polygonCheck").ifPresent(r -> line("| `polygonCheck` (polygon scan alone) | holesRegular | "
                + big(counts.get("holesRegular")) + " | " + fmt(r.score()) + " ± " + fmt(r.error()) + " | | "
                + alloc(r) + " |"));
        line();
        long holed = Arrays.stream(NlsPairs.tiled(BreakdownBenchmark.PAIRS)).filter(BreakdownBenchmark::hasHoles)
                .count();
        line("Of the " + big(BreakdownBenchmark.PAIRS) + " pairs, " + holed + " have a hole in a or b. The weighted "
                + "mean over the three subsets is " + fmt(total / counts.values().stream().mapToInt(i -> i).sum())
                + " ns per evaluation (compare `MorphBenchmark.at`).");
        line();
    }

    /** The "Secondary result ...:stack" blocks of a JMH log. */
    static List<String> stackBlocks(List<String> lines) {
        List<String> blocks = new ArrayList<>();
        StringBuilder cur = null;
        for (String l : lines) {
            if (l.startsWith("Secondary result \"") && l.contains(":stack\"")) {
                if (cur != null) {
                    blocks.add(cur.toString());
                }
                cur = new StringBuilder(l).append('\n');
                continue;
            }
            if (cur != null) {
                if (l.startsWith("....[Thread state: ") && !l.contains("RUNNABLE")) {
                    blocks.add(cur.toString()); // the benchmark runs in RUNNABLE; the rest are JVM threads
                    cur = null;
                } else if (l.startsWith("# ") || l.startsWith("Secondary result \"") || l.startsWith("Result \"")) {
                    blocks.add(cur.toString());
                    cur = null;
                } else {
                    cur.append(l).append('\n');
                }
            }
        }
        if (cur != null) {
            blocks.add(cur.toString());
        }
        return blocks;
    }

    // ---- helpers --------------------------------------------------------------------------------------------

    private static String pairsLabel(String n) {
        return big(Double.parseDouble(n)) + " pairs";
    }

    private static String alloc(Result r) {
        return Double.isFinite(r.alloc()) ? fmt(r.alloc()) + (Double.isFinite(r.allocError()) ? " ± "
                + fmt(r.allocError()) : "") : "n/a";
    }

    private static String cpuModel() {
        try {
            List<String> lines = Files.readAllLines(Path.of("/proc/cpuinfo"));
            long count = lines.stream().filter(l -> l.startsWith("processor")).count();
            String model = lines.stream().filter(l -> l.startsWith("model name")).findFirst()
                    .map(l -> l.substring(l.indexOf(':') + 1).trim()).orElse("unknown");
            String mhz = lines.stream().filter(l -> l.startsWith("cpu MHz")).findFirst()
                    .map(l -> l.substring(l.indexOf(':') + 1).trim() + " MHz").orElse("");
            return model + (mhz.isEmpty() ? "" : ", " + mhz) + " (" + count + " in /proc/cpuinfo)";
        } catch (IOException e) {
            return "unknown (/proc/cpuinfo not readable)";
        }
    }

    private static String memTotal() {
        try {
            return Files.readAllLines(Path.of("/proc/meminfo")).stream().filter(l -> l.startsWith("MemTotal"))
                    .findFirst().map(l -> l.substring(l.indexOf(':') + 1).trim()).orElse("unknown");
        } catch (IOException e) {
            return "unknown";
        }
    }

    private static double mean(int[] v) {
        return Arrays.stream(v).average().orElse(Double.NaN);
    }

    private static int median(int[] v) {
        int[] s = v.clone();
        Arrays.sort(s);
        return s.length == 0 ? 0 : s[s.length / 2];
    }

    private static String num(Object o) {
        double d = Json.number(o);
        return Double.isFinite(d) && d == Math.rint(d) ? Long.toString((long) d) : String.valueOf(o);
    }

    private static String fmtV(Value v) {
        return fmt(v.v()) + " ± " + fmt(v.err());
    }

    /** Three significant figures, thousands separated. */
    static String fmt(double d) {
        if (!Double.isFinite(d)) {
            return "n/a";
        }
        double a = Math.abs(d);
        if (a >= 100) {
            return String.format(Locale.ROOT, "%,.0f", d);
        }
        if (a >= 10) {
            return String.format(Locale.ROOT, "%.1f", d);
        }
        if (a >= 1) {
            return String.format(Locale.ROOT, "%.2f", d);
        }
        return String.format(Locale.ROOT, "%.3f", d);
    }

    /** Large counts: thousands separated, no decimals. */
    static String big(double d) {
        return Double.isFinite(d) ? String.format(Locale.ROOT, "%,.0f", d) : "n/a";
    }

    private void line(String s) {
        out.append(s).append('\n');
    }

    private void line() {
        out.append('\n');
    }
}
