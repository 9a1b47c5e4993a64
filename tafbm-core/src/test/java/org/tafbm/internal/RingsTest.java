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
}
