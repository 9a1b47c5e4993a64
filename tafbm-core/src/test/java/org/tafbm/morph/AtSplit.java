package org.tafbm.morph;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.IntConsumer;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.impl.CoordinateArraySequence;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.tafbm.construction.RingPlan;
import org.tafbm.testdata.NlsPairs;

/**
 * Speed-work diagnostic, not a test: the thread-CPU time (ThreadMXBean) per footprint of {@link TafbmPlan#at} and
 * its parts on the NLS pairs tiled as MorphBenchmark tiles them (copy k of the 574 translated to grid cell k), each
 * part run on its own over every footprint, footprint i at g = 0.05 (1 + i mod 19). Parts: the shell's
 * {@link RingPlan#at}, its {@link RingPlan#isSimple} on the rings made beforehand, the polygon around such a ring,
 * and for scale MorphBenchmark's copyFloor (a's coordinates into a new polygon), and "at, 574 plans shared": the
 * same evaluations as "at" (same pair, same g) on the plans of copy 0 only, so that the two differ only in how many
 * bytes of plans they read (1,000 tiled plans outgrow a 1 MB L2 cache where 574 fit: the reason the 1,000-pair
 * mix of MorphBenchmark.at costs more than the topology kinds' weighted mean). {@code -Dsplit.plain=true} keeps
 * only the plain pairs (no hole on either side, no gate, no slot), and then no shared part. Run with the test classpath:
 * {@code java -cp ... org.tafbm.morph.AtSplit [pairs [rounds]]}; the median and least of the second half of the
 * rounds are printed.
 */
public final class AtSplit {
    private static final ThreadMXBean CPU = ManagementFactory.getThreadMXBean();
    private static final double GAP = 100.0;

    private AtSplit() {
    }

    public static void main(String[] args) {
        int count = args.length > 0 ? Integer.parseInt(args[0]) : 1000;
        int rounds = args.length > 1 ? Integer.parseInt(args[1]) : 30;
        Object state = setUp(count, Boolean.getBoolean("split.plain"));
        String[] names = names(state);
        double[][] times = new double[names.length][rounds];
        for (int r = 0; r < rounds; r++) {
            double[] t = round(state);
            for (int k = 0; k < names.length; k++) {
                times[k][r] = t[k];
            }
        }
        System.out.printf("%d footprints, %d rounds (first %d warm-up), thread-CPU ns per footprint: median, min%n",
                size(state), rounds, rounds / 2);
        for (int k = 0; k < names.length; k++) {
            double[] rest = java.util.Arrays.copyOfRange(times[k], rounds / 2, rounds);
            java.util.Arrays.sort(rest);
            System.out.printf("%-24s %9.1f %9.1f%n", names[k], rest[rest.length / 2], rest[0]);
        }
    }

    /** The tiled pairs planned and the parts to time: an opaque state for {@link #round}. */
    public static Object setUp(int count, boolean plainOnly) {
        List<NlsPairs.Pair> base = NlsPairs.all();
        Envelope env = new Envelope();
        for (NlsPairs.Pair p : base) {
            env.expandToInclude(p.detailed().getEnvelopeInternal());
            env.expandToInclude(p.generalized().getEnvelopeInternal());
        }
        int copies = (count + base.size() - 1) / base.size();
        int columns = (int) Math.ceil(Math.sqrt(copies));
        TafbmMorpher morpher = new TafbmMorpher();
        List<TafbmPlan> plans = new ArrayList<>();
        List<TafbmPlan> shared = new ArrayList<>();
        List<Polygon> as = new ArrayList<>();
        for (int k = 0; k < count; k++) {
            int copy = k / base.size();
            NlsPairs.Pair p = base.get(k % base.size());
            Polygon a = p.detailed();
            Polygon b = p.generalized();
            if (copy > 0) {
                AffineTransformation t = AffineTransformation.translationInstance((copy % columns)
                        * (env.getWidth() + GAP), (copy / columns) * (env.getHeight() + GAP));
                a = (Polygon) t.transform(a);
                b = (Polygon) t.transform(b);
            }
            TafbmPlan plan = morpher.plan(a, b);
            boolean plain = a.getNumInteriorRing() + b.getNumInteriorRing() == 0 && plan.closingGates()
                    + plan.openingGates() + plan.closedSlots() == 0;
            if (!plainOnly || plain) {
                plans.add(plan);
                shared.add(copy == 0 ? plan : shared.get(k % base.size()));
                as.add(a);
            }
        }
        int n = plans.size();
        TafbmPlan[] ps = plans.toArray(new TafbmPlan[0]);
        Polygon[] detailed = as.toArray(new Polygon[0]);
        RingPlan[] shells = new RingPlan[n];
        double[] g = new double[n];
        Coordinate[][] rings = new Coordinate[n][];
        GeometryFactory[] factories = new GeometryFactory[n];
        for (int i = 0; i < n; i++) {
            shells[i] = shellOf(ps[i]);
            g[i] = 0.05 * (1 + i % 19);
            rings[i] = shells[i].at(g[i]);
            factories[i] = detailed[i].getFactory();
        }
        if (Boolean.getBoolean("split.stats")) {
            stats(shells, rings);
        }
        Object[] sink = new Object[1];
        Map<String, IntConsumer> steps = new LinkedHashMap<>();
        steps.put("at", i -> sink[0] = ps[i].at(g[i]));
        if (!plainOnly) {
            TafbmPlan[] sp = shared.toArray(new TafbmPlan[0]);
            steps.put("at, 574 plans shared", i -> sink[0] = sp[i].at(g[i]));
        }
        steps.put("copyFloor", i -> sink[0] = copy(detailed[i]));
        steps.put("shell RingPlan.at", i -> sink[0] = shells[i].at(g[i]));
        steps.put("shell isSimple", i -> sink[0] = rings[i] != null && shells[i].isSimple(rings[i], factories[i]));
        steps.put("polygon of the ring", i -> sink[0] = rings[i] == null ? null : MorphResult.ok(factories[i]
                .createPolygon(factories[i].createLinearRing(new CoordinateArraySequence(rings[i], 3, 0))), g[i]));
        return new Object[] {n, steps, sink};
    }

    /** The names of the state's parts, in order. */
    @SuppressWarnings("unchecked")
    public static String[] names(Object state) {
        return ((Map<String, IntConsumer>) ((Object[]) state)[1]).keySet().toArray(new String[0]);
    }

    /** How many footprints the state has. */
    public static int size(Object state) {
        return (Integer) ((Object[]) state)[0];
    }

    /** One round: each part over every footprint, its thread-CPU ns per footprint, in the order of {@link #names}. */
    @SuppressWarnings("unchecked")
    public static double[] round(Object state) {
        int n = size(state);
        Map<String, IntConsumer> steps = (Map<String, IntConsumer>) ((Object[]) state)[1];
        double[] out = new double[steps.size()];
        int k = 0;
        for (IntConsumer s : steps.values()) {
            long t0 = CPU.getCurrentThreadCpuTime();
            for (int rep = 0; rep < 5; rep++) {
                for (int i = 0; i < n; i++) {
                    s.accept(i);
                }
            }
            out[k++] = (CPU.getCurrentThreadCpuTime() - t0) / 5.0 / n;
        }
        return out;
    }

    private static void stats(RingPlan[] shells, Coordinate[][] rings) {
        long vertices = 0;
        long sides = 0;
        long pairs = 0;
        long boxed = 0;
        for (int i = 0; i < shells.length; i++) {
            vertices += rings[i] == null ? 0 : rings[i].length - 1;
            sides += ((int[]) field(shells[i], "source")).length;
            byte[] c = (byte[]) field(shells[i], "candidates");
            pairs += c == null ? 0 : c.length / 2;
            boxed += c == null ? 0 : 1;
        }
        System.out.printf("per footprint: %.1f output vertices, %.1f plan sides, %.1f candidate pairs, %d of %d "
                + "boxed%n", vertices / (double) shells.length, sides / (double) shells.length,
                pairs / (double) shells.length, boxed, shells.length);
    }

    private static Object field(Object o, String name) {
        try {
            java.lang.reflect.Field f = o.getClass().getDeclaredField(name);
            f.setAccessible(true);
            return f.get(o);
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException(e);
        }
    }

    private static RingPlan shellOf(TafbmPlan plan) {
        try {
            java.lang.reflect.Field f = TafbmPlan.class.getDeclaredField("shell");
            f.setAccessible(true);
            return (RingPlan) f.get(plan);
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException(e);
        }
    }

    /** MorphBenchmark.copy: a new polygon with new coordinates equal to a's. */
    private static Polygon copy(Polygon a) {
        GeometryFactory f = a.getFactory();
        LinearRing shell = f.createLinearRing(copy(a.getExteriorRing().getCoordinateSequence()));
        int holes = a.getNumInteriorRing();
        if (holes == 0) {
            return f.createPolygon(shell);
        }
        LinearRing[] h = new LinearRing[holes];
        for (int k = 0; k < holes; k++) {
            h[k] = f.createLinearRing(copy(a.getInteriorRingN(k).getCoordinateSequence()));
        }
        return f.createPolygon(shell, h);
    }

    private static Coordinate[] copy(CoordinateSequence seq) {
        Coordinate[] c = new Coordinate[seq.size()];
        for (int i = 0; i < c.length; i++) {
            c[i] = new Coordinate(seq.getX(i), seq.getY(i));
        }
        return c;
    }
}
