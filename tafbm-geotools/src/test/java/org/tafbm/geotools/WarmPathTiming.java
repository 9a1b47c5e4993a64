package org.tafbm.geotools;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.LongSupplier;
import java.util.logging.Logger;
import org.geotools.api.feature.FeatureFactory;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.data.simple.SimpleFeatureCollection;
import org.geotools.data.simple.SimpleFeatureIterator;
import org.geotools.factory.CommonFactoryFinder;
import org.locationtech.jts.geom.Geometry;
import org.tafbm.geotools.internal.BoundedCache;
import org.tafbm.geotools.internal.FeatureMorpher;
import org.tafbm.geotools.internal.MorphSettings;
import org.tafbm.geotools.internal.OnceLog;
import org.tafbm.geotools.internal.PlanKey;
import org.tafbm.morph.MorphPlan;
import org.tafbm.morph.TafbmMorpher;
import org.tafbm.morph.TafbmOptions;

/**
 * Diagnostic (test-scope tool, run by hand): where {@code TransformationBenchmark.morphWarm}'s time goes, on
 * its layer ({@link TiledLayer}, 1,000 features, g cycling through 0.05:0.05:0.95 per request), timed on this
 * thread's CPU clock (ThreadMXBean, so other processes on a busy machine do not count; GC threads do not
 * either). Each variant is one request's worth of 1,000 features; variants alternate within each round, and the
 * median and quartiles over all rounds are printed, in ns per feature:
 *
 * <ul>
 *   <li>plain: the benchmark's plainIteration (a pass over the input reading each default geometry);</li>
 *   <li>warm: the benchmark's morphWarm (execute, then the same pass over the output; plans cached);</li>
 *   <li>request: execute, open and close the output iterator (the fixed cost per request);</li>
 *   <li>morph: FeatureMorpher's per-feature work alone over features read beforehand;</li>
 *   <li>key: the cache key and lookup alone (PlanKey, BoundedCache.getIfPresent) over those features;</li>
 *   <li>hash: the key's hash alone;</li>
 *   <li>touch: every x and y of a and b read once, the least a full comparison with a stored key costs;</li>
 *   <li>eval: MorphPlan.evaluate alone, the same plans in the same order;</li>
 *   <li>build: the output feature built as MorphingIterator builds it, over those features;</li>
 *   <li>with {@code -Dwarmpath.map=true}, the whole map (the bundled NLS map as the FULL JOIN view, as
 *       TransformationBenchmark's map benchmarks): mapPlain, a pass over the view, and mapWarm, the process in
 *       whole-map mode with its map plans cached; per request, so the printed figure is µs per request.</li>
 * </ul>
 *
 * <p>Args: rounds (default 30), requests per variant and round (default 5), optionally the variants to run
 * (comma-separated; plain and warm are needed for the ratio, and with touch and eval also for the floor line:
 * (plain + touch + eval) / plain, roughly the least warm / plain can be with a full comparison and the core's
 * evaluation, whatever the process does besides).
 *
 * <p>With {@code -Dwarmpath.after=warm} every timed request of a part (every variant but plain, warm and the
 * map's two, which stay back to back as in JMH) comes right after an untimed warm request, so that each part is
 * timed in the cache state the warm path leaves (a request's allocation and the other features' plans and keys
 * push the layer's geometries, keys and plans out of the CPU's caches), not hot from the part's own previous
 * request: on the benchmark's layer the parts read several times slower that way (touch and hash 3-5 times),
 * which is what they cost inside morphWarm.
 */
public final class WarmPathTiming {
    private static final int FEATURES = 1000;
    private static final double TA = 10_000;
    private static final double TB = 50_000;
    private static final ThreadMXBean CPU = ManagementFactory.getThreadMXBean();
    /** The variants that are whole benchmark operations, timed back to back as JMH times them. */
    private static final List<String> WHOLE = List.of("plain", "warm", "mapPlain", "mapWarm");

    private WarmPathTiming() {
    }

    /** Prints the split (see the class doc); ns per feature on this thread's CPU clock. */
    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 30;
        int reps = args.length > 1 ? Integer.parseInt(args[1]) : 5;
        Map<String, LongSupplier> variants = variants();
        String afterName = System.getProperty("warmpath.after");
        LongSupplier after = afterName == null ? null : variants.get(afterName);
        if (afterName != null && after == null) {
            throw new IllegalArgumentException("warmpath.after: no variant " + afterName);
        }
        if (args.length > 2) { // a subset, e.g. for a profiler: plain,warm
            variants.keySet().retainAll(List.of(args[2].split(",")));
        }
        Map<String, List<Double>> times = new LinkedHashMap<>();
        variants.keySet().forEach(k -> times.put(k, new ArrayList<>()));
        long sink = 0;
        for (int r = -5; r < rounds; r++) { // 5 rounds of warm-up
            for (Map.Entry<String, LongSupplier> v : variants.entrySet()) {
                for (int i = 0; i < reps; i++) {
                    if (after != null && !WHOLE.contains(v.getKey())) {
                        sink += after.getAsLong(); // untimed: leaves the caches as that request does
                    }
                    long t0 = CPU.getCurrentThreadCpuTime();
                    sink += v.getValue().getAsLong();
                    long t = CPU.getCurrentThreadCpuTime() - t0;
                    if (r >= 0) {
                        times.get(v.getKey()).add((double) t / FEATURES);
                    }
                }
            }
        }
        System.out.printf(Locale.ROOT, "%-8s %8s %8s %8s  (ns per feature, thread CPU, %d requests each; sink %d)%n",
                "variant", "q1", "median", "q3", rounds * reps, sink);
        times.forEach((k, v) -> {
            double[] s = quartiles(v);
            System.out.printf(Locale.ROOT, "%-8s %8.0f %8.0f %8.0f%n", k, s[0], s[1], s[2]);
        });
        List<Double> warm = times.get("warm");
        List<Double> plain = times.get("plain");
        if (warm == null || plain == null) {
            return;
        }
        // the ratio within each round (the same minute of load for both), then its spread over the rounds
        List<Double> ratios = new ArrayList<>();
        for (int r = 0; r < rounds; r++) {
            ratios.add(quartiles(warm.subList(r * reps, (r + 1) * reps))[1]
                    / quartiles(plain.subList(r * reps, (r + 1) * reps))[1]);
        }
        double[] q = quartiles(ratios);
        System.out.printf(Locale.ROOT, "warm/plain per round: median %.2f (q1 %.2f, q3 %.2f)%n", q[1], q[0], q[2]);
        List<Double> touch = times.get("touch");
        List<Double> eval = times.get("eval");
        if (touch == null || eval == null) {
            return;
        }
        // what no process can go below: the pass, every vertex of a and b read once (the full comparison's
        // reads) and the core's evaluation; the process's own cost is warm minus this
        List<Double> floors = new ArrayList<>();
        for (int r = 0; r < rounds; r++) {
            double p = quartiles(plain.subList(r * reps, (r + 1) * reps))[1];
            floors.add((p + quartiles(touch.subList(r * reps, (r + 1) * reps))[1]
                    + quartiles(eval.subList(r * reps, (r + 1) * reps))[1]) / p);
        }
        double[] f = quartiles(floors);
        System.out.printf(Locale.ROOT, "(plain+touch+eval)/plain per round: median %.2f (q1 %.2f, q3 %.2f)%n", f[1],
                f[0], f[2]);
    }

    /**
     * The variants (see the class doc) over one new fixture: each call is one request's worth of features. Public
     * for {@link WarmPathAb}, which runs two builds' variants side by side.
     */
    public static Map<String, LongSupplier> variants() {
        Fixture x = new Fixture();
        Map<String, LongSupplier> variants = new LinkedHashMap<>();
        variants.put("plain", () -> TiledLayer.drain(x.layer));
        variants.put("warm", () -> TiledLayer.drain(x.morph(x.nextScale())));
        variants.put("request", x::request);
        variants.put("morph", x::morphOnly);
        variants.put("key", x::keyOnly);
        variants.put("hash", x::hashOnly);
        variants.put("touch", x::touchOnly);
        variants.put("eval", x::evalOnly);
        variants.put("build", x::buildOnly);
        if (Boolean.getBoolean("warmpath.map")) {
            MapFixture m = new MapFixture();
            variants.put("mapPlain", () -> TiledLayer.drain(m.view));
            variants.put("mapWarm", () -> TiledLayer.drain(m.morph(x.nextScale())));
        }
        return variants;
    }

    static double[] quartiles(List<Double> v) {
        double[] s = v.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return new double[] {s[s.length / 4], s[s.length / 2], s[3 * s.length / 4]};
    }

    /** The bundled whole map as the FULL JOIN view, with a process whose map plans are cached. */
    private static final class MapFixture {
        final SimpleFeatureCollection view;
        final MorphProcess process = new MorphProcess(TafbmMorpher::new, new BoundedCache<>(10_000),
                new BoundedCache<>(10_000), new OnceLog(Logger.getLogger("WarmPathTiming.map"), 10_000));

        MapFixture() {
            try {
                view = NlsMapLayer.source(NlsMapLayer.store()).getFeatures();
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
            TiledLayer.drain(morph("30000.0")); // plans every map feature into the cache
        }

        SimpleFeatureCollection morph(String scale) {
            return process.execute(view, NlsMapLayer.B, null, scale, TA, TB, "linear", null, null, NlsMapLayer.ID,
                    null, null, null, null, null);
        }
    }

    /** The layer, a warm process and what the parts need. */
    private static final class Fixture {
        final SimpleFeatureCollection layer = TiledLayer.layer(FEATURES, false);
        final BoundedCache<PlanKey, FeatureMorpher.PlanEntry> cache = new BoundedCache<>(10_000);
        final MorphProcess process = new MorphProcess(TafbmMorpher::new, cache,
                new OnceLog(Logger.getLogger("WarmPathTiming"), 10_000));
        final List<SimpleFeature> read = new ArrayList<>();
        final Geometry[] a = new Geometry[FEATURES];
        final Geometry[] b = new Geometry[FEATURES];
        final MorphPlan[] plans = new MorphPlan[FEATURES];
        final String[] scales = new String[19];
        final String context;
        final FeatureFactory factory = CommonFactoryFinder.getFeatureFactory(null);
        int scale;

        Fixture() {
            for (int i = 0; i < scales.length; i++) {
                double g = (i + 1) * 0.05;
                scales[i] = String.format(Locale.ROOT, "%.1f", TB - g * (TB - TA));
            }
            TiledLayer.drain(morph(scales[0])); // plans every pair into the cache
            try (SimpleFeatureIterator it = layer.features()) {
                while (it.hasNext()) {
                    SimpleFeature f = it.next();
                    a[read.size()] = (Geometry) f.getAttribute(NlsLayer.A);
                    b[read.size()] = (Geometry) f.getAttribute(NlsLayer.B);
                    plans[read.size()] = new TafbmMorpher().plan(a[read.size()], b[read.size()]);
                    read.add(f);
                }
            }
            TafbmOptions o = TafbmOptions.defaults();
            context = new TafbmMorpher(o).name() + "|" + o + "|projected"; // FeatureMorpher's context
            System.out.println("context: " + context.length() + " chars; vertices a+b per feature: "
                    + Arrays.stream(a).mapToInt(Geometry::getNumPoints).sum() / (double) FEATURES + " + "
                    + Arrays.stream(b).mapToInt(Geometry::getNumPoints).sum() / (double) FEATURES);
        }

        String nextScale() {
            String s = scales[scale];
            scale = scale + 1 == scales.length ? 0 : scale + 1;
            return s;
        }

        double nextG() {
            return MorphSettings.of(NlsLayer.B, null, nextScale(), TA, TB, "linear", null, null).g();
        }

        SimpleFeatureCollection morph(String s) {
            return process.execute(layer, NlsLayer.B, null, s, TA, TB, "linear", null, null);
        }

        long request() {
            SimpleFeatureCollection out = morph(nextScale());
            try (SimpleFeatureIterator it = out.features()) {
                return it.hashCode() & 1;
            }
        }

        long morphOnly() {
            MorphSettings settings = MorphSettings.of(NlsLayer.B, null, nextScale(), TA, TB, "linear", null, null);
            FeatureMorpher.Session s = new FeatureMorpher(settings, layer.getSchema(), TafbmMorpher::new, cache,
                    new OnceLog(Logger.getLogger("WarmPathTiming"), 10)).session();
            long n = 0;
            for (SimpleFeature f : read) {
                n += s.morph(f).getNumPoints();
            }
            return n;
        }

        long keyOnly() {
            long n = 0;
            for (int i = 0; i < FEATURES; i++) {
                n += cache.getIfPresent(new PlanKey(a[i], b[i], context)) == null ? 1 : 2;
            }
            return n;
        }

        long hashOnly() {
            long n = 0;
            for (int i = 0; i < FEATURES; i++) {
                n += new PlanKey(a[i], b[i], context).hashCode();
            }
            return n;
        }

        /** Reads every x and y of a and b once: the least a full comparison of both with a stored key costs. */
        long touchOnly() {
            long n = 0;
            for (int i = 0; i < FEATURES; i++) {
                n += touch(a[i]) + touch(b[i]);
            }
            return n;
        }

        private static long touch(Geometry g) {
            double s = 0;
            for (int k = 0; k < g.getNumGeometries(); k++) {
                org.locationtech.jts.geom.Polygon p = (org.locationtech.jts.geom.Polygon) g.getGeometryN(k);
                for (int r = -1; r < p.getNumInteriorRing(); r++) {
                    org.locationtech.jts.geom.CoordinateSequence q =
                            (r < 0 ? p.getExteriorRing() : p.getInteriorRingN(r)).getCoordinateSequence();
                    for (int i = 0; i < q.size(); i++) {
                        s += q.getX(i) + q.getY(i);
                    }
                }
            }
            return Double.doubleToLongBits(s) & 1;
        }

        long evalOnly() {
            double g = nextG();
            long n = 0;
            for (MorphPlan p : plans) {
                n += p.evaluate(g).geometry().getNumPoints();
            }
            return n;
        }

        long buildOnly() {
            long n = 0;
            for (SimpleFeature f : read) {
                Object[] values = new Object[f.getAttributeCount()];
                for (int k = 0; k < values.length; k++) {
                    values[k] = f.getAttribute(k);
                }
                values[0] = f.getAttribute(NlsLayer.B);
                SimpleFeature out = factory.createSimpleFeature(values, layer.getSchema(), f.getID());
                if (f.hasUserData()) {
                    out.getUserData().putAll(f.getUserData());
                }
                n += ((Geometry) out.getDefaultGeometry()).getNumPoints();
            }
            return n;
        }
    }
}
