package org.tafbm.morph;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.IntConsumer;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.internal.Rings;
import org.tafbm.matching.SideMatcher;
import org.tafbm.testdata.NlsPairs;

/**
 * Speed-work diagnostic, not a test: thread-CPU time (ThreadMXBean) of TafbmMorpher.plan and of the steps issue
 * 13's planrest work changed, for two builds in one JVM, rounds alternating between them (same load for both). Each
 * build is given as its classes and test-classes directories; this class is loaded into each build's own class
 * loader (it uses only what both builds have). Run: {@code java -cp <test classpath> org.tafbm.morph.PlanAB
 * rounds baseClasses:baseTestClasses newClasses:newTestClasses jtsJar dirOfThisClass [split]}: with split, the
 * steps of each build's own {@link PlanSplit} (public setUp, names and round for this); prints per step the median
 * and least of the second half of the rounds, µs per pair.
 */
public final class PlanAB {
    private static final ThreadMXBean CPU = ManagementFactory.getThreadMXBean();

    private final Map<String, IntConsumer> steps = new LinkedHashMap<>();
    private final Map<String, Integer> counts = new LinkedHashMap<>();

    /** Prepares the pairs and the steps (public for the driver, through reflection). */
    public PlanAB() {
        List<NlsPairs.Pair> all = NlsPairs.all();
        int n = all.size();
        Polygon[] ra = new Polygon[n];
        Polygon[] rb = new Polygon[n];
        Coordinate[][] sa = new Coordinate[n][];
        Coordinate[][] sb = new Coordinate[n][];
        double[] radius = new double[n];
        List<Integer> slot = new ArrayList<>();
        List<Integer> holes = new ArrayList<>();
        TafbmOptions o = TafbmOptions.defaults();
        for (int i = 0; i < n; i++) {
            ra[i] = all.get(i).detailed();
            rb[i] = all.get(i).generalized();
            sa[i] = Rings.cleanCcw(ra[i].getExteriorRing());
            sb[i] = Rings.cleanCcw(rb[i].getExteriorRing());
            radius[i] = o.radiusFor(rb[i].getArea());
            GeometryFactory f = ra[i].getFactory();
            if (ra[i].getNumInteriorRing() + rb[i].getNumInteriorRing() > 0) {
                holes.add(i);
            } else if (SlotSpike.of(f, sa[i], sb[i], false) != null) {
                slot.add(i);
            }
        }
        TafbmMorpher m = new TafbmMorpher();
        put("TOTAL plan (all pairs)", n, i -> m.plan(ra[i], rb[i]));
        int[] slots = slot.stream().mapToInt(Integer::intValue).toArray();
        put("plan, pairs with a slot (no holes)", slots.length, k -> m.plan(ra[slots[k]], rb[slots[k]]));
        int[] hs = holes.stream().mapToInt(Integer::intValue).toArray();
        put("plan, pairs with holes", hs.length, k -> m.plan(ra[hs[k]], rb[hs[k]]));
        put("MorphInput.forMorph x2", n, i -> {
            MorphInput.forMorph(ra[i], "detailed");
            MorphInput.forMorph(rb[i], "generalized");
        });
        put("SideMatcher.match shells (r, delta)", n,
                i -> new SideMatcher(radius[i], o.angleTolerance()).match(sa[i], sb[i], null));
        Polygon[] a = new Polygon[n];
        Polygon[] b = new Polygon[n];
        for (int i = 0; i < n; i++) {
            a[i] = (Polygon) ra[i].copy();
            b[i] = (Polygon) rb[i].copy();
        }
        put("HoleMatching.of", n, i -> HoleMatching.of(a[i], b[i]));
        put("Gates.of", n, i -> Gates.of(a[i].getFactory(), a[i], b[i], sa[i], sb[i], HoleMatching.of(a[i], b[i])));
    }

    private void put(String name, int count, IntConsumer step) {
        steps.put(name, step);
        counts.put(name, count);
    }

    /** The steps' names. */
    public String[] names() {
        return steps.keySet().toArray(new String[0]);
    }

    /** Each step over its pairs once: thread-CPU µs per pair. */
    public double[] round() {
        double[] out = new double[steps.size()];
        int k = 0;
        for (Map.Entry<String, IntConsumer> e : steps.entrySet()) {
            int c = counts.get(e.getKey());
            long t0 = CPU.getCurrentThreadCpuTime();
            for (int i = 0; i < c; i++) {
                e.getValue().accept(i);
            }
            out[k++] = (CPU.getCurrentThreadCpuTime() - t0) / 1e3 / c;
        }
        return out;
    }

    public static void main(String[] args) throws Exception {
        int rounds = Integer.parseInt(args[0]);
        boolean split = args.length > 5 && args[5].equals("split"); // PlanSplit's steps instead of this class's
        Object[] builds = new Object[2];
        java.lang.reflect.Method[] round = new java.lang.reflect.Method[2];
        String[] names = null;
        URL self = PlanAB.class.getProtectionDomain().getCodeSource().getLocation();
        for (int k = 0; k < 2; k++) {
            List<URL> urls = new ArrayList<>();
            urls.add(Path.of(args[4]).toUri().toURL()); // this class alone, first
            for (String d : args[1 + k].split(":")) {
                urls.add(Path.of(d).toUri().toURL());
            }
            urls.add(Path.of(args[3]).toUri().toURL());
            ClassLoader l = new URLClassLoader(urls.toArray(new URL[0]), ClassLoader.getPlatformClassLoader());
            if (split) {
                Class<?> c = l.loadClass(PlanSplit.class.getName());
                Object state = c.getMethod("setUp", String.class).invoke(null, System.getProperty("split.only"));
                builds[k] = state;
                round[k] = c.getMethod("round", Object.class);
                names = (String[]) c.getMethod("names", Object.class).invoke(null, state);
            } else {
                Class<?> c = l.loadClass(PlanAB.class.getName());
                builds[k] = c.getConstructor().newInstance();
                round[k] = c.getMethod("round");
                names = (String[]) c.getMethod("names").invoke(builds[k]);
            }
        }
        double[][][] t = new double[2][rounds][];
        for (int r = 0; r < rounds; r++) {
            for (int k = 0; k < 2; k++) {
                int which = r % 2 == 0 ? k : 1 - k; // alternate which build goes first
                t[which][r] = (double[]) (split ? round[which].invoke(null, builds[which])
                        : round[which].invoke(builds[which]));
            }
        }
        System.out.printf("%d rounds (first %d warm-up), thread-CPU us per pair: base median/min, new median/min"
                + " (self %s)%n", rounds, rounds / 2, self);
        for (int s = 0; s < names.length; s++) {
            double[][] v = new double[2][];
            for (int k = 0; k < 2; k++) {
                v[k] = new double[rounds - rounds / 2];
                for (int r = rounds / 2; r < rounds; r++) {
                    v[k][r - rounds / 2] = t[k][r][s];
                }
                java.util.Arrays.sort(v[k]);
            }
            System.out.printf("%-40s %9.2f %9.2f   %9.2f %9.2f%n", names[s], v[0][v[0].length / 2], v[0][0],
                    v[1][v[1].length / 2], v[1][0]);
        }
    }
}
