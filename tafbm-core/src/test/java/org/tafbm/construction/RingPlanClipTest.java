package org.tafbm.construction;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.internal.Rings;
import org.tafbm.matching.SideMatcher;

/** {@link RingPlan#atClipped}: a slot cut off at a share of its depth, square to its first wall. */
class RingPlanClipTest {
    private static final GeometryFactory F = new GeometryFactory();

    /** A 40 × 20 m block with a 30 m deep, 4 m wide slot from its west side (the ring CCW from (0 0)). */
    private static final String SLOT = "POLYGON ((0 0, 40 0, 40 20, 0 20, 0 12, 30 12, 30 8, 0 8, 0 0))";

    private static Polygon read(String wkt) throws Exception {
        return (Polygon) new WKTReader(F).read(wkt);
    }

    /** The plan of a ring onto itself: every g gives the ring, so only the clip changes it. */
    private static RingPlan identity(Polygon p) {
        Coordinate[] r = Rings.cleanCcw(p.getExteriorRing());
        return RingPlan.of(SideMatcher.match(r, r, 5, 20), null, RingPlan.Pin.CENTRE,
                p.getCentroid().getCoordinate(), null);
    }

    /** WKT comparison after rounding to 1e-9 (the construction's own rounding) and normalization. */
    private static void assertSame(Polygon got, Polygon want) {
        Coordinate[] c = got.getExteriorRing().getCoordinates();
        for (Coordinate x : c) {
            x.x = Math.rint(x.x * 1e9) / 1e9 + 0.0;
            x.y = Math.rint(x.y * 1e9) / 1e9 + 0.0;
        }
        Polygon rounded = F.createPolygon(c);
        assertThat(rounded.isValid()).isTrue();
        assertThat(rounded.norm().toText()).isEqualTo(want.norm().toText());
    }

    private static int vertex(RingPlan plan, double x, double y) {
        Coordinate[] v = plan.vertices(0.5);
        for (int i = 0; i < v.length; i++) {
            if (v[i].distance(new Coordinate(x, y)) < 1e-9) {
                return i;
            }
        }
        throw new AssertionError("no plan vertex at " + x + " " + y);
    }

    private static int[] slot(RingPlan plan) {
        return new int[] {vertex(plan, 0, 12), vertex(plan, 30, 12), vertex(plan, 0, 8)};
    }

    @Test
    void halfTheShareCutsTheSlotAtHalfItsDepth() throws Exception {
        RingPlan plan = identity(read(SLOT));
        Coordinate[] r = plan.atClipped(0.5, new int[][] {slot(plan)}, new double[] {0.5});
        Polygon got = F.createPolygon(r);
        Polygon want = read("POLYGON ((0 0, 40 0, 40 20, 0 20, 0 12, 15 12, 15 8, 0 8, 0 0))");
        assertSame(got, want);
    }

    @Test
    void theWholeShareLeavesTheRingAsItIs() throws Exception {
        RingPlan plan = identity(read(SLOT));
        assertSame(F.createPolygon(plan.atClipped(0.5, new int[][] {slot(plan)}, new double[] {1})), read(SLOT));
    }

    /** The line is square to the first wall, and the part of an end wall that jogs beyond it goes with it. */
    @Test
    void aJoggingEndWallIsCutByOneLineSquareToTheWall() throws Exception {
        Polygon a = read("POLYGON ((0 0, 40 0, 40 20, 0 20, 0 12, 30 12, 30 11, 31 11, 31 9, 30 9, 30 8, 0 8, 0 0))");
        RingPlan plan = identity(a);
        int[] s = {vertex(plan, 0, 12), vertex(plan, 30, 12), vertex(plan, 0, 8)};
        // deepest 31 m: 0.9 of it is 27.9 m
        Polygon got = F.createPolygon(plan.atClipped(0.5, new int[][] {s}, new double[] {0.9}));
        Polygon want = read("POLYGON ((0 0, 40 0, 40 20, 0 20, 0 12, 27.9 12, 27.9 8, 0 8, 0 0))");
        assertSame(got, want);
        // SlotSpike gives the end wall's first corner beyond the jog, (31 11): the wall is still the longest side
        int[] spiked = {vertex(plan, 0, 12), vertex(plan, 31, 11), vertex(plan, 0, 8)};
        assertSame(F.createPolygon(plan.atClipped(0.5, new int[][] {spiked}, new double[] {0.9})), want);
        // 30.5 m: only the jog's tip is cut
        Polygon tip = F.createPolygon(plan.atClipped(0.5, new int[][] {s}, new double[] {30.5 / 31}));
        Polygon tipWant = read("POLYGON ((0 0, 40 0, 40 20, 0 20, 0 12, 30 12, 30 11, 30.5 11, 30.5 9, 30 9, 30 8, "
                + "0 8, 0 0))");
        assertSame(tip, tipWant);
    }

    /** Two slots whose runs share vertices are refused, not cut into a ring that crosses itself. */
    @Test
    void overlappingSlotsAreRefused() throws Exception {
        RingPlan plan = identity(read(SLOT));
        assertThatThrownBy(() -> plan.atClipped(0.5, new int[][] {slot(plan), slot(plan)}, new double[] {0.5, 0.5}))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("slot 1");
    }

    @Test
    void sharesOutsideTheUnitIntervalAreRefused() throws Exception {
        RingPlan plan = identity(read(SLOT));
        assertThatThrownBy(() -> plan.atClipped(0.5, new int[][] {slot(plan)}, new double[] {0}))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("share");
        assertThatThrownBy(() -> plan.atClipped(0.5, new int[][] {slot(plan)}, new double[0]))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("1 slots but 0 shares");
    }
}
