package org.tafbm.morph;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.tafbm.testdata.NlsPairs;

/**
 * CourtyardSlit decides whether a hole is open at the other end (at least {@link CourtyardSlit#OPEN} of it outside the
 * other end's shell) without an overlay where {@link ClipArea}'s estimate is far enough from the line: it must decide
 * as the overlay's difference area does, on holes about the NLS footprints' corners and on their real courtyards.
 */
class CourtyardSlitShortcutTest {
    private static final GeometryFactory F = NlsPairs.FACTORY;

    @Test
    void openAsTheOverlaySays() {
        Random rnd = new Random(9);
        int open = 0;
        int closed = 0;
        for (NlsPairs.Pair p : NlsPairs.all()) {
            Polygon shell = F.createPolygon(p.detailed().getExteriorRing().getCoordinates());
            Coordinate[] c = shell.getCoordinates();
            for (int k = 0; k < 6; k++) {
                // a rectangle (convex) or an L (not) about a vertex of the shell: partly in, partly out
                Coordinate v = c[rnd.nextInt(c.length - 1)];
                double w = 1 + rnd.nextDouble() * 8;
                double h = 1 + rnd.nextDouble() * 8;
                double x = v.x - rnd.nextDouble() * w;
                double y = v.y - rnd.nextDouble() * h;
                Polygon hole = F.createPolygon(k % 2 == 0
                        ? new Coordinate[] {new Coordinate(x, y), new Coordinate(x + w, y), new Coordinate(x + w, y + h),
                            new Coordinate(x, y + h), new Coordinate(x, y)}
                        : new Coordinate[] {new Coordinate(x, y), new Coordinate(x + w, y),
                            new Coordinate(x + w, y + h / 2), new Coordinate(x + w / 2, y + h / 2),
                            new Coordinate(x + w / 2, y + h), new Coordinate(x, y + h), new Coordinate(x, y)});
                boolean want = OverlayNGRobust.overlay(hole, shell, OverlayNG.DIFFERENCE).getArea()
                        >= CourtyardSlit.OPEN * hole.getArea();
                assertThat(CourtyardSlit.open(hole, shell)).as(p.id() + " " + hole).isEqualTo(want);
                open += want ? 1 : 0;
                closed += want ? 0 : 1;
            }
            for (int j = 0; j < p.generalized().getNumInteriorRing(); j++) { // the real courtyards of b
                Polygon hole = F.createPolygon(p.generalized().getInteriorRingN(j).getCoordinates());
                assertThat(CourtyardSlit.open(hole, shell)).as(p.id() + " hole " + j).isEqualTo(
                        OverlayNGRobust.overlay(hole, shell, OverlayNG.DIFFERENCE).getArea()
                                >= CourtyardSlit.OPEN * hole.getArea());
            }
        }
        assertThat(open).isGreaterThan(300);
        assertThat(closed).isGreaterThan(300);
    }
}
