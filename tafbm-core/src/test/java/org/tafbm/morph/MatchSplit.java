package org.tafbm.morph;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import java.util.List;
import java.util.function.IntConsumer;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.construction.RingPlan;
import org.tafbm.internal.Rings;
import org.tafbm.matching.SideMatcher;
import org.tafbm.matching.SideMatching;
import org.tafbm.testdata.NlsPairs;

/**
 * Speed-work diagnostic, not a test (issue 13, the shell matching): thread-CPU time (ThreadMXBean) of the steps of
 * one plain shell candidate of {@link TafbmMorpher#plan} on the bundled NLS pairs, each over every pair with its
 * inputs made beforehand: SideMatcher.match of the cleaned shells (r and δ of the defaults, no shift), RingPlan.of
 * of that matching (CENTRE pin), ValidityRepair.probesValid of that plan, and RingPlan.at at g = 1/100 … 99/100
 * (SlotSpike.steadier's evaluations). Prints per step the median and least of the second half of the rounds, µs
 * per pair. Run with the test classpath: {@code java -cp ... org.tafbm.morph.MatchSplit [rounds]}.
 */
public final class MatchSplit {
    private static final ThreadMXBean CPU = ManagementFactory.getThreadMXBean();

    private MatchSplit() {
    }

    /**
     * Runs the steps: {@code rounds} alone times this build; {@code rounds base new jts} times two builds in one JVM,
     * rounds alternating between them (the same load for both), each build given as its classes:test-classes
     * directories (this class must be in both) and loaded with the JTS jar into its own class loader.
     */
    public static void main(String[] args) throws Exception {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 10;
        if (args.length < 4) {
            Object state = setUp();
            double[][] t = new double[rounds][];
            for (int r = 0; r < rounds; r++) {
                t[r] = round(state);
            }
            print(names(), new double[][][] {t}, rounds);
            return;
        }
        java.lang.reflect.Method[] round = new java.lang.reflect.Method[2];
        Object[] state = new Object[2];
        for (int k = 0; k < 2; k++) {
            List<java.net.URL> urls = new java.util.ArrayList<>();
            for (String d : args[1 + k].split(":")) {
                urls.add(java.nio.file.Path.of(d).toUri().toURL());
            }
            urls.add(java.nio.file.Path.of(args[3]).toUri().toURL());
            ClassLoader l = new java.net.URLClassLoader(urls.toArray(new java.net.URL[0]),
                    ClassLoader.getPlatformClassLoader());
            Class<?> c = l.loadClass(MatchSplit.class.getName());
            state[k] = c.getMethod("setUp").invoke(null);
            round[k] = c.getMethod("round", Object.class);
        }
        double[][][] t = new double[2][rounds][];
        for (int r = 0; r < rounds; r++) {
            for (int k = 0; k < 2; k++) {
                int which = r % 2 == 0 ? k : 1 - k;
                t[which][r] = (double[]) round[which].invoke(null, state[which]);
            }
        }
        print(names(), t, rounds);
    }

    private static void print(String[] names, double[][][] t, int rounds) {
        System.out.printf("%d rounds, thread-CPU us per pair, median and min of the second half, per build%n", rounds);
        for (int s = 0; s < names.length; s++) {
            StringBuilder line = new StringBuilder(String.format("%-30s", names[s]));
            for (double[][] build : t) {
                double[] rest = new double[rounds - rounds / 2];
                for (int r = rounds / 2; r < rounds; r++) {
                    rest[r - rounds / 2] = build[r][s];
                }
                Arrays.sort(rest);
                line.append(String.format(" %9.2f %9.2f  ", rest[rest.length / 2], rest[0]));
            }
            System.out.println(line);
        }
    }

    /** The step names, in the order of {@link #round}. */
    public static String[] names() {
        return new String[] {"SideMatcher.match", "RingPlan.of", "ValidityRepair.probesValid", "RingPlan.at x99"};
    }

    /** The pairs' inputs, made once: an opaque state for {@link #round}. */
    public static Object setUp() {
        TafbmOptions o = TafbmOptions.defaults();
        List<NlsPairs.Pair> all = NlsPairs.all();
        int n = all.size();
        Coordinate[][] sa = new Coordinate[n][];
        Coordinate[][] sb = new Coordinate[n][];
        Coordinate[] centre = new Coordinate[n];
        double[] radius = new double[n];
        GeometryFactory[] f = new GeometryFactory[n];
        SideMatching[] m = new SideMatching[n];
        RingPlan[] plan = new RingPlan[n];
        for (int i = 0; i < n; i++) {
            Polygon a = MorphInput.forMorph(all.get(i).detailed(), "detailed");
            Polygon b = MorphInput.forMorph(all.get(i).generalized(), "generalized");
            sa[i] = Rings.cleanCcw(a.getExteriorRing());
            sb[i] = Rings.cleanCcw(b.getExteriorRing());
            radius[i] = o.radiusFor(b.getArea());
            centre[i] = a.getCentroid().getCoordinate();
            f[i] = a.getFactory();
            m[i] = new SideMatcher(radius[i], o.angleTolerance()).match(sa[i], sb[i]);
            plan[i] = RingPlan.of(m[i], null, RingPlan.Pin.CENTRE, centre[i], null);
        }
        double delta = o.angleTolerance();
        IntConsumer[] steps = {
            i -> new SideMatcher(radius[i], delta).match(sa[i], sb[i]),
            i -> RingPlan.of(m[i], null, RingPlan.Pin.CENTRE, centre[i], null),
            i -> ValidityRepair.probesValid(plan[i], f[i]),
            i -> {
                for (int k = 1; k < 100; k++) {
                    plan[i].at(k / 100.0);
                }
            }
        };
        return new Object[] {n, steps};
    }

    /** One round: each step over every pair, its thread-CPU µs per pair. */
    public static double[] round(Object state) {
        int n = (Integer) ((Object[]) state)[0];
        IntConsumer[] steps = (IntConsumer[]) ((Object[]) state)[1];
        double[] out = new double[steps.length];
        for (int s = 0; s < steps.length; s++) {
            long t0 = CPU.getCurrentThreadCpuTime();
            for (int i = 0; i < n; i++) {
                steps[s].accept(i);
            }
            out[s] = (CPU.getCurrentThreadCpuTime() - t0) / 1e3 / n;
        }
        return out;
    }
}
