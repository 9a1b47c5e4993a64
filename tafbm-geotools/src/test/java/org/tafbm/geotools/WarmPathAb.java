package org.tafbm.geotools;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.lang.reflect.InvocationTargetException;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.LongSupplier;

/**
 * Diagnostic (test-scope tool, run by hand): {@link WarmPathTiming}'s variants for two builds of tafbm-geotools's
 * main classes in one JVM, requests of the two interleaved, so that both see the same minutes of load on a busy
 * machine. Each build's classes (org.tafbm.geotools.*, this test code included) are loaded child-first by their
 * own class loader; GeoTools, JTS and the core are shared. Which build goes first alternates request by request.
 * The variants that run the same code in both builds (eval, build, hash; plain) show the method's own bias and
 * noise. Prints, per variant, each build's median ns per feature
 * (thread CPU) and the median over rounds of the per-round ratio B / A, and each build's warm / plain.
 *
 * <p>Args: the main classes of build A (e.g. main's, compiled to a directory), of build B, the test classes
 * directory, rounds (default 20), requests per variant, build and round (default 5).
 */
public final class WarmPathAb {
    private static final ThreadMXBean CPU = ManagementFactory.getThreadMXBean();

    private WarmPathAb() {
    }

    /** Runs the comparison (see the class doc). */
    public static void main(String[] args) throws ReflectiveOperationException, IOException {
        int rounds = args.length > 3 ? Integer.parseInt(args[3]) : 20;
        int reps = args.length > 4 ? Integer.parseInt(args[4]) : 5;
        List<Map<String, LongSupplier>> builds = List.of(load(args[0], args[2]), load(args[1], args[2]));
        Map<String, List<List<Double>>> times = new LinkedHashMap<>();
        for (String v : builds.get(0).keySet()) {
            times.put(v, List.of(new ArrayList<>(), new ArrayList<>()));
        }
        long sink = 0;
        for (int r = -5; r < rounds; r++) {
            for (Map.Entry<String, List<List<Double>>> v : times.entrySet()) {
                for (int i = 0; i < reps; i++) {
                    for (int k = 0; k < 2; k++) {
                        int b = (i + k) % 2; // A first, then B first: neither always runs in the other's wake
                        long t0 = CPU.getCurrentThreadCpuTime();
                        sink += builds.get(b).get(v.getKey()).getAsLong();
                        long t = CPU.getCurrentThreadCpuTime() - t0;
                        if (r >= 0) {
                            v.getValue().get(b).add(t / 1000.0);
                        }
                    }
                }
            }
        }
        System.out.printf(Locale.ROOT, "%-8s %8s %8s %9s %16s  (ns per feature; sink %d)%n", "variant", "A", "B",
                "B/A", "B/A q1-q3", sink);
        times.forEach((v, t) -> {
            double[] q = quartiles(perRound(t.get(1), t.get(0), rounds, reps));
            System.out.printf(Locale.ROOT, "%-8s %8.0f %8.0f %9.3f %7.3f-%.3f%n", v,
                    WarmPathTiming.quartiles(t.get(0))[1], WarmPathTiming.quartiles(t.get(1))[1], q[1], q[0], q[2]);
        });
        for (int b = 0; b < 2; b++) {
            double[] q = quartiles(perRound(times.get("warm").get(b), times.get("plain").get(b), rounds, reps));
            System.out.printf(Locale.ROOT, "%s: warm/plain per round median %.2f (q1 %.2f, q3 %.2f)%n",
                    b == 0 ? "A" : "B", q[1], q[0], q[2]);
        }
    }

    private static List<Double> perRound(List<Double> num, List<Double> den, int rounds, int reps) {
        List<Double> out = new ArrayList<>();
        for (int r = 0; r < rounds; r++) {
            out.add(WarmPathTiming.quartiles(num.subList(r * reps, (r + 1) * reps))[1]
                    / WarmPathTiming.quartiles(den.subList(r * reps, (r + 1) * reps))[1]);
        }
        return out;
    }

    private static double[] quartiles(List<Double> v) {
        return WarmPathTiming.quartiles(v);
    }

    @SuppressWarnings("unchecked")
    private static Map<String, LongSupplier> load(String mainClasses, String testClasses)
            throws ReflectiveOperationException, IOException {
        URL[] urls = {Path.of(mainClasses).toUri().toURL(), Path.of(testClasses).toUri().toURL()};
        ClassLoader loader = new ChildFirst(urls, WarmPathAb.class.getClassLoader());
        try {
            return (Map<String, LongSupplier>) loader.loadClass(WarmPathTiming.class.getName())
                    .getMethod("variants").invoke(null);
        } catch (InvocationTargetException e) {
            throw new IllegalStateException(e.getCause());
        }
    }

    /** Loads org.tafbm.geotools.* from its own URLs first, everything else from the parent. */
    private static final class ChildFirst extends URLClassLoader {
        ChildFirst(URL[] urls, ClassLoader parent) {
            super(urls, parent);
        }

        @Override
        protected Class<?> loadClass(String name, boolean resolve) throws ClassNotFoundException {
            if (!name.startsWith("org.tafbm.geotools.")) {
                return super.loadClass(name, resolve);
            }
            synchronized (getClassLoadingLock(name)) {
                Class<?> c = findLoadedClass(name);
                if (c == null) {
                    c = findClass(name);
                }
                if (resolve) {
                    resolveClass(c);
                }
                return c;
            }
        }
    }
}
