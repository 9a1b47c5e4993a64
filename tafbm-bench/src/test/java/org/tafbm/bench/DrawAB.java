package org.tafbm.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import java.util.Locale;

/**
 * Diagnostic, not a test: the drawing pair and the plain pair of {@link TransformationBenchmark} timed on this
 * thread's CPU clock (ThreadMXBean: other processes and GC threads do not count), interleaved in every round over
 * one {@link TransformationBenchmark.Layer}: one sweep of {@link TransformationBenchmark#plainDraw} and one of
 * {@link TransformationBenchmark#morphWarmDraw} (19 requests each), then 19 requests of plainIteration and of
 * morphWarm alternating. Prints the medians per feature over the rounds after the first third (JIT warm-up), the
 * ratio morphWarmDraw / plainDraw and the difference per feature with quartiles, and morphWarm / plainIteration
 * for comparison. On a busy machine this is steadier than JMH's separate forks, which meet different moments of
 * the machine. Run: {@code java -Xms2g -Xmx2g -cp tafbm-bench/target/test-classes:tafbm-bench/target/benchmarks.jar
 * org.tafbm.bench.DrawAB [rounds, default 45]}.
 */
public final class DrawAB {
    private static final int SWEEP = TransformationBenchmark.SWEEP_REQUESTS;
    private static final double FEATURES = SWEEP * (double) TransformationBenchmark.FEATURES;

    private DrawAB() {
    }

    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 45;
        ThreadMXBean cpu = ManagementFactory.getThreadMXBean();
        TransformationBenchmark b = new TransformationBenchmark();
        TransformationBenchmark.Layer s = new TransformationBenchmark.Layer();
        s.setUp();
        double[][] t = new double[4][rounds]; // plainDraw, morphWarmDraw, plainIteration, morphWarm: ns per feature
        long sink = 0;
        for (int r = 0; r < rounds; r++) {
            long t0 = cpu.getCurrentThreadCpuTime();
            sink += b.plainDraw(s);
            long t1 = cpu.getCurrentThreadCpuTime();
            sink += b.morphWarmDraw(s);
            long t2 = cpu.getCurrentThreadCpuTime();
            long plain = 0;
            long warm = 0;
            for (int k = 0; k < SWEEP; k++) {
                long t3 = cpu.getCurrentThreadCpuTime();
                sink += b.plainIteration(s);
                long t4 = cpu.getCurrentThreadCpuTime();
                sink += b.morphWarm(s);
                plain += t4 - t3;
                warm += cpu.getCurrentThreadCpuTime() - t4;
            }
            t[0][r] = (t1 - t0) / FEATURES;
            t[1][r] = (t2 - t1) / FEATURES;
            t[2][r] = plain / FEATURES;
            t[3][r] = warm / FEATURES;
        }
        int skip = rounds / 3;
        double[] ratio = new double[rounds];
        double[] diff = new double[rounds];
        double[] plainRatio = new double[rounds];
        for (int r = 0; r < rounds; r++) {
            ratio[r] = t[1][r] / t[0][r];
            diff[r] = t[1][r] - t[0][r];
            plainRatio[r] = t[3][r] / t[2][r];
        }
        System.out.printf(Locale.ROOT, "%d rounds (first %d dropped), thread CPU, ns per feature (medians): plainDraw "
                + "%.0f, morphWarmDraw %.0f, plainIteration %.0f, morphWarm %.0f%n", rounds, skip, q(t[0], skip, 0.5),
                q(t[1], skip, 0.5), q(t[2], skip, 0.5), q(t[3], skip, 0.5));
        System.out.printf(Locale.ROOT, "morphWarmDraw / plainDraw %.3f [q1 %.3f, q3 %.3f]; difference %.0f ns [q1 %.0f, "
                + "q3 %.0f]; morphWarm / plainIteration %.3f (sink %d)%n", q(ratio, skip, 0.5), q(ratio, skip, 0.25),
                q(ratio, skip, 0.75), q(diff, skip, 0.5), q(diff, skip, 0.25), q(diff, skip, 0.75),
                q(plainRatio, skip, 0.5), sink);
    }

    /** The p-quantile of the values after the first {@code skip} (nearest rank). */
    private static double q(double[] v, int skip, double p) {
        double[] x = Arrays.copyOfRange(v, skip, v.length);
        Arrays.sort(x);
        return x[(int) Math.round(p * (x.length - 1))];
    }
}
