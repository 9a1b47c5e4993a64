package org.tafbm.internal;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.LinearRing;
import org.tafbm.testdata.Shapes;

/** Ring cleaning: which vertices {@link Rings#cleanCcw} drops as collinear (turn below COLLINEAR_TURN). */
class RingsTest {
    /** A 10 m square whose top side has a middle vertex raised by d: the turn there is about 0.4 d radians. */
    private static Coordinate[] cleanedWithBump(double d) {
        LinearRing r = Shapes.polygon("POLYGON ((0 0, 10 0, 10 10, 5 " + (10 + d) + ", 0 10, 0 0))").getExteriorRing();
        return Rings.cleanCcw(r);
    }

    @Test
    void dropsAVertexWhoseTurnIsBelowTheThresholdAndKeepsOneJustAbove() {
        // both turns are far below the 1e-6 cross/dot ratio, so atan2 decides them (the cheap test only settles
        // clearly bent corners): 4e-11 rad is dropped, 4e-9 rad (four times COLLINEAR_TURN) kept
        assertThat(cleanedWithBump(1e-10)).hasSize(4);
        assertThat(cleanedWithBump(1e-8)).hasSize(5);
        assertThat(Math.abs(Rings.turn(new Coordinate(10, 10), new Coordinate(5, 10 + 1e-8), new Coordinate(0, 10))))
                .isGreaterThan(Rings.COLLINEAR_TURN);
    }

    @Test
    void keepsClearlyBentVertices() {
        assertThat(cleanedWithBump(1e-3)).hasSize(5);
        assertThat(cleanedWithBump(-1)).hasSize(5);
    }

    @Test
    void cleansRepeatsCollinearRunsAndTheWrapAndNeverTouchesTheInput() {
        // clockwise, a repeated corner, collinear vertices on two sides, and a repeated closing point
        LinearRing cw = Shapes.polygon("POLYGON ((0 0, 0 5, 0 10, 10 10, 10 10, 10 0, 5 0, 0 0))").getExteriorRing();
        Coordinate[] before = cw.copy().getCoordinates();
        assertThat(text(Rings.cleanCcw(cw))).isEqualTo("10 0, 10 10, 0 10, 0 0"); // the cleaned ring reversed
        // openCcw keeps the collinear vertices and reads a clockwise ring backwards from its first vertex
        assertThat(text(Rings.openCcw(cw))).isEqualTo("0 0, 5 0, 10 0, 10 10, 0 10, 0 5");
        assertThat(cw.getCoordinates()).isEqualTo(before);
        // the first vertex collinear (its neighbours are the last and the second), and a repeated closing point
        LinearRing wrap = org.tafbm.testdata.NlsPairs.FACTORY.createLinearRing(new Coordinate[] {new Coordinate(5, 0), new Coordinate(10, 0),
            new Coordinate(10, 10), new Coordinate(0, 10), new Coordinate(0, 0), new Coordinate(5, 0),
            new Coordinate(5, 0)});
        assertThat(text(Rings.cleanCcw(wrap))).isEqualTo("10 0, 10 10, 0 10, 0 0");
        assertThat(text(Rings.openCcw(wrap))).isEqualTo("5 0, 10 0, 10 10, 0 10, 0 0");
        // a run of collinear vertices on one side: all of them go
        LinearRing run = Shapes.polygon("POLYGON ((0 0, 2 0, 4 0, 6 0, 10 0, 10 10, 0 10, 0 0))").getExteriorRing();
        assertThat(text(Rings.cleanCcw(run))).isEqualTo("0 0, 10 0, 10 10, 0 10");
    }

    private static String text(Coordinate[] c) {
        StringBuilder b = new StringBuilder();
        for (Coordinate p : c) {
            b.append(b.length() == 0 ? "" : ", ").append(fmt(p.x)).append(' ').append(fmt(p.y));
        }
        return b.toString();
    }

    private static String fmt(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }
}
