package org.tafbm.morph;

import org.locationtech.jts.algorithm.distance.DiscreteHausdorffDistance;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.testdata.NlsPairs;

public final class Explore4 {
    static double maxCornerDev(Polygon p, double minSide) {
        double worst = 0;
        for (int r = 0; r <= p.getNumInteriorRing(); r++) {
            Coordinate[] c = (r == 0 ? p.getExteriorRing() : p.getInteriorRingN(r - 1)).getCoordinates();
            int n = c.length - 1;
            // merge short sides away: use sides longer than minSide only
            java.util.List<double[]> dirs = new java.util.ArrayList<>();
            for (int i = 0; i < n; i++) {
                double dx = c[i + 1].x - c[i].x, dy = c[i + 1].y - c[i].y;
                if (Math.hypot(dx, dy) >= minSide) dirs.add(new double[] {Math.atan2(dy, dx)});
            }
            for (int i = 0; i < dirs.size(); i++) {
                double t = Math.toDegrees(dirs.get((i + 1) % dirs.size())[0] - dirs.get(i)[0]);
                t = ((t % 360) + 540) % 360 - 180;
                double dev = Math.min(Math.abs(Math.abs(t) - 90), Math.abs(t));
                dev = Math.min(dev, Math.abs(Math.abs(t) - 180));
                worst = Math.max(worst, dev);
            }
        }
        return worst;
    }

    public static void main(String[] args) {
        TafbmMorpher m = new TafbmMorpher();
        double worstRect = 0; String worstId = null; int rectPairs = 0;
        double worstJump = 0; String jumpId = null;
        double worstEnd = 0;
        for (NlsPairs.Pair p : NlsPairs.all()) {
            MorphPlan plan = m.plan(p.detailed(), p.generalized());
            boolean rect = maxCornerDev(p.detailed(), 0) <= 1 && maxCornerDev(p.generalized(), 0) <= 1;
            if (rect) rectPairs++;
            double hab = DiscreteHausdorffDistance.distance(p.detailed(), p.generalized());
            Polygon prev = plan.at(0);
            for (int k = 1; k <= 100; k++) {
                MorphResult r = plan.evaluate(k / 100.0);
                if (rect && !r.isFallback()) {
                    double d = maxCornerDev(r.geometry(), 0);
                    if (d > worstRect) { worstRect = d; worstId = p.id() + "@" + k; }
                }
                double j = hab < 1e-6 ? 0 : DiscreteHausdorffDistance.distance(prev, r.geometry()) / (0.01 * hab);
                if (j > worstJump) { worstJump = j; jumpId = p.id() + "@" + k + " " + r.status(); }
                prev = r.geometry();
            }
            double size = Math.sqrt(p.generalized().getArea());
            double e0 = DiscreteHausdorffDistance.distance(plan.at(1e-12), p.generalized()) / size;
            if (e0 > 1e-6) System.out.println("end0 " + p.id() + " " + e0 + " " + plan.evaluate(1e-12).status());
            worstEnd = Math.max(worstEnd, e0);
            if (hab == 0) System.out.println("hab0 " + p.id() + " " + p.detailed() + " " + p.generalized());
            worstEnd = Math.max(worstEnd, DiscreteHausdorffDistance.distance(plan.at(1 - 1e-12), p.detailed()) / size);
        }
        System.out.println("rectPairs=" + rectPairs + " worstRect=" + worstRect + " " + worstId);
        System.out.println("worstJump=" + worstJump + " " + jumpId + " worstEnd=" + worstEnd);
    }
}
