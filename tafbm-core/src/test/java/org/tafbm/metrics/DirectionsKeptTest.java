package org.tafbm.metrics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;
import static org.tafbm.metrics.TestPolygons.transform;
import static org.tafbm.metrics.TestPolygons.wkt;

import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;

class DirectionsKeptTest {
    static final Polygon A = wkt("POLYGON ((0 0, 6 0, 6 2, 3 2, 3 4, 0 4, 0 0))");
    static final Polygon B = wkt("POLYGON ((0 0, 6 0, 6 4, 0 4, 0 0))");

    static Polygon rotated(Polygon p, double degrees) {
        return transform(p, AffineTransformation.rotationInstance(Math.toRadians(degrees), 3, 2));
    }

    @Test
    void theEndsKeepEverything() {
        assertThat(DirectionsKept.share(A, A, B, 2)).isEqualTo(1.0);
        assertThat(DirectionsKept.share(B, A, B, 2)).isEqualTo(1.0);
        assertThat(DirectionsKept.share(TestPolygons.reversed(B), A, B, 2)).isEqualTo(1.0);
    }

    @Test
    void aRotatedShapeKeepsNothingOutsideTheTolerance() {
        assertThat(DirectionsKept.share(rotated(B, 45), A, B, 2)).isEqualTo(0.0);
        assertThat(DirectionsKept.share(rotated(B, 1.5), A, B, 2)).isEqualTo(1.0);
        assertThat(DirectionsKept.share(rotated(B, 2.5), A, B, 2)).isEqualTo(0.0);
    }

    /** b turned by 6° from a: a side at 3° is between its a direction and the nearest b direction. */
    @Test
    void directionsBetweenASideOfAAndTheNearestOfBAreKept() {
        Polygon b6 = rotated(B, 6);
        assertThat(DirectionsKept.share(rotated(A, 3), A, b6, 1)).isEqualTo(1.0);
        assertThat(DirectionsKept.share(rotated(A, 7.5), A, b6, 1)).isEqualTo(0.0);
        assertThat(DirectionsKept.share(rotated(A, -1.5), A, b6, 1)).isEqualTo(0.0);
        DirectionsKept k = DirectionsKept.of(A, b6, 1);
        assertThat(k.isKept(Math.toRadians(93))).isTrue();
        assertThat(k.isKept(Math.toRadians(-87))).isTrue(); // the downward sides: 270° → 276°
        assertThat(k.isKept(Math.toRadians(45))).isFalse();
    }

    /** Length-weighted: of the trapezoid's sides 4 + 2 + 4 are axis-parallel, the slanted one (√20) is not. */
    @Test
    void shareIsByLength() {
        Polygon trapezoid = wkt("POLYGON ((0 0, 4 0, 4 2, 0 4, 0 0))");
        assertThat(DirectionsKept.share(trapezoid, B, B, 2)).isCloseTo(10 / (10 + Math.sqrt(20)), within(1e-12));
    }

    @Test
    void badInput() {
        assertThatThrownBy(() -> DirectionsKept.of(A, wkt("POLYGON EMPTY"), 2))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("empty");
        assertThatThrownBy(() -> DirectionsKept.of(A, B, 90)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("[0, 90)");
        assertThatThrownBy(() -> DirectionsKept.share(wkt("POLYGON EMPTY"), A, B, 2))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
