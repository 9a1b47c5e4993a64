package org.tafbm.morph;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.tafbm.testdata.NlsPairs;
import org.tafbm.testdata.Shapes;

/** ClipArea's estimate ± bound holds the overlay's intersection area, for convex and other clip rings. */
class ClipAreaTest {
    @Test
    void convexity() {
        assertThat(ClipArea.isConvex(ring("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))"))).isTrue();
        assertThat(ClipArea.isConvex(ring("POLYGON ((0 0, 0 4, 4 4, 4 0, 0 0))"))).isTrue(); // clockwise
        assertThat(ClipArea.isConvex(ring("POLYGON ((0 0, 2 0, 2 0, 4 0, 4 4, 0 4, 0 0))"))).isTrue();
        assertThat(ClipArea.isConvex(ring("POLYGON ((0 0, 4 0, 4 4, 2 1, 0 4, 0 0))"))).isFalse();
        assertThat(ClipArea.isConvex(ring("POLYGON ((0 0, 4 0, 4 1, 1 1, 1 4, 0 4, 0 0))"))).isFalse();
    }

    @Test
    void holdsTheOverlayAreaOnRealHoles() {
        int checked = 0;
        for (NlsPairs.Pair p : NlsPairs.all()) {
            for (int i = 0; i < p.detailed().getNumInteriorRing(); i++) {
                for (int j = 0; j < p.generalized().getNumInteriorRing(); j++) {
                    checked += check(hole(p.detailed(), i), hole(p.generalized(), j), p.id());
                }
            }
            // a's shell against b's and its holes: large rings, most of them not convex
            checked += check(hole(p.detailed(), -1), hole(p.generalized(), -1), p.id());
        }
        assertThat(checked).isGreaterThan(1200);
    }

    @Test
    void holdsTheOverlayAreaOnRandomRings() {
        Random rnd = new Random(5);
        int checked = 0;
        for (int k = 0; k < 2000; k++) {
            checked += check(star(rnd), star(rnd), "random " + k);
        }
        assertThat(checked).isEqualTo(4000);
    }

    /** Both ways round, each with the convexity flag as it is: 2. */
    private static int check(Polygon x, Polygon y, String what) {
        double want = OverlayNGRobust.overlay(x, y, OverlayNG.INTERSECTION).getArea();
        Coordinate[] rx = x.getExteriorRing().getCoordinates();
        Coordinate[] ry = y.getExteriorRing().getCoordinates();
        for (double[] got : new double[][] {ClipArea.overlap(rx, ry, ClipArea.isConvex(ry)),
            ClipArea.overlap(ry, rx, ClipArea.isConvex(rx))}) {
            assertThat(Math.abs(got[0] - want)).as(what + ": " + x + " / " + y).isLessThanOrEqualTo(got[1]);
            assertThat(got[1]).as(what).isLessThan(1e-6 * Math.max(1, Math.min(x.getArea(), y.getArea())));
        }
        return 2;
    }

    /** A random star-shaped ring about (10, 10) (simple, often not convex) on a 0.5 grid, so edges often meet. */
    private static Polygon star(Random rnd) {
        int n = 3 + rnd.nextInt(9);
        Coordinate[] c = new Coordinate[n + 1];
        double cx = 8 + rnd.nextInt(5);
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * (i + 0.8 * rnd.nextDouble()) / n;
            double r = 1 + rnd.nextInt(8);
            c[i] = new Coordinate(Math.round(2 * (cx + r * Math.cos(a))) / 2.0, Math.round(2 * (10 + r * Math.sin(a)))
                    / 2.0);
        }
        c[n] = c[0].copy();
        Polygon p = NlsPairs.FACTORY.createPolygon(c);
        return p.isValid() && p.getArea() > 0 ? p : star(rnd);
    }

    private static Polygon hole(Polygon p, int i) {
        return NlsPairs.FACTORY.createPolygon((i < 0 ? p.getExteriorRing() : p.getInteriorRingN(i)).getCoordinates());
    }

    private static Coordinate[] ring(String wkt) {
        return Shapes.polygon(wkt).getExteriorRing().getCoordinates();
    }
}
