package org.tafbm.morph;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.tafbm.testdata.NlsPairs;
import org.tafbm.testdata.Shapes;

/**
 * HoleMatching decides some pairs without an overlay (a lone candidate with a vertex inside the other hole; holes
 * whose rings neither meet nor nest) and orders the others by ClipArea's estimates where they are far enough apart:
 * the pairs must be those of the plain rule, greedy by the overlay's intersection area, largest first, in that order
 * (ties included: the grid's holes often overlap by the same area).
 */
class HoleMatchingTest {
    private static final GeometryFactory F = NlsPairs.FACTORY;

    @Test
    void nestedDisjointAndTouchingHoles() {
        Polygon a = Shapes.polygon("POLYGON ((0 0, 20 0, 20 20, 0 20, 0 0), (2 2, 8 2, 8 8, 2 8, 2 2))");
        Polygon inner = Shapes.polygon("POLYGON ((0 0, 20 0, 20 20, 0 20, 0 0), (3 3, 7 3, 7 7, 3 7, 3 3))");
        Polygon touching = Shapes.polygon("POLYGON ((0 0, 20 0, 20 20, 0 20, 0 0), (8 8, 12 8, 12 12, 8 12, 8 8))");
        // an L-shaped hole whose envelope holds a's hole but which does not overlap it
        Polygon around = Shapes.polygon("POLYGON ((0 0, 20 0, 20 20, 0 20, 0 0),"
                + " (1 9, 10 9, 10 1, 11 1, 11 10, 1 10, 1 9))");
        assertThat(HoleMatching.of(a, inner).pairs()).isDeepEqualTo(new int[][] {{0, 0}});
        assertThat(HoleMatching.of(inner, a).pairs()).isDeepEqualTo(new int[][] {{0, 0}});
        assertThat(HoleMatching.of(a, touching).pairs()).isEmpty();
        assertThat(HoleMatching.of(a, around).pairs()).isEmpty();
        assertThat(HoleMatching.of(a, a).pairs()).isDeepEqualTo(new int[][] {{0, 0}});
    }

    @Test
    void randomHolesMatchAsTheOverlayRuleDoes() {
        Random rnd = new Random(12);
        int paired = 0;
        int unpaired = 0;
        for (int k = 0; k < 3000; k++) {
            Polygon a = holed(rnd, 1 + rnd.nextInt(3));
            Polygon b = holed(rnd, 1 + rnd.nextInt(3));
            int[][] got = HoleMatching.of(a, b).pairs();
            int[][] want = reference(a, b);
            assertThat(got).as(a.toText() + " / " + b.toText()).isDeepEqualTo(want);
            paired += got.length;
            unpaired += a.getNumInteriorRing() - got.length;
        }
        assertThat(paired).isGreaterThan(600);
        assertThat(unpaired).isGreaterThan(600);
    }

    @Test
    void congruentOverlapsTieAsTheOverlaySays() {
        // two copies of the same pair of overlapping holes, at map coordinates, the second moved and its hole of a
        // read the other way round: the true areas tie, the overlay's and the estimates differ in their last bits
        // and disagree on the order about a time in four; the order must be the overlay's
        Random rnd = new Random(3);
        for (int k = 0; k < 400; k++) {
            double x = 380_000 + rnd.nextDouble() * 1000;
            double y = 6_670_000 + rnd.nextDouble() * 1000;
            double turn = rnd.nextDouble();
            double ox = 7.3 + rnd.nextDouble();
            double oy = rnd.nextDouble();
            double dx = 0.5 + rnd.nextDouble();
            double dy = rnd.nextDouble();
            LinearRing shell = rect(x - 5, y - 5, 20, 20, 0);
            Polygon a = F.createPolygon(shell, new LinearRing[] {rect(x, y, 3, 2, turn),
                rect(x + ox, y + oy, 3, 2, turn).reverse()});
            Polygon b = F.createPolygon(shell, new LinearRing[] {rect(x + dx, y + dy, 2.5, 2.2, turn + 0.3),
                rect(x + ox + dx, y + oy + dy, 2.5, 2.2, turn + 0.3)});
            assertThat(HoleMatching.of(a, b).pairs()).as(a.toText() + " / " + b.toText())
                    .isDeepEqualTo(reference(a, b));
        }
    }

    /** A w × h rectangle from (x, y), turned by the angle (radians). */
    private static LinearRing rect(double x, double y, double w, double h, double turn) {
        double c = Math.cos(turn);
        double s = Math.sin(turn);
        return F.createLinearRing(new Coordinate[] {new Coordinate(x, y), new Coordinate(x + w * c, y + w * s),
            new Coordinate(x + w * c - h * s, y + w * s + h * c), new Coordinate(x - h * s, y + h * c),
            new Coordinate(x, y)});
    }

    /** Holes of a random 3 × 3 grid cell size, in a 40 × 40 shell; they may touch, never overlap each other. */
    private static Polygon holed(Random rnd, int holes) {
        List<LinearRing> rings = new ArrayList<>();
        boolean[] used = new boolean[9];
        for (int h = 0; h < holes; h++) {
            int cell = rnd.nextInt(9);
            if (used[cell]) {
                continue;
            }
            used[cell] = true;
            double x = 2 + 12 * (cell % 3) + rnd.nextInt(4);
            double y = 2 + 12 * (cell / 3) + rnd.nextInt(4);
            double w = 1 + rnd.nextInt(8);
            double t = 1 + rnd.nextInt(8);
            int kind = rnd.nextInt(3);
            // rectangles and triangles are convex (ClipArea clips by them); L shapes are not (a fan of triangles)
            Coordinate[] c = kind == 0
                    ? new Coordinate[] {new Coordinate(x, y), new Coordinate(x + w, y), new Coordinate(x + w, y + t),
                        new Coordinate(x, y + t), new Coordinate(x, y)}
                    : kind == 1 ? new Coordinate[] {new Coordinate(x, y), new Coordinate(x + w, y),
                        new Coordinate(x, y + t), new Coordinate(x, y)}
                    : new Coordinate[] {new Coordinate(x, y), new Coordinate(x + w + 1, y),
                        new Coordinate(x + w + 1, y + 1), new Coordinate(x + 1, y + 1),
                        new Coordinate(x + 1, y + t + 1), new Coordinate(x, y + t + 1), new Coordinate(x, y)};
            rings.add(F.createLinearRing(c));
        }
        LinearRing shell = F.createLinearRing(new Coordinate[] {new Coordinate(0, 0), new Coordinate(40, 0),
            new Coordinate(40, 40), new Coordinate(0, 40), new Coordinate(0, 0)});
        return F.createPolygon(shell, rings.toArray(new LinearRing[0]));
    }

    /** The plain rule: every pair's overlay area, greedy from the largest. */
    private static int[][] reference(Polygon a, Polygon b) {
        List<double[]> overlaps = new ArrayList<>();
        for (int i = 0; i < a.getNumInteriorRing(); i++) {
            for (int j = 0; j < b.getNumInteriorRing(); j++) {
                double area = OverlayNGRobust.overlay(F.createPolygon(a.getInteriorRingN(i).getCoordinates()),
                        F.createPolygon(b.getInteriorRingN(j).getCoordinates()), OverlayNG.INTERSECTION).getArea();
                if (area > 0) {
                    overlaps.add(new double[] {area, i, j});
                }
            }
        }
        overlaps.sort((x, y) -> Double.compare(y[0], x[0]));
        boolean[] usedA = new boolean[a.getNumInteriorRing()];
        boolean[] usedB = new boolean[b.getNumInteriorRing()];
        List<int[]> out = new ArrayList<>();
        for (double[] o : overlaps) {
            int i = (int) o[1];
            int j = (int) o[2];
            if (!usedA[i] && !usedB[j]) {
                usedA[i] = true;
                usedB[j] = true;
                out.add(new int[] {i, j});
            }
        }
        return out.toArray(new int[0][]);
    }
}
