package org.tafbm.morph;

import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.tafbm.testdata.NlsPairs;

/** Diagnostics, not a test: run with java -cp. */
public final class Explore {
    public static void main(String[] args) {
        TafbmOptions o = TafbmOptions.defaults();
        if (args.length > 0) o = o.withAngleTolerance(Double.parseDouble(args[0]));
        if (args.length > 1) o = o.withStartPoint(TafbmOptions.StartPoint.valueOf(args[1]));
        TafbmMorpher m = new TafbmMorpher(o);
        int fallbacks = 0, invalid = 0, total = 0, pairsWithFb = 0;
        java.util.Map<String, Integer> reasons = new java.util.TreeMap<>();
        long t0 = System.nanoTime();
        for (NlsPairs.Pair p : NlsPairs.all()) {
            MorphPlan plan = m.plan(p.detailed(), p.generalized());
            boolean any = false;
            for (int k = 1; k < 100; k++) {
                MorphResult r = plan.evaluate(k / 100.0);
                total++;
                if (r.isFallback()) { fallbacks++; any = true; reasons.merge(r.reason(), 1, Integer::sum);
                    if (args.length > 2) System.out.println(p.id() + " g=" + k / 100.0 + " " + r.reason()); }
                if (!IsValidOp.isValid(r.geometry())) invalid++;
            }
            if (any) pairsWithFb++;
        }
        System.out.println(o + " total=" + total + " fallbacks=" + fallbacks + " pairs=" + pairsWithFb
                + " invalid=" + invalid + " " + reasons + " ms=" + (System.nanoTime() - t0) / 1e6);
    }
}
