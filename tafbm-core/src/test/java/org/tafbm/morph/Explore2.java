package org.tafbm.morph;

import org.locationtech.jts.geom.Coordinate;
import org.tafbm.internal.RingPlan;
import org.tafbm.internal.Rings;
import org.tafbm.matching.SideMatcher;
import org.tafbm.matching.SideMatching;
import org.tafbm.testdata.NlsPairs;

public final class Explore2 {
    public static void main(String[] args) {
        NlsPairs.Pair p = NlsPairs.byId(args[0]);
        System.out.println("A " + p.detailed());
        System.out.println("B " + p.generalized());
        Coordinate[] ca = Rings.cleanCcw(p.detailed().getExteriorRing());
        Coordinate[] cb = Rings.cleanCcw(p.generalized().getExteriorRing());
        SideMatching m = SideMatcher.match(ca, cb, 0.5 * Math.sqrt(p.generalized().getArea()), 20);
        for (int j = 0; j <= m.sizeB(); j++) System.out.print(m.split(j) + " ");
        System.out.println(" na=" + m.sizeA() + " nb=" + m.sizeB());
        for (int i = 0; i < m.sizeA(); i++) System.out.println(i + " " + m.vertexA(i) + " subset=" + m.subsetOf(i) + " hom=" + m.isHomogeneous(i) + " ins=" + m.isInserted(i));
        for (int j = 0; j < m.sizeB(); j++) System.out.println("b" + j + " " + m.vertexB(j));
        RingPlan rp = RingPlan.of(m, null, RingPlan.Pin.CENTRE, p.detailed().getCentroid().getCoordinate());
        for (String gs : args[1].split(",")) {
            double g = Double.parseDouble(gs);
            Coordinate[] r = rp.at(g);
            System.out.println("g=" + g + " " + (r == null ? "null" : p.detailed().getFactory().createPolygon(r)));
        }
    }
}
