package org.tafbm.morph;

import org.locationtech.jts.geom.Polygon;
import org.tafbm.testdata.NlsPairs;
import org.tafbm.testdata.Shapes;

public final class Explore7 {
    static Polygon shell(Polygon p) { return p.getFactory().createPolygon(p.getExteriorRing().getCoordinates()); }
    public static void main(String[] args) {
        NlsPairs.Pair p = NlsPairs.byId(args[0]);
        TafbmPlan plan = new TafbmMorpher().plan(p.detailed(), p.generalized());
        double g = Double.parseDouble(args[1]);
        Polygon x = plan.at(g), y = plan.at(g + 0.01);
        System.out.println("shell jump " + Shapes.regionHausdorff(shell(x), shell(y), 1));
        for (int i = 0; i < x.getNumInteriorRing(); i++) {
            Polygon hx = x.getFactory().createPolygon(x.getInteriorRingN(i).getCoordinates());
            Polygon hy = x.getFactory().createPolygon(y.getInteriorRingN(i).getCoordinates());
            System.out.println("hole " + i + " jump " + Shapes.regionHausdorff(hx, hy, 1));
        }
        System.out.println("shells a-b " + Shapes.regionHausdorff(shell(p.detailed()), shell(p.generalized()), 1));
        System.out.println(x);
    }
}
