package org.tafbm.morph;

import org.tafbm.testdata.NlsPairs;

public final class Explore3 {
    public static void main(String[] args) {
        NlsPairs.Pair p = NlsPairs.byId(args[0]);
        double s = Math.sqrt(p.generalized().getArea());
        for (double rf : new double[] {0.05, 0.1, 0.2, 0.3, 0.5, 1, 2}) {
            for (double d : new double[] {10, 20, 30, 45}) {
                TafbmPlan plan = new TafbmMorpher(TafbmOptions.defaults().withMatchRadius(rf * s).withAngleTolerance(d)).plan(p.detailed(), p.generalized());
                int fb = 0;
                for (int k = 1; k < 100; k++) if (plan.evaluate(k / 100.0).isFallback()) fb++;
                System.out.print("r=" + rf + " d=" + d + " fb=" + fb + "; ");
            }
            System.out.println();
        }
    }
}
