package org.tafbm.morph;

import org.locationtech.jts.geom.Coordinate;
import org.tafbm.internal.RingPlan;
import org.tafbm.internal.Rings;
import org.tafbm.internal.Validity;
import org.tafbm.matching.SideMatcher;
import org.tafbm.matching.SideMatching;
import org.tafbm.testdata.NlsPairs;

public final class Explore5 {
    public static void main(String[] args) {
        NlsPairs.Pair p = NlsPairs.byId(args[0]);
        Coordinate[] ca = Rings.cleanCcw(p.detailed().getInteriorRingN(0));
        Coordinate[] cb = Rings.cleanCcw(p.generalized().getInteriorRingN(0));
        SideMatching m = SideMatcher.match(ca, cb, 0.5 * Math.sqrt(Math.abs(Rings.signedArea(cb))), 20);
        RingPlan rp = RingPlan.of(m, null, RingPlan.Pin.CENTRE, ca[0]);
        for (double g : new double[] {1e-12, 1e-9, 1e-6, 1e-3}) {
            Coordinate[] r = rp.at(g);
            System.out.println(g + " " + (r == null ? "null" : Validity.isSimpleCcwRing(r) + " " + p.detailed().getFactory().createLineString(r)));
        }
    }
}
