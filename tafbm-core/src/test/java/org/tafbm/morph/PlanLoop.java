package org.tafbm.morph;

import java.util.List;
import org.tafbm.testdata.NlsPairs;

/** Speed-work diagnostic, not a test: plans every NLS pair in a loop for a profiler ({@code [seconds] [gates]}: with gates, only HoleMatching and Gates of the pairs with holes). */
public final class PlanLoop {
    private PlanLoop() {
    }

    public static void main(String[] args) {
        double seconds = args.length > 0 ? Double.parseDouble(args[0]) : 30;
        List<NlsPairs.Pair> all = NlsPairs.all();
        TafbmMorpher m = new TafbmMorpher();
        boolean gates = args.length > 1 && args[1].equals("gates");
        long end = System.nanoTime() + (long) (seconds * 1e9);
        long n = 0;
        while (System.nanoTime() < end) {
            for (NlsPairs.Pair p : all) {
                if (!gates) {
                    m.plan(p.detailed(), p.generalized());
                } else if (p.detailed().getNumInteriorRing() + p.generalized().getNumInteriorRing() > 0) {
                    var sa = org.tafbm.internal.Rings.cleanCcw(p.detailed().getExteriorRing());
                    var sb = org.tafbm.internal.Rings.cleanCcw(p.generalized().getExteriorRing());
                    HoleMatching h = HoleMatching.of(p.detailed(), p.generalized());
                    Gates.of(p.detailed().getFactory(), p.detailed(), p.generalized(), sa, sb, h);
                }
            }
            n++;
        }
        System.out.println(n + " rounds");
    }
}
