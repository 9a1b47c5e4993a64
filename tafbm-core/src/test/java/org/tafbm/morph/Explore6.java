package org.tafbm.morph;

import org.tafbm.testdata.NlsPairs;
import org.tafbm.testdata.Shapes;

public final class Explore6 {
    public static void main(String[] args) {
        NlsPairs.Pair p = NlsPairs.byId(args[0]);
        TafbmPlan plan = new TafbmMorpher().plan(p.detailed(), p.generalized());
        double hab = Shapes.regionHausdorff(p.detailed(), p.generalized(), 0.5);
        System.out.println("hab=" + hab + " matched=" + plan.matchedHoles() + " lonely=" + plan.unmatchedHoles());
        MorphResult prev = plan.evaluate(0);
        for (int k = 1; k <= 100; k++) {
            MorphResult r = plan.evaluate(k / 100.0);
            double j = Shapes.regionHausdorff(prev.geometry(), r.geometry(), 0.5) / (0.01 * hab);
            if (j > 3 || args.length > 1) System.out.println(k + " " + r.status() + " jump=" + j + " holes=" + r.geometry().getNumInteriorRing());
            prev = r;
        }
        if (args.length > 2) System.out.println(plan.at(Double.parseDouble(args[2])));
    }
}
