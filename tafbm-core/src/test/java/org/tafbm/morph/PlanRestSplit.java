package org.tafbm.morph;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.IntConsumer;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.construction.Validity;
import org.tafbm.internal.Rings;
import org.tafbm.testdata.NlsPairs;

/**
 * Speed-work diagnostic, not a test: thread-CPU time (ThreadMXBean) of the steps of {@link TafbmMorpher#plan} other
 * than the slot search and RingPlan, finer than PlanSplit, on the bundled NLS pairs; median and least of the second
 * half of the rounds, µs per pair (sum over all 574 pairs / 574). Run with the test classpath:
 * {@code java -cp ... org.tafbm.morph.PlanRestSplit [rounds]}.
 */
public final class PlanRestSplit {
    private static final ThreadMXBean CPU = ManagementFactory.getThreadMXBean();

    private PlanRestSplit() {
    }

    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 8;
        List<NlsPairs.Pair> all = NlsPairs.all();
        int n = all.size();
        Polygon[] ra = new Polygon[n];
        Polygon[] rb = new Polygon[n];
        Polygon[] a = new Polygon[n];
        Polygon[] b = new Polygon[n];
        Coordinate[][] sa = new Coordinate[n][];
        Coordinate[][] sb = new Coordinate[n][];
        HoleMatching[] hm = new HoleMatching[n];
        int holes = 0;
        long va = 0;
        long vb = 0;
        for (int i = 0; i < n; i++) {
            ra[i] = all.get(i).detailed();
            rb[i] = all.get(i).generalized();
            a[i] = (Polygon) ra[i].copy();
            b[i] = (Polygon) rb[i].copy();
            sa[i] = Rings.cleanCcw(a[i].getExteriorRing());
            sb[i] = Rings.cleanCcw(b[i].getExteriorRing());
            hm[i] = HoleMatching.of(a[i], b[i]);
            holes += a[i].getNumInteriorRing() + b[i].getNumInteriorRing() > 0 ? 1 : 0;
            va += sa[i].length;
            vb += sb[i].length;
        }
        System.out.printf("%d pairs, %d with a hole on either side; mean shell vertices a %.1f b %.1f%n", n, holes,
                va / (double) n, vb / (double) n);
        Map<String, IntConsumer> s = new LinkedHashMap<>();
        TafbmMorpher morpher = new TafbmMorpher();
        s.put("TOTAL plan", i -> morpher.plan(ra[i], rb[i]));
        s.put("forMorph x2", i -> {
            MorphInput.forMorph(ra[i], "detailed");
            MorphInput.forMorph(rb[i], "generalized");
        });
        s.put("  getCoordinates x2", i -> {
            ra[i].getCoordinates();
            rb[i].getCoordinates();
        });
        s.put("  cleanCcw shells x2", i -> {
            Rings.cleanCcw(ra[i].getExteriorRing());
            Rings.cleanCcw(rb[i].getExteriorRing());
        });
        s.put("  closed x2", i -> {
            Rings.closed(sa[i], true);
            Rings.closed(sb[i], true);
        });
        Coordinate[][] ca = new Coordinate[n][];
        Coordinate[][] cb = new Coordinate[n][];
        for (int i = 0; i < n; i++) {
            ca[i] = Rings.closed(sa[i], true);
            cb[i] = Rings.closed(sb[i], true);
        }
        s.put("  isSimpleCcwRing x2", i -> {
            Validity.isSimpleCcwRing(ca[i]);
            Validity.isSimpleCcwRing(cb[i]);
        });
        s.put("copy x2", i -> {
            ra[i].copy();
            rb[i].copy();
        });
        s.put("centroids x2 + area b", i -> {
            a[i].getCentroid();
            b[i].getCentroid();
            b[i].getArea();
        });
        s.put("HoleMatching.of", i -> HoleMatching.of(a[i], b[i]));
        GeometryFactory f = NlsPairs.FACTORY;
        s.put("Gates.of", i -> Gates.of(f, a[i], b[i], sa[i], sb[i], hm[i]));
        Map<String, double[]> times = new LinkedHashMap<>();
        for (String k : s.keySet()) {
            times.put(k, new double[rounds]);
        }
        for (int r = 0; r < rounds; r++) {
            for (Map.Entry<String, IntConsumer> e : s.entrySet()) {
                long t0 = CPU.getCurrentThreadCpuTime();
                for (int i = 0; i < n; i++) {
                    e.getValue().accept(i);
                }
                times.get(e.getKey())[r] = (CPU.getCurrentThreadCpuTime() - t0) / 1e3 / n;
            }
        }
        times.forEach((k, v) -> {
            double[] rest = java.util.Arrays.copyOfRange(v, rounds / 2, rounds);
            java.util.Arrays.sort(rest);
            System.out.printf("%-40s %9.2f %9.2f%n", k, rest[rest.length / 2], rest[0]);
        });
    }
}
